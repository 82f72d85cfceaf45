"""The large-problem table of docs/performance.md from `bwplan bench --out` folders'
bench.json files.

Usage: python scripts/bench_table.py DIR/bench.json ...
(one line per file, for astar/deadlocks)"""

import json
import statistics
import sys

from blockworld.bench.generate import generate
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import HEURISTICS
from blockworld.task.ground import builtin_domain, ground

# Slaney & Thiebaux's optimal solver (C), as quoted in issue 14: random 100-block problems
# about 26 ms each; every IPC-2000 instance up to 50 blocks in at most 12 ms.
ANCHOR = {100: "≈ 26 ms (random)", 50: "≤ 12 ms (IPC-2000, ≤ 50 blocks)"}


def root_bound(name: str) -> int:
    """The deadlock bound of the problem's initial state (random-B-P-SEED, as bench made it)."""
    _, blocks, places, seed = name.split("-")
    task = ground(
        builtin_domain(), parse_pddl(generate(int(blocks), int(places), int(seed), colours=False))
    )
    return HEURISTICS.get("deadlocks").make(task.world, task.goal)(task.initial)


print(
    "| blocks | places | solved, valid | length = root bound "
    "| wall median | wall worst | CPU median | CPU worst "
    "| expanded median | generated median | memory max | Slaney & Thiébaux |"
)
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for path in sys.argv[1:]:
    data = json.load(open(path))
    runs = [r for r in data["runs"] if r["planner"] == "astar/deadlocks"]
    _, blocks, places, _ = runs[0]["problem"].split("-")
    solved = [r for r in runs if r["status"] == "solved" and r["valid"]]
    wall, cpu = [r["seconds"] for r in runs], [r["cpu"] for r in runs]
    tight = sum(r["length"] == root_bound(r["problem"]) for r in solved)
    print(
        f"| {blocks} | {places} | {len(solved)}/{len(runs)} | {tight}/{len(runs)} "
        f"| {statistics.median(wall):.2f} s | {max(wall):.2f} s | {statistics.median(cpu):.2f} s "
        f"| {max(cpu):.2f} s | {statistics.median(r['expanded'] or 0 for r in runs):g} "
        f"| {statistics.median(r['generated'] or 0 for r in runs):g} "
        f"| {max(r['memory_mb'] for r in runs):.0f} MB | {ANCHOR.get(int(blocks), '-')} |"
    )
