"""A* with each heuristic on seeded random problems: lengths must agree; prints medians."""

import statistics
import sys
import time

from check_admissible import task_for

from blockworld.api import solve
from blockworld.search import Limits

blocks, places, count = (int(a) for a in sys.argv[1:4])
names = sys.argv[4:] or ["in-position", "deadlocks"]
rows = {name: [] for name in names}
for seed in range(count):
    task = task_for(blocks, places, seed, False)
    lengths = set()
    for name in names:
        start = time.perf_counter()
        r = solve(task, "astar", name, Limits(timeout=120))
        rows[name].append((time.perf_counter() - start, r.expanded))
        lengths.add(r.length)
        print(seed, name, r.status, r.length, r.expanded, f"{rows[name][-1][0]:.3f}s", flush=True)
    assert len(lengths) == 1, lengths
for name, values in rows.items():
    print(
        name,
        "median s",
        round(statistics.median(v[0] for v in values), 4),
        "median expanded",
        statistics.median(v[1] for v in values),
    )
