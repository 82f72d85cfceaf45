"""A state's children for the lazy A* (`search.lazy`): a good order, and each child's
heuristic value worked out from its parent for the one block that moved.

*Order.* Constructive moves first (a clear block onto its goal support L, when L is clear
and is a place or a block in position), then the must-move blocks onto places (goal-open
places first, the natural parking), then onto blocks, then the blocks in position. The
order only decides how soon the search meets a good child, never what it returns.

Constructive moves are only put first, not taken alone. With one unlimited table some
optimal plan starts with one (the classical dominance result: anything a plan would park
on L can go to the table instead). With finitely many named places that exchange fails: a
plan may park another block on L, or move L, because no other spot is free, and replacing
those moves shifts the conflict elsewhere; we have no proof, so no child is pruned on that
account. (The measurement `constructive` of scripts/measure.py finds no counterexample on any
reachable state of small problems; that is evidence, not an argument.)

*Symmetric places.* Two free places with the same goal entry (both open, or both wanted
free) are interchangeable: swapping their names maps the state and the goal to themselves,
so a block moved onto either has the same distance to the goal. Only the first is offered.

*Incremental values.* Let x move from y to z. Only x's status can change: nothing stands on
x, and the towers under y and z keep theirs, so the must-move set M' is M with x's bit
recomputed (x is wrong on z, or z is a must-move block). In the deadlock graph only the
edges at x change: another block's "now above", "chain" and "above its chain" sets gain or
lose x alone. So the child's graph G' and the parent's G agree on G - x, and with
F = fvs(G - x), shared by every move of x:
- x in position after the move: fvs(G') = F;
- x on a loop (above its own goal chain): fvs(G') = F + 1;
- x with no edge in or none out: it lies on no cycle, fvs(G') = F;
- otherwise, if the minimum feedback set S found for G - x leaves no path in G - x - S
  (which has no cycle) from x's successors to its predecessors, S breaks G' too: F;
- otherwise, if G - x has F vertex-disjoint cycles (found greedily, `feedback.cycle_packing`)
  and G' has a cycle through x that avoids all of them (a path in G - x, clear of their
  vertices, from x's successors to its predecessors): those F cycles are cycles of G' too
  (they avoid x, and G' agrees with G on G - x), so G' has F + 1 disjoint cycles and every
  feedback set needs a vertex of each: fvs(G') >= F + 1; and S + x breaks G' (a cycle of G'
  avoiding x is one of G - x, hit by S): fvs(G') = F + 1. (On the slowest 16-block /
  6-place benchmark, 98% of the values the next case used to work out were F + 1.)
- otherwise fvs(G') is decided on G' (parent's rows with x's bit fixed, and x's row):
  *The last case, on one component* below.
*From the parent's feedback set.* fvs(G - x) is computed once per moved block x, but most
often read off G's own minimum set S (|S| = F0) and a greedy packing of disjoint cycles of
G: adding x to a feedback set of G - x breaks G, so fvs(G - x) >= F0 - 1; if x is in S,
S - x breaks G - x, so fvs(G - x) = F0 - 1 with that set; if x is not in S, S breaks G - x,
and if the packing has F0 cycles none of which passes through x, they are cycles of G - x,
so fvs(G - x) = F0 with S. (The same packing, avoiding x, serves as G - x's below.)
Otherwise only x's strongly connected component C of G is searched: cycles lie within
components, so fvs(G - x) = F0 - |S & C| + fvs(G[C] - x), and S being minimum, |S & C| =
fvs(G[C]), so fvs(G[C] - x) is |S & C| or one less: one decision (a set of |S & C| - 1?).

*The last case, on one component.* Likewise there fvs(G') is F or F + 1 (G' - x = G - x),
and only x's component C of G' need be searched: each strong component of G - x lies in
one of G' (its cycles are in G'), so C - x is a union of them and S_x (the set found for
G - x) meets it in fvs((G - x)[C - x]) vertices, call it k; the other components of G' are
those of G - x outside C. So fvs(G') = F - k + fvs(G'[C]), with fvs(G'[C]) = k or k + 1:
one decision (a set of k?).

*A cycle through x first.* Before that search: take a shortest path in G - x from x's
successors to its predecessors (with x, a cycle C_x of G'), and pack disjoint cycles
greedily in G - x - C_x. If there are F of them, they are cycles of G' too (they avoid x),
disjoint from C_x, so G' has F + 1 disjoint cycles: fvs(G') = F + 1, with S_x + x. (On
30 blocks / 8 places this settles about a sixth of the last cases, each far cheaper than
the search.)

*Sets handed down.* Each case above gives not only fvs(G') but a minimum set of G': S_x
when the value is F (x in position: G' is G - x; no path around x once S_x is out: S_x
breaks G'), S_x + x when it is F + 1 (a cycle of G' avoiding x lies in G - x), and in the
last case (S_x - C) + the set found for G'[C], or S_x + x when there is none. The child's
own expansion starts from that set (`PositionAnalysis.inherit`) instead of searching its
graph again: the graph depends on the state alone, so any minimum set of it will do.

x's edges in G': out to its chain's must-move blocks and to the blocks above its chain
(the parent's set, with x itself in it exactly when z's stack meets x's chain); in from
the must-move blocks under z, those whose chain holds x, and those whose chain meets the
stack x now stands on. tests/test_lazy.py checks every value against `bound`.
"""

from __future__ import annotations

from array import array
from collections.abc import Iterator
from typing import TYPE_CHECKING

from ..task.world import OPEN, Move, State
from .feedback import component_of, cycle_packing, fits, shortest_path

if TYPE_CHECKING:
    from .positions import PositionAnalysis

Child = tuple[Move, State]


class RankedChildren:
    """Iterates (move, child state); `evaluate(move, child)` is h(child), `estimate` is h
    or a lower bound that costs no feedback-set search."""

    def __init__(self, analysis: PositionAnalysis, state: State, deadlocks: bool) -> None:
        world = analysis.world
        self.analysis, self.deadlocks, self.n = analysis, deadlocks, world.n
        self.entries = world.decode(state)
        self.towers = analysis.towers(state)
        self.moving = analysis.must_move(self.towers)
        self.support = [0] * (world.n + 1)
        for location, block in enumerate(self.entries):
            if block:
                self.support[block] = location
        self._graph: tuple[list[int], dict[int, int]] | None = (
            None  # (cover, out), made on the first deadlock value
        )
        self._without: dict[int, tuple[int, int]] = {}  # x -> fvs(G - x): size, a set
        self._stacks: dict[int, tuple[int, int, int]] = {}  # z -> `_stack(z)`
        self._packings: dict[int, tuple[int, int]] = {}  # x -> `_packing(x)`
        self._base: tuple[int, int, int, int] | None = None  # G's fvs: size, set; a packing
        self._inherited = analysis.inherited_sets.pop(state, None)  # a minimum set of G, if known
        # A generator of its own, not a method's: it holds no reference back to this
        # object, so a spent cursor is freed at once, without the cycle collector.
        self._moves = _ordered(analysis, self.entries, self.moving, self.support)

    def __iter__(self) -> Iterator[Child]:
        return self._moves

    def __next__(self) -> Child:
        return next(self._moves)

    def evaluate(self, move: Move, child: State) -> int:
        """h(child)."""
        value, exact, chosen = self._estimate(move)
        if not exact:
            value, chosen = self._full(move)
        if chosen is not None:
            self.analysis.inherit(child, chosen)
        return value

    def estimate(self, move: Move, child: State) -> tuple[int, bool]:
        """(h(child), True), or (a lower bound, False) when only the last case of the module
        docstring would give h: F is a lower bound there (fvs(G') >= fvs(G - x))."""
        value, exact, chosen = self._estimate(move)
        if chosen is not None:
            self.analysis.inherit(child, chosen)
        return value, exact

    def _estimate(self, move: Move) -> tuple[int, bool, int | None]:
        """`estimate`, with a minimum feedback set of G' when the case gives one (module
        docstring, *Sets handed down*)."""
        x, _, z = move
        analysis, block, bit = self.analysis, x + 1, 1 << x
        want = analysis.wanted[z]
        must = (
            (want != OPEN and want != block)
            or (analysis.has_target[block] and analysis.target[block] != z)
            or (z < self.n and self.moving >> z & 1)
        )
        moving = self.moving | bit if must else self.moving & ~bit
        count = moving.bit_count()
        if not self.deadlocks or not moving:
            return count, True, None
        if self._graph is None:
            self._graph = analysis.graph(self.towers, self.moving)
        cover, out = self._graph
        rest, chosen = self._fvs_without(block, out)
        if not must:
            return count + rest, True, chosen
        stack, under, covering = self._stack(z)
        own = bit if analysis.chain_locations[block] & stack else 0
        if own:
            return count + rest + 1, True, chosen | bit
        out_x = (analysis.chain_blocks[block] | cover[block] & ~bit) & moving
        in_x = (under | analysis.chain_into[block] | covering) & moving & ~bit
        if not self._cycle_through(bit, in_x & ~chosen, out_x & ~chosen, out, chosen):
            return count + rest, True, chosen  # the set chosen for G - x breaks G' too
        packed, used = self._packing(block, out)
        if packed == rest and self._cycle_through(bit, in_x & ~used, out_x & ~used, out, used):
            return count + rest + 1, True, chosen | bit  # F + 1 disjoint cycles: module docstring
        return count + rest, False, None

    def _fvs_without(self, block: int, out: dict[int, int]) -> tuple[int, int]:
        """fvs(G - x): its size and a minimum set, mostly from G's own (module docstring:
        *From the parent's feedback set*)."""
        known = self._without.get(block)
        if known is None:
            if self._base is None:
                chosen = self._inherited
                if chosen is None:
                    chosen = self.analysis.minimum_set(out)
                within = 0
                for b in out:
                    within |= 1 << (b - 1)
                self._base = (chosen.bit_count(), chosen, *cycle_packing(out, within))
            size, chosen, packed, used = self._base
            bit = 1 << (block - 1)
            if chosen & bit:
                known = (size - 1, chosen & ~bit)
            elif packed == size and not used & bit:
                known = (size, chosen)
            else:  # on x's strong component C of G only: fvs(G[C] - x) is |S & C| or one less
                within = 0
                for b in out:
                    within |= 1 << (b - 1)
                component = component_of(out, block, within)
                smaller = fits(out, component & ~bit, (chosen & component).bit_count() - 1)
                known = (
                    (size, chosen) if smaller is None else (size - 1, chosen & ~component | smaller)
                )
            self._without[block] = known
        return known

    def _packing(self, block: int, out: dict[int, int]) -> tuple[int, int]:
        """Vertex-disjoint cycles of G - x, found greedily: (how many, their vertices)."""
        known = self._packings.get(block)
        if known is None and self._base is not None and not self._base[3] >> (block - 1) & 1:
            known = self._packings[block] = self._base[2:]  # G's packing avoids x: one of G - x
        if known is None:
            within = 0
            for b in out:
                within |= 1 << (b - 1)
            known = self._packings[block] = cycle_packing(out, within & ~(1 << (block - 1)))
        return known

    def _full(self, move: Move) -> tuple[int, int]:
        """The last case: fvs(G') on G', the parent's rows with x's bit fixed and x's row;
        h(child) and a minimum feedback set of G'."""
        x, _, z = move
        analysis, block, bit = self.analysis, x + 1, 1 << x
        moving = self.moving | bit  # x must move (the other cases answered otherwise)
        assert self._graph is not None  # made by `estimate`, which answered otherwise
        cover, out = self._graph
        _, under, covering = self._stack(z)
        out_x = (analysis.chain_blocks[block] | cover[block] & ~bit) & moving
        in_x = (under | analysis.chain_into[block] | covering) & moving & ~bit
        graph = {
            b: succ & ~bit | (bit if in_x >> (b - 1) & 1 else 0)
            for b, succ in out.items()
            if b != block
        }
        graph[block] = out_x
        rest, chosen = self._without[block]
        within = 0
        for b in graph:
            within |= 1 << (b - 1)
        around = shortest_path(out, out_x, in_x, bit)  # a cycle through x, less x
        if around and cycle_packing(out, within & ~bit & ~around, enough=rest)[0] >= rest:
            return moving.bit_count() + rest + 1, chosen | bit  # *A cycle through x first*
        component = component_of(graph, block, within)
        smaller = fits(graph, component, (chosen & component).bit_count())
        if smaller is None:  # fvs(G') = F + 1, and S_x + x breaks G'
            return moving.bit_count() + rest + 1, chosen | bit
        return moving.bit_count() + rest, chosen & ~component | smaller

    @staticmethod
    def _cycle_through(bit: int, into: int, out_of: int, out: dict[int, int], chosen: int) -> bool:
        """Is x on a cycle of G' once `chosen` (a minimum feedback set of G - x) is taken
        out? That is, does G - x - chosen, which has no cycle, lead from x's successors
        to its predecessors?"""
        if not into or not out_of:
            return False
        blocked = chosen | bit
        reached = frontier = out_of
        while frontier:
            if reached & into:
                return True
            step, mask = 0, frontier
            while mask:
                low = mask & -mask
                step |= out[low.bit_length()]
                mask ^= low
            frontier = step & ~blocked & ~reached
            reached |= frontier
        return bool(reached & into)

    def _stack(self, z: int) -> tuple[int, int, int]:
        """The locations from z down to its place (bit L for location L: a block's bit is
        its number - 1, as in block masks), the blocks among them, and the must-move blocks
        whose goal chain meets them."""
        known = self._stacks.get(z)
        if known is None:
            n, support, stack, location = self.n, self.support, 0, z
            while True:
                stack |= 1 << location
                if location >= n:
                    break
                location = support[location + 1]
            chains, covering = self.analysis.chain_locations, 0
            assert self._graph is not None  # asked for deadlock values only
            for b in self._graph[1]:
                if chains[b] & stack:
                    covering |= 1 << (b - 1)
            known = self._stacks[z] = (stack, stack & ((1 << n) - 1), covering)
        return known


def _ordered(
    analysis: PositionAnalysis, entries: array[int], moving: int, support: list[int]
) -> Iterator[Child]:
    """The children in the order of the module docstring, symmetric places once."""
    n, wanted, target = analysis.world.n, analysis.wanted, analysis.target
    clear: list[int] = []
    places: list[int] = []
    seen: set[int] = set()
    for location, block in enumerate(entries):
        if block:
            continue
        if location < n:
            clear.append(location)
        elif wanted[location] > 0 or wanted[location] not in seen:  # one of each class
            seen.add(wanted[location])
            places.append(location)
    places.sort(key=lambda p: wanted[p] != OPEN)
    movers = [x for x in clear if moving >> x & 1]
    settled = [x for x in clear if not moving >> x & 1]
    done: set[int] = set()
    for x in movers:
        goal_support = target[x + 1]
        if (
            goal_support is not None
            and not entries[goal_support]
            and (goal_support >= n or not moving >> goal_support & 1)
        ):
            done.add(x)
            yield _child(entries, x, support[x + 1], goal_support)
    for group, destinations in (
        (movers, places),
        (movers, clear),
        (settled, places),
        (settled, clear),
    ):
        for x in group:
            skip = target[x + 1] if x in done else None
            y = support[x + 1]
            for z in destinations:
                if z != x and z != skip:
                    yield _child(entries, x, y, z)


def _child(entries: array[int], x: int, y: int, z: int) -> Child:
    child = entries[:]
    child[y] = 0
    child[z] = x + 1
    return (x, y, z), child.tobytes()
