"""Shorter plans by re-planning windows: the `anytime` planner's plan improvement.

A plan passes through states s0, s1, ..., sK. For a window of it, steps i to j, the moves
i+1..j lead from s_i to s_j; any shorter way from s_i to s_j can replace them, and the rest
of the plan still applies from s_j on, unchanged. So for windows of a growing width, slid
along the plan, an optimal search (the lazy A* of `search.lazy` with the `deadlocks` bound)
from s_i with the *complete* state s_j as its goal is asked for a plan shorter than j - i
(its cut g + h >= j - i keeps nothing else). A window differs from its end in few blocks,
so the bound is close there and a search is small; each one is capped (1,000 expansions
and one second by default: on a wide window of a large problem a single evaluation of the
bound can take long), and a window its search cannot settle is left as it is.

Each replacement keeps the plan valid (the new moves lead from s_i to s_j, the old suffix
follows from s_j) and makes it shorter, so the loop ends; a result is returned only after
`shorten.replay` checks it from the start.
"""

from __future__ import annotations

from collections.abc import Callable

from ..heuristics.deadlocks import make_deadlock_bound
from ..search.core import Limits
from ..search.lazy import lazy_astar
from ..task.world import Goal, Move, State, World
from .shorten import replay, shorten

WIDTHS = (8, 16, 32, 64)  # window widths, in moves, tried in turn (again while one helps)
BUDGET = 1000  # expansions a window's search may use
SECONDS = 1.0  # and seconds: one evaluation on a large window can take long


def improve(
    world: World,
    initial: State,
    goal: Goal,
    plan: tuple[Move, ...],
    out_of_time: Callable[[], bool] = lambda: False,
    widths: tuple[int, ...] = WIDTHS,
    budget: int | None = BUDGET,
    seconds: float | None = SECONDS,
) -> tuple[Move, ...]:
    """`plan` with windows replaced by shorter ways between their ends, while time lasts
    (`out_of_time()`): never longer, and a valid plan whenever `plan` is one. `budget` and
    `seconds` cap each window's search (None: no cap)."""
    moves = list(plan)
    states = _states(world, initial, moves)
    length = len(moves) + 1
    while len(moves) < length:  # another round of every width while the last one helped
        length = len(moves)
        for width in widths:
            i = 0
            while i + 2 <= len(moves):
                if out_of_time():
                    return _checked(world, initial, goal, moves, plan)
                j = min(i + width, len(moves))
                better = _shorter(
                    world,
                    states[i],
                    states[j],
                    j - i,
                    Limits(max_expansions=budget, timeout=seconds),
                )
                if better is None:
                    if j == len(moves):
                        break
                    i += max(1, width // 2)
                    continue
                moves[i:j] = better
                states[i : j + 1] = _states(world, states[i], better)  # from s_j on, as it was
                # stay at i: the window that starts here now reaches further along the plan
    return _checked(world, initial, goal, moves, plan)


def _shorter(
    world: World, start: State, end: State, length: int, limits: Limits
) -> list[Move] | None:
    """A way from `start` to `end` of fewer than `length` moves, or None (none, or none
    found within the limits)."""
    target = Goal(tuple(world.decode(end)))
    bound = make_deadlock_bound(world, target)
    order = getattr(bound, "ordered_successors")  # noqa: B009 (HeuristicFn does not declare it)
    found = lazy_astar(world, start, target, bound, order, limits, upper=length)
    if found.status != "solved" or found.plan is None:
        return None
    assert isinstance(found.plan, tuple)
    return list(found.plan)


def _states(world: World, start: State, moves: list[Move]) -> list[State]:
    states = [start]
    for move in moves:
        states.append(world.apply(states[-1], move))
    return states


def _checked(
    world: World, initial: State, goal: Goal, moves: list[Move], plan: tuple[Move, ...]
) -> tuple[Move, ...]:
    result = shorten(world, initial, goal, tuple(moves))
    return (
        result if len(result) <= len(plan) and replay(world, initial, goal, list(result)) else plan
    )
