"""Descent: a good plan fast where an optimal search cannot finish (the `anytime` planner's
second incumbent).

From the current state take a *productive* move: one after which the deadlock bound h
(`heuristics.deadlocks`) is smaller, such as a block put on its final support or a block
parked so that a deadlock is broken. A plan of productive moves alone has h(initial)
moves, and is optimal. Where no move is productive (with few free places, every block that
can move would land where it must move again), take the first move of the `towers` plan
from there: that plan builds the goal towers bottom up, and its first move is its own kind
of progress. A state already passed through is never entered again.

It ends within `upper` steps: a descent whose moves so far plus h reach `upper` (no shorter
plan can come out of it) stops with no plan, as one that meets a limit does (`anytime`
gives the length of its incumbent). When the towers move leads back to a passed state,
the towers plan from there finishes the descent. Every plan it returns is a valid one (each
move is a legal move of the world, and it ends in a goal state).

Only children whose bound the parent's analysis gives exactly without a search for
disjoint cycles (`RankedChildren.estimate`) are tried as productive: the others would cost
a feedback-set search each, where the towers move serves about as well. With fewer than
three places there is nothing to gain (`towers` searches those exactly).
"""

from __future__ import annotations

from collections.abc import Callable

from ..heuristics.positions import PositionAnalysis
from ..heuristics.successors import RankedChildren
from ..task.world import Goal, Move, State, World
from .towers import towers_plan


def descend(
    world: World,
    initial: State,
    goal: Goal,
    upper: float,
    out_of_time: Callable[[], bool] = lambda: False,
) -> list[Move] | None:
    """A plan shorter than `upper` made of productive and towers moves, or None (none was
    found before a move plus the bound reached `upper`, or `out_of_time()` said so)."""
    if world.m < 3:
        return None
    analysis = PositionAnalysis(world, goal)
    state, h = initial, analysis.bound(initial)
    seen, moves = {initial}, list[Move]()
    while h:
        if len(moves) + h >= upper or out_of_time():
            return None
        found = _productive(analysis, state, h, seen)
        if found is not None:
            move, state, h = found
        else:
            plan = towers_plan(world, state, goal)
            move, state = plan[0], world.apply(state, plan[0])
            if state in seen:  # the towers plan would go round: take all of it
                moves += plan
                return moves if len(moves) < upper else None
            h = analysis.bound(state)
        seen.add(state)
        moves.append(move)
    return moves


def _productive(
    analysis: PositionAnalysis, state: State, h: int, seen: set[State]
) -> tuple[Move, State, int] | None:
    """The first child, in the analysis's order (moves to a final support first), whose
    bound is known exactly to be below h and that was not seen before: (move, child, bound)."""
    children = RankedChildren(analysis, state, True)
    for move, child in children:
        value, exact = children.estimate(move, child)
        if exact and value < h and child not in seen:
            return move, child, value
    return None
