"""The built-in vector planners. Each declares what it is; `solve` checks support first.

They keep the planner contract of `blockworld.plugin` (`Planner`), and are registered in the
`bwplan.planners` entry-point group like any plugin. `VectorPlanner` is their base, and an
outside planner's over the S(x) vectors (`blockworld.plugin.VectorPlanner`).
"""

from __future__ import annotations

import abc
from dataclasses import dataclass
from typing import Any

from ..heuristics.base import HeuristicFn
from ..search import Limits, SearchObserver, SearchResult, best_first, breadth_first
from ..search.core import Priority
from ..search.idastar import ida_star
from ..search.lazy import lazy_astar
from ..task.ground import Task
from ..task.world import State


@dataclass(frozen=True)
class VectorPlanner(abc.ABC):
    """A planner over the paper's S(x) vectors: it takes only the blockworld domain shape.

    Subclass it, give `solve`, and construct it with `name`, `description`, `optimal`,
    `complete` and `uses_heuristic`; `supports` refuses a task whose domain is not the
    blockworld shape (`Task.shape_error`), so `solve` may call `task.vectors()`.
    """

    name: str
    description: str
    optimal: bool
    complete: bool
    uses_heuristic: bool
    problems = "blockworld-shape domains (the S(x) vectors); goals of above/free facts"

    def supports(self, task: Task) -> str | None:
        """None when the planner can take the task, else the reason it cannot."""
        return task.shape_error

    @abc.abstractmethod
    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        """Search; `options` carries planner-specific settings such as `weight`."""


class _BestFirst(VectorPlanner):
    @abc.abstractmethod
    def priority(self, **options: Any) -> Priority:
        """The key `(g, h) -> tuple` the open list is ordered by."""

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        if heuristic is None:  # planners that take no heuristic (ucs) order by g alone
            heuristic = _zero
        return best_first(*task.vectors(), heuristic, self.priority(**options), limits, observer)


def _zero(state: State) -> float:
    return 0.0


class AStar(_BestFirst):
    def priority(self, **options: Any) -> Priority:
        return lambda g, h: (g + h, h)

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        """Partial expansion (`search.lazy`) when the heuristic orders successors; it is
        admissible then, so the plan is still optimal."""
        order = getattr(heuristic, "ordered_successors", None)
        if order is None or heuristic is None:
            return super().solve(task, heuristic, limits, observer, **options)
        return lazy_astar(*task.vectors(), heuristic, order, limits, observer)


class WeightedAStar(_BestFirst):
    def priority(self, weight: float = 2.0, **options: Any) -> Priority:
        return lambda g, h: (g + weight * h, h)


class UniformCost(_BestFirst):
    def priority(self, **options: Any) -> Priority:
        return lambda g, h: (g,)


class GreedyBestFirst(_BestFirst):
    def priority(self, **options: Any) -> Priority:
        return lambda g, h: (h, g)


class BreadthFirst(VectorPlanner):
    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        return breadth_first(*task.vectors(), limits, observer)


class IterativeDeepeningAStar(VectorPlanner):
    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        return ida_star(
            *task.vectors(), _zero if heuristic is None else heuristic, limits, observer
        )


ASTAR = AStar("astar", "A* with f = g + h (the paper's planner)", True, True, True)
WASTAR = WeightedAStar(
    "wastar", "weighted A*, f = g + W*h (--weight W >= 1, default 2)", False, True, True
)
UCS = UniformCost("ucs", "uniform-cost search (Dijkstra), f = g", True, True, False)
GBFS = GreedyBestFirst("gbfs", "greedy best-first search, f = h", False, True, True)
BFS = BreadthFirst("bfs", "breadth-first search, goal test on generation", True, True, False)
IDASTAR = IterativeDeepeningAStar(
    "idastar",
    "IDA*: depth-first A* in rising f bounds, memory linear in the plan length",
    True,
    True,
    True,
)
