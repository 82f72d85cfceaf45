"""Assignment policies: who does each action, the paper's vector {(A1,H1) ... (Aw,Hw)}.

Policies are registered in the `bwplan.assigners` entry-point group. For a team of any size:
`human` and `robot` (the operators only, the robots only: each action to the quickest of them
the cell lets do it), `alternate` (the agents take turns in the order of the cell file),
`fastest` and `makespan`. The paper's trials, `trial1` and `trial2`, are defined for one
operator and one robot; a policy says which teams it takes with `supports` (optional for a
plugin: one without it is asked to assign whatever the team).

The sequential policies run the plan one action after another, as the paper's trials do;
`makespan` lets the agents work at the same time and may reorder the moves (see
`hrc.makespan`). Every policy honours the cell's constraints or raises a UsageError that says
which one it breaks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..errors import UsageError
from .actions import PLACE, STACK, Assembly, AssemblyAction
from .cellfile import HUMAN as OPERATOR
from .cellfile import ROBOT as ARM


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
        who = "the operators" if len(assembly.cell.humans) > 1 else "the operator"
        raise _cannot(
            policy,
            f"{who} must do at least {need} of the {assembly.n} actions "
            f"(min_operator_share {assembly.cell.min_operator_share:g}), "
            f"this policy gives {given}",
        )


def one_of_each(assembly: Assembly) -> str | None:
    """None for a team of one operator and one robot, else why a policy needs one."""
    cell = assembly.cell
    if len(cell.humans) == 1 and len(cell.robots) == 1:
        return None
    return f"it is defined for one operator and one robot, and the cell has {cell.team}"


@dataclass(frozen=True)
class ByKind:
    """Each action to an agent of the kind `rule` names for it (human or robot): the quickest
    of those the cell lets do it (ties: the first in the file). When none may, the check says
    why."""

    name: str
    description: str
    rule: Callable[[AssemblyAction], str]
    pair_only: bool = False  # the paper's trials: one operator and one robot
    parallel: bool = False

    def supports(self, assembly: Assembly) -> str | None:
        if self.pair_only:
            return one_of_each(assembly)
        kinds = {self.rule(a) for a in assembly.actions}
        if OPERATOR in kinds and not assembly.cell.humans:
            return "the cell has no operator"
        if ARM in kinds and not assembly.cell.robots:
            return "the cell has no robot"
        return None

    def assign(self, assembly: Assembly) -> Allocation:
        chosen = []
        for i, action in enumerate(assembly.actions):
            kind = self.rule(action)
            mine = [a for a in assembly.cell.agents if assembly.cell.agents[a].kind == kind]
            able = [a for a in mine if assembly.refusal(i, a) is None] or mine
            chosen.append(min(able, key=lambda a: assembly.durations[i][a]))
        allocation = Allocation.of(self.name, assembly, tuple(chosen), None)
        check_constraints(assembly, self.name, allocation)
        return allocation


@dataclass(frozen=True)
class Alternate:
    """The agents take turns in the order of the cell file: action i to agent i mod N."""

    name: str = "alternate"
    description: str = "the agents take turns in the order of the cell file"
    parallel: bool = False

    def supports(self, assembly: Assembly) -> str | None:
        return None

    def assign(self, assembly: Assembly) -> Allocation:
        team = tuple(assembly.cell.agents)
        chosen = tuple(team[i % len(team)] for i in range(assembly.n))
        allocation = Allocation.of(self.name, assembly, chosen, None)
        check_constraints(assembly, self.name, allocation)
        return allocation


@dataclass(frozen=True)
class Fastest:
    """Least sequential total time with the plan's order: each action to its quickest agent.

    Exact: the total is a sum over actions, so the choices are independent; a minimum
    operator share moves to an operator the actions whose switch costs least (ties: plan
    order).
    """

    name: str = "fastest"
    description: str = "least total time, one action after another, plan order"
    parallel: bool = False

    def supports(self, assembly: Assembly) -> str | None:
        return None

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
    description: str = "every agent at once, moves reordered, least makespan"
    parallel: bool = True

    def supports(self, assembly: Assembly) -> str | None:
        return None

    def assign(self, assembly: Assembly) -> Allocation:
        from .makespan import optimise

        try:
            schedule = optimise(assembly)
        except UsageError as err:
            raise _cannot(self.name, str(err)) from None
        return Allocation.of(self.name, assembly, schedule.agents, schedule.starts, schedule.status)


TRIAL1 = ByKind(
    "trial1",
    "the paper's trial 1: the operator places, the robot stacks",
    lambda action: OPERATOR if action.kind == PLACE else ARM,
    pair_only=True,
)
TRIAL2 = ByKind(
    "trial2",
    "the paper's trial 2: the operator stacks, the robot places",
    lambda action: OPERATOR if action.kind == STACK else ARM,
    pair_only=True,
)
HUMAN = ByKind("human", "the operators do everything", lambda action: OPERATOR)
ROBOT = ByKind("robot", "the robots do everything", lambda action: ARM)
ALTERNATE = Alternate()
FASTEST = Fastest()
MAKESPAN = Makespan()
