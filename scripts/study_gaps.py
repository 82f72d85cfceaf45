"""Where does a lower bound fall short? Exact distances on every reachable state of a small
random problem, against a registered heuristic: how many states it is short by 0, 1, 2, ...
moves, and for a few of the states it misses most, an optimal plan with the number of moves
each block makes in it (the deadlock bound counts at most two a block; with few places an
optimal plan often moves blocks three times, to park them on towers that must change).

    python scripts/study_gaps.py 6 3 1                 # 6 blocks, 3 places, seed 1
    python scripts/study_gaps.py 6 4 7 --partial --heuristic deadlocks --show 3 --max-moving 4

--max-moving M shows only states with at most M blocks not in position (the simplest cases).
"""

from __future__ import annotations

import argparse
import collections
import random

from blockworld.heuristics.positions import PositionAnalysis
from blockworld.registry.entries import HEURISTICS
from blockworld.search.exact import distances_to_goal
from blockworld.task.ground import Task
from blockworld.task.world import State
from measurements.core import random_task


def optimal_plan(task: Task, dist: dict[State, int], state: State) -> list[tuple[str, str, str]]:
    """Steps down the exact distances (each to a child one move nearer the goal)."""
    world, steps = task.world, []
    assert world is not None
    while dist[state]:
        move, state = next(
            (m, c) for m, c in world.successors(state) if dist.get(c) == dist[state] - 1
        )
        steps.append(world.move_names(move))
    return steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("blocks", type=int)
    parser.add_argument("places", type=int)
    parser.add_argument("seed", type=int)
    parser.add_argument("--partial", action="store_true")
    parser.add_argument("--heuristic", default="deadlocks")
    parser.add_argument("--show", type=int, default=4, help="states to show (default 4)")
    parser.add_argument(
        "--max-moving",
        type=int,
        help="show only states with at most this many blocks not in position",
    )
    args = parser.parse_args()
    task = random_task(args.blocks, args.places, args.seed, args.partial)
    world, initial, goal = task.vectors()
    dist = distances_to_goal(world, initial, goal)
    h = HEURISTICS.get(args.heuristic).make(world, goal)
    analysis = PositionAnalysis(world, goal)
    short: dict[int, list[State]] = collections.defaultdict(list)
    for state, optimum in dist.items():
        value = h(state)
        assert value <= optimum, ("not admissible", world.towers(state), value, optimum)
        short[int(optimum - value)].append(state)
    print(
        f"{len(dist)} states; short by k moves: "
        + ", ".join(f"{k}: {len(v)}" for k, v in sorted(short.items()))
    )
    print("goal", world.towers(next(s for s, d in dist.items() if d == 0)))
    rng = random.Random(0)
    shown = 0
    for k in sorted(short, reverse=True):
        if k == 0 or shown >= args.show:
            break
        states = [
            s for s in short[k] if args.max_moving is None or analysis.count(s) <= args.max_moving
        ]
        for state in rng.sample(states, min(args.show - shown, len(states))):
            shown += 1
            plan = optimal_plan(task, dist, state)
            moves = collections.Counter(step[0] for step in plan)
            print(
                f"\nshort by {k}: {world.towers(state)}  optimum {dist[state]}, "
                f"{args.heuristic} {h(state)}, not in position {analysis.count(state)}"
            )
            for step in plan:
                print("   MOVE({},{},{})".format(*step))
            print("   moves per block:", dict(sorted(moves.items())))


if __name__ == "__main__":
    main()
