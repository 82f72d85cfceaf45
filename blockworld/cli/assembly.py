"""Commands for the human-robot cell: assign."""

from __future__ import annotations

import json
import sys
from typing import TYPE_CHECKING

import click

from ..errors import ExitCode
from . import planning
from .group import EXIT_CODES, STATUS_EXIT, echo_warnings, load_cell_file, main

if TYPE_CHECKING:
    from ..task.ground import Task  # annotations only: the CLI starts without the task model
    from ..task.plan import Plan


@main.command(
    "assign", epilog=EXIT_CODES, short_help="Assign a plan's moves to the operator and the robot."
)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option(
    "--plan",
    "plan_path",
    type=click.Path(dir_okay=False),
    help="Assign this plan (a sas_plan file, validated first) instead of planning.",
)
@click.option(
    "--policy",
    help="Assign with this policy and print the instructions "
    "(default: every policy side by side, as --compare).",
)
@click.option(
    "--compare",
    is_flag=True,
    help="Every policy side by side: total, makespan, "
    "operator share, expected time with drops and mistakes (the default).",
)
@click.option("--cell", "cell_path", type=click.Path(dir_okay=False), help="Cell file (TOML).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of text.")
@click.option(
    "--gantt",
    type=click.Path(dir_okay=False),
    help="With --policy: draw the timeline to FILE.png|svg.",
)
def assign_command(
    problem: str,
    domain_path: str | None,
    plan_path: str | None,
    policy: str | None,
    compare: bool,
    cell_path: str | None,
    as_json: bool,
    gantt: str | None,
    planner: str,
    heuristic: str,
) -> None:
    """Plan for PROBLEM (or take --plan FILE) and assign the moves to the operator and the
    robot: every policy side by side, or one with --policy.

    \b
    Examples:
      bwplan assign problems/experiment.pddl
      bwplan assign problems/experiment.pddl --policy trial1
      bwplan assign problems/experiment.pddl --policy makespan --cell cells/constrained.toml
      bwplan run problems/experiment.pddl --plan-file sas_plan
      bwplan assign problems/experiment.pddl --plan sas_plan --policy trial2
    """
    from ..api import assign, load
    from ..hrc.report import compare_lines, compare_policies

    if compare and policy:
        raise click.UsageError("give either --policy NAME or --compare, not both")
    if gantt and not policy:
        raise click.UsageError("--gantt needs --policy NAME")
    if gantt:
        from ..storage.files import check_writable

        check_writable(gantt)
    task = load(problem, domain_path)
    echo_warnings(task.warnings)
    cell = load_cell_file(cell_path)
    plan = _given_plan(task, plan_path) if plan_path else _planned(task, planner, heuristic)
    if not policy:
        rows = compare_policies(task, plan, cell)
        click.echo(
            json.dumps({"cell": cell.source, "length": plan.cost, "policies": rows})
            if as_json
            else "\n".join(compare_lines(rows, cell))
        )
        return
    assignment = assign(task, plan, policy, cell, gantt=gantt)
    click.echo(json.dumps(assignment.as_json()) if as_json else assignment.text)


def _given_plan(task: Task, path: str) -> Plan:
    """The plan in a sas_plan file; an invalid one ends the command (exit 10) with the reason."""
    from ..task.plan import check_steps, read_plan, validate_task

    plan = read_plan(path)
    check_steps(task.domain, task.problem, plan, path)
    verdict = validate_task(task, plan)
    if not verdict.valid:
        click.echo(f"bwplan: error: {path}: {verdict.message}", err=True)
        sys.exit(ExitCode.UNSOLVABLE)
    return plan


def _planned(task: Task, planner: str, heuristic: str) -> Plan:
    from ..api import solve

    result = solve(task, planner, heuristic)
    if result.plan is None:
        click.echo(f"no plan ({result.status}): nothing to assign", err=True)
        sys.exit(STATUS_EXIT[result.status])
    return result.plan


# `assign` plans with the same --planner and --heuristic as `run`, defined once there.
assign_command.params.extend(p for p in planning.run.params if p.name in {"planner", "heuristic"})
