"""Lower bounds on the makespan of every way to finish the assembly from a timed state.

A timed state (`timed`) is a configuration C at time tau, some moves still in progress, each
agent a free from ready[a] on (tau when idle), g moves started of which o by operators. Every
move still to come starts at tau or later. The bound is the largest of seven; each holds for
every completion, however many moves it makes, so it is admissible for the search, and at
the initial state it is a lower bound on the optimal makespan over all plans.

**Moves still needed** (`heuristics.deadlocks`). Let M be the blocks of C not in position and
F the size of a minimum feedback vertex set of C's deadlock graph. Every completion moves
each block of M, and at least F of them twice, so it makes at least J = |M| + F moves:
for each b in M a *last* move that puts b on its goal support t(b) for good, and at least F
other moves. When the goal fixes t(b) and the blocks below it down to a place (b's *goal
tower*), b's last move lands on that tower: t(b) never moves once b is on it, nor anything
under t(b), so the tower under t(b) is already the final one. d_a(b) is agent a's time for
b's last move (onto t(b); the least over targets when the goal leaves t(b) open), undefined
when a cannot handle b or cannot reach b's goal tower; dmin_a is a's least time for any move.

1. **In progress**: the moves in progress end at their agents' ready times.

2. **Agents' load.** Let P_a(k) be the sum of the k smallest of the list L_a = F copies of
   dmin_a and d_a(b) for b in M. Then makespan >= the J-th smallest value of
   {ready[a] + P_a(k) : a, 1 <= k <= |L_a|}. *Proof.* Say a makes f_a last moves and o_a
   other moves; it ends no earlier than ready[a] + (its last moves' d_a) + o_a * dmin_a >=
   ready[a] + P_a(k_a) with k_a = f_a + min(o_a, F), since its last moves are distinct
   entries of L_a and min(o_a, F) copies of dmin_a are there too. Sum_a k_a >= |M| +
   min(sum_a o_a, F) >= J. P_a increases, so the values ready[a] + P_a(k), k <= k_a, are all
   at most the makespan: J values of the set are.

3. **Operators' share.** A completion makes at least g + J moves and the operators must do
   need(n) of n moves, need increasing: at least H = need(g + J) - o more operator moves,
   each at least dmin_a long. Makespan >= the H-th smallest of {ready[a] + k * dmin_a : a an
   operator, k >= 1}, by the argument of 2.

4. **Towers.** A move touches two towers, the ones its block leaves and lands on (never the
   same: the block is the top of the first and lands on the top of the second), and two
   moves that touch one tower never overlap in time: the top of a tower is a location both
   would read or write (one takes the top block x while the other puts a block on x, or on
   the block under x, which is not free until x has left, or takes x too). So the moves
   touching tower p run one after another, and none starts before the move in progress on
   p ends (release(p)). Each b in M leaves the tower it stands in now with its first move
   and lands on its goal tower with its last (one move when it moves once, touching both).
   Makespan >= max over p of max(tau, release(p)) + the sum of those moves' least times
   (over agents) on p.

5. **Chains.** A block moves only when free, so the first moves of the blocks of M in one
   tower run from the top down, one after another: the first move of b starts no earlier
   than tau + est(b), est(b) the least times of the blocks above it added up. b's last move
   starts after the last move of t(b) (when t(b) is in M: both touch t(b), and t(b) cannot
   move once b is on it) and after the first move of the block now on t(b) (t(b) must be
   free). So fin(b) = max(est(b), fin(t(b)), est(c) + first(c) for c on t(b)) + least d(b),
   taken along the goal towers from the bottom up, and makespan >= tau + max fin(b).

6. **Room.** Moves that overlap in time touch pairwise distinct towers (4), two each, and
   there are at most m towers (one on each of the m places), so at most s = min(agents,
   floor(m / 2)) moves run at once. From tau on the moves take at least W + R in all: W =
   the least times of the J moves still to come (each block of M's last move at least its
   least d(b), the F others at least the least time of any move), R = the time left of the
   moves in progress. So makespan >= tau + ceil((W + R) / s).

7. **Lanes.** The moves from tau on (those in progress from tau) are intervals of which at
   most s overlap at any moment (6). Intervals are an interval graph, whose chromatic number
   is its largest clique: they split into s *lanes*, each a sequence of moves none of which
   overlap. Two moves in progress overlap (both run at tau), so each lane holds at most one,
   first; the lanes are free from r_1..r_s on: the ends of the moves in progress, tau for the
   others. A lane is a machine any agent may work on, so the argument of 2 holds with the
   lanes for agents and every move at its least time: with Q(k) the sum of the k smallest of
   F copies of the quickest move's time and the least d(b) for b in M, makespan >= the J-th
   smallest of {r_i + Q(k) : 1 <= i <= s, k >= 1}. It adds to 6 what 6 averages away (a lane
   makes whole moves: five moves of 3 s on two lanes take 9 s, not 7.5), and it adds nothing
   to 2 when s is the number of agents (each agent is a lane, its times no less), so it is
   worked out only when there are fewer lanes than agents.

Everything that depends on C alone (M, F, the sorted lists, the tower sums, the chains, W) is
worked out once per configuration and kept. When C is reached by one move from a known
configuration, F is worked out from the parent's deadlock graph for the one block that moved
(`heuristics.successors`, the lazy A*'s incremental values: the same number, far cheaper on
large problems, where the feedback sets took most of the time).
"""

from __future__ import annotations

from bisect import bisect_left
from dataclasses import dataclass

from ..heuristics.positions import PositionAnalysis
from ..heuristics.successors import RankedChildren
from ..task.world import Goal, Move, State, World
from .crew import CANNOT, Crew


@dataclass(frozen=True)
class Configuration:
    """What the bound knows of one configuration (times relative to its tau)."""

    moves: int  # J: moves every completion still makes
    prefixes: tuple[tuple[int, ...], ...]  # per agent group: P_a(1..), at most J long
    load: dict[int, int]  # place -> least time of the moves that must touch its tower
    busiest: int  # the largest of those
    chain: int  # max fin(b), relative
    work: int  # W of bound 6: the least total time of the J moves
    lanes: tuple[int, ...]  # Q(1..J) of bound 7


class MakespanBound:
    """The bound of the module docstring for one world, goal and crew."""

    def __init__(self, world: World, goal: Goal, crew: Crew) -> None:
        self.world, self.crew = world, crew
        self.analysis = analysis = PositionAnalysis(world, goal)
        n, agents = world.n, crew.size
        self.goal_tower: list[int | None] = [None] * (n + 1)  # place under b's goal tower
        for block in range(1, n + 1):
            at, steps = analysis.target[block], 0
            while at is not None and world.is_block(at) and steps <= n:
                at, steps = analysis.target[at + 1], steps + 1
            self.goal_tower[block] = at if at is not None and steps <= n else None
        locations = range(n + world.m)
        # per agent and block number: its least time for any move, and for the last move
        self.any_time: list[list[int | None]] = []
        self.last_time: list[list[int | None]] = []
        for a in range(agents):
            anyone: list[int | None] = [None] * (n + 1)
            last: list[int | None] = [None] * (n + 1)
            for block in range(1, n + 1):
                times = [crew.duration(a, block - 1, t) for t in locations if t != block - 1]
                times = [t for t in times if t != CANNOT]
                if not times:
                    continue
                anyone[block] = min(times)
                target, tower = analysis.target[block], self.goal_tower[block]
                if target is None:
                    last[block] = min(times)
                elif tower is None or tower not in crew.unreachable[a]:
                    d = crew.duration(a, block - 1, target)
                    last[block] = None if d == CANNOT else d
            self.any_time.append(anyone)
            self.last_time.append(last)
        self.least_move = [_least(self.any_time, b) for b in range(n + 1)]
        self.least_last = [_least(self.last_time, b) for b in range(n + 1)]
        self.quickest = min((t for t in self.least_move if t is not None), default=0)
        self.dmin = [min((t for t in row if t is not None), default=None) for row in self.any_time]
        self.members = [
            [a for a in range(agents) if crew.group[a] == g] for g in range(max(crew.group) + 1)
        ]
        self._known: dict[State, Configuration | None] = {}
        self._children: tuple[State, RankedChildren] | None = None  # the last parent's

    def configuration(
        self, state: State, parent: State | None = None, move: Move | None = None
    ) -> Configuration | None:
        """The state's part of the bound; None when no completion exists (a block of M
        that no agent may move, or whose last move no agent may make). `parent`, `move`:
        a configuration `move` leads from to `state`, for the incremental F."""
        if state in self._known:
            return self._known[state]
        needed = None
        if parent is not None and move is not None:
            children = self._children
            if children is None or children[0] != parent:
                children = self._children = (parent, RankedChildren(self.analysis, parent, True))
            needed = children[1].evaluate(move, state)  # |M| + F
        found = self._configuration(state, needed)
        if len(self._known) > 200_000:
            self._known.clear()  # bound memory: the values are cheap to work out again
        self._known[state] = found
        return found

    def _configuration(self, state: State, needed: int | None) -> Configuration | None:
        analysis, world, n = self.analysis, self.world, self.world.n
        towers = analysis.towers(state)
        moving = analysis.must_move(towers)
        if not moving:
            return Configuration(0, tuple(() for _ in self.members), {}, 0, 0, 0, ())
        if needed is None:
            extra = analysis.minimum(analysis.graph(towers, moving)[1])
        else:
            extra = needed - moving.bit_count()
        must = [b for b in range(1, n + 1) if moving >> (b - 1) & 1]
        if any(self.least_move[b] is None or self.least_last[b] is None for b in must):
            return None
        needed = len(must) + extra
        prefixes = []
        for agents in self.members:
            a = agents[0]
            dmin = self.dmin[a]
            times = [] if dmin is None else [dmin] * extra
            times += sorted(t for b in must if (t := self.last_time[a][b]) is not None)
            total, prefix = 0, []
            for t in times[:needed]:
                total += t
                prefix.append(total)
            prefixes.append(tuple(prefix))
        # est(b) from the top of each tower down; the tower sums of 4
        est: dict[int, int] = {}
        load: dict[int, int] = {}
        for place, tower in enumerate(towers):
            above = 0
            for block in reversed(tower):
                if not moving >> (block - 1) & 1:
                    break  # the blocks not in position are the top of a tower
                est[block] = above
                first = self.least_move[block]
                assert first is not None
                above += first
                load[n + place] = load.get(n + place, 0) + first
        chain = max(est[b] + (self.least_move[b] or 0) for b in must)
        entries = world.decode(state)
        fin: dict[int, int] = {}
        for block in analysis.goal_order:
            if block not in est:
                continue
            start, target = est[block], analysis.target[block]
            if target is not None:
                if world.is_block(target) and target + 1 in fin:
                    start = max(start, fin[target + 1])
                on = entries[target]
                if on and on != block and on in est:
                    start = max(start, est[on] + (self.least_move[on] or 0))
            last = self.least_last[block]
            assert last is not None
            fin[block] = start + last
            chain = max(chain, fin[block])
            home = self.goal_tower[block]
            if home is not None:
                load[home] = load.get(home, 0) + last
        least = sorted([self.quickest] * extra + [self.least_last[b] or 0 for b in must])
        lanes, total = [], 0
        for t in least:
            total += t
            lanes.append(total)
        work = total  # every needed move at its least time
        return Configuration(
            needed, tuple(prefixes), load, max(load.values()), chain, work, tuple(lanes)
        )

    def at(
        self,
        state: State,
        tau: int,
        ready: list[int],
        moves: int,
        operator_moves: int,
        release: dict[int, int] | None = None,
        cutoff: int | None = None,
    ) -> int | None:
        """The bound (ms, absolute) at a timed state; None when it cannot be finished.
        `release`: place -> when the move in progress on its tower ends (after tau).
        `cutoff`: a value the caller needs the bound only to reach (a plan that ends then
        is known): once a part reaches it, the rest is not worked out."""
        known = self.configuration(state)
        if known is None:
            return None
        best = max(max(ready), tau + known.chain, tau + known.busiest)
        if release:
            for place, end in release.items():
                total = known.load.get(place)
                if total is not None and end + total > best:
                    best = end + total
        if cutoff is not None and best >= cutoff:
            return best
        needed = known.moves
        slots = min(self.crew.size, self.world.m // 2)  # bound 6
        if slots:
            # each move in progress holds two towers: its time left, counted once
            busy = sum(end - tau for end in release.values()) // 2 if release else 0
            best = max(best, tau + -(-(known.work + busy) // slots))
            if slots < self.crew.size and needed:  # bound 7
                # two places per move in progress, both at its end: every other value
                ends = sorted(release.values())[::2] if release else []
                free = [*ends[:slots], *[tau] * (slots - len(ends))]
                best = _smallest(needed, [(r, known.lanes) for r in free], best)
            if cutoff is not None and best >= cutoff:
                return best
        if needed:
            sequences = [
                (ready[a], prefix)
                for agents, prefix in zip(self.members, known.prefixes, strict=True)
                for a in agents
            ]
            if sum(len(prefix) for _, prefix in sequences) < needed:
                return None
            best = _smallest(needed, sequences, best)
        crew = self.crew
        if crew.share:
            short = crew.need(moves + needed) - operator_moves
            if short > 0:
                values = []
                for a in range(crew.size):
                    dmin = self.dmin[a]
                    if crew.operator[a] and dmin is not None:
                        values += [ready[a] + k * dmin for k in range(1, short + 1)]
                if len(values) < short:
                    return None
                values.sort()
                best = max(best, values[short - 1])
        return best


def _smallest(k: int, sequences: list[tuple[int, tuple[int, ...]]], best: int) -> int:
    """max(best, the k-th smallest of {r + p : (r, prefix) in sequences, p in prefix}), at
    least k values given. Most nodes' k-th value is below best: counting the values below it
    (prefixes increase: bisect) says so without listing them."""
    below = 0
    for r, prefix in sequences:
        below += bisect_left(prefix, best - r)
    if below >= k:
        return best
    values = sorted(r + p for r, prefix in sequences for p in prefix)
    return max(best, values[k - 1])


def _least(rows: list[list[int | None]], block: int) -> int | None:
    times = [t for row in rows if (t := row[block]) is not None]
    return min(times) if times else None
