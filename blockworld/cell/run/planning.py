"""Planning for the cell: the first plan, and new plans from an observed state, with the same
planner, heuristic and policy."""

from __future__ import annotations

from ...api import solve
from ...errors import BwplanError, ExitCode
from ...hrc.cellfile import CellFile
from ...search import Limits
from ...task.ground import Task
from .schedule import Schedule, plan_schedule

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
) -> Schedule:
    """Plan from the task's initial state and assign; Unreachable when no plan is found."""
    result = solve(task, planner, heuristic, Limits(timeout=timeout))
    if result.plan is None:
        what = (
            "proven unreachable"
            if result.status == "unsolvable"
            else f"not reached ({result.status})"
        )
        where = "the initial state" if version == 1 else "the state the cell is in"
        raise Unreachable(f"goal {what} from {where} (planner {planner})")
    return plan_schedule(task, result.plan, policy, cell, version)


def replan(
    task: Task, planner: str, heuristic: str, policy: str, cell: CellFile, version: int
) -> Schedule:
    """A new schedule from an observed state; any failure to make one ends the run."""
    try:
        return schedule_for(task, planner, heuristic, policy, cell, version, REPLAN_TIMEOUT)
    except Unreachable:
        raise
    except BwplanError as err:
        raise Unreachable(f"no new plan: {err}") from None
