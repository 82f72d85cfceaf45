"""Discrete-event execution of an assigned plan: the digital twin's timeline.

Actions run in order of their start times (one after another when the assignment gives no
times). Two actions depend on each other when they read or write a common S(x) entry (the
moved block, where it comes from, where it goes): the later one must not start before the
earlier one ends. The checks: no agent does two things at once; no action starts before the
actions it depends on have ended; every intermediate state is physical; the executed order is
a valid plan for the independent validator; the cell's constraints hold.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import BwplanError
from ..task.plan import Plan, validate_task
from ..task.world import State, World
from .actions import Assembly, AssemblyAction, base
from .assign import Allocation


class TimelineError(BwplanError):
    """A schedule broke an invariant: a bug in the policy that made it."""


@dataclass(frozen=True)
class ScheduledAction:
    index: int  # plan index (0-based) of the action
    action: AssemblyAction
    agent: str
    start: int  # ms
    end: int  # ms
    B: tuple[int, ...]  # the paper's vectors after the action
    P: tuple[int, ...]
    towers: frozenset[int]  # places whose towers the action touched


@dataclass(frozen=True)
class Timeline:
    policy: str
    entries: tuple[ScheduledAction, ...]  # in execution order
    total: int  # ms, sum of the durations (sequential execution)
    makespan: int  # ms, end of the last action as scheduled
    expected_total: float  # ms, with drops and mistakes
    expected_makespan: float  # ms, the same order re-timed with expected durations
    violations: tuple[str, ...]

    def check(self) -> Timeline:
        if self.violations:
            raise TimelineError(
                f"schedule of policy '{self.policy}' is invalid: " + "; ".join(self.violations)
            )
        return self


def _physical(world: World, state: State) -> str | None:
    entries = world.decode(state)
    on = [block for block in entries if block]
    if sorted(on) != list(range(1, world.n + 1)):
        return "some block is not on exactly one support"
    support = world.supports(state)
    for block in range(1, world.n + 1):
        location, steps = support[block], 0
        while world.is_block(location):
            location, steps = support[location + 1], steps + 1
            if steps > world.n:
                return f"{world.blocks[block - 1]} stands in a cycle"
    return None


def _inapplicable(world: World, state: State, action: AssemblyAction) -> str | None:
    entries = world.decode(state)
    x, y, z = action.move
    if entries[y] != x + 1:
        return f"{action.block} is not on {action.source}"
    for location in (x, z):
        if entries[location]:
            return f"{world.locations[location]} is not free"
    return None


def _early_starts(
    order: list[int], agents: list[str], durations: list[float], touches: list[set[int]]
) -> list[float]:
    """Each action as early as its agent and its dependencies allow, keeping `order`."""
    start = [0.0] * len(order)
    end = [0.0] * len(order)
    free: dict[str, float] = {}
    for k, i in enumerate(order):
        ready = max([end[j] for j in order[:k] if touches[i] & touches[j]], default=0.0)
        start[i] = max(ready, free.get(agents[i], 0.0))
        end[i] = free[agents[i]] = start[i] + durations[i]
    return start


def execute(assembly: Assembly, assignment: Allocation) -> Timeline:
    world, actions, n = assembly.world, assembly.actions, assembly.n
    agents = [assignment.agent(i) for i in range(n)]
    durations = [assembly.durations[i][agents[i]] for i in range(n)]
    touches = [set(a.move) for a in actions]
    if assignment.starts is None:
        order = list(range(n))
        starts = [sum(durations[:i]) for i in range(n)]
    else:
        starts = list(assignment.starts)
        order = sorted(range(n), key=lambda i: (starts[i], i))
    violations: list[str] = []
    entries: list[ScheduledAction] = []
    state = assembly.task.vectors()[1]
    for i in order:
        action = actions[i]
        blocked = _inapplicable(world, state, action)
        if blocked:  # the states after it would mean nothing
            violations.append(f"step {action.step} {action.notation} cannot run: {blocked}")
            break
        touched = frozenset(base(world, state, loc) for loc in action.move[1:])
        reason = assembly.refusal(i, agents[i], touched)
        if reason:
            violations.append(f"step {action.step}: {reason}")
        state = world.apply(state, action.move)
        broken = _physical(world, state)
        if broken:
            violations.append(f"after step {action.step}: {broken}")
        b, p = world.vectors(state)
        entries.append(
            ScheduledAction(
                i,
                action,
                agents[i],
                starts[i],
                starts[i] + durations[i],
                tuple(int(v) for v in b),
                tuple(int(v) for v in p),
                touched,
            )
        )
    violations += _overlaps(assembly, entries, touches)
    if sum(assembly.operator(agent) for agent in agents) < assembly.min_operator_actions:
        violations.append(f"the operator does fewer than {assembly.min_operator_actions} actions")
    verdict = validate_task(
        assembly.task, Plan(tuple(assembly.plan.steps[e.index] for e in entries))
    )
    if not verdict.valid:
        violations.append(f"the executed order is not a valid plan: {verdict.message}")
    expected = [assembly.expected[i][agents[i]] for i in range(n)]
    if assignment.starts is None:
        expected_makespan = sum(expected)
    else:
        early = _early_starts(order, agents, expected, touches)
        expected_makespan = max((early[i] + expected[i] for i in range(n)), default=0.0)
    return Timeline(
        assignment.policy,
        tuple(entries),
        sum(durations),
        max((e.end for e in entries), default=0),
        sum(expected),
        expected_makespan,
        tuple(violations),
    )


def _overlaps(
    assembly: Assembly, entries: list[ScheduledAction], touches: list[set[int]]
) -> list[str]:
    """Pairs of actions that run at the same time although they must not."""
    found = []
    for k, first in enumerate(entries):
        for second in entries[k + 1 :]:
            if second.start >= first.end:
                break  # entries are in start order: no later one overlaps `first`
            pair = f"steps {first.action.step} and {second.action.step}"
            if first.agent == second.agent:
                found.append(f"{pair}: the {first.agent} does two things at once")
            if touches[first.index] & touches[second.index]:
                found.append(
                    f"{pair}: step {second.action.step} starts before step "
                    f"{first.action.step}, which it depends on, has ended"
                )
            if assembly.cell.one_agent_per_tower and first.towers & second.towers:
                found.append(f"{pair}: two agents at one tower at once")
    return found
