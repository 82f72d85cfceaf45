"""Assignment policies: who does each action, the paper's vector {(A1,H1) ... (Aw,Hw)}.

Policies are registered in the `bwplan.assigners` entry-point group. The sequential ones run
the plan one action after another, as the paper's trials do; `makespan` lets the operator
and the robot work at the same time and may reorder the moves (see `hrc.makespan`). Every
policy honours the cell's constraints or raises a UsageError that says which one it breaks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..errors import UsageError
from .actions import PLACE, STACK, Assembly, AssemblyAction


@dataclass(frozen=True)
class Allocation:
    """What a policy decides: who does each action (H_i) and, for a parallel policy, when it
    starts. `bw.assign` times it on the cell and returns the public `Assignment`."""

    policy: str
    human: tuple[bool, ...]  # H_i by plan step: True = an operator
    starts: tuple[int, ...] | None  # ms by plan step; None = one after another, plan order
    status: str = ""  # how good: "optimal", "greedy", ... ("" when by rule)
    agents: tuple[str, ...] = ()  # the agent by plan step; () = "human" where H_i, else "robot"

    @classmethod
    def of(
        cls,
        policy: str,
        assembly: Assembly,
        agents: tuple[str, ...],
        starts: tuple[int, ...] | None,
        status: str = "",
    ) -> Allocation:
        """The allocation giving step i to agents[i] (any of the cell's agents)."""
        return cls(policy, tuple(assembly.operator(a) for a in agents), starts, status, agents)

    def agent(self, index: int) -> str:
        if self.agents:
            return self.agents[index]
        return "human" if self.human[index] else "robot"

    def vector(self, assembly: Assembly) -> list[tuple[str, bool]]:
        """The paper's {(A1,H1) ... (Aw,Hw)}, actions in MOVE(x,y,z) notation."""
        return [(a.notation, h) for a, h in zip(assembly.actions, self.human, strict=False)]


def _cannot(policy: str, message: str) -> UsageError:
    return UsageError(f"policy '{policy}' cannot honour the cell: {message}")


def check_constraints(assembly: Assembly, policy: str, allocation: Allocation) -> None:
    """Raise when a sequential assignment breaks a cell constraint."""
    for i in range(assembly.n):
        reason = assembly.refusal(i, allocation.agent(i))
        if reason:
            action = assembly.actions[i]
            raise _cannot(policy, f"step {action.step} {action.notation}: {reason}")
    need, given = assembly.min_operator_actions, sum(allocation.human)
    if given < need:
        raise _cannot(
            policy,
            f"the operator must do at least {need} of the {assembly.n} actions "
            f"(min_operator_share {assembly.cell.min_operator_share:g}), "
            f"this policy gives {given}",
        )


@dataclass(frozen=True)
class RulePolicy:
    """A fixed rule: H_i from the action and its plan position (0-based)."""

    name: str
    description: str
    rule: Callable[[AssemblyAction, int], bool]
    parallel: bool = False

    def assign(self, assembly: Assembly) -> Allocation:
        human = tuple(self.rule(a, i) for i, a in enumerate(assembly.actions))
        allocation = Allocation(self.name, human, None)
        check_constraints(assembly, self.name, allocation)
        return allocation


@dataclass(frozen=True)
class Fastest:
    """Least sequential total time with the plan's order: each action to its quicker agent.

    Exact: the total is a sum over actions, so the choices are independent; a minimum
    operator share moves to an operator the actions whose switch costs least (ties: plan
    order).
    """

    name: str = "fastest"
    description: str = "least total time, one action after another, plan order"
    parallel: bool = False

    def assign(self, assembly: Assembly) -> Allocation:
        times = assembly.durations
        chosen = [
            min(assembly.allowed(i), key=lambda a: (times[i][a], a)) for i in range(assembly.n)
        ]
        need = assembly.min_operator_actions - sum(assembly.operator(a) for a in chosen)
        if need > 0:
            switches = []
            for i, agent in enumerate(chosen):
                operators = [a for a in assembly.allowed(i) if assembly.operator(a)]
                if not assembly.operator(agent) and operators:
                    best = min(operators, key=lambda a: (times[i][a], a))
                    switches.append((times[i][best] - times[i][agent], i, best))
            for _, i, best in sorted(switches)[:need]:
                chosen[i] = best
        allocation = Allocation.of(self.name, assembly, tuple(chosen), None, "optimal")
        check_constraints(assembly, self.name, allocation)
        return allocation


@dataclass(frozen=True)
class Makespan:
    name: str = "makespan"
    description: str = "operator and robot in parallel, moves reordered, least makespan"
    parallel: bool = True

    def assign(self, assembly: Assembly) -> Allocation:
        from .makespan import optimise

        try:
            schedule = optimise(assembly)
        except UsageError as err:
            raise _cannot(self.name, str(err)) from None
        return Allocation.of(self.name, assembly, schedule.agents, schedule.starts, schedule.status)


TRIAL1 = RulePolicy(
    "trial1",
    "the paper's trial 1: the operator places, the robot stacks",
    lambda action, i: action.kind == PLACE,
)
TRIAL2 = RulePolicy(
    "trial2",
    "the paper's trial 2: the operator stacks, the robot places",
    lambda action, i: action.kind == STACK,
)
HUMAN = RulePolicy("human", "the operator does everything", lambda action, i: True)
ROBOT = RulePolicy("robot", "the robot does everything", lambda action, i: False)
ALTERNATE = RulePolicy(
    "alternate", "operator and robot take turns, the operator first", lambda action, i: i % 2 == 0
)
FASTEST = Fastest()
MAKESPAN = Makespan()
