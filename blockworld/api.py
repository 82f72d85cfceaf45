"""The public application layer behind `import blockworld as bw`: every front end uses it.

The command line, the cell executive, the pytest plugin and users' own code call these
functions and get the result types of `blockworld.results`, the only ones there are. Read
the names through `blockworld`, not from here.

It stands on the parts below: `task` (reading, grounding, plans, the validator),
`registry` (installed planners, heuristics and assigners) and `hrc` (assignment; OR-Tools
and matplotlib only when a policy or a chart needs them).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import replace
from typing import TYPE_CHECKING, Any, cast, get_args

from .errors import BwplanError, UsageError
from .registry.entries import (
    DEFAULT_HEURISTIC,
    DEFAULT_PLANNER,
    HEURISTICS,
    PLANNERS,
    Entry,
    is_family,
    planners_for,
)
from .results import (
    AssignedStep,
    Assignment,
    Comparison,
    ComparisonRow,
    HeuristicInfo,
    MakespanPlan,
    PlannerInfo,
    Result,
    Status,
)
from .search import Limits, SearchObserver, SearchResult
from .task.ground import Task
from .task.load import load_task
from .task.plan import Plan, Validation, check_steps, read_plan, validate_task

if TYPE_CHECKING:
    from .hrc.cellfile import CellFile
    from .hrc.report import PolicyRun

__all__ = [
    "load",
    "solve",
    "validate",
    "compare",
    "assign",
    "plan_for_makespan",
    "list_planners",
    "list_heuristics",
]

MAKESPAN_TIMEOUT = 10.0  # seconds: plan_for_makespan's default limit

PathLike = str | os.PathLike[str]


def load(problem: PathLike, domain: PathLike | None = None, *, strict: bool = False) -> Task:
    """Read, check and ground a problem file.

    The domain is `domain` when given, else a `domain.pddl` beside the problem, else the
    built-in blockworld domain when the problem names it. `strict` makes a feature used
    without its requirement an error instead of a warning (`Task.warnings`).

    >>> import blockworld as bw
    >>> task = bw.load("problems/paper-example.pddl")
    >>> task.source, task.world.blocks
    ('problems/paper-example.pddl', ('b1', 'b2', 'b3'))

    Raises `InputError` (a `ParseError`, `SemanticError` or `StateError`) with the file,
    line and column when the file is wrong, and `UsageError` when no domain can be found.
    """
    return load_task(os.fspath(problem), None if domain is None else os.fspath(domain), strict)


def _positive(name: str, value: float | None) -> None:
    if value is not None and not value > 0:
        raise UsageError(f"{name} must be positive, got {value!r}")


def solve(
    task: Task,
    planner: str = DEFAULT_PLANNER,
    heuristic: str | None = None,
    limits: Limits | None = None,
    *,
    timeout: float | None = None,
    max_expansions: int | None = None,
    observer: SearchObserver | None = None,
    **options: float,
) -> Result:
    """Plan with an installed planner.

    `heuristic=None` means the planner's default (the one `bwplan run` uses); planners that
    take no heuristic ignore it. `timeout` (seconds) and `max_expansions` end the search
    cleanly with status `timeout` or `limit`; they are shorthands for the fields of
    `limits`, a `bw.Limits`, which also takes `max_memory_mb` and a `progress(expanded,
    seconds)` callback. An `observer` (such as `blockworld.tree.TreeRecorder`) hears of
    every node the search generates and expands. `options` are planner settings, such as
    `weight=3` for `wastar`.

    >>> import blockworld as bw
    >>> result = bw.solve(bw.load("problems/paper-example.pddl"))
    >>> result.status, result.length
    ('solved', 2)
    >>> result.plan.paper_notation()
    ['MOVE(b3,b2,p2)', 'MOVE(b1,p1,b3)']
    >>> bw.solve(bw.load("problems/unsolvable.pddl"), "bfs").status
    'unsolvable'

    Raises `UsageError` for an unknown planner or heuristic, or a planner that cannot take
    the problem (the message names those that can).
    """
    _positive("timeout", timeout)
    _positive("max_expansions", max_expansions)
    limits = limits or Limits()
    if timeout is not None:
        limits = replace(limits, timeout=timeout)
    if max_expansions is not None:
        limits = replace(limits, max_expansions=max_expansions)
    engine = PLANNERS.get(planner)
    reason = engine.supports(task)
    if reason:
        raise UsageError(
            f"planner '{planner}' cannot take this problem: {reason}; {_who_can(task)}"
        )
    heuristic_fn, heuristic_name = None, None
    if engine.uses_heuristic:
        info = HEURISTICS.get(heuristic or DEFAULT_HEURISTIC)
        heuristic_fn, heuristic_name = info.make(task.world, task.goal), info.name
    settings: dict[str, Any] = options  # planner-specific settings, passed through as given
    found = _kept(planner, engine.solve(task, heuristic_fn, limits, observer, **settings))
    plan = found.plan
    if plan is not None and not isinstance(plan, Plan):
        assert task.world is not None, "moves come from vector planners, which need a world"
        plan = Plan.from_moves(task.world, plan)
    proven = found.extra.get("proven_optimal")  # planners that prove a bound say both
    return Result(
        found.status,
        planner,
        heuristic_name,
        plan,
        found.expanded,
        found.generated,
        found.seconds,
        found.reason,
        found.extra.get("lower_bound") if proven is not None else None,
        proven,
    )


def _kept(planner: str, found: object) -> SearchResult:
    """A planner's answer, checked against the plugin contract: a plugin's slip is reported
    as that planner's (an internal error, exit 1), not as a traceback of bwplan's."""
    if not isinstance(found, SearchResult):
        broken = f"returned {type(found).__name__}, not a SearchResult"
    elif found.status not in get_args(Status):
        broken = f"returned status {found.status!r}, not one of {', '.join(get_args(Status))}"
    elif found.status == "solved" and found.plan is None:
        broken = "returned status 'solved' without a plan"
    else:
        return found
    raise BwplanError(f"planner '{planner}' broke the plugin contract: {broken}")


def _who_can(task: Task) -> str:
    able = planners_for(task)
    if able:
        return f"planners that can: {', '.join(able)}"
    if any(name.startswith("up:") for name in PLANNERS.names()):
        return "no installed planner can"
    return (
        "no installed planner can; the up: planners (unified-planning) take most "
        "STRIPS and ADL domains: pip install -e plugins/bwplan-up"
    )


def validate(task: Task, plan: Plan | PathLike) -> Validation:
    """Check a plan with bwplan's validator, which applies the domain's actions to sets of
    facts and shares nothing with the search: valid, or the first failing step and why.

    `plan` is a `Plan` or the path of a plan file (one `(move b3 b2 p2)` step a line, as
    Fast Downward writes `sas_plan`).

    >>> import blockworld as bw
    >>> task = bw.load("problems/paper-example.pddl")
    >>> bw.validate(task, bw.solve(task).plan).message
    'plan valid: 2 steps reach the goal'
    >>> backwards = bw.Plan(bw.solve(task).plan.steps[::-1])
    >>> verdict = bw.validate(task, backwards)
    >>> verdict.valid, verdict.failed_step
    (False, 2)
    >>> verdict.message
    'step 2 (move b3 b2 p2): precondition (free b3) is false'

    Raises `InputError` when a plan file cannot be read or names what the domain lacks.
    """
    if not isinstance(plan, Plan):
        source = os.fspath(plan)
        plan = read_plan(source)
        check_steps(task.domain, task.problem, plan, source)
    return validate_task(task, plan)


def compare(
    task: Task,
    planners: str | Iterable[str],
    heuristic: str | None = None,
    *,
    timeout: float | None = None,
) -> Comparison:
    """Run several planners on one task, one after another, and validate every plan.

    Planners are named `PLANNER` or `PLANNER/HEURISTIC` (a list, or one comma-separated
    string as `bwplan compare --planners` takes); the others run with `heuristic`
    (None: each planner's default). `seconds` is each planner's own figure (the search
    alone for bwplan's planners; for `up:` planners the engine call, starting its process
    included). The planners that are optimal with their heuristic (an admissible one, or
    none) must agree on the length (or all prove the problem unsolvable);
    `Comparison.disagreement` says where they do not, or which plans are invalid. A planner
    that cannot take the problem gets a row with status `unsupported` and the reason.

    >>> import blockworld as bw
    >>> task = bw.load("problems/experiment.pddl")
    >>> comparison = bw.compare(task, ["astar", "idastar/blind", "towers"])
    >>> [(row.planner, row.status, row.length, row.optimal) for row in comparison.rows]
    [('astar', 'solved', 4, True), ('idastar/blind', 'solved', 4, True), ('towers', 'solved', 4, False)]
    >>> print(comparison.disagreement)
    None

    Raises `UsageError` for an unknown planner or heuristic, before anything runs.
    """  # noqa: E501
    _positive("timeout", timeout)
    labels = planners.split(",") if isinstance(planners, str) else list(planners)
    labels = [label.strip() for label in labels if label.strip()]
    if not labels:
        raise UsageError("no planner to compare")
    configured = [(label, *_configure(label, heuristic)) for label in labels]  # fail before running
    rows = []
    for label, name, engine, info in configured:
        optimal = bool(engine.optimal and (info is None or info.admissible))
        reason = engine.supports(task)
        if reason:
            rows.append(
                ComparisonRow(label, "unsupported", None, None, None, None, None, optimal, reason)
            )
            continue
        result = solve(task, name, info.name if info else heuristic, Limits(timeout=timeout))
        valid = None if result.plan is None else validate_task(task, result.plan).valid
        rows.append(
            ComparisonRow(
                label,
                result.status,
                result.length,
                result.expanded,
                result.generated,
                result.seconds,
                valid,
                optimal,
                result.reason,
            )
        )
    return Comparison.of(rows)


def _configure(label: str, heuristic: str | None) -> tuple[str, Any, Any]:
    """(planner name, planner, heuristic entry or None); unknown names are usage errors."""
    name, _, own = label.partition("/")
    engine = PLANNERS.get(name)
    if not engine.uses_heuristic:
        if own:
            raise UsageError(f"planner '{name}' takes no heuristic (in '{label}')")
        return name, engine, None
    return name, engine, HEURISTICS.get(own or heuristic or DEFAULT_HEURISTIC)


def assign(
    task: Task,
    plan: Plan,
    policy: str = "trial1",
    cell: PathLike | CellFile | None = None,
    *,
    gantt: PathLike | None = None,
) -> Assignment:
    """Give every action of a valid plan to one of the cell's agents, and time it.

    `policy` is an installed assigner (`trial1`: operator places, robot stacks, as in the
    paper's first trial; `makespan`: both at once, least time to the end, which needs the
    `hrc` extra). `cell` is a cell file (TOML), or one already read; None is the default
    cell (Table II's mean durations). `gantt` names a .png or .svg file to draw the
    timeline to (needs the `plot` extra).

    >>> import blockworld as bw
    >>> task = bw.load("problems/experiment.pddl")
    >>> plan = bw.solve(task, heuristic="paper").plan   # the paper's sequence (Fig. 6)
    >>> assignment = bw.assign(task, plan, "trial1")
    >>> assignment.total_seconds
    27.0
    >>> [(step.agent, step.kind) for step in assignment.steps]
    [('human', 'place'), ('robot', 'stack'), ('human', 'place'), ('robot', 'stack')]
    >>> assignment.steps[0].instruction
    'Operator, move the green block 6 to place 4'

    Raises `UsageError` for an unknown policy, one that cannot honour the cell, an invalid
    plan or a problem outside the blockworld domain; `InputError` for a bad cell file.
    """
    from .hrc.report import assign_plan

    verdict = validate_task(task, plan)
    if not verdict.valid:
        raise UsageError(f"cannot assign an invalid plan: {verdict.message}")
    cell = _cell(cell)
    outcome = assign_plan(task, plan, policy, cell, None if gantt is None else os.fspath(gantt))
    return _assignment(outcome)


def _cell(cell: PathLike | CellFile | None) -> CellFile:
    from .hrc.cellfile import CellFile, default_cell_file, read_cell_file

    if isinstance(cell, CellFile):
        return cell
    return default_cell_file() if cell is None else read_cell_file(os.fspath(cell))


def _assignment(outcome: PolicyRun) -> Assignment:
    """The public Assignment of an assigned and checked plan."""
    from .hrc.instructions import instruction
    from .hrc.report import text_lines

    work, timeline, chosen = outcome.assembly, outcome.timeline, outcome.assignment
    steps = tuple(
        AssignedStep(
            number,
            entry.action.step,
            entry.action.notation,
            entry.agent,
            cast(Any, entry.action.kind),
            instruction(work.world, entry.action, entry.agent),
            entry.start / 1000,
            entry.end / 1000,
            tuple(entry.B),
            tuple(entry.P),
        )
        for number, entry in enumerate(timeline.entries, 1)
    )
    return Assignment(
        chosen.policy,
        work.cell.source,
        chosen.status or "by rule",
        steps,
        timeline.total / 1000,
        timeline.makespan / 1000,
        round(timeline.expected_total) / 1000,
        round(timeline.expected_makespan) / 1000,
        "\n".join(text_lines(outcome)),
        tuple(chosen.vector(work)),
    )


def plan_for_makespan(
    task: Task,
    cell: PathLike | CellFile | None = None,
    *,
    timeout: float | None = MAKESPAN_TIMEOUT,
    planner: str = DEFAULT_PLANNER,
    heuristic: str | None = None,
    gantt: PathLike | None = None,
) -> MakespanPlan:
    """Choose the plan *and* its schedule that end soonest for the cell's agents: not only
    the fewest moves, but whichever plan lets the agents finish first, under the cell's
    durations and constraints (needs the `hrc` extra).

    The answer comes with a proven lower bound on the makespan of every plan and schedule
    that honours the cell; `proven_optimal` when the makespan reaches it. `timeout`
    (seconds, default 10; None: until proven) bounds the whole call; when it stops the
    search, the best plan found so far is returned with its bound. `planner` and
    `heuristic` make the fewest-moves plan it is compared with (`fewest_moves`, scheduled by
    the `makespan` policy), also the first plan the search must beat. `gantt` draws the
    chosen schedule to a .png or .svg file (needs the `plot` extra).

    >>> import blockworld as bw
    >>> task = bw.load("problems/larger.pddl")
    >>> best = bw.plan_for_makespan(task)
    >>> best.makespan_seconds, best.proven_optimal, best.length
    (21.2, True, 8)
    >>> best.fewest_moves.makespan_seconds
    21.2

    Raises `UsageError` when no plan honours the cell, or for an unknown planner or
    heuristic; `InputError` for a bad cell file.
    """
    import time

    from .hrc.objective import choice_lines, choose
    from .hrc.report import draw_gantt

    _positive("timeout", timeout)
    cell = _cell(cell)
    began = time.monotonic()
    fewest = solve(task, planner, heuristic, timeout=timeout)
    if fewest.status == "unsolvable":
        text = "no plan: the goal cannot be reached from the initial state"
        return MakespanPlan("unsolvable", None, None, None, False, None, None, 0.0, 0, "", text)
    left = None if timeout is None else max(0.0, timeout - (time.monotonic() - began))
    choice = choose(task, cell, fewest.plan, left)
    reason = choice.stopped or choice.unscheduled
    text = "\n".join(choice_lines(choice))
    seconds = time.monotonic() - began
    reference = None if choice.fewest is None else _assignment(choice.fewest)
    chosen = choice.run
    if chosen is not None and gantt is not None:
        draw_gantt(task, chosen, os.fspath(gantt))
    return MakespanPlan(
        "timeout" if chosen is None else "solved",
        None if chosen is None else chosen.assembly.plan,
        None if chosen is None else _assignment(chosen),
        choice.lower_bound / 1000,
        choice.proven,
        fewest.plan,
        reference,
        seconds,
        choice.expanded,
        reason,
        text,
    )


def list_planners() -> list[PlannerInfo]:
    """Every installed planner (plugins too), with what it declares; a plugin that failed
    to load is listed with its `error`, and the others as usual.

    >>> import blockworld as bw
    >>> astar = next(p for p in bw.list_planners() if p.name == "astar")
    >>> astar.optimal, astar.uses_heuristic, astar.distribution, astar.default
    (True, True, 'bwplan', True)
    """
    found: list[PlannerInfo] = []
    for entry in PLANNERS.load_all():
        family = entry.error is None and is_family(entry.loaded)
        if family:
            found += _members(entry)  # may record the family's own error
        if entry.error is not None:
            found.append(_failed_planner(entry.name, entry.distribution, entry.error))
        elif not family:
            found.append(_planner(entry.name, entry, entry.loaded))
    return found


def _failed_planner(name: str, distribution: str, error: str) -> PlannerInfo:
    return PlannerInfo(name, distribution, "", False, False, False, "", error)


def _planner(name: str, entry: Entry, planner: Any) -> PlannerInfo:
    return PlannerInfo(
        name,
        entry.distribution,
        planner.description,
        bool(planner.optimal),
        bool(planner.complete),
        bool(planner.uses_heuristic),
        str(planner.problems),
        None,
        name == DEFAULT_PLANNER,
    )


def _members(entry: Entry) -> list[PlannerInfo]:
    members = PLANNERS.members(entry)
    if not members and entry.error is None:
        hint = getattr(entry.loaded, "install_hint", "a planner family; no members installed")
        return [
            PlannerInfo(f"{entry.name}:*", entry.distribution, hint, False, False, False, "", None)
        ]
    found = []
    for member in members:
        name = f"{entry.name}:{member}"
        try:
            found.append(_planner(name, entry, cast(Any, entry.loaded).resolve(member)))
        except Exception as err:  # one broken member does not hide the others
            found.append(_failed_planner(name, entry.distribution, f"{type(err).__name__}: {err}"))
    return found


def list_heuristics() -> list[HeuristicInfo]:
    """Every installed heuristic, with whether it is admissible, sorted by name; entry
    points naming a heuristic under another name (`st` for `deadlocks`) are its `aliases`.
    A plugin that failed to load is listed with its `error`.

    >>> import blockworld as bw
    >>> {h.name: h.admissible for h in bw.list_heuristics()}["paper-printed"]
    False
    """
    loaded = HEURISTICS.load_all()
    canonical = {
        entry.name
        for entry in loaded
        if entry.error is None and entry.name == cast(Any, entry.loaded).name
    }
    failed: list[HeuristicInfo] = []
    aliases: dict[str, list[str]] = {}
    own: dict[str, tuple[Entry, Any]] = {}
    for entry in loaded:
        if entry.error is not None:
            failed.append(HeuristicInfo(entry.name, entry.distribution, "", False, entry.error))
            continue
        info = cast(Any, entry.loaded)
        if entry.name == info.name:
            own[info.name] = (entry, info)
        elif info.name in canonical:
            aliases.setdefault(info.name, []).append(entry.name)  # listed under its own name
        else:  # registered under aliases only: listed under its own name all the same
            own.setdefault(info.name, (entry, info))
            aliases.setdefault(info.name, []).append(entry.name)
    found = failed + [
        HeuristicInfo(
            name,
            entry.distribution,
            info.description,
            bool(info.admissible),
            None,
            name == DEFAULT_HEURISTIC,
            tuple(aliases.get(name, ())),
        )
        for name, (entry, info) in own.items()
    ]
    return sorted(found, key=lambda heuristic: heuristic.name)
