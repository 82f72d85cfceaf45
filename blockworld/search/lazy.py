"""A* with partial expansion: children are generated and evaluated one at a time, best first.

A large blocks-world state has thousands of children (every clear block onto every free
location), yet with a strong heuristic A* keeps only the few that stay on an optimal path.
Here an expansion does not evaluate them all: it leaves a *cursor* in the open list, an
entry standing for the node's children not generated yet, and generates children from it
only while the cursor is the best entry.

*Why it stays optimal.* The true distance h* changes by at most 1 along a move, so every
child c of a node p has g(c) + h*(c) >= g(p) + 1 + h*(p) - 1 >= g(p) + h(p) = f(p) for an
admissible h (consistency is not needed). The cursor's key f(p) is therefore a lower bound
on the f* of every child it still stands for, as an unevaluated child in the open list
would be under A*'s own argument: while a plan shorter than the best found is possible,
some open entry, a node or a cursor covering the next node of that plan, has a key at most
its length, so the search cannot stop at a longer plan. A goal is recognised when it is
popped, as in `core.best_first`.

The children come in the order the heuristic suggests (`ordered_successors(state)`, moves
it judges likely to be optimal first); the order decides how soon a good child turns up,
never whether the result is optimal. Each cursor pop generates children until one has
f <= f(p) (it is popped next, so the search dives), pushing the worse ones on the way; a
cursor whose node has been reached more cheaply since is dropped (the node's new expansion
has its own).

*Values on demand.* A child may come with a lower bound on its h instead of h itself (for
the deadlock bound: when only a feedback-set search would settle it); it is keyed by that
bound, which keeps the argument above, and evaluated when popped: pushed back with its
true key if that is higher, expanded otherwise. Most such children are never popped. (The
observer is told the true h either way, and the search is the same with or without one.)

*Moving again the block just moved* (x from y to z, then z to z') is left out. At a node
reached with its least g, it never starts an optimal continuation: the node's parent
would reach the same state (x from y to z' directly, or no move when z' = y) one move
sooner, which is a plan shorter than the optimum. A* reaches the nodes of an optimal plan
with their least g in turn (each from the one before, which keeps its optimal move), so
nothing is lost. (The recorded move is the one that gave the node its g; when that g
improves the node is expanded again with the new move.) Duplicates, reopening, limits and
the observer are as in `core.best_first`: the observer hears of every node actually
generated, and an expansion is a node's first pop.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from typing import Any, Protocol, cast

from ..task.world import Goal, Move, State, World
from .core import Guard, Limits, SearchObserver, SearchResult
from .store import OpenList, StateTable


class Children(Protocol):
    """A node's children, (move, child) in the order to try them (iterating again resumes
    where the last loop stopped), and their h values worked out from the parent."""

    def __iter__(self) -> Iterator[tuple[Move, State]]: ...

    def evaluate(self, move: Move, child: State) -> float:
        """The heuristic's value of the child."""

    def estimate(self, move: Move, child: State) -> tuple[float, bool]:
        """(h, True), or (a lower bound on h, False) when h itself would cost much more."""


OrderedSuccessors = Callable[[State], Children]


def lazy_astar(
    world: World,
    initial: State,
    goal: Goal,
    heuristic: Callable[[State], float],
    ordered_successors: OrderedSuccessors,
    limits: Limits = Limits(),
    observer: SearchObserver | None = None,
    weight: float = 1,
    upper: float = math.inf,
) -> SearchResult:
    """A* (f = g + h, ties to lower h, then first generated) with partial expansion.

    `weight` W > 1 orders by g + W*h instead (weighted A*: plans within a factor W of the
    optimum, found much sooner). `upper`: only plans shorter than it are wanted, so a state
    with g + h >= upper is not kept (h admissible: every plan through it is that long); the
    status is "unsolvable" when no shorter plan exists. With W = 1, `extra["lower_bound"]`
    is the largest key popped, a proven lower bound on the optimum while no plan shorter
    than `upper` is found: as argued above, while a plan of length C* < upper exists some
    open entry has key <= C*, and a pop takes the least key (stale entries only lower it).
    """
    guard = Guard(limits)
    h0 = guard.bounded(heuristic)(initial)
    if h0 >= upper:
        if observer is not None:
            observer.generated(0, None, None, initial, 0, h0, False)
        status, reason = guard.exhausted()
        return SearchResult(
            status,
            None,
            0,
            0,
            guard.elapsed(),
            1,
            reason,
            {"lower_bound": h0 if status == "unsolvable" else 0},
        )
    table = StateTable(world, initial)
    root = table.key(initial)
    table.record(root, 0, None)
    node_ids: dict[int, int] = {root: 0} if observer is not None else {}
    frontier = OpenList()
    frontier.push((weight * h0, h0, 0), root)
    lower = h0
    # Cursor ids are negative, state keys never are: one open list holds both.
    cursors: dict[int, tuple[Any, ...]] = {}
    next_cursor = -1
    tentative: dict[
        int, tuple[Any, ...]
    ] = {}  # open states keyed by a lower bound: (children, move)
    generated = expanded = 0
    if observer is not None:
        observer.generated(0, None, None, initial, 0, h0, False)
    while frontier:
        priority, key = frontier.pop()
        if weight == 1 and priority[0] > lower and not guard.out_of_time():
            lower = priority[0]  # (past the deadline children are keyed inf, unevaluated)
        if key >= 0:
            g = cast(int, priority[2])
            if table.is_closed(key) or g > cast(int, table.g(key)):
                continue  # a stale entry: this state was reached more cheaply since
            state = table.state(key)
            if key in tentative:  # keyed by a lower bound: now the value itself
                children, move, h = tentative.pop(key)
                if h is None:
                    h = children.evaluate(move, state) if not guard.out_of_time() else math.inf
                if g + weight * h > priority[0]:
                    if g + h < upper:
                        frontier.push((g + weight * h, h, g), key)
                    continue
            if goal.satisfied_by(world, state):
                plan, keys = table.path(key)
                if observer is not None:
                    observer.solved([node_ids[k] for k in keys])
                return SearchResult(
                    "solved",
                    plan,
                    expanded,
                    generated,
                    guard.elapsed(),
                    len(table),
                    extra={"lower_bound": g} if weight == 1 else {},
                )
            stop = guard.check(expanded)
            if stop:
                return SearchResult(
                    stop[0],
                    None,
                    expanded,
                    generated,
                    guard.elapsed(),
                    len(table),
                    stop[1],
                    {"lower_bound": lower} if weight == 1 else {},
                )
            table.close(key)
            expanded += 1
            node = node_ids[key] if observer is not None else 0
            if observer is not None:
                observer.expanded(node, expanded)
            cursor = (ordered_successors(state), key, g, node, table.last_block(key))
            key, next_cursor = next_cursor, next_cursor - 1
        else:
            cursor = cursors.pop(key)
            if cast(int, table.g(cursor[1])) < cursor[2]:
                continue  # its node was reached more cheaply since and has a newer cursor
            if guard.out_of_time():
                stop = guard.check(expanded)
                assert stop is not None  # out of time is a stop
                return SearchResult(
                    stop[0],
                    None,
                    expanded,
                    generated,
                    guard.elapsed(),
                    len(table),
                    stop[1],
                    {"lower_bound": lower} if weight == 1 else {},
                )
        children, parent, g, node, last = cursor
        bound, child_g = priority[0], g + 1
        for move, child in children:
            if move[0] == last:
                continue  # moving again the block just moved: see the module docstring
            generated += 1
            child_key = table.child_key(parent, move)
            known = table.g(child_key)
            duplicate = known is not None and known <= child_g
            if duplicate and observer is None:
                h, exact = 0.0, True
            elif guard.out_of_time():
                h, exact = math.inf, True
            else:
                h, exact = children.estimate(move, child)
            value = h if exact or observer is None else children.evaluate(move, child)
            if observer is not None:
                observer.generated(generated, node, move, child, child_g, value, duplicate)
            if duplicate or child_g + h >= upper:
                continue
            table.record(child_key, child_g, move)  # also reopens it if it was closed
            if observer is not None:
                node_ids[child_key] = generated
            if exact:
                tentative.pop(child_key, None)
            else:
                tentative[child_key] = (children, move, None if observer is None else value)
            frontier.push((child_g + weight * h, h, child_g), child_key)
            if child_g + weight * h <= bound:
                break  # it goes before this cursor: the rest can wait
        else:
            continue  # every child generated: the cursor is spent
        cursors[key] = cursor
        frontier.push(priority, key)
    status, reason = guard.exhausted()
    bound = upper if status == "unsolvable" else lower
    return SearchResult(
        status,
        None,
        expanded,
        generated,
        guard.elapsed(),
        len(table),
        reason,
        {"lower_bound": bound} if weight == 1 else {},
    )
