"""The instruction texts of the paper, shown to the operator and announcing the robot's moves.

"Operator, move the green block 6 to place 4" (onto a place) and "Robot stacks the grey
block 9 on top of the green block 6" (onto a block). The colour comes from the problem's
`has-colour` facts (a block without one is just "block 6"); numbers are the 1-based
declaration numbers, which are also the S(x) values.
"""

from __future__ import annotations

from ..task.world import World
from .actions import PLACE, AssemblyAction
from .cellfile import label


def block_phrase(world: World, block: str) -> str:
    number = world.blocks.index(block) + 1
    colour = world.colours[number - 1]
    return f"the {colour} block {number}" if colour else f"block {number}"


def instruction(world: World, action: AssemblyAction, agent: str) -> str:
    who = label(agent)
    moved = block_phrase(world, action.block)
    if action.kind == PLACE:
        return f"{who}, move {moved} to place {world.places.index(action.target) + 1}"
    return f"{who} stacks {moved} on top of {block_phrase(world, action.target)}"
