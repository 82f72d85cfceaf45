"""The position heuristics: `in-position` (blocks not in position) and `deadlocks` (those
plus a minimum feedback vertex set of the deadlock graph), both from `positions.PositionAnalysis`,
whose docstring holds the lower bounds' proofs (Slaney & Thiébaux 2001, for named places).
Each comes with the successor order it suggests (`successors.RankedChildren`), which the lazy
A* of `search.lazy` expands partially.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..task.world import Goal, State, World
from .base import HeuristicFn, HeuristicSpec
from .positions import PositionAnalysis
from .successors import RankedChildren


class OrderedHeuristic:
    """h(state), with the successor order it suggests (the lazy A* of `search.lazy` uses it)."""

    __slots__ = ("evaluate", "ordered_successors")

    def __init__(
        self, evaluate: Callable[[State], int], ordered_successors: Callable[..., Any]
    ) -> None:
        self.evaluate, self.ordered_successors = evaluate, ordered_successors

    def __call__(self, state: State) -> int:
        return self.evaluate(state)


def make_in_position(world: World, goal: Goal) -> HeuristicFn:
    """Blocks not in position: admissible (each moves at least once, module docstring) and
    consistent (a move changes the status of the moved block only, so h drops by <= 1).
    It dominates `paper`: each mismatched goal entry belongs to a must-move block (the one
    that is there, or the one wanted there) and each such block explains at most two."""
    analysis = PositionAnalysis(world, goal)
    return OrderedHeuristic(analysis.count, lambda state: RankedChildren(analysis, state, False))


def make_deadlock_bound(world: World, goal: Goal) -> HeuristicFn:
    """Blocks not in position + minimum feedback vertex set of the deadlock graph:
    admissible by the lemma in the module docstring (every plan moves a cycle-hitting set
    of must-move blocks twice). It dominates `in-position`. Not always consistent; the
    search reopens states reached more cheaply, so A* with it stays optimal."""
    analysis = PositionAnalysis(world, goal)
    return OrderedHeuristic(
        analysis.bound, lambda state, deadlocks=True: RankedChildren(analysis, state, deadlocks)
    )


IN_POSITION = HeuristicSpec(
    "in-position", True, "blocks not in position (must move at least once)", make_in_position
)
DEADLOCK = HeuristicSpec(
    "deadlocks",
    True,
    "Slaney & Thiebaux: blocks not in position + minimum "
    "hitting set of deadlocks (the strongest admissible one)",
    make_deadlock_bound,
)
