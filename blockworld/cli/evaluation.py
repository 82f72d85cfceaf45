"""Commands that compare planners: bench, compare, planners."""

from __future__ import annotations

import json
import sys

import click

from ..errors import ExitCode, UsageError
from ..registry.entries import DEFAULT_HEURISTIC
from .group import EXIT_CODES, MAX_BLOCKS, FiniteRange, main


@main.command(short_help="Benchmark planners, each run in its own process.", epilog=EXIT_CODES)
@click.argument("paths", nargs=-1, type=click.Path())
@click.option(
    "--blocks", type=click.IntRange(min=1, max=MAX_BLOCKS), help="Random suite: blocks per problem."
)
@click.option(
    "--places",
    type=click.IntRange(min=1, max=MAX_BLOCKS),
    help="Random suite: places per problem (default: one per block); --ipc: places to convert to.",
)
@click.option(
    "--count",
    type=click.IntRange(min=1),
    default=10,
    show_default=True,
    help="Random suite: problems.",
)
@click.option("--seed", type=int, default=1, show_default=True, help="Random suite: first seed.")
@click.option(
    "--ipc",
    "ipc_paths",
    multiple=True,
    type=click.Path(),
    help="IPC 4-operator blocks files or folders, converted (repeatable).",
)
@click.option(
    "--planners",
    default="astar",
    show_default=True,
    help="Comma-separated planners, PLANNER or PLANNER/HEURISTIC "
    "(astar/paper, towers, up:fast-downward-opt).",
)
@click.option(
    "--heuristic",
    help="Heuristic for planners given without one (default: bwplan run's, deadlocks).",
)
@click.option(
    "--reference",
    default="up:fast-downward-opt",
    show_default=True,
    help="Planner the others are compared with (run too if not listed); 'none' for no ratios.",
)
@click.option(
    "--timeout",
    type=FiniteRange(min=0, min_open=True),
    default=60,
    show_default=True,
    help="Seconds per run.",
)
@click.option(
    "--jobs", type=click.IntRange(min=1), default=2, show_default=True, help="Runs at a time."
)
@click.option(
    "--executor",
    type=click.Choice(["local", "dask"]),
    default="local",
    show_default=True,
    help="Local processes, or a dask.distributed cluster (pip install 'bwplan[bench]').",
)
@click.option(
    "--scheduler", help="Dask scheduler address (default: a LocalCluster of --jobs workers)."
)
@click.option(
    "--out", "out_dir", type=click.Path(file_okay=False), help="Write runs.csv and bench.json here."
)
@click.option(
    "--plot",
    "plot_path",
    type=click.Path(dir_okay=False),
    help="Draw FILE.png or FILE.svg: problems solved against time (a cactus plot) and "
    "plan length against the optimum (or the bound where none is known).",
)
def bench(
    paths: tuple[str, ...],
    blocks: int | None,
    places: int | None,
    count: int,
    seed: int,
    ipc_paths: tuple[str, ...],
    planners: str,
    heuristic: str | None,
    reference: str,
    timeout: float,
    jobs: int,
    executor: str,
    scheduler: str | None,
    out_dir: str | None,
    plot_path: str | None,
) -> None:
    """Run a suite of problems through planners, each run in its own process, and compare.

    Suites (combine freely): PATHS (blockworld problem files or folders), --blocks with
    --places/--count/--seed (random), --ipc (IPC-2000 blocks instances, converted; their
    OPTIMAL.md, when beside them, gives the optimum). Prints a table per run and a summary:
    medians, and per planner the median ratio of its whole-process time to the reference's.

    \b
    Examples:
      bwplan bench --blocks 9 --places 5 --count 10 --planners astar
      bwplan bench --ipc problems/ipc2000-blocks --planners astar,towers --reference astar
      bwplan bench problems --planners astar,bfs --reference astar --out bench-out
      bwplan bench problems --planners astar,towers --reference astar --plot bench.svg
    """
    from ..bench.plot import check_path
    from ..bench.report import format_runs, format_summary, summarize, write_outputs
    from ..bench.suite import folder_suite, ipc_suite, planner_labels, random_suite, run_suite

    if plot_path:
        check_path(plot_path)  # a bad name must not cost the whole run
    labels = planner_labels(planners, heuristic)  # unknown names fail now, not in every run
    if not labels:
        raise UsageError("--planners names no planner")
    yardstick = None if reference == "none" else reference
    if yardstick is not None:
        try:
            named = planner_labels(yardstick)
        except UsageError as err:
            raise UsageError(f"--reference: {err}; 'none' for no ratios") from None
        if named != [yardstick]:
            raise UsageError(f"--reference names one planner, or 'none': got {reference!r}")
        if yardstick not in labels:
            labels.append(yardstick)

    suite = folder_suite(paths) if paths else []
    if blocks:
        suite += random_suite(blocks, places or blocks, count, seed)
    if ipc_paths:
        suite += ipc_suite(ipc_paths, places)
    if not suite:
        raise UsageError("no problems: give PATHS, --blocks or --ipc")
    records = run_suite(suite, labels, timeout, jobs, executor, scheduler)
    summary = summarize(records, labels, yardstick)
    click.echo(format_runs(records))
    click.echo()
    click.echo(format_summary(summary))
    if out_dir:
        config = {
            "problems": len(suite),
            "planners": labels,
            "reference": yardstick,
            "timeout": timeout,
            "jobs": jobs,
            "executor": executor,
        }
        write_outputs(out_dir, records, summary, config)
    if plot_path:
        from ..bench.plot import draw

        draw(
            records,
            labels,
            plot_path,
            f"bwplan bench: {len(suite)} problems, --timeout {timeout:g} s, --jobs {jobs}",
        )


@main.command(
    "planners", short_help="List the installed planners and heuristics.", epilog=EXIT_CODES
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of tables.")
def planners_command(as_json: bool) -> None:
    """List every installed planner and heuristic: what each declares, its distribution, and
    the error of any plugin that failed to load (the others still work).

    \b
    Planners declare whether they are optimal (shortest plans, with an admissible heuristic),
    complete (find a plan whenever one exists, prove unsolvable otherwise), whether they take
    --heuristic, and which problems they take.
    """
    from ..api import list_heuristics, list_planners
    from .tables import listing_tables

    found, heuristics = list_planners(), list_heuristics()
    if as_json:
        click.echo(
            json.dumps(
                {
                    "planners": [p.as_json() for p in found],
                    "heuristics": [h.as_json() for h in heuristics],
                }
            )
        )
    else:
        click.echo(listing_tables(found, heuristics))


@main.command(
    "compare",
    short_help="Solve a problem with several planners side by side.",
    epilog="""\b
Exit codes (compare):
  0   the table is printed and the optimal planners agree
  1   an optimal planner disagrees with another, or a plan is invalid (a bug somewhere)
  2   usage error (unknown planner or heuristic)
  3   input error in the problem or domain file""",
)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option(
    "--planners",
    "labels",
    default="astar,idastar,up:fast-downward-opt",
    show_default=True,
    help="Comma-separated PLANNER or PLANNER/HEURISTIC (astar/paper, bfs, up:fast-downward).",
)
@click.option(
    "--heuristic",
    default=DEFAULT_HEURISTIC,
    show_default=True,
    help="Heuristic for the planners named without one.",
)
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option("--timeout", type=FiniteRange(min=0, min_open=True), help="Seconds per planner.")
@click.option(
    "--json", "as_json", is_flag=True, help="Print a JSON list of rows instead of a table."
)
def compare_command(
    problem: str,
    labels: str,
    heuristic: str,
    domain_path: str | None,
    timeout: float | None,
    as_json: bool,
) -> None:
    """Solve PROBLEM with several planners; print planner, status, length, expanded, seconds.

    Each plan is checked by bwplan's validator (column valid); planners that are optimal with
    their heuristic (column optimal) must find the same length. `-` is unknown or not
    applicable (up: planners report expanded only when the engine logs it). seconds is the
    planner's own time: the search for bwplan's planners, the engine call (its process start
    included) for up: planners.

    \b
    Examples:
      bwplan compare problems/experiment.pddl
      bwplan compare problems/larger.pddl --planners astar,astar/in-position,idastar,towers
      bwplan compare problems/paper-example.pddl --planners bfs,ucs,up:fast-downward --json
    """
    from ..api import compare, load

    task = load(problem, domain_path)
    names = [label.strip() for label in labels.split(",") if label.strip()]
    if not names:
        raise UsageError("--planners names no planner")
    comparison = compare(task, names, heuristic, timeout=timeout)
    if as_json:
        click.echo(json.dumps([row.as_json() for row in comparison.rows]))
    else:
        click.echo(comparison.table)
    if comparison.disagreement:
        click.echo(f"bwplan: error: {comparison.disagreement}", err=True)
        sys.exit(ExitCode.INTERNAL)
