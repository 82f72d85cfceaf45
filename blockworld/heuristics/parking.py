"""Parking: the deadlock bound, plus one when the first move of every plan that short would
park a block where it cannot wait.

Notation as in `deadlocks`: M the must-move blocks, G the deadlock graph, F = fvs(G), and
for a plan f(b) and l(b) the times of b's first and last moves (b in M). The deadlock bound
is D = |M| + F. A plan of exactly D moves is *tight*.

*A tight plan.* Every plan moves each block of M once plus once more for each block of
M - O (O: the blocks moved exactly once), and M - O meets every cycle of G (the lemma of
`deadlocks`), so |M - O| >= F. In a tight plan all of it is equality: the blocks outside M
never move, the set H = M - O is a minimum feedback vertex set of G, each block of H moves
exactly twice and each of O once.

*Times valid in every plan* (from the lemma's proof: at l(x) the tower under x is
chain(x), final): for x in M,
- (a) y in M now above x: f(y) < f(x) (x must be clear to move);
- (b) y in chain(x), y in M: l(y) < l(x);
- (c) y in M now above a location of chain(x), y not in chain(x): f(y) < l(x).

*Rule.* Suppose (1) no constructive move exists: no clear block x of M whose goal support
t(x) is clear and is a place or a block not in M; and (2) every clear block of M has a goal
support. Then the first move of a tight plan is not the last move of its block: that block
x would land on t(x) for good, so t(x) is clear and, if a block, never moves again: not in
M; that is a constructive move. Nor does a block outside M move. So it is the first of two
moves of a block h of H, clear now, which then *waits* on the location z it lands on (clear
now, z not h's own support) until its second and last move, at l(h). While it waits,
nothing in z's stack (z down to its place, as it is now) can move, and no block can land
on a location of that stack. Call

- NeedL: blocks of M with l(y) < l(h); NeedF (containing NeedL): blocks with f(y) < l(h),
  so y makes a move after the first move of the plan and before l(h). By (b) and (c),
  chain(h) is in NeedL and the blocks above chain(h) in NeedF; for y in NeedL, by (a), (b)
  and (c) at y, chain(y) is in NeedL and the blocks above y and above chain(y) in NeedF;
  for y in NeedF, by (a), the blocks above y are in NeedF; and a y in NeedF known to be in
  O has f(y) = l(y): it is in NeedL. (h itself is left out of both.)
- h must be in some minimum feedback vertex set (fvs(G - h) = F - 1: *essential*).
- y is in O when it is in no minimum feedback vertex set of G (fvs(G - y) = F:
  *inessential*), or when G - h has F - 1 vertex-disjoint cycles (a greedy packing) that
  avoid y: H - h is a feedback set of G - h of F - 1 vertices, so it takes one vertex of
  each of those cycles and none else, not y. (With F = 1, H = {h}: every other block.)

If z's stack holds a block of NeedF (it cannot move while h is on top), or the goal support
t(y) of a block y of NeedL (y cannot land there), h cannot wait on z. So if for every clear
essential h of M and every clear z, one of them holds, no plan is tight, and every plan has
at least D + 1 moves: the bound is D + 1, else D. It dominates `deadlocks`.

*Essential, cheaply* (as in `successors`): with S a minimum set of G and a greedy packing
of disjoint cycles, y in S is essential (S - y breaks G - y); y not in S, with F packed
cycles none through y, is not (those cycles lie in G - y); otherwise it is decided on y's
strong component C: fvs(G - y) = F - |S & C| + fvs(G[C] - y), one `fits` question.

The rule costs a few graph searches, so the lazy A* (`search.lazy`) gets the deadlock value
as a lower bound for each child and pays for the rule only on the children it pops.
tests/test_parking.py checks the bound against exact distances on every reachable state
of small problems.
"""

from __future__ import annotations

from collections.abc import Callable

from ..task.world import Goal, Move, State, World
from .base import HeuristicFn, HeuristicSpec
from .deadlocks import OrderedHeuristic
from .feedback import bits, component_of, cycle_packing, fits
from .positions import PositionAnalysis
from .successors import RankedChildren


class ParkingAnalysis(PositionAnalysis):
    """`PositionAnalysis` with the rule of the module docstring (`waits`, `parking_bound`)."""

    def parking_bound(self, state: State) -> int:
        """The deadlock bound, plus one when the rule holds."""
        value = self.bound(state)
        return value + self.waits(state) if value else 0

    def waits(self, state: State) -> int:
        """1 when no plan of the deadlock bound's length exists by the rule, else 0."""
        n = self.world.n
        entries = state if self.world.typecode == "B" else self.world.decode(state)
        towers = self.towers(state)
        moving = self.must_move(towers)
        clear = [loc for loc, block in enumerate(entries) if not block]
        for x in clear:
            if x < n and moving >> x & 1:
                goal_support = self.target[x + 1]
                if goal_support is None:
                    return 0  # its last move may go anywhere: (2) fails
                if not entries[goal_support] and (
                    goal_support >= n or not moving >> goal_support & 1
                ):
                    return 0  # a constructive move: (1) fails
        cover, out = self.graph(towers, moving)
        chosen = self.minimum_set(out)
        least = chosen.bit_count()
        if not least:
            return 0
        within = 0
        for b in out:
            within |= 1 << (b - 1)
        known: dict[int, bool] = {}
        components: dict[int, int] = {}
        packing: list[tuple[int, int]] = []  # made when first needed

        def essential(block: int) -> bool:
            answer = known.get(block)
            if answer is None:
                bit = 1 << (block - 1)
                if not packing:
                    packing.append(cycle_packing(out, within))
                packed, used = packing[0]
                if chosen & bit:
                    answer = True
                elif packed == least and not used & bit:
                    answer = False
                else:
                    component = components.get(block)
                    if component is None:
                        component = component_of(out, block, within)
                        components.update(dict.fromkeys(bits(component), component))
                    answer = (
                        fits(out, component & ~bit, (chosen & component).bit_count() - 1)
                        is not None
                    )
                known[block] = answer
            return answer

        above = [0] * (n + 1)
        stacks: dict[int, int] = {}  # clear location -> its stack, as locations (bit L)
        for p, tower in enumerate(towers):
            mask = 0
            for block in reversed(tower):
                above[block] = mask & moving
                mask |= 1 << (block - 1)
            stacks[tower[-1] - 1 if tower else n + p] = mask | 1 << (n + p)
        support = self.world.supports(state)
        for x in clear:
            if x >= n or not moving >> x & 1:
                continue
            spots = [stacks[z] for z in clear if z != x and z != support[x + 1]]
            # With h in H, the rest of H is a minimum set of G - h (F - 1 vertices): a block
            # that F - 1 disjoint cycles of G - h avoid is in none of them, so it is in O.
            rest: list[tuple[int, int]] = [] if least > 1 else [(0, 0)]

            def in_o(block: int, h: int = x, rest: list[tuple[int, int]] = rest) -> bool:
                if not rest:
                    rest.append(cycle_packing(out, within & ~(1 << h)))
                packed, used = rest[0]
                return packed == least - 1 and not used >> (block - 1) & 1 or not essential(block)

            if not self._cannot_wait(x + 1, spots, moving, cover, above, in_o) and essential(x + 1):
                return 0  # h, which may be the first to wait, has a spot
        return 1

    def _cannot_wait(
        self,
        h: int,
        spots: list[int],
        moving: int,
        cover: list[int],
        above: list[int],
        in_o: Callable[[int], bool],
    ) -> bool:
        """Does every spot's stack hold a block of NeedF or a goal support of a block of
        NeedL (module docstring)? The sets grow until they do; the blocks of NeedF known to
        be in O (`in_o`, whose test may cost a graph search) join NeedL only when the rest
        has not settled it."""
        chains, target, own = self.chain_blocks, self.target, ~(1 << (h - 1))
        need_l = chains[h] & moving & own
        need_f = (need_l | cover[h] & moving) & own
        todo_l, todo_f, unknown, blocked = need_l, need_f, need_f & ~need_l, 0
        while True:
            while todo_l or todo_f:
                if todo_l:
                    low = todo_l & -todo_l
                    todo_l ^= low
                    y = low.bit_length()
                    goal_support = target[y]
                    if goal_support is not None:
                        blocked |= 1 << goal_support
                    more = chains[y] & moving & own & ~need_l
                    need_l |= more
                    todo_l |= more
                    more = (more | (cover[y] & moving) | above[y]) & own & ~need_f
                else:
                    low = todo_f & -todo_f
                    todo_f ^= low
                    more = above[low.bit_length()] & own & ~need_f
                need_f |= more
                todo_f |= more
                unknown |= more & ~need_l
            blocked |= need_f
            if all(spot & blocked for spot in spots):
                return True
            unknown &= ~need_l
            while unknown:
                low = unknown & -unknown
                unknown ^= low
                if in_o(low.bit_length()):
                    need_l |= low  # in O: its one move is its last
                    todo_l |= low
                    break
            else:
                return False


class ParkingChildren(RankedChildren):
    """The deadlock children (order, incremental values), each value a lower bound: the
    rule's term is added when the lazy A* pops the child."""

    def __init__(self, analysis: ParkingAnalysis, state: State) -> None:
        super().__init__(analysis, state, True)
        self.parking = analysis

    def evaluate(self, move: Move, child: State) -> int:
        value = super().evaluate(move, child)  # the deadlock value (ours answers inexact)
        return value + self.parking.waits(child) if value else 0

    def estimate(self, move: Move, child: State) -> tuple[int, bool]:
        value, exact = super().estimate(move, child)
        return value, exact and not value


def make_parking_bound(world: World, goal: Goal) -> HeuristicFn:
    """The deadlock bound + 1 when no plan that short exists by the rule of the module
    docstring: admissible, and it dominates `deadlocks`."""
    analysis = ParkingAnalysis(world, goal)
    return OrderedHeuristic(analysis.parking_bound, lambda state: ParkingChildren(analysis, state))


PARKING = HeuristicSpec(
    "parking",
    True,
    "deadlocks + 1 when the first move of every plan that "
    "short would park a block where it cannot wait",
    make_parking_bound,
)
