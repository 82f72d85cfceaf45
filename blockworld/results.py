"""Every result type of the public layer, defined once (read them through `blockworld`).

`bw.solve` returns a `Result`, `bw.compare` a `Comparison` of `ComparisonRow`s, `bw.assign`
an `Assignment` of `AssignedStep`s, `bw.plan_for_makespan` a `MakespanPlan` (two
`Assignment`s), `bw.list_planners` and `bw.list_heuristics` lists of `PlannerInfo` and
`HeuristicInfo`. The command line prints these same values (its `--json`
objects are their `as_json()`), the cell executive and the pytest plugin read them, and
users' code gets them: there is no second copy below. All are frozen: a result is a value.

This module imports only the task model's `Plan` and the search's `Status`, so reading a
result costs next to nothing.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from .search.status import Status as Status  # defined beneath the search, named here too
from .task.plan import Plan


def _plan_json(plan: Plan | None) -> list[list[str]]:
    """A plan as argument lists, as `--json` prints it ([] without one)."""
    return [list(step.args) for step in plan.steps] if plan else []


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
    """What stopped a search that ended in `timeout` or `limit`, or (`anytime`) why the plan
    is not proven optimal."""
    lower_bound: float | None = None
    """A proven lower bound on the optimal plan's length, from planners that prove one
    (`anytime`); None from the others."""
    proven_optimal: bool | None = None
    """With a `lower_bound`: the plan's length is that bound, so the plan is optimal."""

    @property
    def length(self) -> int | None:
        """The number of moves of the plan, None without one."""
        return None if self.plan is None else self.plan.cost

    def as_json(self) -> dict[str, Any]:
        """The fields `bwplan run --json` prints (the plan as argument lists)."""
        found: dict[str, Any] = {
            "status": self.status,
            "planner": self.planner,
            "heuristic": self.heuristic,
            "plan": _plan_json(self.plan),
            "length": self.length,
            "expanded": self.expanded,
            "generated": self.generated,
            "seconds": round(self.seconds, 6),
        }
        if self.reason:
            found["reason"] = self.reason
        if self.lower_bound is not None:
            found["lower_bound"] = self.lower_bound
            found["proven_optimal"] = self.proven_optimal
        return found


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

    def as_json(self) -> dict[str, Any]:
        """The row as `bwplan compare --json` prints it."""
        return asdict(self)


def _cell(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3f}"
    return str(value)


@dataclass(frozen=True)
class Comparison:
    """What `compare` returns: a row per planner, and what is wrong, if anything."""

    rows: tuple[ComparisonRow, ...]
    disagreement: str | None
    """None when every plan is valid and the optimal planners agree; else what is wrong."""

    @classmethod
    def of(cls, rows: Iterable[ComparisonRow]) -> Comparison:
        """The comparison of these rows: invalid plans, or optimal planners at odds (the same
        length, or all proving the problem unsolvable, is agreement)."""
        rows = tuple(rows)
        invalid = [row.planner for row in rows if row.valid is False]
        if invalid:
            return cls(rows, f"invalid plans from {', '.join(invalid)}")
        answers = {
            row.planner: row.length
            for row in rows
            if row.optimal and row.status in ("solved", "unsolvable")
        }
        if len(set(answers.values())) > 1:
            found = ", ".join(
                f"{planner} {'unsolvable' if length is None else length}"
                for planner, length in answers.items()
            )
            return cls(rows, f"optimal planners disagree: {found}")
        return cls(rows, None)

    @property
    def table(self) -> str:
        """The table `bwplan compare` prints: a line per row, then each row's reason."""
        header = ("planner", "status", "length", "expanded", "seconds", "optimal", "valid")
        table = [header] + [
            (
                row.planner,
                row.status,
                _cell(row.length),
                _cell(row.expanded),
                _cell(row.seconds),
                "yes" if row.optimal else "no",
                {True: "yes", False: "NO", None: "-"}[row.valid],
            )
            for row in self.rows
        ]
        widths = [max(len(line[i]) for line in table) for i in range(len(header))]
        lines = [
            "  ".join(
                cell.ljust(width) if i < 2 else cell.rjust(width)
                for i, (cell, width) in enumerate(zip(line, widths, strict=False))
            ).rstrip()
            for line in table
        ]
        lines += [f"  {row.planner}: {row.reason}" for row in self.rows if row.reason]
        return "\n".join(lines)

    @property
    def text(self) -> str:
        """The table, and the disagreement on a last line when there is one."""
        return self.table if self.disagreement is None else f"{self.table}\n{self.disagreement}"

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
    agent: str
    """The cell's name for the agent: `human` (the operator), `robot`, or another agent of
    the cell."""
    kind: Literal["place", "stack"]
    """`place`: onto a place; `stack`: onto a block."""
    instruction: str
    """The paper's instruction for the agent."""
    start: float
    """Seconds from the start of the assembly."""
    end: float
    B: tuple[int, ...] = ()
    """The paper's B vector after the action."""
    P: tuple[int, ...] = ()
    """The paper's P vector after the action."""

    def as_json(self) -> dict[str, Any]:
        found = asdict(self)
        found["B"], found["P"] = list(self.B), list(self.P)
        return found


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
    vector: tuple[tuple[str, bool], ...] = ()
    """The paper's {(A1,H1) ... (Aw,Hw)} in plan order: each move and whether the operator
    (True) or the robot does it."""

    def as_json(self) -> dict[str, Any]:
        """The fields `bwplan assign --policy P --json` prints."""
        return {
            "policy": self.policy,
            "cell": self.cell,
            "schedule": self.schedule,
            "vector": [[action, human] for action, human in self.vector],
            "assignment": [step.as_json() for step in self.steps],
            "total_seconds": self.total_seconds,
            "makespan_seconds": self.makespan_seconds,
            "expected_total_seconds": self.expected_total_seconds,
            "expected_makespan_seconds": self.expected_makespan_seconds,
        }

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class MakespanPlan:
    """What `plan_for_makespan` returns: the plan and schedule that end soonest for the
    cell, a proven lower bound on every plan's makespan, and the fewest-moves plan scheduled
    by the `makespan` policy beside them."""

    status: Status
    """`solved` (then `plan` and `assignment` are set), `unsolvable`, or `timeout` (no plan
    found in time)."""
    plan: Plan | None
    assignment: Assignment | None
    """Who makes each move of `plan`, and when (policy `objective makespan`)."""
    lower_bound_seconds: float | None
    """Proven: no plan with any schedule that honours the cell ends sooner."""
    proven_optimal: bool
    """The makespan is the lower bound: no plan and schedule ends sooner."""
    fewest_plan: Plan | None
    """The fewest-moves plan of the planner asked (None when it found none)."""
    fewest_moves: Assignment | None
    """`fewest_plan` scheduled by the `makespan` policy (None when it cannot be)."""
    seconds: float
    """The whole choice: the fewest-moves plan, its schedule and the search."""
    expanded: int
    """Timed states the search expanded."""
    reason: str = ""
    """What stopped the search short of a proof (`time limit`), or why `fewest_moves` is
    None."""
    text: str = field(default="", repr=False)
    """The report `bwplan run --objective makespan` prints."""

    @property
    def length(self) -> int | None:
        """The number of moves of `plan`, None without one."""
        return None if self.plan is None else self.plan.cost

    @property
    def makespan_seconds(self) -> float | None:
        """When the last move of `plan` ends, as scheduled."""
        return None if self.assignment is None else self.assignment.makespan_seconds

    def as_json(self) -> dict[str, Any]:
        """The fields `bwplan run --objective makespan --json` prints: the plan, the proof,
        the assignment's fields, and `fewest_moves` to compare."""
        found: dict[str, Any] = {
            "objective": "makespan",
            "status": self.status,
            "plan": _plan_json(self.plan),
            "length": self.length,
            "lower_bound_seconds": self.lower_bound_seconds,
            "proven_optimal": self.proven_optimal,
            "seconds": round(self.seconds, 6),
            "expanded": self.expanded,
        }
        if self.reason:
            found["reason"] = self.reason
        if self.assignment is not None:
            found.update(self.assignment.as_json())
        found["makespan_seconds"] = self.makespan_seconds
        fewest = self.fewest_moves
        found["fewest_moves"] = (
            None
            if self.fewest_plan is None
            else {
                "plan": _plan_json(self.fewest_plan),
                "length": self.fewest_plan.cost,
                "makespan_seconds": None if fewest is None else fewest.makespan_seconds,
                "total_seconds": None if fewest is None else fewest.total_seconds,
                "schedule": None if fewest is None else fewest.schedule,
            }
        )
        return found

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class PlannerInfo:
    """An installed planner, as `bwplan planners` lists it.

    A planner family with no member installed (the `up` bridge without an engine) is one
    row `FAMILY:*` whose `description` says what to install and whose flags are False."""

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
    default: bool = False
    """The planner `bwplan run` uses when none is given."""

    @property
    def declared(self) -> bool:
        """A planner that loaded and declares what it is (not a failed plugin, not a family
        placeholder)."""
        return self.error is None and bool(self.problems)

    def as_json(self) -> dict[str, Any]:
        """The planner as `bwplan planners --json` prints it."""
        declared = {
            "optimal": self.optimal,
            "complete": self.complete,
            "uses_heuristic": self.uses_heuristic,
            "problems": self.problems,
            "default": self.default,
        }
        return _listed(
            self.name,
            self.distribution,
            self.description,
            declared if self.declared else {},
            self.error,
        )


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
    default: bool = False
    """The heuristic `bwplan run` uses when none is given."""
    aliases: tuple[str, ...] = ()
    """Other entry-point names for it (`st` for `deadlocks`)."""

    def as_json(self) -> dict[str, Any]:
        """The heuristic as `bwplan planners --json` prints it."""
        declared = {
            "admissible": self.admissible,
            "default": self.default,
            "aliases": list(self.aliases),
        }
        return _listed(
            self.name,
            self.distribution,
            self.description,
            declared if self.error is None else {},
            self.error,
        )


def _listed(
    name: str, distribution: str, description: str, declared: dict[str, Any], error: str | None
) -> dict[str, Any]:
    """An installed plugin as `bwplan planners --json` prints it: what it declares, between
    where it comes from and its load error."""
    return {
        "name": name,
        "distribution": distribution,
        "description": description,
        **declared,
        "error": error,
    }
