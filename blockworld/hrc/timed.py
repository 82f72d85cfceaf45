"""The plan and its schedule chosen together: A* over timed states, least makespan first.

**Schedules as paths.** A schedule is semi-active when no move can start earlier without
moving another: each starts at time 0 or when some move ends (an *epoch*). Every schedule
can be shifted to a semi-active one no longer than it (start each move at the latest end of
its agent's previous move and of the earlier moves it conflicts with), so the least
makespan over semi-active schedules is the least over all. A path of the search builds one
epoch by epoch: at epoch tau an idle agent *starts* a move that touches no location of the
moves in progress, or the search *advances* to the next epoch, the earliest end of a move in
progress (the moves ending then are done; the idle agents that started nothing waited).
Moves in progress touch pairwise disjoint locations, so they commute: the configuration C of
a node is the one after all of them, and a new move is applicable in C exactly when it is
applicable now. The moves of the path ordered by start time are a valid plan (moves that
overlap in time touch no common S(x) entry; `timeline` replays it and checks).

**Node.** (tau, C, the moves in progress with their agents and ends, the moves and operator
moves started so far). The path's history matters no further: everything a completion needs
is there. Goal: C satisfies the goal, nothing in progress, the operators' share met; its
makespan is tau.

**Fewer paths to one node.** Within an epoch, agents start moves in increasing index order
(a set of starts at one epoch is made once, not in every order). Agents of one group of
interchangeable agents (`crew`) start in index order too, and only the lowest idle one may
be next: renaming maps the other orders to it.

**Dominance.** Node A dominates node B when both have the same C and the same moves in
progress by the same groups, A is no later (tau, and every end), A's agents may still start
at least as many moves at its epoch per group, and A's operators are no further behind:
o_A - o_B >= max(0, g_A - g_B) (each move B makes beyond A's could be an operator's). *Any
completion of B is one of A no longer*: its moves, at the same times, are feasible from A
(agents and locations are free no later), and shifting them to A's epochs only makes them
earlier; the share condition keeps it met. A dominated node is dropped, and a node dominated
by a new one is dropped from the open list.

**Order.** Nodes are expanded by the admissible bound f of `bounds`, least first, ties by
the fewest moves still needed, then the latest tau (deepest first, so equal bounds dive to
a plan). Goals are recorded when generated; a node whose f is not below the best plan's
makespan is not kept. When the least f left is no better than the best plan, that plan is
optimal; when time runs out first, that least f (with the best makespan, if lower) is a
proven lower bound on the optimum.
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass
from operator import ge

from ..task.world import Goal, Move, State, World
from .bounds import MakespanBound
from .crew import CANNOT, Crew

MAX_NODES = 3_000_000  # nodes kept (~200 bytes each, plus their states) before the search stops


@dataclass(frozen=True)
class TimedPlan:
    """A plan with its schedule: the moves in the order they start, who makes each, when."""

    moves: tuple[Move, ...]
    agents: tuple[int, ...]  # crew indices
    starts: tuple[int, ...]  # ms
    makespan: int  # ms


@dataclass(frozen=True)
class TimedOutcome:
    """What the search found: a plan better than the incumbent (or None), and the proof."""

    found: TimedPlan | None
    lower_bound: int  # ms: no plan ends sooner
    proven: bool  # lower_bound is the makespan of the best plan (found or the incumbent's)
    expanded: int
    generated: int
    stopped: str  # why the search stopped short of a proof ("" when it did not)


# A move in progress: (agent, end, move, the places of the towers it touches)
_Running = tuple[int, int, Move, int, int]
_Started = tuple[int, Move]  # the agent and the move a node was reached by starting
# A node kept for dominance: tau, the moves in progress (group, move) and their ends, caps,
# at the start of its epoch, moves, operator moves, its index
_Kept = tuple[
    int,
    frozenset[tuple[int, Move]],
    dict[tuple[int, Move], int],
    tuple[int, ...],
    bool,
    int,
    int,
    int,
]


def _bases(world: World, state: State) -> list[int]:
    """The place (location index) at the bottom of each location's tower."""
    entries, n = world.decode(state), world.n
    base = list(range(n + world.m))
    for place in range(n, n + world.m):
        block = entries[place]
        while block:
            base[block - 1] = place
            block = entries[block - 1]
    return base


def _twin_places(world: World, goal: Goal, crew: Crew) -> dict[int, tuple[int, ...]]:
    """Per place, what makes it what it is to the search: the goal's entry for it (and for
    nothing else: an empty place has nothing on it), every agent's time to put each block
    on it, and who can reach it. Two empty places with the same, neither touched by a move in
    progress, are interchangeable: renaming one as the other maps the node and the goal to
    themselves, so a block is offered the first of them only."""
    found = {}
    for place in range(world.n, world.n + world.m):
        found[place] = (
            goal.entries[place],
            *(crew.duration(a, b, place) for a in range(crew.size) for b in range(world.n)),
            *(place in crew.unreachable[a] for a in range(crew.size)),
        )
    return found


class _Search:
    def __init__(
        self, world: World, initial: State, goal: Goal, crew: Crew, bound: MakespanBound
    ) -> None:
        self.world, self.initial, self.goal, self.crew, self.bound = (
            world,
            initial,
            goal,
            crew,
            bound,
        )
        self.best = 1 << 62
        self.best_node = -1
        # node: (tau, state, running, last agent started at tau, moves, operator moves,
        # parent, (agent, move) started to reach it or None)
        self.nodes: list[
            tuple[int, State, tuple[_Running, ...], int, int, int, int, _Started | None]
        ] = []
        self.dead: list[bool] = []
        self.open: list[tuple[int, int, int, int]] = []
        self.seen: dict[State, list[_Kept]] = {}  # the nodes kept, by configuration
        self._moves: dict[State, list[tuple[Move, State, int, int]]] = {}
        self.generated = 0
        self.quickest = [bound.dmin[members[0]] or 0 for members in bound.members]
        self.twins = _twin_places(world, goal, crew)

    def moves(self, state: State) -> list[tuple[Move, State, int, int]]:
        """The state's moves with their children and the two towers each touches."""
        found = self._moves.get(state)
        if found is None:
            base = _bases(self.world, state)
            found = [
                (m, child, base[m[1]], base[m[2]]) for m, child in self.world.successors(state)
            ]
            if len(self._moves) > 200_000:
                self._moves.clear()
            self._moves[state] = found
        return found

    def caps(self, busy: set[int], last: int) -> tuple[int, ...]:
        """Per group, how many of its idle agents may still start a move at this epoch: all
        of them while its lowest idle agent comes after the last one to start, else none."""
        found = []
        for members in self.bound.members:
            idle = [a for a in members if a not in busy]
            found.append(len(idle) if idle and idle[0] > last else 0)
        return tuple(found)

    def dominates(
        self,
        entry: _Kept,
        tau: int,
        ends: dict[tuple[int, Move], int],
        caps: tuple[int, ...],
        moves: int,
        operators: int,
    ) -> bool:
        """Whether the stored node dominates one of the same configuration at tau with
        these moves in progress (group, move -> end), caps, moves and operator moves: it is
        no later, its operators no further behind, and either the same moves are in
        progress, ending no later, with caps as large, or it is at the start of its epoch
        (every idle agent may start) with a subset of them in progress, ending no later."""
        t, held, e, c, fresh, g, o, _ = entry
        if t > tau or (self.crew.share and o - operators < max(0, g - moves)):
            return False
        if len(held) == len(ends):
            return (
                held == ends.keys() and all(e[k] <= ends[k] for k in held) and all(map(ge, c, caps))
            )
        return fresh and held <= ends.keys() and all(e[k] <= ends[k] for k in held)

    def add(
        self,
        tau: int,
        state: State,
        running: tuple[_Running, ...],
        last: int,
        moves: int,
        operators: int,
        parent: int,
        step: _Started | None,
    ) -> None:
        crew = self.crew
        node = (tau, state, running, last, moves, operators, parent, step)
        if step is None:
            known = self.bound.configuration(state)
        else:  # one move from the parent's configuration: its F incrementally
            known = self.bound.configuration(state, self.nodes[parent][1], step[1])
        if known is None:
            return
        if not running and not known.moves:  # every block in position: the goal holds
            if operators >= crew.need(moves):
                if tau < self.best:
                    self.best, self.best_node = tau, len(self.nodes)
                    self.nodes.append(node)
                    self.dead.append(True)  # never expanded: its completions end later
                return
        busy = {r[0] for r in running}
        caps = self.caps(busy, last)
        ends = {(crew.group[a], m): e for a, e, m, _, _ in running}
        held = frozenset(ends)
        stored = self.seen.get(state)
        if stored is not None:
            for entry in stored:
                if self.dominates(entry, tau, ends, caps, moves, operators):
                    return
            mine = (tau, held, ends, caps, last < 0, moves, operators, -1)
            kept = []
            for entry in stored:
                t, h, e, c, _, g, o, index = entry
                if self.dominates(mine, t, e, c, g, o):
                    self.dead[index] = True  # its completions are the new node's, no sooner
                else:
                    kept.append(entry)
            stored[:] = kept
        ready = [tau] * crew.size
        release: dict[int, int] = {}
        for agent, end, _, source, target in running:
            ready[agent] = end
            release[source] = end
            release[target] = end
        if running and 0 in caps:
            # idle agents that may not start now wait for the next epoch: the earliest end
            # of a move in progress, or of one started now by an agent that still may
            soonest = min(r[1] for r in running)
            for g, cap in enumerate(caps):
                if cap:
                    soonest = min(soonest, tau + self.quickest[g])
            for g, cap in enumerate(caps):
                if not cap:
                    for a in self.bound.members[g]:
                        if a not in busy:
                            ready[a] = soonest
        f = self.bound.at(state, tau, ready, moves, operators, release, self.best)
        if f is None or f >= self.best:
            return
        index = len(self.nodes)
        self.nodes.append(node)
        self.dead.append(False)
        if stored is None:
            stored = self.seen[state] = []
        stored.append((tau, held, ends, caps, last < 0, moves, operators, index))
        self.generated += 1
        heapq.heappush(self.open, (f, known.moves, -tau, index))

    def expand(self, index: int) -> None:
        tau, state, running, last, moves, operators, _, _ = self.nodes[index]
        crew = self.crew
        busy = {r[0] for r in running}
        locked = {loc for r in running for loc in r[2]}
        starters = []
        idle_before: dict[int, bool] = {}
        for a in range(crew.size):
            if a in busy:
                continue
            group = crew.group[a]
            first_idle = group not in idle_before
            idle_before[group] = True
            if a > last and first_idle:
                starters.append(a)
        if starters:
            entries = self.world.decode(state)
            offered: set[tuple[int, ...]] = set()
            skip = set()  # empty places interchangeable with an earlier one
            for place, twin in self.twins.items():
                if entries[place] == 0 and place not in locked:
                    if twin in offered:
                        skip.add(place)
                    offered.add(twin)
            for move, child, source, target in self.moves(state):
                if move[0] in locked or move[1] in locked or move[2] in locked:
                    continue
                if move[2] in skip:
                    continue
                for a in starters:
                    d = crew.duration(a, move[0], move[2])
                    if d == CANNOT:
                        continue
                    far = crew.unreachable[a]
                    if far and (source in far or target in far):
                        continue
                    started = tuple(sorted(running + ((a, tau + d, move, source, target),)))
                    self.add(
                        tau,
                        child,
                        started,
                        a,
                        moves + 1,
                        operators + crew.operator[a],
                        index,
                        (a, move),
                    )
        if running:
            soonest = min(r[1] for r in running)
            still = tuple(r for r in running if r[1] > soonest)
            self.add(soonest, state, still, -1, moves, operators, index, None)

    def plan(self) -> TimedPlan | None:
        if self.best_node < 0:
            return None
        steps = []
        index = self.best_node
        while index >= 0:
            tau, _, _, _, _, _, parent, step = self.nodes[index]
            if step is not None:
                steps.append((tau, *step))
            index = parent
        steps.sort(key=lambda s: s[0])  # stable: the path's order within an epoch
        return TimedPlan(
            tuple(m for _, _, m in steps),
            tuple(a for _, a, _ in steps),
            tuple(t for t, _, _ in steps),
            self.best,
        )


def _beam(
    world: World,
    initial: State,
    goal: Goal,
    crew: Crew,
    bound: MakespanBound,
    incumbent: int | None,
    width: int,
    deadline: float | None,
) -> tuple[TimedPlan | None, int]:
    """A plan soon: the search's successors, a layer of the `width` best nodes at a time."""
    run = _Search(world, initial, goal, crew, bound)
    if incumbent is not None:
        run.best = incumbent
    run.add(0, initial, (), -1, 0, 0, -1, None)
    layer = [entry[3] for entry in run.open]
    expanded = 0
    while layer:
        run.open = []
        for index in layer:
            if not run.dead[index]:
                run.dead[index] = True
                run.expand(index)
                expanded += 1
        if deadline is not None and time.monotonic() > deadline:
            break
        layer = [
            entry[3]
            for entry in heapq.nsmallest(width, run.open)
            if not run.dead[entry[3]] and entry[0] < run.best
        ]
    return run.plan(), expanded


def search(
    world: World,
    initial: State,
    goal: Goal,
    crew: Crew,
    *,
    incumbent: int | None = None,
    deadline: float | None = None,
    max_nodes: int = MAX_NODES,
    beam: int = 0,
) -> TimedOutcome:
    """The least-makespan plan and schedule (module docstring), or one better than
    `incumbent` (ms) when given; `deadline` is a time.monotonic() value. `beam`: first a
    beam search of that width for a good plan to prune with."""
    bound = MakespanBound(world, goal, crew)
    dived = None
    if beam:
        dived, _ = _beam(world, initial, goal, crew, bound, incumbent, beam, deadline)
        if dived is not None:
            incumbent = dived.makespan
    run = _Search(world, initial, goal, crew, bound)
    if incumbent is not None:
        run.best = incumbent
    run.add(0, initial, (), -1, 0, 0, -1, None)
    expanded, stopped = 0, ""
    while run.open:
        f, _, _, index = run.open[0]
        if f >= run.best:
            break
        heapq.heappop(run.open)
        if run.dead[index]:
            continue
        if expanded % 256 == 0:
            if deadline is not None and time.monotonic() > deadline:
                heapq.heappush(run.open, (f, 0, 0, index))
                stopped = "time limit"
                break
            if len(run.nodes) > max_nodes:
                heapq.heappush(run.open, (f, 0, 0, index))
                stopped = "node limit"
                break
        run.dead[index] = True  # expanded: a later dominated copy finds it stored
        expanded += 1
        run.expand(index)
    live = [entry[0] for entry in run.open if not run.dead[entry[3]]] if stopped else []
    lower = min([run.best, *live])
    found = run.plan() or dived
    return TimedOutcome(found, lower, lower >= run.best, expanded, run.generated, stopped)
