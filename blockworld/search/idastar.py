"""IDA*: iterative-deepening A*, memory linear in the plan length.

Each iteration is a depth-first search that cuts off every node whose f = g + h exceeds the
threshold; the next threshold is the least f that was cut off. Only the current path is kept,
and a successor already on it is skipped (a cycle), so the search ends on any finite state
space; when an iteration cuts nothing off, every simple path has been tried and the problem
is unsolvable. With an admissible heuristic the first goal found is optimal: every node of a
shortest plan has f <= its length, so no threshold passes it without reaching the goal.

Successors come from `World.successors` in the same order as the best-first engine, less one
kind that no shortest plan needs: moving again the block the last move moved (x from y to z,
then z to z', is one move from y to z', or none when z' = y). Node ids
are generation numbers counted across iterations (a state re-generated in a later iteration
gets a new id); `expanded` and `generated` add up over all iterations.
"""

from __future__ import annotations

import math

from ..task.world import Goal, Move, State, World
from .core import Guard, Heuristic, Limits, SearchObserver, SearchResult
from .status import Status


def ida_star(
    world: World,
    initial: State,
    goal: Goal,
    heuristic: Heuristic,
    limits: Limits = Limits(),
    observer: SearchObserver | None = None,
) -> SearchResult:
    guard = Guard(limits)
    heuristic = guard.bounded(heuristic)
    search = _DepthFirst(world, goal, heuristic, guard, observer)
    threshold = heuristic(initial)
    if observer is not None:
        observer.generated(0, None, None, initial, 0, threshold, False)
    if goal.satisfied_by(world, initial):
        if observer is not None:
            observer.solved([0])
        return search.result("solved", ())
    while True:
        outcome = search.iteration(initial, threshold)
        if not isinstance(outcome, float):
            return outcome
        if outcome == math.inf:
            status, reason = guard.exhausted()
            return search.result(status, None, reason)
        threshold = outcome


class _DepthFirst:
    def __init__(
        self,
        world: World,
        goal: Goal,
        heuristic: Heuristic,
        guard: Guard,
        observer: SearchObserver | None,
    ) -> None:
        self.world, self.goal, self.heuristic = world, goal, heuristic
        self.guard, self.observer = guard, observer
        self.expanded = self.generated = 0

    def result(
        self, status: Status, plan: tuple[Move, ...] | None, reason: str = "", depth: int = 0
    ) -> SearchResult:
        return SearchResult(
            status, plan, self.expanded, self.generated, self.guard.elapsed(), depth + 1, reason
        )

    def _expand(self, node: int) -> tuple[Status, str] | None:
        stop = self.guard.check(self.expanded)
        if stop is None:
            self.expanded += 1
            if self.observer is not None:
                self.observer.expanded(node, self.expanded)
        return stop

    def iteration(self, initial: State, threshold: float) -> SearchResult | float:
        """One bounded depth-first pass: a final result, or the next threshold (inf: none)."""
        world, goal, heuristic, observer = self.world, self.goal, self.heuristic, self.observer
        next_threshold = math.inf
        stop = self._expand(0)
        if stop:
            return self.result(stop[0], None, stop[1])
        frames = [(initial, 0, world.successors(initial))]
        on_path: set[State] = {initial}
        moves: list[Move] = []
        while frames:
            state, node, children = frames[-1]
            step = next(children, None)
            if step is None:
                frames.pop()
                on_path.discard(state)
                if moves:
                    moves.pop()
                continue
            move, child = step
            if moves and move[0] == moves[-1][0]:
                continue  # the block just moved: one move from its old support does the same
            self.generated += 1
            g = len(frames)
            duplicate = child in on_path
            h = heuristic(child) if not duplicate or observer is not None else 0.0
            if observer is not None:
                observer.generated(self.generated, node, move, child, g, h, duplicate)
            if duplicate:
                continue
            if h == math.inf:  # a dead end, or past --timeout (see Guard.bounded): which?
                stop = self.guard.check(self.expanded)
                if stop:
                    return self.result(stop[0], None, stop[1], len(frames))
            if g + h > threshold:
                next_threshold = min(next_threshold, g + h)
                continue
            if goal.satisfied_by(world, child):
                if observer is not None:
                    observer.solved([n for _, n, _ in frames] + [self.generated])
                return self.result("solved", (*moves, move), depth=g)
            stop = self._expand(self.generated)
            if stop:
                return self.result(stop[0], None, stop[1], len(frames))
            frames.append((child, self.generated, world.successors(child)))
            on_path.add(child)
            moves.append(move)
        return float(next_threshold)
