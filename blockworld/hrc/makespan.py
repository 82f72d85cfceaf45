"""The makespan policy: operator and robot in parallel, the moves reordered, as early as possible.

Which orders keep the plan valid? In the S(x) model a move (x, y, z) reads and writes the
entries of three locations: x (must be free), y (x leaves it) and z (x arrives; must be
free). Model each location as a unary resource occupied by
  * every *visit* of a block on it, from the start of the move that brings the block to the
    end of the move that takes it away (from time 0 for the initial occupant, to the end for
    the final one), and
  * every move of the location itself, when it is a block (it must be free then);
and keep each block's own moves in their plan order (it must be where its next move takes it
from). A schedule is a valid plan exactly when no resource holds two of these at once: then
every move finds x on y, x free and z free, and two moves that overlap in time touch no common
location, so they commute and any serialisation of the schedule is a valid plan. This allows
every reordering of the plan's moves except ones that change the order of one block's own
moves (only possible when a block visits a location twice).

Cell constraints: an agent that cannot handle a block is excluded from its moves; when an
agent cannot reach some place, each move keeps the towers it touches in the plan's order (the
moves of the blocks it takes from and puts on stay on the same side of it), so the towers an
action touches do not depend on the order. `one_agent_per_tower` needs no constraint: two
moves on one tower at once would share its top location, which the resources already forbid
(the timeline checks it all the same).

Agents: any number (the cell's `agents`); each move goes to exactly one agent allowed to do
it, each agent's moves do not overlap, and the operators do at least `min_operator_share` of
the moves.

Solver: OR-Tools CP-SAT, one worker (reproducible), optimal makespan first, then the least
total work at that makespan. It proves optimality quickly for plans up to a few dozen moves;
when the time limit stops it first, the best schedule found is used and reported as not
proven optimal; if it found none, the greedy schedule below is used (plan order, each move to
the agent that finishes it first, as early as the resources allow).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

from ..errors import UsageError
from .actions import Assembly

TIME_LIMIT = 10.0  # seconds per CP-SAT solve


@dataclass(frozen=True)
class MakespanSolution:
    """CP-SAT's (or the greedy fallback's) answer: agents and start times by plan index."""

    agents: tuple[str, ...]  # by plan index
    starts: tuple[int, ...]  # milliseconds, by plan index
    status: str  # "optimal", "feasible (time limit)", "greedy"


def _structure(
    assembly: Assembly,
) -> tuple[
    dict[int, list[tuple[int | None, int | None]]], dict[int, list[int]], dict[int, list[int]]
]:
    """Per block its moves in plan order; per location its visits [arrival, departure]."""
    entries = assembly.world.decode(assembly.task.vectors()[1])
    # the move that brought each location's block, None: there from the start, or "empty"
    arrival: dict[int, Any] = {
        loc: (None if entries[loc] else "empty") for loc in range(len(entries))
    }
    visits: dict[int, list[tuple[int | None, int | None]]] = {loc: [] for loc in arrival}
    own: dict[int, list[int]] = {loc: [] for loc in arrival}
    for i, action in enumerate(assembly.actions):
        x, y, z = action.move
        own[x].append(i)
        visits[y].append((arrival[y], i))  # the block leaving y: its visit ends with move i
        arrival[y] = "empty"
        arrival[z] = i
    for loc, start in arrival.items():
        if start != "empty":
            visits[loc].append((start, None))  # occupied until the end
    chains = {x: moves for x, moves in own.items() if len(moves) > 1}
    return visits, own, chains


def _frozen_towers(assembly: Assembly) -> list[tuple[int, int]]:
    """(before, after) pairs keeping each move's supports where the plan has them."""
    pairs = []
    moves_of: dict[int, list[int]] = {}
    for i, action in enumerate(assembly.actions):
        moves_of.setdefault(action.move[0], []).append(i)
    for i, action in enumerate(assembly.actions):
        for loc in action.move[1:]:
            for j in moves_of.get(loc, []):
                pairs.append((j, i) if j < i else (i, j))
    return pairs


def _choices(assembly: Assembly) -> list[list[str]]:
    """The agents allowed to do each move; the explanation when no agent may."""
    result = []
    for i in range(assembly.n):
        agents = [a for a in assembly.cell.agents if assembly.refusal(i, a) is None]
        if not agents:
            assembly.allowed(i)  # raises the explanation
        result.append(agents)
    return result


def _check_share(assembly: Assembly, choices: list[list[str]]) -> None:
    possible = sum(any(assembly.operator(a) for a in c) for c in choices)
    if assembly.min_operator_actions > possible:
        raise UsageError(
            f"the cell asks the operator to do at least {assembly.min_operator_actions} "
            f"of the {assembly.n} actions (min_operator_share "
            f"{assembly.cell.min_operator_share:g}), but the operator may do fewer"
        )


def greedy(assembly: Assembly) -> MakespanSolution:
    """Plan order; each move to the allowed agent that ends it first; starts as early as
    possible."""
    choices = _choices(assembly)
    _check_share(assembly, choices)
    touches = [set(a.move) for a in assembly.actions]
    need = assembly.min_operator_actions
    free_at = dict.fromkeys(assembly.cell.agents, 0)
    ends: list[int] = []
    agents, starts = [], []
    for i in range(assembly.n):
        ready = max([ends[j] for j in range(i) if touches[i] & touches[j]], default=0)
        options = choices[i]
        operators = [a for a in options if assembly.operator(a)]
        left = sum(any(assembly.operator(a) for a in c) for c in choices[i:])
        if need > 0 and operators and left <= need:
            options = operators
        agent = min(options, key=lambda a: (max(ready, free_at[a]) + assembly.durations[i][a], a))
        start = max(ready, free_at[agent])
        free_at[agent] = start + assembly.durations[i][agent]
        ends.append(free_at[agent])
        agents.append(agent)
        starts.append(start)
        need -= assembly.operator(agent)
    return MakespanSolution(tuple(agents), tuple(starts), "greedy")


def agent_intervals(
    model: Any, assembly: Assembly, choices: dict[int, list[str]], start: list[Any], end: list[Any]
) -> tuple[list[dict[str, Any]], list[Any]]:
    """Per move i of `choices` (index -> its allowed agents): does[i][agent], true for the
    agent that makes it, and its interval start[i]..end[i] with that agent's duration; each
    agent's moves do not overlap. `start` and `end` are indexed like the plan (the moves
    not in `choices` have no entry in the results' places)."""
    from ortools.sat.python import cp_model

    durations = assembly.durations
    does: list[dict[str, Any]] = []  # in the order of `choices`
    span: list[Any] = []
    lanes: dict[str, list[Any]] = {a: [] for a in assembly.cell.agents}
    for i, choice in choices.items():
        does.append({a: model.new_bool_var(f"{a}{i}") for a in choice})
        model.add_exactly_one(does[-1].values())
        times = sorted({durations[i][a] for a in choice})
        size = model.new_int_var_from_domain(cp_model.Domain.from_values(times), f"d{i}")
        model.add(size == sum(durations[i][a] * does[-1][a] for a in choice))
        span.append(model.new_interval_var(start[i], size, end[i], f"move{i}"))
        for agent, present in does[-1].items():
            lanes[agent].append(
                model.new_optional_fixed_size_interval_var(
                    start[i], durations[i][agent], present, f"{agent}{i}"
                )
            )
    for lane in lanes.values():
        model.add_no_overlap(lane)
    return does, span


def one_worker(time_limit: float, deterministic: float | None = None) -> Any:
    """A CP-SAT solver that gives the same answer on every run: one worker, a fixed seed;
    `deterministic`, when given, bounds its work in CP-SAT's deterministic time too."""
    from ortools.sat.python import cp_model

    solver = cp_model.CpSolver()
    solver.parameters.num_workers = 1
    solver.parameters.random_seed = 1  # CP-SAT's default, said out loud
    solver.parameters.max_time_in_seconds = time_limit
    if deterministic is not None:
        solver.parameters.max_deterministic_time = deterministic
    return solver


def optimise(assembly: Assembly, time_limit: float = TIME_LIMIT) -> MakespanSolution:
    """The least makespan over agents and valid orders (see the module docstring)."""
    from ortools.sat.python import cp_model

    start_hint = greedy(assembly)
    n, durations = assembly.n, assembly.durations
    if n == 0:
        return MakespanSolution((), (), "optimal")
    choices = _choices(assembly)
    horizon = sum(max(d[a] for a in c) for d, c in zip(durations, choices, strict=True))
    model = cp_model.CpModel()
    start = [model.new_int_var(0, horizon, f"s{i}") for i in range(n)]
    end = [model.new_int_var(0, horizon, f"e{i}") for i in range(n)]
    does, span = agent_intervals(model, assembly, dict(enumerate(choices)), start, end)
    visits, own, chains = _structure(assembly)
    for moves in chains.values():
        for before, after in itertools.pairwise(moves):
            model.add(start[after] >= end[before])
    for loc, stays in visits.items():
        intervals = [span[i] for i in own[loc]]
        for arrive, leave in stays:
            begin = 0 if arrive is None else start[arrive]
            finish = horizon if leave is None else end[leave]
            length = model.new_int_var(0, horizon, f"stay{loc}_{arrive}_{leave}")
            intervals.append(
                model.new_interval_var(begin, length, finish, f"visit{loc}_{arrive}_{leave}")
            )
        if len(intervals) > 1:
            model.add_no_overlap(intervals)
    if assembly.has_reach_limits:
        for before, after in _frozen_towers(assembly):
            model.add(start[after] >= end[before])
    _check_share(assembly, choices)
    if assembly.min_operator_actions:
        model.add(
            sum(v for d in does for a, v in d.items() if assembly.operator(a))
            >= assembly.min_operator_actions
        )
    makespan = model.new_int_var(0, horizon, "makespan")
    model.add_max_equality(makespan, end)

    def hint(starts: list[int], agents: list[str]) -> None:
        model.clear_hints()
        for i in range(n):
            model.add_hint(start[i], starts[i])
            for agent, present in does[i].items():
                model.add_hint(present, agent == agents[i])

    hint(list(start_hint.starts), list(start_hint.agents))
    solver = one_worker(time_limit)
    model.minimize(makespan)
    status = solver.solve(model)
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return start_hint
    proven = status == cp_model.OPTIMAL

    def chosen() -> list[str]:
        return [next(a for a, v in d.items() if solver.value(v)) for d in does]

    if proven:  # second pass: the least total work among the optimal schedules
        best = solver.value(makespan)
        hint([solver.value(s) for s in start], chosen())
        model.add(makespan <= best)
        model.minimize(sum(end[i] - start[i] for i in range(n)))
        again = solver.solve(model)
        if again not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            raise AssertionError("CP-SAT lost the schedule it had just found")
    return MakespanSolution(
        tuple(chosen()),
        tuple(solver.value(s) for s in start),
        "optimal" if proven else "feasible (time limit)",
    )
