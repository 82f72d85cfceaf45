"""Planning commands: run, tree, validate."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import click

from ..errors import ExitCode, UsageError
from ..registry.entries import DEFAULT_HEURISTIC
from ..tree.table import TABLE_FORMATS
from .group import (
    EXIT_CODES,
    STATUS_EXIT,
    STRICT_HELP,
    FiniteRange,
    echo_warnings,
    load_cell_file,
    main,
    states_json,
    vector_text,
)

if TYPE_CHECKING:  # annotations only: `bwplan --help` starts without the task model
    from ..results import Result
    from ..search import Limits
    from ..task.ground import Task
    from ..tree import TreeRecorder


def objective_option(help: str) -> Callable[[Callable[..., None]], Callable[..., None]]:
    """--objective moves|makespan, with the command's own help."""
    return click.option(
        "--objective",
        type=click.Choice(["moves", "makespan"]),
        default="moves",
        show_default=True,
        help=help,
    )


@main.command(short_help="Plan for PROBLEM and print the plan.", epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option(
    "--domain",
    "domain_path",
    type=click.Path(dir_okay=False),
    help="Domain file (default: domain.pddl beside the problem, else the built-in blockworld).",
)
@click.option(
    "--planner", default="astar", show_default=True, help="Planner name (see `bwplan planners`)."
)
@click.option(
    "--heuristic",
    default=DEFAULT_HEURISTIC,
    show_default=True,
    help="Heuristic name: 'deadlocks' is the strongest admissible one (blocks not in "
    "position + deadlocks; the fastest optimal search); 'paper' is the paper's eq. 7 "
    "as written (admissible; Table I, Fig. 3); 'paper-printed' is eq. 7 without its "
    "1/2, as the paper prints it (overestimates: plans may not be optimal).",
)
@click.option(
    "--weight",
    type=FiniteRange(min=1),
    help="Weight W of --planner wastar, f = g + W*h (default 2).",
)
@click.option(
    "--anytime",
    is_flag=True,
    help="A plan at once, then a search for a shorter one: at --timeout, the best plan "
    "found and a proven lower bound on the optimum ('length L, optimum >= LB'; "
    "JSON lower_bound, optimal). Same as --planner anytime.",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of text.")
@click.option(
    "--plan-file", type=click.Path(dir_okay=False), help="Write the plan as a sas_plan file."
)
@click.option(
    "--max-expansions", type=click.IntRange(min=1), help="Stop after N expansions (status limit)."
)
@click.option(
    "--timeout", type=FiniteRange(min=0, min_open=True), help="Stop after SECONDS (status timeout)."
)
@click.option(
    "--max-memory", type=FiniteRange(min=1), help="Stop when the process uses MB of memory."
)
@click.option(
    "--tree",
    "tree_file",
    type=click.Path(dir_okay=False),
    help="Write the search tree to FILE; the extension picks the format: .graphml, .gexf, "
    ".json (node-link), .dot, a Fig. 3-like picture .svg / .png, or .html: one "
    "self-contained page to explore it in a browser (zoom, details, replay).",
)
@click.option(
    "--tree-depth",
    type=click.IntRange(min=0),
    help="Levels below the root kept in the tree file (default: all).",
)
@click.option(
    "--table",
    "show_table",
    is_flag=True,
    help="Print Table I: the root and its children, with g, h, f (the paper's printed "
    "h values need --heuristic paper-printed, which overestimates).",
)
@click.option(
    "--table-depth",
    type=click.IntRange(min=0),
    default=1,
    show_default=True,
    help="Levels below the root shown by --table.",
)
@click.option(
    "--table-format",
    type=click.Choice(TABLE_FORMATS),
    default="text",
    show_default=True,
    help="How --table is printed.",
)
@click.option("--strict", is_flag=True, help=STRICT_HELP)
@click.option(
    "--quiet",
    "-q",
    is_flag=True,
    help="No progress line (shown on a terminal when a search lasts over a second).",
)
@click.option(
    "--assign",
    "policy",
    help="Assign the actions to operator and robot with this policy "
    "(trial1, trial2, human, robot, alternate, fastest, makespan) and print the instructions.",
)
@click.option(
    "--cell",
    "cell_path",
    type=click.Path(dir_okay=False),
    help="Cell file (TOML) with durations and constraints (default: Table II's means).",
)
@click.option(
    "--gantt", type=click.Path(dir_okay=False), help="Draw the timeline to FILE.png or FILE.svg."
)
@objective_option(
    "moves: the fewest moves. makespan: the plan and schedule the cell's agents finish "
    "soonest (--cell's durations and constraints), with a proven lower bound, beside the "
    "fewest-moves plan scheduled by the makespan policy; --timeout (default 10) bounds the "
    "whole choice, --planner and --heuristic make the fewest-moves plan."
)
def run(
    problem: str,
    domain_path: str | None,
    planner: str,
    heuristic: str,
    weight: float | None,
    anytime: bool,
    as_json: bool,
    plan_file: str | None,
    max_expansions: int | None,
    timeout: float | None,
    max_memory: float | None,
    tree_file: str | None,
    tree_depth: int | None,
    show_table: bool,
    table_depth: int,
    table_format: str,
    strict: bool,
    quiet: bool,
    policy: str | None,
    cell_path: str | None,
    gantt: str | None,
    objective: str,
) -> None:
    """Plan for PROBLEM and print the plan.

    \b
    Examples:
      bwplan run problems/paper-example.pddl
      bwplan run problems/experiment.pddl --json --plan-file sas_plan
      bwplan run problems/larger.pddl --timeout 10 --max-expansions 100000
      bwplan run problems/paper-example.pddl --table --heuristic paper-printed
      bwplan run problems/paper-example.pddl --tree fig3.png --tree-depth 1
      bwplan run problems/paper-example.pddl --tree tree.html
      bwplan run problems/experiment.pddl --assign trial1 --gantt trial1.png
      bwplan run problems/larger.pddl --anytime --timeout 5
      bwplan run problems/experiment.pddl --objective makespan --cell cells/constrained.toml
    """
    from ..search import Limits
    from ..storage.files import check_writable, write_atomic
    from .progress import progress_line

    for output in filter(None, (plan_file, tree_file, gantt)):
        check_writable(output)  # before the search, whose result would be lost
    if objective == "makespan":
        given = {
            "--assign": policy,
            "--tree": tree_file,
            "--table": show_table,
            "--weight": weight,
            "--max-expansions": max_expansions,
            "--max-memory": max_memory,
        }
        clash = [name for name, value in given.items() if value]
        if clash:
            raise UsageError(
                f"--objective makespan chooses the plan and its assignment itself; it cannot be "
                f"combined with {', '.join(clash)}"
            )
        _run_for_time(
            problem,
            domain_path,
            "anytime" if anytime else planner,
            heuristic,
            timeout,
            strict,
            cell_path,
            gantt,
            plan_file,
            as_json,
        )
        return
    if show_table and as_json:
        raise UsageError("--table prints text; it cannot be combined with --json")
    if anytime:
        if planner not in ("astar", "anytime"):
            raise UsageError(
                f"--anytime is its own planner; it cannot be combined with --planner {planner}"
            )
        planner = "anytime"
    if tree_file:
        from ..tree import check_path  # the tree's modules only when a run asks for them

        check_path(tree_file)
    if (cell_path or gantt) and not policy:
        raise click.UsageError("--cell and --gantt need --assign POLICY")
    cell = load_cell_file(cell_path) if policy else None
    with progress_line(not (quiet or as_json)) as progress:
        task, result, recorder = _search(
            problem,
            domain_path,
            planner,
            heuristic,
            weight,
            Limits(max_expansions, timeout, max_memory, progress),
            record=bool(tree_file or show_table),
            strict=strict,
        )
    if tree_file and recorder is not None:
        from ..tree import export

        export(recorder.graph(tree_depth), tree_file, task.world, _tree_title(problem, result))
    if plan_file and result.plan is not None:
        write_atomic(plan_file, result.plan.to_sas())
    assignment = None
    if policy and result.plan is not None:
        from ..api import assign

        assignment = assign(task, result.plan, policy, cell, gantt=gantt)
    if as_json:
        payload = result.as_json()
        if task.world is not None:
            payload.update(states_json(task))
        if assignment is not None:
            payload.update(assignment.as_json())
        click.echo(json.dumps(payload))
    else:
        _print_run(task, result)
        if assignment is not None:
            click.echo(assignment.text)
    if show_table and recorder is not None:
        from ..tree import format_table, table_rows

        click.echo(
            format_table(table_rows(recorder.graph(table_depth), table_depth), table_format),
            nl=False,
        )
    sys.exit(STATUS_EXIT[result.status])


def _run_for_time(
    problem: str,
    domain_path: str | None,
    planner: str,
    heuristic: str,
    timeout: float | None,
    strict: bool,
    cell_path: str | None,
    gantt: str | None,
    plan_file: str | None,
    as_json: bool,
) -> None:
    """`run --objective makespan`: the plan and schedule that end soonest, and the proof."""
    from ..api import MAKESPAN_TIMEOUT, load, plan_for_makespan
    from ..storage.files import write_atomic

    task = load(problem, domain_path, strict=strict)
    echo_warnings(task.warnings)
    cell = load_cell_file(cell_path)
    best = plan_for_makespan(
        task,
        cell,
        timeout=MAKESPAN_TIMEOUT if timeout is None else timeout,
        planner=planner,
        heuristic=heuristic,
        gantt=gantt,
    )
    if plan_file and best.plan is not None:
        write_atomic(plan_file, best.plan.to_sas())
    if as_json:
        payload = best.as_json()
        if task.world is not None:
            payload.update(states_json(task))
        click.echo(json.dumps(payload))
    else:
        _print_states(task)
        click.echo(best.text)
    sys.exit(STATUS_EXIT[best.status])


def _tree_title(problem: str, result: Result) -> str:
    return f"{Path(problem).name} · {result.planner}, h = {result.heuristic}"


def _search(
    problem: str,
    domain_path: str | None,
    planner: str,
    heuristic: str,
    weight: float | None,
    limits: Limits,
    record: bool,
    strict: bool = False,
) -> tuple[Task, Result, TreeRecorder | None]:
    """Load and solve; with `record`, a TreeRecorder observes the search (else none: no cost)."""
    from ..api import load, solve

    if weight is not None and planner != "wastar":
        raise UsageError(f"--weight is for --planner wastar, not {planner}")
    task = load(problem, domain_path, strict=strict)
    echo_warnings(task.warnings)
    recorder = None
    if record:
        from ..tree import TreeRecorder  # only when recording: a plain run does not import it

        if task.world is None:
            raise UsageError("the search tree and Table I need a problem in the blockworld domain")
        recorder = TreeRecorder(task.world)
    if weight is None:
        result = solve(task, planner, heuristic, limits, observer=recorder)
    else:
        result = solve(task, planner, heuristic, limits, observer=recorder, weight=weight)
    if recorder is not None and not recorder.nodes:
        raise UsageError(f"planner '{planner}' does not report its search tree")
    return task, result, recorder


@main.command(short_help="Write the search tree of PROBLEM to FILE.", epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("file", type=click.Path(dir_okay=False))
def tree(
    problem: str,
    file: str,
    domain_path: str | None,
    planner: str,
    heuristic: str,
    weight: float | None,
    max_expansions: int | None,
    timeout: float | None,
    max_memory: float | None,
    tree_depth: int | None,
) -> None:
    """Search PROBLEM and write its search tree to FILE (format by extension); no plan printed.

    \b
    Examples:
      bwplan tree problems/paper-example.pddl tree.png
      bwplan tree problems/experiment.pddl tree.graphml --tree-depth 2
      bwplan tree problems/experiment.pddl tree.html --heuristic blind
    """
    from ..search import Limits
    from ..storage.files import check_writable
    from ..tree import check_path, export

    check_path(file)
    check_writable(file)
    task, result, recorder = _search(
        problem,
        domain_path,
        planner,
        heuristic,
        weight,
        Limits(max_expansions, timeout, max_memory),
        record=True,
    )
    assert recorder is not None  # record=True
    graph = recorder.graph(tree_depth)
    export(graph, file, task.world, _tree_title(problem, result))
    click.echo(f"search {result.status}: wrote {graph.number_of_nodes()} nodes to {file}")
    sys.exit(STATUS_EXIT[result.status])


# `tree` takes the same search options as `run`, defined once there.
tree.params.extend(
    p
    for p in run.params
    if p.name
    in {
        "domain_path",
        "planner",
        "heuristic",
        "weight",
        "max_expansions",
        "timeout",
        "max_memory",
        "tree_depth",
    }
)


def _print_states(task: Task) -> None:
    if task.world is not None:
        states = states_json(task)
        click.echo(
            f"initial  B = {vector_text(states['initial']['B'])}  "
            f"P = {vector_text(states['initial']['P'])}"
        )
        click.echo(
            f"goal     B = {vector_text(states['goal']['B'])}  "
            f"P = {vector_text(states['goal']['P'])}"
            + ("   (* = left open)" if None in states["goal"]["B"] + states["goal"]["P"] else "")
        )


def _print_run(task: Task, result: Result) -> None:
    _print_states(task)
    heuristic = f", heuristic {result.heuristic}" if result.heuristic else ""
    if result.plan is not None:
        click.echo(f"plan ({result.length} moves, planner {result.planner}{heuristic}):")
        for number, step in enumerate(result.plan.paper_notation(), 1):
            click.echo(f"  {number:>3}. {step}")
    elif result.status == "unsolvable":
        click.echo(
            "no plan: the goal cannot be reached from the initial state (search space exhausted)"
        )
    else:
        click.echo(f"stopped ({result.status}): {result.reason}")
    if result.lower_bound is not None:
        click.echo(_bound_line(result))
    counts = ["?" if n is None else n for n in (result.expanded, result.generated)]
    click.echo(f"expanded {counts[0]}, generated {counts[1]}, {result.seconds:.3f} s")


def _bound_line(result: Result) -> str:
    """What the anytime planner proved: the plan optimal, or how far it may be from it."""
    lower = result.lower_bound
    if result.plan is None or result.length is None:
        return f"no plan found; optimum ≥ {lower:g}"
    if result.proven_optimal:
        return f"length {result.length}, proven optimal"
    gap = (result.length - lower) / lower if lower else float("inf")
    return f"length {result.length}, optimum ≥ {lower:g} (gap at most {gap:.1%})"


@main.command("validate", short_help="Check a plan file against PROBLEM.", epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("planfile", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option("--strict", is_flag=True, help=STRICT_HELP)
def validate_command(problem: str, planfile: str, domain_path: str | None, strict: bool) -> None:
    """Check that PLANFILE solves PROBLEM: valid, or the first failing step and why."""
    from ..api import load, validate

    task = load(problem, domain_path, strict=strict)
    echo_warnings(task.warnings)
    verdict = validate(task, planfile)
    click.echo(verdict.message)
    sys.exit(ExitCode.SOLVED if verdict.valid else ExitCode.UNSOLVABLE)
