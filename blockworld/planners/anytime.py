"""`anytime`: a plan at once, then a proof: the best plan found and a proven lower bound.

1. The `towers` plan (polynomial), shortened by merging a block's consecutive moves
   (`shorten`): the incumbent, of length U.
2. The lazy A* with the admissible heuristic (`search.lazy`), keeping only states with
   g + h < U: it looks for a shorter plan, and the keys it pops are lower bounds.

What it returns, with `extra["lower_bound"]` (LB) and `extra["optimal"]`:
- A* finds a plan: it is optimal (A* with an admissible h and only the cut g + h >= U,
  which removes no plan shorter than U), LB = its length.
- A* runs out of states: no plan is shorter than U, so the incumbent is optimal, LB = U.
- A limit stops A*: the incumbent, status `solved` (a valid plan), LB = the larger of h at
  the root and the largest key A* popped (each a lower bound, `lazy_astar`'s docstring),
  and `reason` says the optimum was not proven. Without an incumbent (the towers phase
  itself was stopped), the limit's status, with LB.
--max-expansions counts A*'s expansions only (the towers phase, a few hundred steps, runs
under the time and memory limits). The heuristic must be admissible (the CLI's default, deadlocks, is); the lower bound rests
on it.
"""
from __future__ import annotations

import math
from dataclasses import replace

from ..errors import UsageError
from ..heuristics.base import HeuristicFn
from ..search import Guard, Limits, SearchObserver, SearchResult
from ..search.lazy import lazy_astar
from ..task.ground import Task
from .builtin import VectorPlanner
from .shorten import shorten
from .towers import TOWERS


class AnytimePlanner(VectorPlanner):
    def solve(self, task: Task, heuristic: HeuristicFn | None, limits: Limits,
              observer: SearchObserver | None = None, **options: float) -> SearchResult:
        world, guard = task.world, Guard(limits)
        first = TOWERS.solve(task, None, replace(limits, max_expansions=None))
        if first.status == "unsolvable":
            return first  # no state satisfies the goal
        incumbent = None
        if first.plan is not None:
            incumbent = shorten(world, task.initial, task.goal, first.plan)
        upper = math.inf if incumbent is None else len(incumbent)
        order = getattr(heuristic, "ordered_successors", None)
        if heuristic is None or order is None:
            raise UsageError("planner 'anytime' needs a heuristic that orders successors "
                             "(deadlocks or in-position)")
        left = None if limits.timeout is None else max(limits.timeout - guard.elapsed(), 1e-3)
        found = lazy_astar(world, task.initial, task.goal, heuristic, order,
                           replace(limits, timeout=left), observer, upper=upper)
        expanded, generated = first.expanded + found.expanded, first.generated + found.generated
        lower = found.extra.get("lower_bound", 0)
        if found.status == "solved":
            plan, lower, reason = found.plan, len(found.plan), ""
        elif found.status == "unsolvable":
            plan, lower, reason = incumbent, upper, ""
        else:
            plan = incumbent
            reason = (f"{found.reason}: best plan found, not proven optimal "
                      f"(optimum >= {lower:g})")
        if plan is None:
            return SearchResult(found.status, None, expanded, generated, guard.elapsed(),
                                found.stored, found.reason, {"lower_bound": lower, "optimal": False})
        return SearchResult("solved", plan, expanded, generated, guard.elapsed(), found.stored,
                            reason, {"lower_bound": lower, "optimal": lower >= len(plan)})


ANYTIME = AnytimePlanner("anytime", "a plan at once (towers, shortened), then A* for a shorter one "
                         "and a proven lower bound; returns the best plan at the deadline",
                         optimal=False, complete=True, uses_heuristic=True)
