"""The public functions and result types behind `import blockworld as bw`.

A thin, typed layer over `solve`, `compare`, `plan`, `registry`, `catalog` and `hrc`: it
turns their results into frozen values whose fields are the documented promise, so those
modules stay free to change. Read the names through `blockworld`, not from here.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from collections.abc import Iterable
from typing import Any, Literal, cast

from .catalog import heuristic_listings, planner_listings
from .compare import compare as compare_rows
from .compare import disagreement, format_table
from .errors import UsageError
from .task.ground import Task
from .hrc.report import json_fields, load_cell, run_policy, text_lines
from .task.plan import Plan, Validation, check_steps, read_plan, validate_task
from .registry.entries import DEFAULT_PLANNER
from .search import Limits
from .solve import load_task
from .solve import solve as run_planner

Status = Literal["solved", "unsolvable", "timeout", "limit"]
"""How a search ended: a plan found, the problem proven unsolvable, or a limit reached."""

PathLike = str | os.PathLike[str]


@dataclass(frozen=True)
class Result:
    """What `solve` returns: how the search ended, the plan, and the planner's counts."""
    status: Status
    """`solved` (then `plan` is set), `unsolvable`, `timeout` or `limit` (the type
    `Status` names these four)."""
    planner: str
    """The planner's name, as given."""
    heuristic: str | None
    """The heuristic it ran with; None for planners that take none."""
    plan: Plan | None
    """The plan when `status` is `solved`, else None."""
    expanded: int | None
    """Nodes expanded; None when the planner does not say (some plugin planners)."""
    generated: int | None
    """Nodes generated; None when the planner does not say."""
    seconds: float
    """The planner's own time: the search, not reading the problem."""
    reason: str = ""
    """What stopped a search that ended in `timeout` or `limit`."""

    @property
    def length(self) -> int | None:
        """The number of moves of the plan, None without one."""
        return None if self.plan is None else self.plan.cost


@dataclass(frozen=True)
class ComparisonRow:
    """One planner's line in a `Comparison`."""
    planner: str
    """The label as given: `PLANNER` or `PLANNER/HEURISTIC`."""
    status: str
    """A `Status`, or `unsupported` when the planner cannot take the problem."""
    length: int | None
    expanded: int | None
    generated: int | None
    seconds: float | None
    valid: bool | None
    """The plan checked by bwplan's validator; None without a plan."""
    optimal: bool
    """Optimal with the heuristic it ran with, so its length must be the optimum."""
    reason: str = ""
    """Why it is unsupported, or what stopped it."""


@dataclass(frozen=True)
class Comparison:
    """What `compare` returns: a row per planner, and what is wrong, if anything."""
    rows: tuple[ComparisonRow, ...]
    disagreement: str | None
    """None when every plan is valid and the optimal planners agree; else what is wrong."""
    text: str = field(repr=False)
    """The table `bwplan compare` prints."""

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class AssignedStep:
    """One action of an `Assignment`, in the order it is executed."""
    step: int
    """Position in the execution order, from 1."""
    plan_step: int
    """Position of the move in the plan, from 1 (`makespan` may reorder moves)."""
    action: str
    """The move in the paper's notation, `MOVE(b3,b2,p2)`."""
    agent: Literal["human", "robot"]
    kind: Literal["place", "stack"]
    """`place`: onto a place; `stack`: onto a block."""
    instruction: str
    """The paper's instruction for the agent."""
    start: float
    """Seconds from the start of the assembly."""
    end: float


@dataclass(frozen=True)
class Assignment:
    """What `assign` returns: who does each action, when, and the times."""
    policy: str
    cell: str
    """Where the cell came from: its file, or `<default cell>`."""
    schedule: str
    """`by rule`, or how good a schedule the policy found (`optimal`, ...)."""
    steps: tuple[AssignedStep, ...]
    total_seconds: float
    """The actions one after another."""
    makespan_seconds: float
    """Until the last action ends, as scheduled (operator and robot may overlap)."""
    expected_total_seconds: float
    """`total_seconds` with the cell's drops and mistakes, in expectation."""
    expected_makespan_seconds: float
    text: str = field(repr=False)
    """The report `bwplan run --assign` prints."""

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class PlannerInfo:
    """An installed planner, as `bwplan planners` lists it."""
    name: str
    distribution: str
    """The Python distribution that registers it (`bwplan`, `bwplan-up`, ...)."""
    description: str
    optimal: bool
    """It returns shortest plans (with an admissible heuristic, when it takes one)."""
    complete: bool
    """It finds a plan whenever one exists, and proves unsolvable otherwise."""
    uses_heuristic: bool
    problems: str
    """Which problems it takes, in words."""
    error: str | None
    """Why the plugin failed to load; then the flags above are False."""


@dataclass(frozen=True)
class HeuristicInfo:
    """An installed heuristic, as `bwplan planners` lists it."""
    name: str
    distribution: str
    description: str
    admissible: bool
    """Never above the number of moves still needed."""
    error: str | None
    """Why the plugin failed to load; then `admissible` is False."""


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


def solve(task: Task, planner: str = DEFAULT_PLANNER, heuristic: str | None = None, *,
          timeout: float | None = None, max_expansions: int | None = None,
          **options: float) -> Result:
    """Plan with an installed planner.

    `heuristic=None` means the planner's default (the one `bwplan run` uses); planners that
    take no heuristic ignore it. `timeout` (seconds) and `max_expansions` end the search
    cleanly with status `timeout` or `limit`. `options` are planner settings, such as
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
    settings: dict[str, Any] = options  # planner-specific settings, passed through as given
    found = run_planner(task, planner, heuristic, Limits(max_expansions, timeout), **settings)
    return Result(cast(Status, found.status), found.planner, found.heuristic, found.plan,
                  found.expanded, found.generated, found.seconds, found.reason)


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


def compare(task: Task, planners: str | Iterable[str], heuristic: str | None = None, *,
            timeout: float | None = None) -> Comparison:
    """Run several planners on one task, one after another, and validate every plan.

    Planners are named `PLANNER` or `PLANNER/HEURISTIC` (a list, or one comma-separated
    string as `bwplan compare --planners` takes); the others run with `heuristic`
    (None: each planner's default). The planners that are optimal with their heuristic must
    agree on the length (or all prove the problem unsolvable); `Comparison.disagreement`
    says where they do not, or which plans are invalid.

    >>> import blockworld as bw
    >>> task = bw.load("problems/experiment.pddl")
    >>> comparison = bw.compare(task, ["astar", "idastar/blind", "towers"])
    >>> [(row.planner, row.status, row.length, row.optimal) for row in comparison.rows]
    [('astar', 'solved', 4, True), ('idastar/blind', 'solved', 4, True), ('towers', 'solved', 4, False)]
    >>> print(comparison.disagreement)
    None

    Raises `UsageError` for an unknown planner or heuristic, before anything runs.
    """
    _positive("timeout", timeout)
    labels = planners.split(",") if isinstance(planners, str) else list(planners)
    rows = compare_rows(task, labels, heuristic, Limits(timeout=timeout))
    wrong = disagreement(rows)
    table = format_table(rows)
    return Comparison(tuple(ComparisonRow(row.planner, row.status, row.length, row.expanded,
                                          row.generated, row.seconds, row.valid, row.optimal,
                                          row.reason) for row in rows),
                      wrong, table if wrong is None else f"{table}\n{wrong}")


def assign(task: Task, plan: Plan, policy: str = "trial1", cell: PathLike | None = None
           ) -> Assignment:
    """Give every action of a valid plan to the operator or the robot, and time it.

    `policy` is an installed assigner (`trial1`: operator places, robot stacks, as in the
    paper's first trial; `makespan`: both at once, least time to the end; see the README).
    `cell` is a cell file (TOML); None is the default cell (Table II's mean durations).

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
    verdict = validate_task(task, plan)
    if not verdict.valid:
        raise UsageError(f"cannot assign an invalid plan: {verdict.message}")
    outcome = run_policy(task, plan, policy, load_cell(None if cell is None else os.fspath(cell)))
    fields = json_fields(outcome)
    steps = tuple(AssignedStep(s["step"], s["plan_step"], s["action"], s["agent"], s["kind"],
                               s["instruction"], s["start"], s["end"]) for s in fields["assignment"])
    return Assignment(fields["policy"], fields["cell"], fields["schedule"], steps,
                      fields["total_seconds"], fields["makespan_seconds"],
                      fields["expected_total_seconds"], fields["expected_makespan_seconds"],
                      "\n".join(text_lines(outcome)))


def planners() -> list[PlannerInfo]:
    """Every installed planner (plugins too), with what it declares; a plugin that failed
    to load is listed with its `error`.

    >>> import blockworld as bw
    >>> astar = next(p for p in bw.planners() if p.name == "astar")
    >>> astar.optimal, astar.uses_heuristic, astar.distribution
    (True, True, 'bwplan')
    """
    found = []
    for listing in planner_listings():
        flags = listing.properties
        found.append(PlannerInfo(listing.name, listing.distribution, listing.description,
                                 bool(flags.get("optimal")), bool(flags.get("complete")),
                                 bool(flags.get("uses_heuristic")), str(flags.get("problems", "")),
                                 listing.error))
    return found


def heuristics() -> list[HeuristicInfo]:
    """Every installed heuristic, with whether it is admissible; a plugin that failed to
    load is listed with its `error`.

    >>> import blockworld as bw
    >>> {h.name: h.admissible for h in bw.heuristics()}["paper-printed"]
    False
    """
    return [HeuristicInfo(listing.name, listing.distribution, listing.description,
                          bool(listing.properties.get("admissible")), listing.error)
            for listing in heuristic_listings()]
