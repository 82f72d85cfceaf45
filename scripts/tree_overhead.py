"""What the search-tree recorder costs: A* with and without it, in one invocation.

    python scripts/tree_overhead.py [--runs 7] [--expansions 10000]

Runs blind A* on problems/larger.pddl until 10^4 expansions, alternating plain and recorded
runs so machine load hits both alike, and prints medians and their ratios: the search with
the recorder attached, and the search plus building the networkx graph afterwards.
"""

import argparse
import statistics
import time
from pathlib import Path

from blockworld.api import solve
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.tree import TreeRecorder

PROBLEM = Path(__file__).resolve().parent.parent / "problems" / "larger.pddl"


def timed(function):
    start = time.perf_counter()
    value = function()
    return time.perf_counter() - start, value


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--expansions", type=int, default=10_000)
    args = parser.parse_args()
    task = load_task(PROBLEM)
    limits = Limits(max_expansions=args.expansions)
    plain, recorded, built = [], [], []
    for _ in range(args.runs):
        seconds, result = timed(lambda: solve(task, "astar", "blind", limits))
        plain.append(seconds)
        recorder = TreeRecorder(task.world)
        seconds, watched = timed(
            lambda recorder=recorder: solve(task, "astar", "blind", limits, observer=recorder)
        )
        recorded.append(seconds)
        assert (watched.expanded, watched.generated) == (result.expanded, result.generated)
        seconds, tree = timed(recorder.graph)
        built.append(seconds)
        assert tree.number_of_nodes() == result.generated + 1
    base = statistics.median(plain)
    print(
        f"{PROBLEM.name}, astar/blind, {result.expanded} expansions, {result.generated} generated, "
        f"median of {args.runs} runs"
    )
    print(f"  no observer         {base:.3f} s   1.00")
    print(
        f"  recorder            {statistics.median(recorded):.3f} s   "
        f"{statistics.median(recorded) / base:.2f}"
    )
    print(
        f"  recorder + graph()  {statistics.median(recorded) + statistics.median(built):.3f} s   "
        f"{(statistics.median(recorded) + statistics.median(built)) / base:.2f}"
    )


if __name__ == "__main__":
    main()
