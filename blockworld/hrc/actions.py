"""A plan's moves as assembly actions: kind, durations per agent, towers touched, feasibility.

Times are kept in integer milliseconds so that sums are exact (Table II's 27.0 s is 27000).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

from ..errors import UsageError
from ..task.ground import Task
from ..task.plan import Plan
from ..task.world import Move, State, World
from .cellfile import CellFile, is_operator

PLACE, STACK = "place", "stack"


@dataclass(frozen=True)
class AssemblyAction:
    step: int  # 1-based position in the plan
    move: Move  # location indices (block, from, to)
    kind: str  # "place" (onto a place) or "stack" (onto a block)
    block: str
    source: str
    target: str

    @property
    def notation(self) -> str:
        return f"MOVE({self.block},{self.source},{self.target})"


def classify(world: World, move: Move) -> str:
    return STACK if world.is_block(move[2]) else PLACE


def base(world: World, state: State, location: int) -> int:
    """The place (location index) at the bottom of the tower that `location` belongs to."""
    support = world.supports(state)
    while world.is_block(location):
        location = support[location + 1]
    return location


def replay(world: World, state: State, moves: Iterable[Move]) -> list[State]:
    """The states after each move (no checks: the caller validates)."""
    states = []
    for move in moves:
        state = world.apply(state, move)
        states.append(state)
    return states


def ms(seconds: float) -> int:
    return round(seconds * 1000)


def operator_actions(share: float, n: int) -> int:
    """The fewest of `n` actions the operators must do under `min_operator_share` = share
    (the share of n rounded to a thousandth, then up, so 0.5 of 3 is 2)."""
    return -(-round(share * n * 1000) // 1000)


@dataclass(frozen=True)
class Assembly:
    """Everything an assigner needs: the task, the plan's actions and the cell."""

    task: Task
    plan: Plan
    cell: CellFile

    @property
    def world(self) -> World:
        return self.task.vectors()[0]

    @cached_property
    def actions(self) -> tuple[AssemblyAction, ...]:
        world = self.world
        result = []
        for number, step in enumerate(self.plan.steps, 1):
            block, source, target = (world.index(name) for name in step.args)
            move = (block, source, target)
            result.append(AssemblyAction(number, move, classify(world, move), *step.args))
        return tuple(result)

    @property
    def n(self) -> int:
        return len(self.plan.steps)

    @cached_property
    def durations(self) -> list[dict[str, int]]:
        """Nominal milliseconds per action and agent."""
        return [
            {
                name: ms(agent.duration(a.kind, a.block, a.target))
                for name, agent in self.cell.agents.items()
            }
            for a in self.actions
        ]

    @cached_property
    def expected(self) -> list[dict[str, float]]:
        """Expected milliseconds with drops and mistakes, per action and agent."""
        return [
            {name: agent.expected(d[name]) for name, agent in self.cell.agents.items()}
            for d in self.durations
        ]

    @cached_property
    def towers(self) -> list[frozenset[int]]:
        """Places whose towers each action touches (from and to), executed in plan order."""
        world, state, _ = self.task.vectors()
        result = []
        for action in self.actions:
            _, y, z = action.move
            result.append(frozenset((base(world, state, y), base(world, state, z))))
            state = world.apply(state, action.move)
        return result

    def refusal(self, index: int, agent: str, towers: frozenset[int] | None = None) -> str | None:
        """Why `agent` cannot do action `index` (touching `towers`), or None when it can."""
        spec, action = self.cell.agents[agent], self.actions[index]
        if action.block in spec.cannot_handle:
            return f"{spec.subject} cannot handle {action.block}"
        touched = self.towers[index] if towers is None else towers
        out = sorted(
            self.world.locations[p] for p in touched if self.world.locations[p] in spec.cannot_reach
        )
        if out:
            return f"{spec.subject} cannot reach {', '.join(out)}"
        return None

    def allowed(self, index: int) -> list[str]:
        """Agents that may do action `index` in the plan's order; error when none may."""
        agents = [a for a in self.cell.agents if self.refusal(index, a) is None]
        if not agents:
            action = self.actions[index]
            reasons = "; ".join(str(self.refusal(index, a)) for a in self.cell.agents)
            raise UsageError(f"no agent can do step {action.step} {action.notation}: {reasons}")
        return agents

    @property
    def min_operator_actions(self) -> int:
        return operator_actions(self.cell.min_operator_share, self.n)

    def operator(self, agent: str) -> bool:
        """Whether `agent` counts towards `min_operator_share`."""
        return is_operator(self.cell.agents[agent])

    @property
    def has_reach_limits(self) -> bool:
        return any(a.cannot_reach for a in self.cell.agents.values())


def assembly(task: Task, plan: Plan, cell: CellFile) -> Assembly:
    if task.world is None:
        raise UsageError(f"assignment needs the blockworld domain: {task.shape_error}")
    cell.check_names(task.world)
    return Assembly(task, plan, cell)
