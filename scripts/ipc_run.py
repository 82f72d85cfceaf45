"""Solve the IPC-2000 blocks instances (one place per block) with A* + a heuristic; compare
with half of OPTIMAL.md."""

import statistics
import sys
import time
from pathlib import Path

from blockworld.api import solve
from blockworld.bench.ipc import convert_file, read_optimal
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.search import Limits
from blockworld.task.ground import builtin_domain, ground

FOLDER = Path(__file__).resolve().parent.parent / "problems" / "ipc2000-blocks"


if __name__ == "__main__":
    heuristic = sys.argv[1] if len(sys.argv) > 1 else "deadlocks"
    best = read_optimal(FOLDER / "OPTIMAL.md")
    times = []
    domain = builtin_domain()
    for name in sorted(best, key=lambda k: tuple(map(int, k.split("-")))):
        text = convert_file(FOLDER / f"probBLOCKS-{name}.pddl").text
        start = time.perf_counter()
        task = ground(domain, parse_pddl(text), check_domain(domain))
        r = solve(task, "astar", heuristic, Limits(timeout=10))
        seconds = time.perf_counter() - start
        times.append(seconds)
        ok = r.length == best[name] // 2
        print(
            f"{name:6} {r.status:8} {r.length} want {best[name] // 2} {'OK' if ok else 'MISMATCH'} "
            f"expanded {r.expanded} {seconds:.3f}s",
            flush=True,
        )
    print(
        "median",
        round(statistics.median(times), 4),
        "max",
        round(max(times), 3),
        "under 1 s",
        sum(t < 1 for t in times),
        "of",
        len(times),
    )
