"""Solve the IPC-2000 blocks instances (one place per block) with A* + a heuristic; compare
with half of OPTIMAL.md. Uses blockworld.ipc when present, else a minimal converter."""
import re
import statistics
import sys
import time
from pathlib import Path

from blockworld.generate import problem_text
from blockworld.ground import builtin_domain, ground
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.search import Limits
from blockworld.solve import solve

FOLDER = Path("/work/shared/benchmarks/ipc2000-blocks")


def convert(text: str) -> str:
    text = text.lower()
    init, goal = text.split("(:goal")
    objects = re.search(r"\(:objects([^)]*)\)", init).group(1).split()
    on = dict(re.findall(r"\(on (\w+) (\w+)\)", init))         # block -> below
    goal_on = re.findall(r"\(on (\w+) (\w+)\)", goal)
    bottoms = [b for b in objects if b not in on]
    above = {below: b for b, below in on.items()}
    towers = []
    for b in bottoms:
        tower = [b]
        while tower[-1] in above:
            tower.append(above[tower[-1]])
        towers.append(tower)
    places = [f"p{i}" for i in range(1, len(objects) + 1)]
    towers += [[] for _ in range(len(places) - len(towers))]
    facts = [f"(above {below} {b})" for b, below in goal_on]
    return problem_text("ipc", towers, facts, objects, places)


def optimal():
    table = (FOLDER / "OPTIMAL.md").read_text()
    return {k: int(v) for k, v in re.findall(r"\| (\d+-\d+) \| (\d+)", table)}


if __name__ == "__main__":
    heuristic = sys.argv[1] if len(sys.argv) > 1 else "st"
    best = optimal()
    times = []
    domain = builtin_domain()
    for name in sorted(best, key=lambda k: tuple(map(int, k.split("-")))):
        text = convert((FOLDER / f"probBLOCKS-{name}.pddl").read_text())
        start = time.perf_counter()
        task = ground(domain, parse_pddl(text), check_domain(domain))
        r = solve(task, "astar", heuristic, Limits(timeout=10))
        seconds = time.perf_counter() - start
        times.append(seconds)
        ok = r.length == best[name] // 2
        print(f"{name:6} {r.status:8} {r.length} want {best[name] // 2} {'OK' if ok else 'MISMATCH'} "
              f"expanded {r.expanded} {seconds:.3f}s", flush=True)
    print("median", round(statistics.median(times), 4), "max", round(max(times), 3),
          "under 1 s", sum(t < 1 for t in times), "of", len(times))
