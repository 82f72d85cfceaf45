"""Planning for the cell: the first plan, and new plans from an observed state, with the same
planner, heuristic and policy, or (objective `makespan`) the plan and schedule chosen for the
cell's time."""

from __future__ import annotations

from ...api import MAKESPAN_TIMEOUT, solve
from ...errors import BwplanError, ExitCode
from ...hrc.cellfile import CellFile
from ...search import Limits
from ...task.ground import Task
from .schedule import Schedule, plan_schedule, schedule_of

REPLAN_TIMEOUT = 60.0  # seconds: the cell waits for the new plan, so planning is bounded


class Unreachable(BwplanError):
    """No plan reaches the goal from the state the cell is in."""

    exit_code = ExitCode.UNSOLVABLE


def schedule_for(
    task: Task,
    planner: str,
    heuristic: str,
    policy: str,
    cell: CellFile,
    version: int,
    timeout: float | None = None,
    objective: str = "moves",
) -> Schedule:
    """Plan from the task's initial state and assign; Unreachable when no plan is found.
    Objective `makespan`: the fewest-moves plan is the one to beat, and the plan and schedule
    that end soonest (found within `timeout`, default MAKESPAN_TIMEOUT) are run instead; the
    policy is not used."""
    result = solve(task, planner, heuristic, Limits(timeout=timeout))
    where = "the initial state" if version == 1 else "the state the cell is in"
    if result.plan is None:
        what = (
            "proven unreachable"
            if result.status == "unsolvable"
            else f"not reached ({result.status})"
        )
        raise Unreachable(f"goal {what} from {where} (planner {planner})")
    if objective != "makespan":
        return plan_schedule(task, result.plan, policy, cell, version)
    from ...hrc.objective import choose

    choice = choose(task, cell, result.plan, MAKESPAN_TIMEOUT if timeout is None else timeout)
    if choice.run is None:  # not even the fewest-moves plan could be scheduled in time
        raise Unreachable(f"no plan chosen for the cell's time from {where} ({choice.stopped})")
    return schedule_of(choice.run, version)


def replan(
    task: Task,
    planner: str,
    heuristic: str,
    policy: str,
    cell: CellFile,
    version: int,
    objective: str = "moves",
) -> Schedule:
    """A new schedule from an observed state; any failure to make one ends the run."""
    timeout = MAKESPAN_TIMEOUT if objective == "makespan" else REPLAN_TIMEOUT
    try:
        return schedule_for(task, planner, heuristic, policy, cell, version, timeout, objective)
    except Unreachable:
        raise
    except BwplanError as err:
        raise Unreachable(f"no new plan: {err}") from None
