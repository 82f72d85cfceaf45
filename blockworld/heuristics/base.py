"""What a heuristic is: a factory `make(world, goal)` -> h(state), and its declaration."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..task.world import Goal, State, World

HeuristicFn = Callable[[State], float]


@dataclass(frozen=True)
class HeuristicSpec:
    """An entry of the `bwplan.heuristics` group; `admissible`: never above the moves left."""

    name: str
    admissible: bool
    description: str
    make: Callable[[World, Goal], HeuristicFn]
