"""`ehc`: enforced hill-climbing (Hoffmann and Nebel's, from FF) over the paper's S(x) vectors.

From the current state, a breadth-first search runs until it generates a state with a lower
heuristic value than the current one, or a goal state; the path to it joins the plan and the
search starts again from there.

Complete, not optimal. Every MOVE can be undone (moving x from y to z leaves x and y free, so
x can move back onto y), so the states reachable from any state on the way are exactly those
reachable from the initial state. A breadth-first search that runs out of states without a
better or a goal state has therefore seen every reachable state, none of them a goal: the
problem is unsolvable. Otherwise each search ends at a state whose value is lower than the
last, or at the goal, and the finitely many states have finitely many values, so the climb
ends. The plan need not be shortest: each search takes the first better state it finds, not
the one nearest the goal.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any

from blockworld.plugin import (
    Guard,
    HeuristicFn,
    Limits,
    Move,
    Planner,
    SearchObserver,
    SearchResult,
    State,
    Task,
    UsageError,
    VectorPlanner,
)


@dataclass(frozen=True)
class EnforcedHillClimbing(VectorPlanner):
    """`VectorPlanner` gives `supports` (the blockworld shape) and the declarations."""

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,  # not told: the climb has no single tree
        **options: Any,
    ) -> SearchResult:
        if options:
            raise UsageError(f"planner '{self.name}' takes no option {', '.join(options)}")
        if heuristic is None:
            raise UsageError(f"planner '{self.name}' needs a heuristic")
        world, state, goal = task.vectors()
        guard = Guard(limits)
        h = guard.bounded(heuristic)  # inf past the deadline: no child looks better then
        plan: list[Move] = []
        expanded = generated = 0
        best = h(state)
        while not goal.satisfied_by(world, state):
            parents: dict[State, tuple[State, Move] | None] = {state: None}
            frontier, better = deque([state]), None
            while frontier and better is None:
                stop = guard.check(expanded)
                if stop is not None:
                    status, reason = stop
                    return SearchResult(
                        status, None, expanded, generated, guard.elapsed(), len(parents), reason
                    )
                current = frontier.popleft()
                expanded += 1
                for move, child in world.successors(current):
                    generated += 1
                    if child in parents:
                        continue
                    parents[child] = (current, move)
                    value = h(child)
                    if value < best or goal.satisfied_by(world, child):
                        better, best = child, value
                        break
                    frontier.append(child)
            if better is None:  # every reachable state seen, none a goal (module docstring)
                status, reason = guard.exhausted()
                return SearchResult(
                    status, None, expanded, generated, guard.elapsed(), len(parents), reason
                )
            plan.extend(_path(parents, better))
            state = better
        return SearchResult("solved", tuple(plan), expanded, generated, guard.elapsed())


def _path(parents: dict[State, tuple[State, Move] | None], state: State) -> list[Move]:
    """The moves from the search's root to `state`."""
    moves = []
    step = parents[state]
    while step is not None:
        state, move = step
        moves.append(move)
        step = parents[state]
    return moves[::-1]


EHC: Planner = EnforcedHillClimbing(
    "ehc",
    "enforced hill-climbing: breadth-first to the next better state (complete, not optimal)",
    optimal=False,
    complete=True,
    uses_heuristic=True,
)
