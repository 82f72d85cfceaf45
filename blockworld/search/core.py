"""One best-first engine (A*, UCS, GBFS, weighted A*) and breadth-first search.

Node ids are generation numbers: the root is 0, the k-th generated successor is k. An
observer, when given, hears of every generated node (duplicates included, flagged), every
expansion and the solution; without one the loop pays a single `is None` test per event.

Tie-breaking (A*): lowest f, then lowest h (prefer nodes nearer the goal), then the node
generated first. Duplicate detection keeps the best g per state; a state reached again with
a lower g is reopened, so heuristics that are admissible but not consistent stay optimal.
"""

from __future__ import annotations

import os
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, cast

from ..task.world import Goal, Move, State, World
from .status import Status
from .store import OpenList, StateTable

if TYPE_CHECKING:
    from ..task.plan import Plan

Heuristic = Callable[[State], float]
Priority = Callable[[int, float], tuple[float, ...]]

_CHECK_EVERY = 64  # expansions between memory checks (the clock is read every expansion)
_PROGRESS_EVERY = 0.25  # seconds between progress reports


@dataclass(frozen=True)
class Limits:
    """Where a search stops cleanly (status `limit` or `timeout`), and who hears of its
    progress; every field None means no limit."""

    max_expansions: int | None = None
    timeout: float | None = None  # seconds
    max_memory_mb: float | None = None  # resident set size of the whole process
    # Called as progress(expanded, seconds) every quarter second while the search runs
    # (a progress display); it rides on the limit checks, so the search loop stays as it is.
    progress: Callable[[int, float], None] | None = None


@dataclass(frozen=True)
class SearchResult:
    """What a planner's `solve` returns; `bw.solve` makes the public `Result` of it."""

    status: Status
    """How the search ended; `solved` needs a `plan`."""
    plan: tuple[Move, ...] | Plan | None
    """The moves as location indices (vector planners), a `Plan` (any planner), or None."""
    expanded: int | None = 0
    """Nodes expanded; None when the planner does not say."""
    generated: int | None = 0
    """Nodes generated; None when the planner does not say."""
    seconds: float = 0.0
    """The planner's own time."""
    stored: int = 0
    """Distinct states kept."""
    reason: str = ""
    """What stopped a search that ended in `timeout` or `limit`."""
    extra: dict[str, Any] = field(default_factory=dict)
    """Planner-specific figures; `lower_bound` and `proven_optimal`, when a planner proves a
    bound on the optimum, become the `Result`'s."""


class SearchObserver(Protocol):
    def generated(
        self,
        node: int,
        parent: int | None,
        move: Move | None,
        state: State,
        g: int,
        h: float,
        duplicate: bool,
    ) -> None: ...
    def expanded(self, node: int, order: int) -> None: ...
    def solved(self, path: list[int]) -> None: ...


def _rss_mb() -> float:
    try:
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except OSError:
        return 0.0


class Guard:
    """Checks the limits every few expansions; says why the search must stop, if it must.
    Every vector planner runs under one (the best-first engine, BFS, IDA*, towers)."""

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.start = time.perf_counter()
        self.deadline = self.start + limits.timeout if limits.timeout is not None else None
        self.next_report = self.start + _PROGRESS_EVERY

    def check(self, expanded: int) -> tuple[Status, str] | None:
        limits = self.limits
        if limits.max_expansions is not None and expanded >= limits.max_expansions:
            return "limit", f"reached --max-expansions {limits.max_expansions}"
        # One clock read an expansion: cheap next to an expansion, and a timeout stays
        # accurate when single expansions are slow (thousands of children).
        now = time.perf_counter()
        if self.deadline is not None and now >= self.deadline:
            return "timeout", f"reached --timeout {limits.timeout:g} s"
        if limits.progress is not None and now >= self.next_report:
            limits.progress(expanded, now - self.start)
            self.next_report = now + _PROGRESS_EVERY
        if expanded % _CHECK_EVERY:
            return None
        if limits.max_memory_mb is not None and _rss_mb() >= limits.max_memory_mb:
            return "limit", f"reached --max-memory {limits.max_memory_mb:g} MB"
        return None

    def exhausted(self) -> tuple[Status, str]:
        """How a search that ran out of states ended: "unsolvable", or "timeout" once the
        deadline has passed, since past it `bounded` answers inf, which proves nothing."""
        if self.out_of_time():
            return "timeout", f"reached --timeout {self.limits.timeout:g} s"
        return "unsolvable", ""

    def out_of_time(self) -> bool:
        return self.deadline is not None and time.perf_counter() >= self.deadline

    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    def bounded(self, heuristic: Heuristic) -> Heuristic:
        """`heuristic`, answering inf once the deadline has passed.

        The clock is read between expansions, but one expansion of a large state calls the
        heuristic for each of its thousands of children; with an expensive heuristic that
        takes seconds. Past the deadline the rest of the expansion costs no more heuristic
        calls, and the next check stops the search before any such child is expanded.
        """
        deadline = self.deadline
        if deadline is None:
            return heuristic
        clock, inf = time.perf_counter, float("inf")
        return lambda state: inf if clock() >= deadline else heuristic(state)


def best_first(
    world: World,
    initial: State,
    goal: Goal,
    heuristic: Heuristic,
    priority: Priority,
    limits: Limits = Limits(),
    observer: SearchObserver | None = None,
) -> SearchResult:
    """Expand states in order of `priority(g, h)`; goal test on expansion."""
    guard = Guard(limits)
    heuristic = guard.bounded(heuristic)
    h0 = heuristic(initial)
    table = StateTable(world, initial)
    root = table.key(initial)
    table.record(root, 0, None)
    node_ids: dict[int, int] = (
        {root: 0} if observer is not None else {}
    )  # a state's best path's node
    frontier = OpenList()
    # g joins the key so that a popped entry says which g it was pushed with; for every
    # built-in priority g follows from the other parts, so the order is unchanged.
    frontier.push((*priority(0, h0), 0), root)
    generated = expanded = 0
    if observer is not None:
        observer.generated(0, None, None, initial, 0, h0, False)
    while frontier:
        (*_, last), key = frontier.pop()
        g = cast(int, last)  # every key ends with the g it was pushed with
        if table.is_closed(key) or g > cast(int, table.g(key)):
            continue  # a stale entry: this state was reached more cheaply since
        state = table.state(key)
        if goal.satisfied_by(world, state):
            plan, keys = table.path(key)
            if observer is not None:
                observer.solved([node_ids[k] for k in keys])
            return SearchResult("solved", plan, expanded, generated, guard.elapsed(), len(table))
        stop = guard.check(expanded)
        if stop:
            return SearchResult(
                stop[0], None, expanded, generated, guard.elapsed(), len(table), stop[1]
            )
        table.close(key)
        expanded += 1
        node = node_ids[key] if observer is not None else 0
        if observer is not None:
            observer.expanded(node, expanded)
        child_g = g + 1
        for move, child in world.successors(state):
            generated += 1
            child_key = table.child_key(key, move)
            known = table.g(child_key)
            duplicate = known is not None and known <= child_g
            h = heuristic(child) if not duplicate or observer is not None else 0.0
            if observer is not None:
                observer.generated(generated, node, move, child, child_g, h, duplicate)
            if duplicate:
                continue
            table.record(child_key, child_g, move)  # also reopens it if it was closed
            if observer is not None:
                node_ids[child_key] = generated
            frontier.push((*priority(child_g, h), child_g), child_key)
    status, reason = guard.exhausted()
    return SearchResult(status, None, expanded, generated, guard.elapsed(), len(table), reason)


def breadth_first(
    world: World,
    initial: State,
    goal: Goal,
    limits: Limits = Limits(),
    observer: SearchObserver | None = None,
) -> SearchResult:
    """Breadth-first search with the goal test on generation: optimal for unit costs."""
    guard = Guard(limits)
    table = StateTable(world, initial)
    root = table.key(initial)
    table.record(root, 0, None)
    node_ids: dict[int, int] = {root: 0} if observer is not None else {}
    if observer is not None:
        observer.generated(0, None, None, initial, 0, 0.0, False)
    if goal.satisfied_by(world, initial):
        if observer is not None:
            observer.solved([0])
        return SearchResult("solved", (), 0, 0, guard.elapsed(), 1)
    queue = deque([root])
    generated = expanded = 0
    while queue:
        key = queue.popleft()
        stop = guard.check(expanded)
        if stop:
            return SearchResult(
                stop[0], None, expanded, generated, guard.elapsed(), len(table), stop[1]
            )
        expanded += 1
        node = node_ids[key] if observer is not None else 0
        if observer is not None:
            observer.expanded(node, expanded)
        child_g = (table.g(key) or 0) + 1  # recorded when queued
        for move, child in world.successors(table.state(key)):
            generated += 1
            child_key = table.child_key(key, move)
            duplicate = table.g(child_key) is not None
            if observer is not None:
                observer.generated(generated, node, move, child, child_g, 0.0, duplicate)
            if duplicate:
                continue
            table.record(child_key, child_g, move)
            if observer is not None:
                node_ids[child_key] = generated
            if goal.satisfied_by(world, child):
                plan, keys = table.path(child_key)
                if observer is not None:
                    observer.solved([node_ids[k] for k in keys])
                return SearchResult(
                    "solved", plan, expanded, generated, guard.elapsed(), len(table)
                )
            queue.append(child_key)
    return SearchResult("unsolvable", None, expanded, generated, guard.elapsed(), len(table))
