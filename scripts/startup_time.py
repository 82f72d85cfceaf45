"""Whole-process time of a command, median of N runs, next to `python -c pass` in the same run.

Usage: python scripts/startup_time.py N -- bwplan run problems/paper-example.pddl"""

import statistics
import subprocess
import sys
import time

count = int(sys.argv[1])
command = sys.argv[sys.argv.index("--") + 1 :]


def median_seconds(argv):
    times = []
    for _ in range(count):
        start = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


subprocess.run(command, check=True, stdout=subprocess.DEVNULL)  # warm caches (lark tables)
ours = median_seconds(command)
bare = median_seconds([sys.executable, "-c", "pass"])
print(
    f"{' '.join(command)}: median {ours:.3f} s over {count} runs; "
    f"bare python start-up {bare:.3f} s (ratio {ours / bare:.1f})"
)
