"""Commands that export a planned run for the digital twin: export urscript, export vc."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, TypeVar

import click

from ..registry.entries import DEFAULT_HEURISTIC, DEFAULT_PLANNER
from .group import EXIT_CODES, echo_warnings, load_cell_file, main

if TYPE_CHECKING:  # annotations only: the CLI starts without the cell's modules
    from ..cell.run.schedule import Schedule
    from ..hrc.cellfile import CellFile

Command = TypeVar("Command", bound=Callable[..., None])


@main.group(epilog=EXIT_CODES)
def export() -> None:
    """Export a planned run for the digital twin.

    URScript for the robot's part, a Python 2.7 script for Visual Components.

    \b
    Examples:
      bwplan export urscript problems/experiment.pddl --cell cells/ur3e.toml
      bwplan export vc problems/experiment.pddl --policy makespan
    """


def _options(command: Command) -> Command:
    for option in reversed(
        [
            click.argument("problem", type=click.Path(dir_okay=False)),
            click.option(
                "--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file."
            ),
            click.option(
                "--policy",
                default="trial1",
                show_default=True,
                help="Assignment policy (see `bwplan assign --compare`).",
            ),
            click.option(
                "--cell", "cell_path", type=click.Path(dir_okay=False), help="Cell file (TOML)."
            ),
            click.option(
                "--planner", default=DEFAULT_PLANNER, show_default=True, help="Planner name."
            ),
            click.option(
                "--heuristic", default=DEFAULT_HEURISTIC, show_default=True, help="Heuristic name."
            ),
            click.option(
                "-o",
                "--output",
                type=click.Path(dir_okay=False),
                help="Write here instead of stdout.",
            ),
        ]
    ):
        command = option(command)
    return command


def _schedule(
    problem: str,
    domain_path: str | None,
    policy: str,
    cell_path: str | None,
    planner: str,
    heuristic: str,
) -> tuple[CellFile, Schedule]:
    from ..api import load
    from ..cell.run.planning import schedule_for

    task = load(problem, domain_path)
    echo_warnings(task.warnings)
    cell = load_cell_file(cell_path)
    return cell, schedule_for(task, planner, heuristic, policy, cell, 1)


def _emit(text: str, output: str | None) -> None:
    if output:
        from ..storage.files import write_atomic

        write_atomic(output, text)
    else:
        click.echo(text, nl=False)


@export.command(epilog=EXIT_CODES)
@_options
def urscript(
    problem: str,
    domain_path: str | None,
    policy: str,
    cell_path: str | None,
    planner: str,
    heuristic: str,
    output: str | None,
) -> None:
    """The robot's part as one URScript program.

    For the teach pendant, URSim or the controller's port 30002. The poses come from the cell
    file's [layout] table; wherever the robot must wait for the operator, the program waits for
    the operator's button on a digital input.

    \b
    Examples:
      bwplan export urscript problems/experiment.pddl --cell cells/ur3e.toml
      bwplan export urscript problems/experiment.pddl --policy makespan --cell cells/ur3e.toml -o plan.script
    """  # noqa: E501
    from pathlib import Path

    from ..cell.export.urscript import program, the_robot

    cell, schedule = _schedule(problem, domain_path, policy, cell_path, planner, heuristic)
    _, layout = the_robot(cell)
    _emit(program(schedule, layout, Path(problem).stem, problem), output)


@export.command(epilog=EXIT_CODES)
@_options
@click.option(
    "--opcua",
    "address",
    default="127.0.0.1:4840",
    show_default=True,
    help="HOST:PORT of `bwplan execute --opcua`, written into the script's endpoint.",
)
def vc(
    problem: str,
    domain_path: str | None,
    policy: str,
    cell_path: str | None,
    planner: str,
    heuristic: str,
    output: str | None,
    address: str,
) -> None:
    """A Python 2.7 script for Visual Components.

    For a Python Script behaviour (Python 2.7, as the paper used). It holds the initial and goal
    B and P vectors, the colours, the plan, the assignment, the steps and the OPC UA variable
    names that `bwplan execute --opcua` serves.

    \b
    Examples:
      bwplan export vc problems/experiment.pddl
      bwplan export vc problems/experiment.pddl --policy trial2 -o experiment_vc.py
    """
    from ..cell.doors.variables import PATH
    from ..cell.export.vc import script

    _, schedule = _schedule(problem, domain_path, policy, cell_path, planner, heuristic)
    _emit(script(schedule, problem, f"opc.tcp://{address}{PATH}"), output)
