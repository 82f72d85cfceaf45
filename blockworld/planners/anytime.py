"""`anytime`: a plan at once, then better ones and a proof: at its deadline the best plan
found and a proven lower bound on the optimum.

1. The `towers` plan (polynomial), shortened by merging a block's consecutive moves
   (`shorten`): the first incumbent, of length U. Then the `descent` plan (productive
   moves, towers moves where none is), shortened, when it is shorter: on 60 blocks and 15
   places it is about a third shorter than the towers plan. The incumbent's windows are
   then re-planned optimally (`windows`), for at most a quarter of the time left.
2. Weighted lazy A* (`search.lazy`): W = 3 for at most half of what is left of --timeout,
   then W = 2 for at most a third of what is left then (without --timeout, W = 3 alone,
   to its end), each keeping only states with g + h < U: a plan it finds (shortened) is
   the new incumbent (its windows re-planned as in 1).
3. The lazy A* (W = 1), with the same cut, for the rest of the time (at least a third):
   it finds the optimum or proves a lower bound; on small problems it is what proves the
   optimum, on large ones the weighted phases are what shorten the plan.

The cut g + h >= U removes no plan shorter than U (h is admissible), so a phase that runs
out of states proves that no plan is shorter than U: the incumbent is optimal. What it
returns, with `extra["lower_bound"]` (LB) and `extra["proven_optimal"]`:
- A* finds a plan: it is optimal (A* with an admissible h and a cut that keeps every plan
  shorter than U), LB = its length.
- A phase runs out of states: the incumbent is optimal, LB = U.
- A limit stops A*: the incumbent, status `solved` (a valid plan), LB = the larger of h at
  the root and the largest key A* popped (each a lower bound, `lazy_astar`'s docstring),
  and `reason` says the optimum was not proven. Without an incumbent (the towers phase
  itself was stopped), the limit's status, with LB.
--max-expansions bounds each search phase (the towers phase, a few hundred steps, runs
under the time and memory limits). The heuristic is always `deadlocks` (it takes no
--heuristic): the lower bound and the proofs rest on its admissibility.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import replace

from ..heuristics.base import HeuristicFn
from ..heuristics.deadlocks import make_deadlock_bound
from ..search import Guard, Limits, SearchObserver, SearchResult
from ..search.lazy import lazy_astar
from ..task.ground import Task
from ..task.world import Move
from .builtin import VectorPlanner
from .descent import descend
from .shorten import shorten
from .towers import TOWERS
from .windows import BUDGET, improve


class AnytimePlanner(VectorPlanner):
    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: float,
    ) -> SearchResult:
        (world, initial, goal), guard = task.vectors(), Guard(limits)
        first = TOWERS.solve(task, None, replace(limits, max_expansions=None))
        if first.status == "unsolvable":
            return first  # no state satisfies the goal
        incumbent = None
        if first.plan is not None:
            incumbent = shorten(world, initial, goal, _moves(first.plan))
        upper = math.inf if incumbent is None else len(incumbent)
        descended = descend(world, initial, goal, upper, guard.out_of_time)
        if descended is not None:
            incumbent = shorten(world, initial, goal, tuple(descended))
        if incumbent is not None:
            incumbent = self._improve(task, incumbent, limits, guard)
            upper = len(incumbent)
        bound = make_deadlock_bound(world, goal)  # its own: admissible, orders children
        # getattr: HeuristicFn, as mypy sees `bound`, does not declare the attribute
        heuristic, order = bound, getattr(bound, "ordered_successors")  # noqa: B009
        expanded, generated = first.expanded or 0, first.generated or 0
        for weight, part in PHASES if limits.timeout is not None else PHASES[:1]:
            left = self._left(limits, guard)
            if left is not None and left <= 0:
                break
            share = None if left is None else left * part
            found = lazy_astar(
                world,
                initial,
                goal,
                heuristic,
                order,
                replace(limits, timeout=share),
                upper=upper,
                weight=weight,
            )
            expanded, generated = (
                expanded + (found.expanded or 0),
                generated + (found.generated or 0),
            )
            if found.status == "solved":
                incumbent = shorten(world, initial, goal, _moves(found.plan))
                incumbent = self._improve(task, incumbent, limits, guard)
                upper = len(incumbent)
            elif found.status == "unsolvable":  # no plan shorter than the incumbent
                return self._result(incumbent, upper, expanded, generated, guard, found.stored, "")
            elif found.reason.startswith("reached --max-memory"):
                break
        left = self._left(limits, guard)
        found = lazy_astar(
            world,
            initial,
            goal,
            heuristic,
            order,
            replace(limits, timeout=None if left is None else max(left, 1e-3)),
            observer,
            upper=upper,
        )
        expanded, generated = expanded + (found.expanded or 0), generated + (found.generated or 0)
        lower = found.extra.get("lower_bound", 0)
        if found.status == "solved":
            plan = _moves(found.plan)
            return self._result(plan, len(plan), expanded, generated, guard, found.stored, "")
        if found.status == "unsolvable":
            return self._result(incumbent, upper, expanded, generated, guard, found.stored, "")
        if incumbent is None:
            return SearchResult(
                found.status,
                None,
                expanded,
                generated,
                guard.elapsed(),
                found.stored,
                found.reason,
                {"lower_bound": lower, "proven_optimal": False},
            )
        reason = f"{found.reason}: best plan found, not proven optimal (optimum >= {lower:g})"
        return self._result(incumbent, lower, expanded, generated, guard, found.stored, reason)

    @classmethod
    def _improve(
        cls, task: Task, plan: tuple[Move, ...], limits: Limits, guard: Guard
    ) -> tuple[Move, ...]:
        """`plan` with its windows re-planned, for at most a quarter of the time left (to
        the end without --timeout), each window within --max-expansions."""
        world, initial, goal = task.vectors()
        left = cls._left(limits, guard)
        out_of_time: Callable[[], bool] = guard.out_of_time
        if left is not None:
            deadline = time.perf_counter() + left / 4
            out_of_time = lambda: time.perf_counter() >= deadline  # noqa: E731
        return improve(
            world,
            initial,
            goal,
            plan,
            out_of_time,
            budget=min(BUDGET, limits.max_expansions or BUDGET),
        )

    @staticmethod
    def _left(limits: Limits, guard: Guard) -> float | None:
        return None if limits.timeout is None else limits.timeout - guard.elapsed()

    @staticmethod
    def _result(
        plan: tuple[Move, ...] | None,
        lower: float,
        expanded: int,
        generated: int,
        guard: Guard,
        stored: int,
        reason: str,
    ) -> SearchResult:
        if plan is None:  # a search ran out of states with no incumbent: there is no plan
            return SearchResult("unsolvable", None, expanded, generated, guard.elapsed(), stored)
        return SearchResult(
            "solved",
            plan,
            expanded,
            generated,
            guard.elapsed(),
            stored,
            reason,
            {"lower_bound": lower, "proven_optimal": lower >= len(plan)},
        )


def _moves(plan: object) -> tuple[Move, ...]:
    """The moves of a vector search's plan (towers and lazy A* give move tuples)."""
    assert isinstance(plan, tuple), plan
    return plan


PHASES = ((3, 1 / 2), (2, 1 / 3))  # weighted phases: W, and the part of the time left it may use


ANYTIME = AnytimePlanner(
    "anytime",
    "a plan at once (towers, then a descent; shortened), then weighted A* for "
    "better ones and A* for a proven lower bound; the best plan at --timeout",
    optimal=False,
    complete=True,
    uses_heuristic=False,
)
