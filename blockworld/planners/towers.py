"""`towers`: a polynomial-time, non-optimal planner for large problems, and its lower bound.

The idea is the classic unstack-stack strategy, adapted to a finite number of places: build
the goal towers bottom up; a block goes onto its goal support as soon as that support is in
its final position and clear; blocks in the way go to a free place, else onto another tower.

Why it terminates, and why its plans are valid: a block is *done* when it stands on its goal
support and that support is a place or a done block. Done blocks are never moved (only
blocks above a not-done block, or on a support meant for another block, are moved, and
those are not done). Each round ends by making one more block done, and moves at most the
blocks above two locations plus one; so a plan has at most n(n+2) moves and the work is
polynomial. Every not-done goal tower has a lowest not-done block whose support is ready,
so a round always has a block to place; with three places or more there is always a tower
to put blocks in the way on (neither the block's nor its target's), so every round finishes.
When all blocks are done the goal holds. With one or two places the reachable states form a
path (two stacks keep their joint order), so they are searched exactly.

It runs under the same limits as every search (`Guard`): it counts as expanded each state it
moves through (one a move) and, with one or two places, each state of the path it examines,
and checks --timeout, --max-expansions and --max-memory before each one.

Partial goals are first completed: goal chains whose bottom the goal leaves open are given a
support (where they already stand when that is final, else a free place or an open tower
top), so that chains which must stay clear each get a tower of their own. When there are
not enough such supports for them, no state satisfies the goal and that is reported.
"""

from __future__ import annotations

from array import array
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, cast

from ..heuristics.base import HeuristicFn
from ..search import Guard, Limits, SearchObserver, SearchResult, Status
from ..task.ground import Task
from ..task.world import OPEN, Goal, Move, State, World
from .builtin import VectorPlanner

if TYPE_CHECKING:
    Entries = array[int]  # a state's entries, as World.decode gives them
NONE = -1
INF = float("inf")


def _goal_links(world: World, goal: Goal) -> tuple[list[int | None], list[int | None]]:
    """want[loc]: the block the goal puts on loc, FREE(-2) or None; under[b]: b's goal support."""
    want = [None if v == OPEN else (v - 1 if v else -2) for v in goal.entries]
    under: list[int | None] = [None] * world.n
    for location, block in enumerate(want):
        if block is not None and block >= 0:
            under[block] = location
    return want, under


def _done_sweep(world: World, entries: Entries, accept: Callable[[int, int], bool]) -> list[bool]:
    """done[b] for a state, bottom up each tower; `accept(block, support)` says b is final there."""
    done = [False] * world.n
    for place in range(world.n, world.n + world.m):
        support, block = place, entries[place] - 1
        while block >= 0 and accept(block, support):
            done[block] = True
            support, block = block, entries[block] - 1
    return done


def out_of_position(world: World, state: State, goal: Goal) -> int:
    """Blocks that must move at least once: an admissible lower bound on the plan length.

    A block is in position when the goal accepts it where it stands (its support is its
    goal support, or the goal leaves both open) on a support in position or a place. Any
    other block stands on the wrong thing, on something that must move (so it must move off
    first), or on a location the goal wants for another block or free.
    """
    want, goal_under = _goal_links(world, goal)

    def accept(block: int, support: int) -> bool:
        return want[support] in (None, block) and goal_under[block] in (None, support)

    return world.n - sum(_done_sweep(world, world.decode(state), accept))


class Unsolvable(Exception):
    pass


class Stopped(Exception):
    """A limit ended the run: the status and reason `Guard.check` gave."""

    def __init__(self, status: Status, reason: str) -> None:
        super().__init__(reason)
        self.status, self.reason = status, reason


Checkpoint = Callable[[], None]  # called before each state is worked through; raises Stopped


def _no_limits() -> None:
    pass


class _Steps:
    """The `Checkpoint` of a run under `guard`: counts the states, and checks the limits before
    every `EVERY`-th (a move takes microseconds, so a check each would cost a quarter of
    the run) and before the one --max-expansions stops at."""

    EVERY = 16  # divides the guard's memory-check period, so memory is checked as often

    def __init__(self, guard: Guard) -> None:
        self.guard, self.count, self.next_check = guard, 0, 0
        self.cap = guard.limits.max_expansions

    def __call__(self) -> None:
        if self.count >= self.next_check:
            stop = self.guard.check(self.count)
            if stop:
                raise Stopped(*stop)
            self.next_check = self.count + self.EVERY
            if self.cap is not None:
                self.next_check = min(self.next_check, self.cap)
        self.count += 1


def _complete(
    world: World, entries: Entries, want: list[int | None], goal_under: list[int | None]
) -> list[int]:
    """A goal support for every block, consistent with the (partial) goal, or Unsolvable."""
    n = world.n
    bottoms = [b for b in range(n) if goal_under[b] is None]
    top: dict[int, int] = {}
    for b in range(n):
        under = goal_under[b]
        if under is None or under >= n:  # a chain bottom: walk to its top
            t = b
            while (above := want[t]) is not None and above >= 0:
                t = above
            top[b] = t
    is_open = {b: want[top[b]] is None for b in top}
    slots = [p for p in range(n, n + world.m) if want[p] is None]
    slots += [top[b] for b in top if goal_under[b] is not None and is_open[b]]
    closed = sum(not is_open[b] for b in bottoms)
    if closed > len(slots) or (bottoms and not slots):
        raise Unsolvable(
            f"the goal leaves {len(bottoms)} towers unsupported, {closed} of them "
            f"to stay clear, with {len(slots)} places or open tower tops to stand on"
        )
    support = list(goal_under)
    free_slots, remaining = set(slots), {"open": len(bottoms) - closed, "closed": closed}

    def stays(
        block: int, below: int
    ) -> bool:  # keep a floating chain where it already stands, when final
        if goal_under[block] is not None:
            return want[below] in (None, block) and goal_under[block] == below
        if below not in free_slots:
            return False
        kind = "open" if is_open[block] else "closed"
        if kind == "closed" and len(free_slots) < 2 and remaining["open"] + remaining["closed"] > 1:
            return False  # its slot is the last one, and other towers still need it
        free_slots.discard(below)
        remaining[kind] -= 1
        support[block] = below
        if kind == "open":
            free_slots.add(top[block])
        return True

    _done_sweep(world, entries, stays)
    empty = sorted((s for s in free_slots if s >= n and entries[s] == 0), reverse=True)
    others = sorted(free_slots.difference(empty), reverse=True)
    for block in sorted((b for b in bottoms if support[b] is None), key=lambda b: not is_open[b]):
        support[block] = (empty or others).pop()
        if is_open[block]:
            others.append(top[block])
    return cast("list[int]", support)  # every block has one now


class _Board:
    """The current state, with the bookkeeping that keeps each choice O(1): which place
    each block's tower stands on, each tower's top, the empty places, and per tower the
    running minimum of `urgency(block, below)` from the bottom up (how soon something in
    the tower is needed)."""

    def __init__(
        self,
        world: World,
        entries: Entries,
        reserved: set[int],
        urgency: Callable[[int, int], float] = lambda block, below: INF,
        step: Checkpoint = _no_limits,
    ) -> None:
        n = self.n = world.n
        self.step = step
        self.on = [v - 1 for v in entries]  # block on each location, or NONE
        self.under = [NONE] * n
        self.stack = [NONE] * n  # the place at the bottom of b's tower
        self.depth = [NONE] * n  # blocks below b in its tower
        self.top = {}  # place -> its top block, or NONE
        self.places = range(n, n + world.m)
        for place in self.places:
            below, block = place, self.on[place]
            while block != NONE:
                self.under[block], self.stack[block] = below, place
                below, block = block, self.on[block]
            self.top[place] = below if below < n else NONE
        self.urgency = urgency
        self.soonest = {p: [INF] for p in self.places}
        for place in self.places:
            block = self.on[place]
            while block != NONE:
                self._push(place, block)
                block = self.on[block]
        self.reserved = reserved
        self.empty: dict[bool, set[int]] = {True: set(), False: set()}  # by reserved or not
        for place in self.places:
            if self.on[place] == NONE:
                self.empty[place in reserved].add(place)
        self.moves: list[Move] = []

    def stack_of(self, location: int) -> int:
        return location if location >= self.n else self.stack[location]

    def above(self, location: int) -> int:
        """How many blocks stand above a location."""
        if location >= self.n:
            return len(self.soonest[location]) - 1
        return len(self.soonest[self.stack[location]]) - 2 - self.depth[location]

    def _push(self, place: int, block: int) -> None:
        soonest = self.soonest[place]
        self.depth[block] = len(soonest) - 1
        soonest.append(min(soonest[-1], self.urgency(block, self.under[block])))

    def move(self, block: int, target: int) -> None:
        self.step()
        below, source = self.under[block], self.stack[block]
        self.soonest[source].pop()
        self.on[below], self.on[target] = NONE, block
        self.top[source] = below if below < self.n else NONE
        if below >= self.n:
            self.empty[below in self.reserved].add(below)
        if target >= self.n:
            self.empty[target in self.reserved].discard(target)
        self.under[block], self.stack[block] = target, self.stack_of(target)
        self.top[self.stack[block]] = block
        self._push(self.stack[block], block)
        self.moves.append((block, below, target))


class _Builder:
    """Builds the completed goal towers bottom up (see the module docstring)."""

    SAMPLE = 32  # candidates compared when a block must be dug out

    def __init__(
        self, world: World, entries: Entries, support: list[int], step: Checkpoint = _no_limits
    ) -> None:
        n = self.n = world.n
        self.support = support
        self.wanted = [NONE] * (n + world.m)  # the block the goal puts on a location
        for block, location in enumerate(support):
            self.wanted[location] = block
        self.done = _done_sweep(world, entries, lambda b, s: support[b] == s)
        self.level = [NONE] * n  # height in the goal tower, 0 on a place
        for block in range(n):
            self._level(block)
        self.board = _Board(
            world,
            entries,
            {
                p
                for p in range(n, n + world.m)
                if self.wanted[p] != NONE and not self.done[self.wanted[p]]
            },
            self.urgency,
            step,
        )
        self.keys = [INF] * world.m  # per place: how soon its tower is needed
        for place in self.board.places:
            self._rekey(place)
        self.candidates = {b for b in range(n) if not self.done[b] and self.ready(support[b])}
        self.pending = list(self.candidates)  # blocks that may be placeable right now

    def _level(self, block: int) -> int:
        chain = []
        while block < self.n and self.level[block] == NONE:
            chain.append(block)
            block = self.support[block]
        level = -1 if block >= self.n else self.level[block]
        for b in reversed(chain):
            level += 1
            self.level[b] = level
        return level

    def need(self, location: int) -> float:
        """How soon the goal needs `location` clear: the level of the block meant to go on it
        next (when it is ready for it), else never."""
        wanted = self.wanted[location]
        if wanted == NONE or self.done[wanted] or not self.ready(location):
            return INF
        return self.level[wanted]

    def urgency(self, block: int, below: int) -> float:
        """How soon a block standing on `below` is in the way: when it or the block meant
        for `below` is needed; never for a done block."""
        return INF if self.done[block] else min(self.level[block], self.need(below))

    def _rekey(self, place: int) -> None:
        board = self.board
        top = board.top[place]
        self.keys[place - self.n] = min(
            board.soonest[place][-1], self.need(place if top == NONE else top)
        )

    def _move(self, block: int, target: int) -> None:
        source = self.board.stack[block]
        self.board.move(block, target)
        self._rekey(source)
        self._rekey(self.board.stack[block])

    def ready(self, location: int) -> bool:
        return location >= self.n or self.done[location]

    def placeable(self, block: int) -> bool:
        on = self.board.on
        return block in self.candidates and on[block] == NONE and on[self.support[block]] == NONE

    def place(self, block: int) -> None:
        """Move a candidate onto its ready, clear goal support: it is done for good."""
        below = self.board.under[block]
        self._move(block, self.support[block])
        self.done[block] = True
        self.candidates.discard(block)
        self._uncovered(below)
        successor = self.wanted[block]
        if successor != NONE:
            self.candidates.add(successor)
            self.pending.append(successor)

    def _uncovered(self, location: int) -> None:
        self.pending.append(location if location < self.n else NONE)
        if self.ready(location):
            self.pending.append(self.wanted[location])

    def store(self, block: int, protect: set[int]) -> None:
        """Move a block out of the way: onto its goal if it can go there, else a free place
        (one no goal tower needs first), else the top of a tower outside `protect`."""
        board = self.board
        if self.placeable(block) and board.stack_of(self.support[block]) not in protect:
            return self.place(block)
        below = board.under[block]
        target = next((p for p in board.empty[False] if p not in protect), None)
        if target is None:
            target = self._least_harm(block, protect)
        self._move(block, target)
        self._uncovered(below)

    def _least_harm(self, block: int, protect: set[int]) -> int:
        """The tower to put a block on when no free place is at hand: one where everything
        is needed later than the block, the tightest such; else the one needed latest (the
        rule of thumb for the container relocation problem)."""
        level, n = self.level[block], self.n
        tightest = latest = NONE
        for index, key in enumerate(self.keys):
            if index + n in protect:
                continue
            if key > level and (tightest == NONE or key < self.keys[tightest]):
                tightest = index
            if latest == NONE or key > self.keys[latest]:
                latest = index
        place = (tightest if tightest != NONE else latest) + n
        top = self.board.top[place]
        return place if top == NONE else top

    def clear(self, location: int, protect: set[int]) -> None:
        board = self.board
        stack = board.stack_of(location)
        while board.on[location] != NONE:
            self.store(board.top[stack], protect)

    def _cost(self, block: int) -> int:
        return self.board.above(block) + self.board.above(self.support[block])

    def dig(self, block: int) -> None:
        """Clear the block and its goal support, then place it."""
        board, target = self.board, self.support[block]
        protect = {board.stack_of(block), board.stack_of(target)}
        self.clear(block, protect)
        if board.stack_of(block) == board.stack_of(target):  # it stands above its own target
            self.store(block, protect)
            protect = {board.stack_of(block), board.stack_of(target)}
        self.clear(target, protect)
        self.place(block)

    def run(self) -> list[Move]:
        while self.candidates:
            while self.pending:
                block = self.pending.pop()
                if block != NONE and self.placeable(block):
                    self.place(block)
            if self.candidates:
                sample = [b for _, b in zip(range(self.SAMPLE), self.candidates, strict=False)]
                self.dig(min(sample, key=self._cost))
        return self.board.moves


def _two_places(
    world: World, entries: Entries, goal: Goal, step: Checkpoint = _no_limits
) -> list[Move]:
    """One or two places: the reachable states form a path; take the nearest goal state."""
    if world.m < 2:
        if goal.satisfied_by(world, world.encode(entries)):
            return []
        raise Unsolvable("with one place no block can move, and the initial state is not the goal")
    board = _Board(world, entries, set(), step=step)
    towers: list[list[int]] = [[], []]
    for side, place in enumerate(board.places):
        block = board.on[place]
        while block != NONE:
            towers[side].append(block)
            block = board.on[block]
    order, start = towers[0] + towers[1][::-1], len(towers[0])

    def state(split: int) -> State:
        step()
        result = [0] * (world.n + 2)
        for side, tower in enumerate((order[:split], order[split:][::-1])):
            below = world.n + side
            for block in tower:
                result[below], below = block + 1, block
        return world.encode(result)

    splits = [k for k in range(world.n + 1) if goal.satisfied_by(world, state(k))]
    if not splits:
        raise Unsolvable(
            "with two places the towers keep their joint order, and no split of it is the goal"
        )
    split = min(splits, key=lambda k: abs(k - start))
    source, target = (board.places[1], board.places[0]) if split > start else board.places
    for _ in range(abs(split - start)):
        destination = board.top[target] if board.top[target] != NONE else target
        board.move(board.top[source], destination)
    return board.moves


def towers_plan(
    world: World, initial: State, goal: Goal, step: Checkpoint = _no_limits
) -> list[Move]:
    """A valid plan from `initial` to `goal`, or Unsolvable when no state satisfies the goal
    (or, with fewer than three places, none is reachable). `step` is called before each
    state is worked through (see the module docstring); it ends the run by raising."""
    entries = world.decode(initial)
    if world.m < 3:
        return _two_places(world, entries, goal, step)
    want, goal_under = _goal_links(world, goal)
    return _Builder(world, entries, _complete(world, entries, want, goal_under), step).run()


class TowersPlanner(VectorPlanner):
    """Polynomial time and always a valid plan when there is one; not optimal. It honours
    the search limits like every planner, counting the states it works through."""

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None = None,
        limits: Limits | None = None,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        guard = Guard(limits or Limits())
        steps = _Steps(guard)
        world, initial, goal = task.vectors()
        bound = out_of_position(world, initial, goal)

        def result(
            status: Status, plan: tuple[Move, ...] | None = None, reason: str = ""
        ) -> SearchResult:
            return SearchResult(
                status,
                plan,
                steps.count,
                steps.count,
                guard.elapsed(),
                reason=reason,
                extra={"lower_bound": bound},
            )

        try:
            plan = tuple(towers_plan(world, initial, goal, steps))
        except Unsolvable as reason:
            return result("unsolvable", reason=str(reason))
        except Stopped as stop:
            return result(stop.status, reason=stop.reason)
        return result("solved", plan)


TOWERS = TowersPlanner(
    "towers",
    "build the goal towers bottom up (polynomial, not optimal)",
    optimal=False,
    complete=True,
    uses_heuristic=False,
)
