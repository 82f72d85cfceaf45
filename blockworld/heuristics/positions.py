"""Blocks in position and deadlocks: the lower bounds of Slaney & Thiébaux (2001), for named places.

Notation: a state gives every block b its support s(b) (a block or a place); the goal G gives
some locations L a wanted entry G[L] (a block, or 0 for "free"; open entries say nothing),
and so some blocks a goal support t(b) (the L with G[L] = b).

**wrong(b)**: the goal cannot hold while b stays where it is: G[s(b)] is fixed and is not b,
or t(b) exists and is not s(b). **must-move (not in position)**: b is wrong, or the block b
stands on must move. Every must-move block moves at least once in every plan: a wrong block
by definition, and a block above a moving block c must leave c first (c must be clear to
move), by induction down the tower. Partial goals are handled soundly because only fixed
goal entries make a block wrong.

**Deadlock graph** over the must-move blocks M. chain(x) is x's goal support t(x), then its
goal support, and so on while the goal fixes them (blocks and, at the bottom, perhaps a
place). Edge x -> y (y in M; y = x allowed, a loop) when y is now above x, or y is in
chain(x), or y is now above some location of chain(x).

*Lemma.* In any plan, let f(b) be the time of b's first move and O the blocks of M moved
exactly once. If x is in O and x -> y, then f(y) < f(x). Proof: x moves once, at t = f(x),
so x never moves after t, nor anything under it then; at the end the goal holds, so at t
the tower under x is already its final one, chain(x) included. (a) y above x now: x must be
clear to move, so y moves before t. (b) y in chain(x): y must move, and not after t.
(c) y above L in chain(x), y not in chain(x): if neither y nor L has moved before t, y is
still in the stack on L, which at t is exactly chain(x)'s part above L, so y would be in
chain(x); hence y or L moved before t, and L cannot move before y has left it.

*Bound.* On a cycle of the graph, if every block were in O, f would strictly decrease all
the way round (a loop x -> x gives f(x) < f(x)). So M - O, the blocks of M moved at least
twice, meets every cycle, and every plan has at least |M| + (minimum feedback vertex set of
the graph) moves. Nothing here uses the number of places, so the bound holds for any finite
number of places; with one unnamed unlimited table and complete goals it is Slaney &
Thiébaux's "blocks not in position + minimum hitting set of deadlocks". The loops are the
named-place refinement: a block standing above its own goal chain (say, above the place
its tower must be built on) must leave and come back.
"""

from __future__ import annotations

from ..task.world import OPEN, Goal, State, World
from .feedback import kernel_feedback, reduce

_KERNELS_KEPT = 20_000  # answers kept (~100 B each); most searches need a few thousand
_SETS_KEPT = 100_000  # minimum sets handed to children (~150 B each) until they are expanded


class PositionAnalysis:
    """Precomputed goal structure; `must_move` and `bound` evaluate states."""

    def __init__(self, world: World, goal: Goal) -> None:
        self.world = world
        n = world.n
        self.wanted = list(goal.entries)
        self.has_target = [False] * (n + 1)  # t(b) exists, by block number
        target: list[int | None] = [None] * (n + 1)
        for location, block in enumerate(goal.entries):
            if block > 0:
                self.has_target[block] = True
                target[block] = location
        self.target = target
        # chain(x) without its place, as a block bitmask (bit b-1 for block b).
        self.chain_blocks = [0] * (n + 1)
        for block in range(1, n + 1):
            mask, at = 0, target[block]
            while at is not None and at < n:
                mask |= 1 << at
                at = target[at + 1]
            self.chain_blocks[block] = mask
        # The same with chain(x)'s place, over locations (bit L for location L), and for
        # each block the blocks whose chain holds it (those above it in its goal tower).
        self.chain_locations = [0] * (n + 1)
        self.chain_into = [0] * (n + 1)
        for block in range(1, n + 1):
            mask, at = 0, target[block]
            while at is not None:
                mask |= 1 << at
                if at >= n:
                    break
                self.chain_into[at + 1] |= 1 << (block - 1)
                at = target[at + 1]
            self.chain_locations[block] = mask
        # Shorter chains first: a block's goal support comes before it.
        self.goal_order = sorted(range(1, n + 1), key=lambda b: self.chain_blocks[b].bit_count())
        self._fvs_cache: dict[tuple[tuple[int, int], ...], int] = {}
        # state -> a minimum feedback set of its deadlock graph, worked out by the parent
        # (`successors`, *Sets handed down*); taken when the state is expanded
        self.inherited_sets: dict[State, int] = {}

    def inherit(self, state: State, chosen: int) -> None:
        """Keep `chosen`, a minimum feedback set of `state`'s deadlock graph, for its expansion."""
        if len(self.inherited_sets) >= _SETS_KEPT:
            self.inherited_sets.clear()  # most are never expanded: bound memory
        self.inherited_sets[state] = chosen

    def towers(self, state: State) -> list[list[int]]:
        """Block numbers bottom to top on each place."""
        n, result = self.world.n, []
        entries = state if self.world.typecode == "B" else self.world.decode(state)
        for p in range(self.world.m):
            tower, block = [], entries[n + p]
            while block:
                tower.append(block)
                block = entries[block - 1]
            result.append(tower)
        return result

    def must_move(self, towers: list[list[int]]) -> int:
        """Bitmask of the blocks not in position (bit b-1 for block b)."""
        wanted, has_target, n = self.wanted, self.has_target, self.world.n
        mask = 0
        for p, tower in enumerate(towers):
            below, moving = n + p, False
            for block in tower:
                want = wanted[below]
                if not moving and want != block and (want != OPEN or has_target[block]):
                    moving = True
                if moving:
                    mask |= 1 << (block - 1)
                below = block - 1
        return mask

    def count(self, state: State) -> int:
        return self.must_move(self.towers(state)).bit_count()

    def graph(self, towers: list[list[int]], moving: int) -> tuple[list[int], dict[int, int]]:
        """cover[b] (blocks now above some location of chain(b)) for every block, and the
        deadlock graph: out[b], for every must-move block b, the blocks b has an edge to
        (b itself for a loop)."""
        n, target, chain_masks = self.world.n, self.target, self.chain_blocks
        above = [0] * (n + 1)  # blocks now above block b
        place_tower = [0] * self.world.m
        for p, tower in enumerate(towers):
            mask = 0
            for block in reversed(tower):
                above[block] = mask
                mask |= 1 << (block - 1)
            place_tower[p] = mask
        cover = [0] * (n + 1)
        for block in self.goal_order:
            location = target[block]
            if location is None:
                continue
            if location < n:
                cover[block] = above[location + 1] | cover[location + 1]
            else:
                cover[block] = place_tower[location - n]
        out = {}
        for tower in towers:
            for block in tower:
                if moving >> (block - 1) & 1:
                    out[block] = (above[block] | chain_masks[block] | cover[block]) & moving
        return cover, out

    def bound(self, state: State) -> int:
        """|M| + minimum feedback vertex set of the deadlock graph (see the module docstring)."""
        towers = self.towers(state)
        moving = self.must_move(towers)
        if not moving:
            return 0
        return moving.bit_count() + self.minimum(self.graph(towers, moving)[1])

    def minimum(self, out: dict[int, int]) -> int:
        """Size of a minimum feedback vertex set of a deadlock graph."""
        return self.minimum_set(out).bit_count()

    def minimum_set(self, out: dict[int, int]) -> int:
        """A minimum feedback vertex set of a deadlock graph (a block mask): its looped
        blocks, and the rest reduced first (`feedback`); the small kernels that remain
        repeat from state to state, so their answers are kept."""
        edges, looped = {}, 0
        for block, succ in out.items():
            bit = 1 << (block - 1)
            if succ & bit:
                looped |= bit
            elif succ:
                edges[block] = succ
        keep = ~looped
        forced, kernel = reduce({b: succ & keep for b, succ in edges.items()})
        if not kernel:
            return looped | forced
        key = tuple(kernel.items())
        chosen = self._fvs_cache.get(key)
        if chosen is None:
            if len(self._fvs_cache) >= _KERNELS_KEPT:
                self._fvs_cache.clear()  # long searches meet ever new kernels: bound memory
            chosen = self._fvs_cache[key] = kernel_feedback(kernel)
        return looped | forced | chosen
