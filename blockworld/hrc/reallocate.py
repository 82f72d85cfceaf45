"""Re-allocation: new agents and times for the steps of a plan under way, when an agent gives a
step up (refuses it) or takes one. Pure: no clock, no I/O; the executive calls it.

**Indices.** Every input and output is indexed by *plan step* (0-based: the plan's i-th move,
`Assembly.actions[i]`, `Allocation.agents[i]`): `planned`, `fixed`, `forbid`, `pin`, and the
result's allocation and `planned`. The executive numbers its steps in *execution order*
instead (`Schedule.steps`, the timeline's entries: step k is the plan step
`steps[k - 1].action.step - 1`); that order decides who waits for whom, so it is the input
`order` (plan steps in the executive's step order). Left out, it is the order of `planned` by
start (ties: plan step), which is the executive's order for a schedule not yet re-allocated;
after a re-allocation the times may be in another order, so the executive passes it. A
re-allocation never changes that order: it changes agents and planned times only.

**Waits** (as `cell.run.schedule` and the executive have them). A step starts when its agent
is free, after every earlier step (in `order`) of the same agent, and after the steps it waits
for: for a sequential allocation (`starts` None) the step before it; for a parallel one the
earlier steps that read or write a common S(x) entry. Those orders keep the plan valid (moves
that share no entry commute, `hrc.makespan`), and a step's towers, hence the cell's reach
rules, do not depend on them. Fixed steps (done or under way) keep their agent and times; no
other step starts before `now_ms`, nor before the end of its agent's fixed steps.

**Who.** A free step may go to the agents the cell lets do it (`Assembly.refusal`) but not to
one that gave it up (`forbid`); a pinned step (`pin`, an agent taking it) goes to that agent.
What the policy does with the other free steps:
  * the rule policies (trial1, trial2, human, robot, alternate, and any other): they keep
    their agents; only a step whose agent may no longer do it changes, to the allowed agent
    that ends it first;
  * `fastest`: its rule again on the free steps (each to its quickest allowed agent; the
    operators' share, as far as it can still be met, by the cheapest switches);
  * `makespan`: the better of that rule-policy answer and greedy earliest-finish list
    scheduling (free steps in `order`, each to the allowed agent that ends it soonest), then
    CP-SAT on the free steps, hinted with it and bounded to about a quarter of a second,
    kept only when it ends sooner.
`min_operator_share` is met when it still can be (an operator's refusal wins over it).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..errors import UsageError
from .actions import Assembly
from .assign import Allocation

STATUS = "reallocated"
TIME_LIMIT = 1.0  # s of wall time for CP-SAT: a guard for a loaded machine
WORK_LIMIT = 0.25  # CP-SAT's deterministic time (about that many seconds here), reproducible
TRIES = 16  # combinations of new agents for the changed steps tried one by one

Times = tuple[tuple[int, int], ...]


@dataclass(frozen=True)
class Reallocation:
    """The new agents (an Allocation of the same policy, status "reallocated"; parallel ones
    carry the new starts) and every step's (start_ms, end_ms), both by plan step."""

    allocation: Allocation
    planned: Times


class NoAgent(UsageError):
    """No agent may do some free step any more: the message says why for each."""


@dataclass(frozen=True)
class _Problem:
    assembly: Assembly
    order: tuple[int, ...]  # plan steps in the executive's order
    waits: tuple[tuple[int, ...], ...]  # by plan step: the plan steps it waits for
    fixed: frozenset[int]
    planned: Times
    kept: tuple[str, ...]  # the current agent by plan step
    choices: Mapping[int, tuple[str, ...]]  # free plan step -> agents it may go to
    busy: Mapping[str, int]  # ms: the end of each agent's fixed steps
    now: int
    share: int  # operator steps to reach (min_operator_share, as far as it can be met)

    @property
    def free(self) -> list[int]:
        return [i for i in self.order if i not in self.fixed]

    def times(self, agents: Sequence[str]) -> Times:
        """Every step as early as its waits and its agent allow, in `order` (fixed: kept)."""
        durations = self.assembly.durations
        found: list[tuple[int, int]] = list(self.planned)
        free_at = dict(self.busy)
        for i in self.order:
            if i in self.fixed:
                continue
            agent = agents[i]
            start = max(self.ready(i, found), free_at.get(agent, 0))
            found[i] = (start, start + durations[i][agent])
            free_at[agent] = found[i][1]
        return tuple(found)

    def ready(self, i: int, found: Sequence[tuple[int, int]]) -> int:
        return max([self.now, *(found[w][1] for w in self.waits[i])])


def _span(times: Times) -> int:
    return max((end for _, end in times), default=0)


def reallocate(
    assembly: Assembly,
    allocation: Allocation,
    planned: Sequence[tuple[int, int]],
    fixed: frozenset[int],
    forbid: frozenset[tuple[int, str]],
    pin: Mapping[int, str],
    now_ms: int,
    *,
    order: Sequence[int] | None = None,
) -> Reallocation:
    """New agents and times for the free steps (module docstring; indices by plan step).

    Raises NoAgent when some free step has no agent left, ValueError for inputs that do not
    fit the plan (a bug of the caller)."""
    problem = _problem(assembly, allocation, planned, fixed, forbid, pin, now_ms, order)
    kept = _keep(problem)
    if allocation.policy == "fastest":
        agents = _fastest(problem)
    elif allocation.policy == "makespan" and allocation.starts is not None:
        agents = min((kept, _greedy(problem)), key=lambda a: _rank(problem, a))
        agents = _improve(problem, agents)
    else:
        agents = kept
    times = problem.times(agents)
    starts = None if allocation.starts is None else tuple(s for s, _ in times)
    return Reallocation(Allocation.of(allocation.policy, assembly, agents, starts, STATUS), times)


def _problem(
    assembly: Assembly,
    allocation: Allocation,
    planned: Sequence[tuple[int, int]],
    fixed: frozenset[int],
    forbid: frozenset[tuple[int, str]],
    pin: Mapping[int, str],
    now: int,
    order: Sequence[int] | None,
) -> _Problem:
    n, team = assembly.n, assembly.cell.agents
    if len(planned) != n:
        raise ValueError(f"planned has {len(planned)} steps, the plan {n}")
    times = tuple((int(s), int(e)) for s, e in planned)
    if order is None:
        order = sorted(range(n), key=lambda i: (times[i][0], i))
    if sorted(order) != list(range(n)):
        raise ValueError("order is not a permutation of the plan's steps")
    unknown = {i for i in [*fixed, *pin, *(i for i, _ in forbid)] if not 0 <= i < n}
    strangers = {a for a in [*pin.values(), *(a for _, a in forbid)] if a not in team}
    if unknown or strangers:
        raise ValueError(f"no such steps {sorted(unknown)} or agents {sorted(strangers)}")
    kept = tuple(allocation.agent(i) for i in range(n))
    touches = [set(a.move) for a in assembly.actions]
    waits: list[tuple[int, ...]] = [()] * n
    for k, i in enumerate(order):
        if allocation.starts is None:
            waits[i] = (order[k - 1],) if k else ()
        else:
            waits[i] = tuple(j for j in order[:k] if touches[i] & touches[j])
    choices = {i: _choices(assembly, i, kept[i], forbid, pin) for i in order if i not in fixed}
    busy: dict[str, int] = {}
    for i in fixed:
        busy[kept[i]] = max(busy.get(kept[i], 0), times[i][1])
    operators = sum(assembly.operator(kept[i]) for i in fixed)
    possible = sum(any(assembly.operator(a) for a in c) for c in choices.values())
    share = min(assembly.min_operator_actions, operators + possible) - operators
    return _Problem(
        assembly, tuple(order), tuple(waits), fixed, times, kept, choices, busy, now, share
    )


def _choices(
    assembly: Assembly,
    i: int,
    agent: str,
    forbid: frozenset[tuple[int, str]],
    pin: Mapping[int, str],
) -> tuple[str, ...]:
    """The agents step i may go to, in the cell file's order; NoAgent when none may."""
    block = assembly.actions[i].block
    if i in pin:
        reason = assembly.refusal(i, pin[i])
        if reason:
            raise NoAgent(f"{assembly.cell.agents[pin[i]].label} may not move {block}: {reason}")
        return (pin[i],)
    found = tuple(
        a for a in assembly.cell.agents if (i, a) not in forbid and assembly.refusal(i, a) is None
    )
    if not found:
        reasons = []
        for a, spec in assembly.cell.agents.items():
            if a != agent:
                reasons.append(assembly.refusal(i, a) or f"{spec.subject} gave it up")
        why = "; ".join(reasons) or "the cell has no other agent"
        raise NoAgent(f"no other agent may move {block}: {why}")
    return found


def _rank(problem: _Problem, agents: Sequence[str]) -> tuple[int, int, int]:
    """The operators' share met first, then the least makespan, then the fewest changes."""
    short = max(0, problem.share - sum(problem.assembly.operator(agents[i]) for i in problem.free))
    changed = sum(agents[i] != problem.kept[i] for i in problem.free)
    return (short, _span(problem.times(agents)), changed)


def _keep(problem: _Problem) -> tuple[str, ...]:
    """The current agents; a step whose agent may no longer do it to another allowed one (each
    combination when there are few such steps, else the one that ends it first)."""
    moved = [i for i in problem.free if problem.kept[i] not in problem.choices[i]]
    options = [problem.choices[i] for i in moved]
    if math.prod(len(o) for o in options) <= TRIES:
        best: tuple[str, ...] | None = None
        for combination in itertools.product(*options):
            agents = list(problem.kept)
            for i, a in zip(moved, combination, strict=True):
                agents[i] = a
            if best is None or _rank(problem, agents) < _rank(problem, best):
                best = tuple(agents)
        assert best is not None
        return best
    return _list_schedule(problem, lambda i: problem.kept[i] in problem.choices[i])


def _greedy(problem: _Problem) -> tuple[str, ...]:
    """Every free step, in order, to the allowed agent that ends it first."""
    return _list_schedule(problem, lambda i: False)


def _list_schedule(problem: _Problem, keep: Callable[[int], bool]) -> tuple[str, ...]:
    """Free steps in order: those `keep` says keep their agent, the others go to the allowed
    agent that ends them first (only operators while the share needs every chance left)."""
    assembly, durations = problem.assembly, problem.assembly.durations
    agents = list(problem.kept)
    found = list(problem.planned)
    free_at = dict(problem.busy)
    need = problem.share
    rest = [any(assembly.operator(a) for a in problem.choices[i]) for i in problem.free]
    position = {a: k for k, a in enumerate(assembly.cell.agents)}
    for k, i in enumerate(problem.free):
        ready = problem.ready(i, found)
        if keep(i):
            options: Sequence[str] = (problem.kept[i],)
        else:
            options = problem.choices[i]
            operators = [a for a in options if assembly.operator(a)]
            if need > 0 and operators and sum(rest[k:]) <= need:
                options = operators
        agent = min(
            options,
            key=lambda a: (max(ready, free_at.get(a, 0)) + durations[i][a], position[a]),
        )
        start = max(ready, free_at.get(agent, 0))
        found[i] = (start, start + durations[i][agent])
        free_at[agent] = found[i][1]
        agents[i] = agent
        need -= assembly.operator(agent)
    return tuple(agents)


def _fastest(problem: _Problem) -> tuple[str, ...]:
    """`fastest`'s rule on the free steps: each to its quickest allowed agent (ties: by name),
    then the cheapest switches to an operator while the share is short."""
    assembly, times = problem.assembly, problem.assembly.durations
    agents = list(problem.kept)
    for i in problem.free:
        agents[i] = min(problem.choices[i], key=lambda a: (times[i][a], a))
    need = problem.share - sum(assembly.operator(agents[i]) for i in problem.free)
    switches = []
    for i in problem.free:
        operators = [a for a in problem.choices[i] if assembly.operator(a)]
        if need > 0 and operators and not assembly.operator(agents[i]):
            best = min(operators, key=lambda a: (times[i][a], a))
            switches.append((times[i][best] - times[i][agents[i]], i, best))
    for _, i, best in sorted(switches)[: max(need, 0)]:
        agents[i] = best
    return tuple(agents)


def _improve(problem: _Problem, agents: tuple[str, ...]) -> tuple[str, ...]:
    """CP-SAT over the free steps' agents and times, hinted with `agents`; the answer only
    when it ends sooner."""
    try:
        found = _solve(problem, agents)
    except ImportError:  # OR-Tools is the hrc extra; without it the list schedule stands
        return agents
    if found is not None and _rank(problem, found) < _rank(problem, agents):
        return found
    return agents


def _solve(problem: _Problem, hint: tuple[str, ...]) -> tuple[str, ...] | None:
    """The least makespan over the free steps' agents, the waits and each agent's order kept
    (the fixed steps are bounds: their ends, and the ends of their agents' work)."""
    from ortools.sat.python import cp_model

    from .makespan import agent_intervals, one_worker

    free = problem.free
    if not free:
        return None
    assembly = problem.assembly
    hinted = problem.times(hint)
    horizon = _span(hinted)  # nothing worse than the hint is of use
    model = cp_model.CpModel()
    start: list[Any] = [None] * assembly.n
    end: list[Any] = [None] * assembly.n
    for i in free:
        start[i] = model.new_int_var(problem.now, horizon, f"s{i}")
        end[i] = model.new_int_var(problem.now, horizon, f"e{i}")
    choices = {i: list(problem.choices[i]) for i in free}
    does_list, _ = agent_intervals(model, assembly, choices, start, end)
    does = dict(zip(free, does_list, strict=True))
    position = {i: k for k, i in enumerate(free)}
    after = [0] * len(free)  # bit k: free step k is (transitively) waited for
    for k, i in enumerate(free):
        for w in problem.waits[i]:
            if w in problem.fixed:
                model.add(start[i] >= problem.planned[w][1])
            else:
                model.add(start[i] >= end[w])
                after[k] |= after[position[w]] | 1 << position[w]
        for a, present in does[i].items():
            if a in problem.busy:
                model.add(start[i] >= problem.busy[a]).only_enforce_if(present)
    for k, i in enumerate(free):  # an agent's steps in order (the waits order some already)
        for j in free[:k]:
            if after[k] >> position[j] & 1:
                continue
            for a in set(does[i]) & set(does[j]):
                model.add(start[i] >= end[j]).only_enforce_if([does[i][a], does[j][a]])
    if problem.share > 0:
        model.add(
            sum(v for i in free for a, v in does[i].items() if assembly.operator(a))
            >= problem.share
        )
    makespan = model.new_int_var(0, horizon, "makespan")
    for i in free:
        model.add(makespan >= end[i])
    for i in free:
        model.add_hint(start[i], hinted[i][0])
        for a, present in does[i].items():
            model.add_hint(present, a == hint[i])
    model.minimize(makespan)
    solver = one_worker(TIME_LIMIT, WORK_LIMIT)
    if solver.solve(model) not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return None
    agents = list(hint)
    for i in free:
        agents[i] = next(a for a, v in does[i].items() if solver.value(v))
    return tuple(agents)
