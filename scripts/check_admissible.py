"""Exhaustive admissibility check: h(s) <= h*(s) on every reachable state of small random
problems."""

import sys

from blockworld.bench.generate import generate
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import HEURISTICS
from blockworld.search.exact import distances_to_goal
from blockworld.task.ground import builtin_domain, ground


def task_for(blocks, places, seed, partial):
    domain = builtin_domain()
    return ground(domain, parse_pddl(generate(blocks, places, seed, partial)), check_domain(domain))


def true_distances(task):
    return distances_to_goal(task.world, task.initial, task.goal)


if __name__ == "__main__":
    names = sys.argv[1:] or ["in-position", "deadlocks"]
    worst = {}
    for blocks in range(2, 7):
        for places in range(1, 4):
            for seed in range(4):
                for partial in (False, True):
                    task = task_for(blocks, places, seed, partial)
                    dist = true_distances(task)
                    for name in names:
                        h = HEURISTICS.get(name).make(task.world, task.goal)
                        for s, d in dist.items():
                            v = h(s)
                            assert v <= d, (name, blocks, places, seed, partial, s, v, d)
                            worst.setdefault(name, []).append(v / d if d else 1.0)
            print(
                blocks,
                places,
                "ok",
                {k: round(sum(v) / len(v), 3) for k, v in worst.items()},
                flush=True,
            )
