"""`misplaced`: the blocks that do not stand on their goal support.

Admissible: a block the goal puts on x that stands elsewhere must move at least once, and
distinct blocks need distinct moves. Consistent too: a move changes one block's support, so
it changes the value by at most 1.
"""

from __future__ import annotations

from blockworld.plugin import Goal, HeuristicFn, HeuristicSpec, State, World


def make_misplaced(world: World, goal: Goal) -> HeuristicFn:
    # S(x) entry i on location x means block b_i stands on x; 0 means x is left free.
    wanted = [
        (goal.entries[location], location) for location in goal.fixed if goal.entries[location]
    ]

    def misplaced(state: State) -> float:
        support = world.supports(state)
        return float(sum(support[block] != location for block, location in wanted))

    return misplaced


MISPLACED = HeuristicSpec(
    "misplaced",
    True,
    "the blocks not on their goal support (each must move at least once)",
    make_misplaced,
)
