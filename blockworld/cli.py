"""`bwplan`: the command line. Thin: parse options, call the library, print."""
from __future__ import annotations

import json
import sys
import traceback

import click

from .errors import BwplanError, ExitCode, InputError, UsageError
from .tree import TABLE_FORMATS, TreeRecorder, check_path, export, format_table, table_rows

EXIT_CODES = """\b
Exit codes:
  0   solved (or the plan is valid)
  1   internal error (a bug: please report it)
  2   usage error (bad option, unknown planner or heuristic)
  3   input error (syntax, semantic or physical-state error in a file)
  10  proven unsolvable (or the plan is invalid)
  11  stopped by a limit (--timeout, --max-expansions, --max-memory)
  130 interrupted (Ctrl-C)"""

STATUS_EXIT = {"solved": ExitCode.SOLVED, "unsolvable": ExitCode.UNSOLVABLE,
               "timeout": ExitCode.LIMIT, "limit": ExitCode.LIMIT}


class _Group(click.Group):
    """Maps every library error to its exit code, in one place."""

    def invoke(self, ctx):
        debug = "--debug" in sys.argv
        try:
            return super().invoke(ctx)
        except BwplanError as err:
            click.echo(f"bwplan: error: {err}", err=True)
            if isinstance(err, InputError) and err.context:
                click.echo(err.context, err=True)
            ctx.exit(err.exit_code)
        except KeyboardInterrupt:
            click.echo("bwplan: interrupted", err=True)
            ctx.exit(ExitCode.INTERRUPTED)
        except (click.exceptions.Exit, click.ClickException, click.exceptions.Abort):
            raise
        except Exception as err:  # a bug: say so briefly, the traceback only with --debug
            if debug:
                traceback.print_exc()
            click.echo(f"bwplan: internal error: {type(err).__name__}: {err}\n"
                       "This is a bug in bwplan; please report it with the input and the "
                       "command (run again with --debug for the traceback).", err=True)
            ctx.exit(ExitCode.INTERNAL)


@click.group(cls=_Group, epilog=EXIT_CODES,
             context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--debug", is_flag=True, help="Show the traceback of internal errors.")
@click.version_option(package_name="bwplan")
def main(debug: bool) -> None:
    """bwplan: optimal blocks-world plans for human-robot collaborative assembly.

    \b
    Examples:
      bwplan run problems/paper-example.pddl
      bwplan run problems/experiment.pddl --json
      bwplan run problems/experiment.pddl --plan-file sas_plan
      bwplan validate problems/paper-example.pddl sas_plan
    """


STRICT_HELP = "Make a feature used without its :requirements declared an error, not a warning."


def _warn(warnings) -> None:
    for warning in warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)


def _vector_text(values) -> str:
    return "(" + ",".join("*" if v is None else str(int(v)) for v in values) + ")"


def _states_json(task) -> dict:
    world = task.world
    entries = list(world.decode(task.initial))  # not world.vectors: numpy is slow to import
    bg, pg = task.goal.vectors(world)
    return {"initial": {"B": entries[:world.n], "P": entries[world.n:]},
            "goal": {"B": bg, "P": pg}}


@main.command(epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False),
              help="Domain file (default: domain.pddl beside the problem, else the built-in blockworld).")
@click.option("--planner", default="astar", show_default=True, help="Planner name (see `bwplan planners`).")
@click.option("--heuristic", default="paper", show_default=True,
              help="Heuristic name: 'paper' is eq. 7 as written (admissible); 'paper-printed' is "
                   "eq. 7 without its 1/2, as the paper prints it (overestimates, plans may not be optimal); "
                   "'st' is the strongest admissible one (blocks not in position + deadlocks; "
                   "fastest optimal search).")
@click.option("--weight", type=float, default=None, help="Weight W for --planner wastar.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of text.")
@click.option("--plan-file", type=click.Path(dir_okay=False), help="Write the plan as a sas_plan file.")
@click.option("--max-expansions", type=click.IntRange(min=1), help="Stop after N expansions (status limit).")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), help="Stop after SECONDS (status timeout).")
@click.option("--max-memory", type=click.FloatRange(min=1), help="Stop when the process uses MB of memory.")
@click.option("--tree", "tree_file", type=click.Path(dir_okay=False),
              help="Write the search tree to FILE; the extension picks the format: .graphml, .gexf, "
                   ".json (node-link), .dot, or a Fig. 3-like picture .svg / .png.")
@click.option("--tree-depth", type=click.IntRange(min=0), help="Levels below the root kept in the tree file (default: all).")
@click.option("--table", "show_table", is_flag=True, help="Print Table I: the root and its children, with g, h, f (the paper's printed "
                   "h values need --heuristic paper-printed, which overestimates).")
@click.option("--table-depth", type=click.IntRange(min=0), default=1, show_default=True,
              help="Levels below the root shown by --table.")
@click.option("--table-format", type=click.Choice(TABLE_FORMATS), default="text", show_default=True,
              help="How --table is printed.")
@click.option("--strict", is_flag=True, help=STRICT_HELP)
@click.option("--quiet", "-q", is_flag=True,
              help="No progress line (shown on a terminal when a search lasts over a second).")
@click.option("--assign", "policy", help="Assign the actions to operator and robot with this policy "
              "(trial1, trial2, human, robot, alternate, fastest, makespan) and print the instructions.")
@click.option("--cell", "cell_path", type=click.Path(dir_okay=False),
              help="Cell file (TOML) with durations and constraints (default: Table II's means).")
@click.option("--gantt", type=click.Path(dir_okay=False), help="Draw the timeline to FILE.png or FILE.svg.")
def run(problem, domain_path, planner, heuristic, weight, as_json, plan_file, max_expansions,
        timeout, max_memory, tree_file, tree_depth, show_table, table_depth, table_format, strict,
        quiet, policy, cell_path, gantt):
    """Plan for PROBLEM and print the plan.

    \b
    Examples:
      bwplan run problems/paper-example.pddl
      bwplan run problems/experiment.pddl --json --plan-file sas_plan
      bwplan run problems/large.pddl --timeout 10 --max-expansions 100000
      bwplan run problems/paper-example.pddl --table --heuristic paper-printed
      bwplan run problems/paper-example.pddl --tree fig3.png --tree-depth 1
      bwplan run problems/experiment.pddl --assign trial1 --gantt trial1.png
    """
    from .output import write_atomic
    from .progress import progress_line

    if show_table and as_json:
        raise UsageError("--table prints text; it cannot be combined with --json")
    if tree_file:
        check_path(tree_file)
    if (cell_path or gantt) and not policy:
        raise click.UsageError("--cell and --gantt need --assign POLICY")
    cell = _cell(cell_path) if policy else None
    with progress_line(not (quiet or as_json)) as progress:
        task, result, recorder = _search(problem, domain_path, planner, heuristic, weight,
                                         (max_expansions, timeout, max_memory, progress),
                                         record=bool(tree_file or show_table), strict=strict)
    if tree_file:
        export(recorder.graph(tree_depth), tree_file)
    if plan_file and result.plan is not None:
        write_atomic(plan_file, result.plan.to_sas())
    outcome = None
    if policy and result.plan is not None:
        from .hrc.report import assign_plan
        outcome = assign_plan(task, result.plan, policy, cell, gantt)
    if as_json:
        payload = {"status": result.status, "planner": result.planner, "heuristic": result.heuristic,
                   "plan": [list(s.args) for s in result.plan.steps] if result.plan else [],
                   "length": result.length, "expanded": result.expanded,
                   "generated": result.generated, "seconds": round(result.seconds, 6)}
        if task.world is not None:
            payload.update(_states_json(task))
        if result.reason:
            payload["reason"] = result.reason
        if outcome is not None:
            from .hrc.report import json_fields
            payload.update(json_fields(outcome))
        click.echo(json.dumps(payload))
    else:
        _print_run(task, result)
        if outcome is not None:
            from .hrc.report import text_lines
            click.echo("\n".join(text_lines(outcome)))
    if show_table:
        click.echo(format_table(table_rows(recorder.graph(table_depth), table_depth), table_format), nl=False)
    sys.exit(STATUS_EXIT[result.status])


def _cell(path):
    from .hrc.report import load_cell
    return load_cell(path)


def _search(problem, domain_path, planner, heuristic, weight, limits, record: bool,
            strict: bool = False):
    """Load and solve; with `record`, a TreeRecorder observes the search (else none: no cost)."""
    from .search import Limits
    from .solve import load_task, solve

    task = load_task(problem, domain_path, strict)
    _warn(task.warnings)
    recorder = None
    if record:
        if task.world is None:
            raise UsageError("the search tree and Table I need a problem in the blockworld domain")
        recorder = TreeRecorder(task.world)
    options = {} if weight is None else {"weight": weight}
    result = solve(task, planner, heuristic, Limits(*limits), observer=recorder, **options)
    if recorder is not None and not recorder.nodes:
        raise UsageError(f"planner '{planner}' does not report its search tree")
    return task, result, recorder


@main.command(epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("file", type=click.Path(dir_okay=False))
def tree(problem, file, domain_path, planner, heuristic, weight, max_expansions, timeout,
         max_memory, tree_depth):
    """Search PROBLEM and write its search tree to FILE (format by extension); no plan printed.

    \b
    Examples:
      bwplan tree problems/paper-example.pddl tree.png
      bwplan tree problems/experiment.pddl tree.graphml --tree-depth 2
    """
    check_path(file)
    _, result, recorder = _search(problem, domain_path, planner, heuristic, weight,
                                  (max_expansions, timeout, max_memory), record=True)
    graph = recorder.graph(tree_depth)
    export(graph, file)
    click.echo(f"search {result.status}: wrote {graph.number_of_nodes()} nodes to {file}")
    sys.exit(STATUS_EXIT[result.status])


# `tree` takes the same search options as `run`, defined once there.
tree.params.extend(p for p in run.params if p.name in {
    "domain_path", "planner", "heuristic", "weight", "max_expansions", "timeout", "max_memory",
    "tree_depth"})


def _print_run(task, result) -> None:
    if task.world is not None:
        states = _states_json(task)
        click.echo(f"initial  B = {_vector_text(states['initial']['B'])}  P = {_vector_text(states['initial']['P'])}")
        click.echo(f"goal     B = {_vector_text(states['goal']['B'])}  P = {_vector_text(states['goal']['P'])}"
                   + ("   (* = left open)" if None in states["goal"]["B"] + states["goal"]["P"] else ""))
    heuristic = f", heuristic {result.heuristic}" if result.heuristic else ""
    if result.status == "solved":
        click.echo(f"plan ({result.length} moves, planner {result.planner}{heuristic}):")
        for number, step in enumerate(result.plan.paper_notation(), 1):
            click.echo(f"  {number:>3}. {step}")
    elif result.status == "unsolvable":
        click.echo("no plan: the goal cannot be reached from the initial state (search space exhausted)")
    else:
        click.echo(f"stopped ({result.status}): {result.reason}")
    counts = ["?" if n is None else n for n in (result.expanded, result.generated)]
    click.echo(f"expanded {counts[0]}, generated {counts[1]}, {result.seconds:.3f} s")


@main.command(epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.argument("planfile", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option("--strict", is_flag=True, help=STRICT_HELP)
def validate(problem, planfile, domain_path, strict):
    """Check that PLANFILE solves PROBLEM: valid, or the first failing step and why."""
    from .plan import check_steps, read_plan, validate_task
    from .solve import load_task

    task = load_task(problem, domain_path, strict)
    _warn(task.warnings)
    plan = read_plan(planfile)
    check_steps(task.domain, task.problem, plan, planfile)
    verdict = validate_task(task, plan)
    click.echo(verdict.message)
    sys.exit(ExitCode.SOLVED if verdict.valid else ExitCode.UNSOLVABLE)


@main.command("import-ipc", epilog=EXIT_CODES)
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--places", type=click.IntRange(min=1), help="Number of places (default: one per block).")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write here instead of stdout.")
def import_ipc(file, places, output):
    """Convert an IPC 4-operator blocks problem FILE into the blockworld domain.

    Goal (on x y) becomes (above y x), (clear x) becomes (free x); (ontable x) is left
    open, with a warning. With one place per block the optimal number of moves is half the
    4-operator optimum.

    \b
    Examples:
      bwplan import-ipc probBLOCKS-4-0.pddl -o blocks-4-0.pddl
      bwplan import-ipc probBLOCKS-9-0.pddl --places 5
    """
    from .ipc import convert_file
    from .output import write_atomic

    conversion = convert_file(file, places)
    for warning in conversion.warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)
    if output:
        write_atomic(output, conversion.text)
    else:
        click.echo(conversion.text, nl=False)


@main.command(epilog=EXIT_CODES)
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--in-place", is_flag=True, help="Rewrite FILE (through a temporary file) instead of printing.")
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False),
              help="Domain of a problem FILE (found as `bwplan run` finds it by default).")
@click.option("--strict", is_flag=True, help=STRICT_HELP)
def fmt(file, in_place, domain_path, strict):
    """Print FILE, a domain or a problem, as canonical PDDL (checked first).

    \b
    Sections in a fixed order, two-space indentation, lower case, one declaration or fact a
    line; comments are kept, each before the section or action it was in or before.

    \b
    Examples:
      bwplan fmt problems/paper-example.pddl
      bwplan fmt domain/blockworld.pddl --in-place
    """
    from .output import write_atomic
    from .pddl.write import write_pddl
    from .solve import read_checked

    model, warnings = read_checked(file, domain_path, strict)
    _warn(warnings)
    text = write_pddl(model)
    if in_place:
        write_atomic(file, text)
    else:
        click.echo(text, nl=False)


@main.command(epilog=EXIT_CODES)
@click.argument("paths", nargs=-1, type=click.Path())
@click.option("--blocks", type=click.IntRange(min=1), help="Random suite: blocks per problem.")
@click.option("--places", type=click.IntRange(min=1),
              help="Random suite: places per problem (default: one per block); --ipc: places to convert to.")
@click.option("--count", type=click.IntRange(min=1), default=10, show_default=True, help="Random suite: problems.")
@click.option("--seed", type=int, default=1, show_default=True, help="Random suite: first seed.")
@click.option("--ipc", "ipc_paths", multiple=True, type=click.Path(),
              help="IPC 4-operator blocks files or folders, converted (repeatable).")
@click.option("--planners", default="astar", show_default=True,
              help="Comma-separated planners, PLANNER or PLANNER/HEURISTIC (astar/st, towers, up:fast-downward-opt).")
@click.option("--heuristic", help="Heuristic for planners given without one.")
@click.option("--reference", default="up:fast-downward-opt", show_default=True,
              help="Planner the others are compared with (run too if not listed); 'none' for no ratios.")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), default=60, show_default=True,
              help="Seconds per run.")
@click.option("--jobs", type=click.IntRange(min=1), default=2, show_default=True, help="Runs at a time.")
@click.option("--executor", type=click.Choice(["local", "dask"]), default="local", show_default=True,
              help="Local processes, or a dask.distributed cluster (pip install 'bwplan[bench]').")
@click.option("--scheduler", help="Dask scheduler address (default: a LocalCluster of --jobs workers).")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), help="Write runs.csv and bench.json here.")
def bench(paths, blocks, places, count, seed, ipc_paths, planners, heuristic, reference, timeout,
          jobs, executor, scheduler, out_dir):
    """Run a suite of problems through planners, each run in its own process, and compare.

    Suites (combine freely): PATHS (blockworld problem files or folders), --blocks with
    --places/--count/--seed (random), --ipc (IPC-2000 blocks instances, converted; their
    OPTIMAL.md, when beside them, gives the optimum). Prints a table per run and a summary:
    medians, and per planner the median ratio of its whole-process time to the reference's.

    \b
    Examples:
      bwplan bench --blocks 9 --places 5 --count 10 --planners astar/st
      bwplan bench --ipc ../shared/benchmarks/ipc2000-blocks --planners astar/st,towers --reference astar/st
      bwplan bench problems --planners astar,bfs --reference astar --out bench-out
    """
    from .bench import folder_suite, ipc_suite, planner_labels, random_suite, run_suite
    from .bench_report import format_runs, format_summary, summarize, write_outputs

    suite = folder_suite(paths) if paths else []
    if blocks:
        suite += random_suite(blocks, places or blocks, count, seed)
    if ipc_paths:
        suite += ipc_suite(ipc_paths, places)
    if not suite:
        raise UsageError("no problems: give PATHS, --blocks or --ipc")
    labels = planner_labels(planners, heuristic)
    reference = None if reference == "none" else reference
    if reference is not None and reference not in labels:
        labels.append(reference)
    records = run_suite(suite, labels, timeout, jobs, executor, scheduler)
    summary = summarize(records, labels, reference)
    click.echo(format_runs(records))
    click.echo()
    click.echo(format_summary(summary))
    if out_dir:
        config = {"problems": len(suite), "planners": labels, "reference": reference,
                  "timeout": timeout, "jobs": jobs, "executor": executor}
        write_outputs(out_dir, records, summary, config)


@main.command(epilog=EXIT_CODES)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of tables.")
def planners(as_json):
    """List every installed planner and heuristic: what each declares, its distribution, and
    the error of any plugin that failed to load (the others still work).

    \b
    Planners declare whether they are optimal (shortest plans, with an admissible heuristic),
    complete (find a plan whenever one exists, prove unsolvable otherwise), whether they take
    --heuristic, and which problems they take.
    """
    from .catalog import format_listings, heuristic_listings, planner_listings

    found, heuristics = planner_listings(), heuristic_listings()
    if as_json:
        click.echo(json.dumps({"planners": [p.as_json() for p in found],
                               "heuristics": [h.as_json() for h in heuristics]}))
    else:
        click.echo(format_listings(found, heuristics))


GENERATE_DISTRIBUTION = """\b
Distribution: each block goes to a uniformly random place, independently, and each
tower's order is a uniformly random permutation of its blocks (random sequential drops).
So a state with tower heights k1..kM has probability M^-N / (k1! ... kM!): short, even
towers are likelier than one tall tower (a uniform draw over states would weigh them
alike). The goal is a second, independent draw of the same kind; with --partial each goal
(above ...) fact is kept with probability 1/2 (at least one is kept). Each block gets a
uniformly random colour of nine. The same arguments always write the same text."""


@main.command(epilog=GENERATE_DISTRIBUTION + "\n\n" + EXIT_CODES)
@click.option("--blocks", "-n", type=click.IntRange(min=1), required=True, help="Number of blocks N.")
@click.option("--places", "-m", type=click.IntRange(min=1), required=True, help="Number of places M.")
@click.option("--seed", type=int, default=0, show_default=True, help="Random seed.")
@click.option("--partial", is_flag=True, help="Keep each goal fact with probability 1/2.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write here instead of stdout.")
def generate(blocks, places, seed, partial, output):
    """Write a random blockworld problem (see the distribution below).

    \b
    Examples:
      bwplan generate --blocks 6 --places 4 --seed 1 -o random.pddl
      bwplan generate --blocks 9 --places 5 --seed 7 --partial | bwplan run /dev/stdin
    """
    from .generate import generate as random_problem
    from .output import write_atomic

    text = random_problem(blocks, places, seed, partial)
    if output:
        write_atomic(output, text)
    else:
        click.echo(text, nl=False)


@main.command(epilog="""\b
Exit codes (compare):
  0   the table is printed and the optimal planners agree
  1   an optimal planner disagrees with another, or a plan is invalid (a bug somewhere)
  2   usage error (unknown planner or heuristic)
  3   input error in the problem or domain file""")
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--planners", "labels", default="astar,idastar,up:fast-downward-opt", show_default=True,
              help="Comma-separated PLANNER or PLANNER/HEURISTIC (astar/st, bfs, up:fast-downward).")
@click.option("--heuristic", default="paper", show_default=True,
              help="Heuristic for the planners named without one.")
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), help="Seconds per planner.")
@click.option("--json", "as_json", is_flag=True, help="Print a JSON list of rows instead of a table.")
def compare(problem, labels, heuristic, domain_path, timeout, as_json):
    """Solve PROBLEM with several planners; print planner, status, length, expanded, seconds.

    Each plan is checked by bwplan's validator (column valid); planners that are optimal with
    their heuristic (column optimal) must find the same length. `-` is unknown or not
    applicable (up: planners report expanded only when the engine logs it). seconds is the
    planner's own time: the search for bwplan's planners, the engine call (its process start
    included) for up: planners.

    \b
    Examples:
      bwplan compare problems/experiment.pddl
      bwplan compare problems/larger.pddl --planners astar,astar/st,idastar/in-position,towers
      bwplan compare problems/paper-example.pddl --planners bfs,ucs,up:fast-downward --json
    """
    from .compare import compare as run_all, disagreement, format_table
    from .search import Limits
    from .solve import load_task

    task = load_task(problem, domain_path)
    names = [label.strip() for label in labels.split(",") if label.strip()]
    if not names:
        raise UsageError("--planners names no planner")
    rows = run_all(task, names, heuristic, Limits(timeout=timeout))
    if as_json:
        click.echo(json.dumps([row.as_json() for row in rows]))
    else:
        click.echo(format_table(rows))
    problem_found = disagreement(rows)
    if problem_found:
        click.echo(f"bwplan: error: {problem_found}", err=True)
        sys.exit(ExitCode.INTERNAL)


@main.command(epilog=EXIT_CODES)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option("--policy", help="Assign with this policy and print the instructions.")
@click.option("--compare", is_flag=True, help="Every policy side by side: total, makespan, "
              "operator share, expected time with drops and mistakes.")
@click.option("--cell", "cell_path", type=click.Path(dir_okay=False), help="Cell file (TOML).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of text.")
@click.option("--gantt", type=click.Path(dir_okay=False), help="With --policy: draw the timeline to FILE.png|svg.")
def assign(problem, domain_path, policy, compare, cell_path, as_json, gantt):
    """Plan for PROBLEM (A*, eq. 7) and assign the actions to the operator and the robot.

    \b
    Examples:
      bwplan assign problems/experiment.pddl --compare
      bwplan assign problems/experiment.pddl --policy makespan --cell cells/constrained.toml
    """
    from .hrc import report
    from .solve import load_task, solve

    if compare == bool(policy):
        raise click.UsageError("give either --policy NAME or --compare")
    if gantt and not policy:
        raise click.UsageError("--gantt needs --policy NAME")
    task = load_task(problem, domain_path)
    _warn(task.warnings)
    cell = _cell(cell_path)
    result = solve(task)
    if result.plan is None:
        click.echo(f"no plan ({result.status}): nothing to assign", err=True)
        sys.exit(STATUS_EXIT[result.status])
    if compare:
        rows = report.compare(task, result.plan, cell)
        click.echo(json.dumps({"cell": cell.source, "length": result.length, "policies": rows}) if as_json
                   else "\n".join(report.compare_lines(rows, cell)))
        return
    outcome = report.assign_plan(task, result.plan, policy, cell, gantt)
    click.echo(json.dumps(report.json_fields(outcome)) if as_json else "\n".join(report.text_lines(outcome)))
