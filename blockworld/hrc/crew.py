"""The cell's agents as the planners for time see them: for every agent, how long it takes to
move any block onto any location, what it may not do, and which agents are interchangeable.

A plan chosen for time is not known in advance, so the durations are tabulated for every
(block, target) pair of the world, in integer milliseconds as `actions.ms` rounds them (the
numbers the timeline replays). An agent may not move a block it cannot handle, nor touch a
tower standing on a place it cannot reach (the towers a move touches are those of its source
and its target, as `Assembly.refusal` has it).

Two agents are *interchangeable* when they have the same table, the same reach and the same
operator role: renaming one as the other maps every schedule to one with the same makespan
that honours the cell, so the search (`timed`) treats them as one group and never tries both
of two idle ones for the same move.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..task.world import World
from .actions import ms, operator_actions
from .cellfile import CellFile, is_operator

CANNOT = -1  # a table entry: the agent may not make this move


@dataclass(frozen=True)
class Crew:
    names: tuple[str, ...]  # the cell's agents, in the cell's order
    operator: tuple[bool, ...]  # counts towards min_operator_share
    table: tuple[tuple[int, ...], ...]  # [agent][block * locations + target]: ms or CANNOT
    unreachable: tuple[frozenset[int], ...]  # place location indices, per agent
    group: tuple[int, ...]  # interchangeable agents share a group number
    share: float  # min_operator_share
    locations: int  # blocks + places of the world

    @property
    def size(self) -> int:
        return len(self.names)

    def duration(self, agent: int, block: int, target: int) -> int:
        """ms for agent (an index) to move block (a location index) onto target, or CANNOT."""
        return self.table[agent][block * self.locations + target]

    def need(self, moves: int) -> int:
        """The fewest of `moves` actions the operators must do."""
        return operator_actions(self.share, moves)


def crew(world: World, cell: CellFile) -> Crew:
    """The crew of `cell` for `world` (the cell's names checked against it by the caller)."""
    locations = world.n + world.m
    names = tuple(cell.agents)
    table, unreachable, operator = [], [], []
    for name in names:
        agent = cell.agents[name]
        row = [CANNOT] * (world.n * locations)
        for block in range(world.n):
            if world.blocks[block] in agent.cannot_handle:
                continue
            for target in range(locations):
                if target != block:
                    kind = "stack" if world.is_block(target) else "place"
                    seconds = agent.duration(kind, world.blocks[block], world.locations[target])
                    row[block * locations + target] = ms(seconds)
        table.append(tuple(row))
        unreachable.append(frozenset(world.index(p) for p in agent.cannot_reach))
        operator.append(is_operator(agent))
    groups: dict[tuple[object, ...], int] = {}
    group = tuple(
        groups.setdefault((table[a], unreachable[a], operator[a]), len(groups))
        for a in range(len(names))
    )
    return Crew(
        names,
        tuple(operator),
        tuple(table),
        tuple(unreachable),
        group,
        cell.min_operator_share,
        locations,
    )
