"""How far past --timeout does each search run? Every registered planner (families left out:
their engines keep their own clocks) with every heuristic it takes, on random problems from
small to large, where one expansion of a large state calls the heuristic for thousands of
children. Prints the worst and the median overshoot (wall time of `solve` minus the timeout).

    python scripts/overshoot.py                 # timeout 0.5 s, sizes 12/4, 40/40, 100/100
    python scripts/overshoot.py --timeout 1 --sizes 12x4 200x200
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.registry.entries import HEURISTICS, PLANNERS, is_family
from blockworld.search import Limits
from blockworld.task.load import load_task


def configurations():
    heuristics = [e.name for e in HEURISTICS.load_all() if e.loaded is not None]
    for entry in PLANNERS.load_all():
        planner = entry.loaded
        if planner is None or is_family(planner):
            continue
        for heuristic in heuristics if planner.uses_heuristic else [None]:
            yield entry.name, heuristic


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=0.5)
    parser.add_argument("--sizes", nargs="+", default=["12x4", "40x40", "100x100"])
    args = parser.parse_args()
    overshoots = []
    with tempfile.TemporaryDirectory() as folder:
        for size in args.sizes:
            blocks, places = map(int, size.split("x"))
            path = Path(folder) / f"random-{size}.pddl"
            path.write_text(generate(blocks, places, seed=1))
            task = load_task(path)
            for planner, heuristic in configurations():
                start = time.perf_counter()
                result = solve(task, planner, heuristic or "paper", Limits(timeout=args.timeout))
                wall = time.perf_counter() - start
                over = wall - args.timeout
                if result.status == "timeout":
                    overshoots.append(over)
                print(
                    f"{size:>8} {planner:>8} {heuristic or '-':>12} {result.status:>10} "
                    f"expanded {result.expanded:>7} wall {wall:6.3f} s  overshoot {over:+.3f} s"
                )
    if overshoots:
        print(
            f"\n{len(overshoots)} timed-out runs: "
            f"overshoot median {statistics.median(overshoots):.3f} s, "
            f"worst {max(overshoots):.3f} s (timeout {args.timeout:g} s)"
        )


if __name__ == "__main__":
    main()
