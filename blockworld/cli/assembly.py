"""Commands for the human-robot cell: assign."""

from __future__ import annotations

import json
import sys
from typing import TYPE_CHECKING

import click

from ..errors import ExitCode
from . import planning
from .group import EXIT_CODES, STATUS_EXIT, FiniteRange, echo_warnings, load_cell_file, main

if TYPE_CHECKING:
    from ..task.ground import Task  # annotations only: the CLI starts without the task model
    from ..task.plan import Plan


@main.command(
    "assign",
    epilog=EXIT_CODES,
    short_help="Assign a plan's moves to the cell's operators and robots.",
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
    help="Every policy side by side: total, makespan, operator share, expected time with "
    "drops and mistakes, each agent's seconds of work (the default).",
)
@click.option("--cell", "cell_path", type=click.Path(dir_okay=False), help="Cell file (TOML).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of text.")
@click.option(
    "--gantt",
    type=click.Path(dir_okay=False),
    help="With --policy or --objective makespan: draw the timeline to FILE.png|svg.",
)
@planning.objective_option(
    "moves: assign the fewest-moves plan (or --plan). makespan: choose the plan too, the "
    "one the cell's agents finish soonest, with a proven lower bound, beside the fewest-moves "
    "plan scheduled by the makespan policy (the comparison has it as a row)."
)
@click.option(
    "--timeout",
    type=FiniteRange(min=0, min_open=True),
    help="For the plan chosen for time (--objective makespan, and its row of the comparison): "
    "stop after SECONDS with the best plan so far and its bound (default 10).",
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
    objective: str,
    timeout: float | None,
    planner: str,
    heuristic: str,
) -> None:
    """Plan for PROBLEM (or take --plan FILE) and assign the moves to the cell's agents
    (an operator and a robot by default): every policy side by side, or one with --policy.

    \b
    Examples:
      bwplan assign problems/experiment.pddl
      bwplan assign problems/experiment.pddl --policy trial1
      bwplan assign problems/experiment.pddl --policy makespan --cell cells/constrained.toml
      bwplan run problems/experiment.pddl --plan-file sas_plan
      bwplan assign problems/experiment.pddl --plan sas_plan --policy trial2
      bwplan assign problems/larger.pddl --objective makespan --timeout 5
      bwplan assign problems/larger.pddl --policy makespan --cell cells/two-robots.toml
    """
    from ..api import MAKESPAN_TIMEOUT, assign, load, plan_for_makespan
    from ..hrc.objective import objective_row
    from ..hrc.report import compare_lines, compare_policies

    for_time = objective == "makespan"
    if compare and policy:
        raise click.UsageError("give either --policy NAME or --compare, not both")
    if for_time and (policy or compare or plan_path):
        raise click.UsageError(
            "--objective makespan chooses the plan and its assignment itself; "
            "it cannot be combined with --policy, --compare or --plan"
        )
    if gantt and not (policy or for_time):
        raise click.UsageError("--gantt needs --policy NAME or --objective makespan")
    if gantt:
        from ..storage.files import check_writable

        check_writable(gantt)
    limit = MAKESPAN_TIMEOUT if timeout is None else timeout
    task = load(problem, domain_path)
    echo_warnings(task.warnings)
    cell = load_cell_file(cell_path)
    if for_time:
        best = plan_for_makespan(
            task, cell, timeout=limit, planner=planner, heuristic=heuristic, gantt=gantt
        )
        click.echo(json.dumps(best.as_json()) if as_json else best.text)
        sys.exit(STATUS_EXIT[best.status])
    plan = _given_plan(task, plan_path) if plan_path else _planned(task, planner, heuristic)
    if not policy:
        rows = compare_policies(task, plan, cell)
        rows.append(objective_row(task, plan, cell, limit))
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
