"""`bwplan compare`: one problem through several planners, side by side, every plan validated.

Planners are named PLANNER or PLANNER/HEURISTIC, as in `bwplan bench`. The runs happen in
this process one after the other; `seconds` is each planner's own figure (the search alone
for bwplan's planners; for `up:` planners the engine call, starting its process included).
Planners that are optimal with the heuristic they run with (an admissible one, or none)
must agree: the same length, or all proving the problem unsolvable. `disagreement` says
where they do not, and so does a plan that does not validate.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

from .errors import UsageError
from .task.ground import Task
from .task.plan import validate_task
from .registry.entries import DEFAULT_HEURISTIC, HEURISTICS, PLANNERS
from .search import Limits
from .solve import solve


@dataclass
class Row:
    planner: str               # the label as given
    status: str                # solved | unsolvable | timeout | limit | unsupported
    length: int | None
    expanded: int | None
    generated: int | None
    seconds: float | None
    valid: bool | None         # the plan checked by bwplan's validator; None without a plan
    optimal: bool              # optimal with this heuristic: its length must be the optimum
    reason: str = ""

    def as_json(self) -> dict:
        return asdict(self)


def _configure(label: str, heuristic: str | None):
    """(planner name, planner, heuristic name or None); unknown names are usage errors."""
    name, _, own = label.partition("/")
    planner = PLANNERS.get(name)
    if not planner.uses_heuristic:
        if own:
            raise UsageError(f"planner '{name}' takes no heuristic (in '{label}')")
        return name, planner, None
    info = HEURISTICS.get(own or heuristic or DEFAULT_HEURISTIC)
    return name, planner, info


def compare(task: Task, labels: list[str], heuristic: str | None = None,
            limits: Limits = Limits()) -> list[Row]:
    configured = [(label, *_configure(label, heuristic)) for label in labels]  # fail before running
    rows = []
    for label, name, planner, info in configured:
        optimal = planner.optimal and (info is None or info.admissible)
        reason = planner.supports(task)
        if reason:
            rows.append(Row(label, "unsupported", None, None, None, None, None, optimal, reason))
            continue
        result = solve(task, name, info.name if info else heuristic, limits)
        valid = None if result.plan is None else validate_task(task, result.plan).valid
        rows.append(Row(label, result.status, result.length, result.expanded, result.generated,
                        result.seconds, valid, optimal, result.reason))
    return rows


def disagreement(rows: list[Row]) -> str | None:
    """What is wrong with the comparison, or None: invalid plans, optimal planners at odds."""
    invalid = [row.planner for row in rows if row.valid is False]
    if invalid:
        return f"invalid plans from {', '.join(invalid)}"
    answers = {row.planner: row.length for row in rows
               if row.optimal and row.status in ("solved", "unsolvable")}
    if len(set(answers.values())) > 1:
        found = ", ".join(f"{planner} {'unsolvable' if length is None else length}"
                          for planner, length in answers.items())
        return f"optimal planners disagree: {found}"
    return None


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3f}"
    return str(value)


def format_table(rows: list[Row]) -> str:
    header = ("planner", "status", "length", "expanded", "seconds", "optimal", "valid")
    table = [header] + [(row.planner, row.status, _cell(row.length), _cell(row.expanded),
                         _cell(row.seconds), "yes" if row.optimal else "no",
                         {True: "yes", False: "NO", None: "-"}[row.valid]) for row in rows]
    widths = [max(len(line[i]) for line in table) for i in range(len(header))]
    lines = ["  ".join(cell.ljust(width) if i < 2 else cell.rjust(width)
                       for i, (cell, width) in enumerate(zip(line, widths))).rstrip()
             for line in table]
    lines += [f"  {row.planner}: {row.reason}" for row in rows if row.reason]
    return "\n".join(lines)
