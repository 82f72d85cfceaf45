"""Exact minimum feedback vertex set of a small directed graph, by reduction and branching.

Graphs are dicts vertex -> bitmask of successors (bit v-1 for vertex v, vertices from 1).
The deadlock graphs of large problems have dozens of vertices but few edges each and a
small answer, which is what this is for:

*Reductions* (each keeps the minimum, with the count of vertices it forces):
- a vertex with no edge in or no edge out lies on no cycle: drop it;
- a vertex with a loop is in every feedback set: take it (count 1), drop it;
- a vertex v with a single predecessor u: every cycle through v passes through u, so some
  minimum set avoids v (swap v for u); drop v and add u -> w for each successor w of v, which
  keeps every cycle through v (as a shorter one through u; u -> u is a loop, taken next);
- a single successor w: the mirror image (u -> w for each predecessor u).

*Branching*, for each strongly connected component of what is left (the kernel): on a
shortest cycle, one of its vertices must go; iterative deepening on the answer k, cut off
when k is below a lower bound (vertex-disjoint cycles, found greedily, each need a vertex
of their own).
"""

from __future__ import annotations

import math
from collections.abc import Iterator


def bits(mask: int) -> Iterator[int]:
    while mask:
        low = mask & -mask
        yield low.bit_length()
        mask ^= low


class _Graph:
    __slots__ = ("out", "into")

    def __init__(self, out: dict[int, int], into: dict[int, int]) -> None:
        self.out, self.into = out, into

    @classmethod
    def of(cls, edges: dict[int, int]) -> _Graph:
        """The graph on the vertices `edges` names (edges to other vertices are left out)."""
        vertices = 0
        for v in edges:
            vertices |= 1 << (v - 1)
        out, into = {}, dict.fromkeys(edges, 0)
        for v, succ in edges.items():
            succ &= vertices
            out[v], bit = succ, 1 << (v - 1)
            while succ:
                low = succ & -succ
                into[low.bit_length()] |= bit
                succ ^= low
        return cls(out, into)

    def copy(self) -> _Graph:
        return _Graph(dict(self.out), dict(self.into))

    def remove(self, v: int) -> int:
        """Drop v; the mask of its former neighbours. (Bit loops inline: this is the hot path.)"""
        bit, out, into = 1 << (v - 1), self.out, self.into
        succ, pred = out.pop(v) & ~bit, into.pop(v) & ~bit
        keep, mask = ~bit, succ
        while mask:
            low = mask & -mask
            into[low.bit_length()] &= keep
            mask ^= low
        mask = pred
        while mask:
            low = mask & -mask
            out[low.bit_length()] &= keep
            mask ^= low
        return succ | pred

    def add_edges(self, sources: int, targets: int) -> None:
        out, into, mask = self.out, self.into, sources
        while mask:
            low = mask & -mask
            out[low.bit_length()] |= targets
            mask ^= low
        mask = targets
        while mask:
            low = mask & -mask
            into[low.bit_length()] |= sources
            mask ^= low

    def reduce(self, todo: int | None = None) -> int:
        """Apply the reductions until none applies; the vertices forced in, as a mask.

        `todo`: the vertices to look at first (default all). A reduced graph that then
        loses vertices needs only their former neighbours looked at: no other vertex's
        edges changed, and each reduction puts the vertices whose edges it changes back."""
        forced, out, into = 0, self.out, self.into
        if todo is None:
            todo = 0
            for v in out:
                todo |= 1 << (v - 1)
        while todo:
            bit = todo & -todo
            todo ^= bit
            v = bit.bit_length()
            succ = out.get(v)
            if succ is None:
                continue
            pred = into[v]
            if succ & bit:
                forced |= bit
                todo |= self.remove(v)
            elif not succ or not pred:
                todo |= self.remove(v)
            elif not pred & (pred - 1) or not succ & (succ - 1):
                self.remove(v)
                self.add_edges(pred, succ)
                todo |= pred | succ
        return forced


def _fits(graph: _Graph, k: int, todo: int | None = None) -> int | None:
    """A feedback vertex set of at most k vertices (a mask), or None. (graph is changed;
    `todo` as in `_Graph.reduce`.)

    The vertices the reductions force in and the branch's choices make a feedback set of
    the graph as given: a contracted vertex's cycles run through the vertex it went into."""
    forced = graph.reduce(todo)
    k -= forced.bit_count()
    if k < 0:
        return None
    if not graph.out:
        return forced
    within = 0
    for v in graph.out:
        within |= 1 << (v - 1)
    # Without reductions between cycles the packing is a little weaker, and much cheaper.
    if k == 0 or cycle_packing(graph.out, within, enough=k + 1)[0] > k:
        return None
    for v in bits(_shortest_cycle(graph.out, within)):  # one of them is in the set
        rest = graph.copy()
        found = _fits(rest, k - 1, rest.remove(v))
        if found is not None:
            return forced | found | 1 << (v - 1)
    return None


def reduce(edges: dict[int, int]) -> tuple[int, dict[int, int]]:
    """The vertices the reductions force in (a mask), and what is left (the kernel,
    vertex -> out): a minimum feedback set of the kernel with them is one of the graph."""
    left = 0
    for v in edges:
        left |= 1 << (v - 1)
    left = _core(edges, left)  # first, in bulk: vertices with no edge out or none in
    if not left:
        return 0, {}
    graph = _Graph.of({v: succ for v, succ in edges.items() if left >> (v - 1) & 1})
    forced = graph.reduce()
    return forced, graph.out


def _core(edges: dict[int, int], within: int) -> int:
    """`within` less the vertices on no cycle found by peeling, again and again, those with
    no edge out or none in (restricted to what is left)."""
    while True:
        reached = keep = 0
        mask = within
        while mask:  # (bit loops inline: a hot path)
            low = mask & -mask
            mask ^= low
            succ = edges.get(low.bit_length(), 0) & within
            if succ:
                reached |= succ
                keep |= low
        keep &= reached
        if keep == within:
            return within
        within = keep


def kernel_feedback(kernel: dict[int, int]) -> int:
    """A minimum feedback vertex set of a reduced graph (a mask): the union over its strongly
    connected components (a cycle lies in one), each by iterative deepening from its lower
    bound."""
    chosen = 0
    for component in _components(kernel):
        graph = _Graph.of({v: kernel[v] & component for v in bits(component)})
        least = cycle_packing(graph.out, component)[0]
        found = _fits(graph.copy(), least)
        while found is None:
            least += 1
            found = _fits(graph.copy(), least)
        chosen |= found
    return chosen


def min_feedback(edges: dict[int, int], within: int) -> int:
    """A minimum feedback vertex set (a mask) of the graph `edges` restricted to `within`."""
    forced, kernel = reduce({v: edges.get(v, 0) & within for v in bits(within)})
    return forced | kernel_feedback(kernel) if kernel else forced


def component_of(edges: dict[int, int], v: int, within: int) -> int:
    """The strongly connected component of v in `edges` restricted to `within` (a mask):
    what v reaches and what reaches v. A path from u back to v runs only through vertices v
    reaches (v reaches u), so the second search stays inside the first one's answer."""
    forward = _reach(edges, v, within)
    seen, left = 1 << (v - 1), forward & ~(1 << (v - 1))
    grew = True
    while grew:  # backwards, by sweeps over what is left: no reverse graph to build
        grew, mask = False, left
        while mask:
            low = mask & -mask
            mask ^= low
            if edges.get(low.bit_length(), 0) & seen:
                seen |= low
                left ^= low
                grew = True
    return seen


def fits(edges: dict[int, int], within: int, k: int) -> int | None:
    """A feedback vertex set of at most k vertices (a mask) of `edges` restricted to
    `within`, or None when there is none."""
    if k < 0:
        return None
    return _fits(_Graph.of({v: edges.get(v, 0) & within for v in bits(within)}), k)


def _reach(edges: dict[int, int], start: int, within: int) -> int:
    seen, frontier = 0, 1 << (start - 1)
    while frontier:
        seen |= frontier
        nxt = 0
        while frontier:
            low = frontier & -frontier
            nxt |= edges.get(low.bit_length(), 0)
            frontier ^= low
        frontier = nxt & within & ~seen
    return seen


def _components(edges: dict[int, int]) -> list[int]:
    """Strongly connected components with at least two vertices (a reduced graph has no loops)."""
    left = 0
    for v in edges:
        left |= 1 << (v - 1)
    reverse: dict[int, int] = {}
    for v, succ in edges.items():
        for w in bits(succ):
            reverse[w] = reverse.get(w, 0) | 1 << (v - 1)
    result = []
    while left:
        start = (left & -left).bit_length()
        component = _reach(edges, start, left) & _reach(reverse, start, left)
        if component & (component - 1):
            result.append(component)
        left &= ~component
    return result


def cycle_packing(edges: dict[int, int], within: int, enough: float = math.inf) -> tuple[int, int]:
    """Vertex-disjoint cycles of `edges` restricted to `within`, chosen greedily (loops, then
    repeatedly a shortest cycle of what is left): (how many, the union of their vertices).
    Each is a cycle of the graph, so any feedback set has at least that many vertices. The
    search for longer cycles stops once the count reaches `enough`."""
    count = used = 0
    mask = within
    while mask:  # loops (bit loops inline here: a hot path)
        low = mask & -mask
        mask ^= low
        if edges.get(low.bit_length(), 0) & low:
            count += 1
            used |= low
    # Two-cycles, the shortest there are once loops are gone, in one pass over the edges
    # (finding each by a breadth-first search from every vertex is the costly part).
    mask = within & ~used
    while mask:
        low = mask & -mask
        mask ^= low
        if used & low:
            continue
        ends = edges.get(low.bit_length(), 0) & within & ~used & ~low
        while ends:
            end = ends & -ends
            ends ^= end
            if edges.get(end.bit_length(), 0) & low:
                count += 1
                used |= low | end
                break
    least = 3  # no loop or two-cycle is left, and taking cycles out makes none shorter
    while count < enough:
        cycle = _shortest_cycle(edges, within & ~used, least)
        if not cycle:
            return count, used
        count += 1
        used |= cycle
        least = cycle.bit_count()
    return count, used


def _shortest_cycle(edges: dict[int, int], within: int, least: int = 2) -> int:
    """The vertices of a shortest cycle of length >= 2 in `edges` restricted to `within`
    (no loops are left there), or 0: breadth-first layers from each vertex, by masks, over
    the part left once vertices with no edge in or none out are peeled off (on no cycle).
    `least`: no cycle there is shorter, so one that long ends the search."""
    within = _core(edges, within)
    best, best_length = 0, None
    for start in bits(within):
        start_bit = 1 << (start - 1)
        layers, reached = [start_bit], start_bit
        frontier = edges.get(start, 0) & within
        while frontier and (best_length is None or len(layers) + 1 < best_length):
            closing, mask = 0, frontier
            while mask:  # (bit loops inline: a hot path)
                low = mask & -mask
                if edges.get(low.bit_length(), 0) & start_bit:
                    closing = low
                    break
                mask ^= low
            if closing:
                best = start_bit | _back_through(edges, layers[1:], closing)
                best_length = len(layers) + 1
                break
            layers.append(frontier)
            reached |= frontier
            step, mask = 0, frontier
            while mask:
                low = mask & -mask
                step |= edges.get(low.bit_length(), 0)
                mask ^= low
            frontier = step & within & ~reached
        if best_length == least:
            break
    return best


def shortest_path(edges: dict[int, int], sources: int, targets: int, blocked: int) -> int:
    """The vertices of a shortest path in `edges` from a vertex of `sources` to one of
    `targets` avoiding `blocked` (a mask), or 0 when there is none."""
    sources &= ~blocked
    layers: list[int] = []
    reached = frontier = sources
    while frontier:
        hit = frontier & targets
        if hit:
            return _back_through(edges, layers, hit & -hit)
        layers.append(frontier)
        step, mask = 0, frontier
        while mask:
            low = mask & -mask
            step |= edges.get(low.bit_length(), 0)
            mask ^= low
        frontier = step & ~blocked & ~reached
        reached |= frontier
    return 0


def _back_through(edges: dict[int, int], layers: list[int], end: int) -> int:
    """A path's vertices (a mask) ending at `end` (a bit): back through the breadth-first
    `layers` before it, a vertex of each with an edge on to the one after."""
    path = nxt = end
    for layer in reversed(layers):
        for u in bits(layer):
            if edges.get(u, 0) & nxt:
                nxt = 1 << (u - 1)
                path |= nxt
                break
    return path
