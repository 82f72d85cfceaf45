"""`balanced`: the operator and the robot share the work evenly, one action after another.

Each action goes, in plan order, to the agent with less busy time so far among those the cell
lets do it (ties: the quicker one for that action). A cell's minimum operator share is then
checked as every sequential policy checks it (`check_constraints`).
"""

from __future__ import annotations

from dataclasses import dataclass

from blockworld.plugin import Allocation, Assembly, Assigner, check_constraints


@dataclass(frozen=True)
class Balanced:
    name: str = "balanced"
    description: str = "each action to the agent with less busy time so far"

    def assign(self, assembly: Assembly) -> Allocation:
        busy = {"human": 0, "robot": 0}
        human = []
        for index in range(assembly.n):
            durations = assembly.durations[index]  # milliseconds by agent
            agent = min(assembly.allowed(index), key=lambda a: (busy[a], durations[a], a))
            busy[agent] += durations[agent]
            human.append(agent == "human")
        allocation = Allocation(self.name, tuple(human), None)
        check_constraints(assembly, self.name, allocation)
        return allocation


BALANCED: Assigner = Balanced()
