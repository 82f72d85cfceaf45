"""Evidence, not proof: is a constructive move always on some optimal plan with named places?

A constructive move puts a clear block x onto its goal support L when L is clear and is a
place or a block in position. In the unlimited-table case some optimal plan starts with it
(the classical dominance result); with finitely many named places the exchange argument
fails where a plan parks another block on L or moves L, so bwplan only *orders* these moves
first and prunes nothing on their account. This script checks h*(s) = 1 + h*(s after the
move) on every reachable state of random problems (2-6 blocks, 2-4 places, complete and
partial goals). Usage: python scripts/check_constructive.py [MAX_BLOCKS]"""

import sys

from check_admissible import task_for

from blockworld.heuristics.positions import PositionAnalysis
from blockworld.search.exact import distances_to_goal


def constructive(world, analysis, state):
    entries, n = world.decode(state), world.n
    moving = analysis.must_move(analysis.towers(state))
    support = world.supports(state)
    for x in range(n):
        goal_support = analysis.target[x + 1]
        if entries[x] or goal_support is None or entries[goal_support]:
            continue
        if goal_support < n and moving >> goal_support & 1:
            continue
        yield x, support[x + 1], goal_support


top = int(sys.argv[1]) if len(sys.argv) > 1 else 6
tested = failed = 0
for blocks in range(2, top + 1):
    for places in range(2, 5):
        for seed in range(6):
            for partial in (False, True):
                task = task_for(blocks, places, seed, partial)
                analysis = PositionAnalysis(task.world, task.goal)
                dist = distances_to_goal(task.world, task.initial, task.goal)
                for state, optimum in dist.items():
                    for move in constructive(task.world, analysis, state):
                        tested += 1
                        if dist.get(task.world.apply(state, move)) != optimum - 1:
                            failed += 1
                            print(
                                "counterexample",
                                blocks,
                                places,
                                seed,
                                partial,
                                task.world.towers(state),
                                move,
                                flush=True,
                            )
    print(f"up to {blocks} blocks: {tested} constructive moves, {failed} not optimal", flush=True)
