"""Whole-process time: `bwplan run` (its defaults: astar, deadlocks) vs
`--planner up:fast-downward-opt` (Fast Downward astar(lmcut()) through unified-planning) on
seeded random problems.

Usage: python scripts/vs_fd.py BLOCKS PLACES COUNT [SEED0]"""

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from blockworld.bench.generate import generate

blocks, places, count = (int(a) for a in sys.argv[1:4])
seed0 = int(sys.argv[4]) if len(sys.argv) > 4 else 0
BWPLAN = str(Path(sys.executable).with_name("bwplan"))
CONFIGS = {"bwplan run": [], "up:fast-downward-opt": ["--planner", "up:fast-downward-opt"]}


def run(path, options):
    start = time.perf_counter()
    out = subprocess.run(
        [BWPLAN, "run", str(path), "--json", *options], capture_output=True, text=True
    )
    seconds = time.perf_counter() - start
    return seconds, json.loads(out.stdout)["length"]


times = {name: [] for name in CONFIGS}
with tempfile.TemporaryDirectory() as folder:
    for seed in range(seed0, seed0 + count):
        path = Path(folder, f"r{seed}.pddl")
        path.write_text(generate(blocks, places, seed))
        lengths = []
        for name, options in CONFIGS.items():
            seconds, length = run(path, options)
            times[name].append(seconds)
            lengths.append(length)
        assert lengths[0] == lengths[1], (seed, lengths)
        print(
            f"seed {seed}: length {lengths[0]}, "
            + ", ".join(f"{n} {t[-1]:.2f} s" for n, t in times.items()),
            flush=True,
        )
medians = {name: statistics.median(t) for name, t in times.items()}
print(
    "medians:",
    {n: round(m, 3) for n, m in medians.items()},
    f"ratio FD / bwplan = {medians['up:fast-downward-opt'] / medians['bwplan run']:.1f}x",
)
