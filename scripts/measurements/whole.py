"""Whole processes: `bwplan run` against Fast Downward, and `bwplan bench` suites
(docs/performance.md#whole-process-figures and #large-problems-optimal-a-with-deadlocks).

The bench measurements run `blockworld.bench.suite.run_suite`, what `bwplan bench` runs: each
(problem, planner) in its own process, wall time from spawn to exit, CPU and peak memory from
`os.wait4`, every plan checked.
"""

from __future__ import annotations

import json
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import (
    PROBLEMS,
    Figure,
    Result,
    Results,
    bwplan,
    count,
    largest,
    markdown,
    median,
    number,
    say,
)

FD = "up:fast-downward-opt"


def vs_fd(blocks: int = 9, places: int = 5, problems: int = 10, seed: int = 1) -> Result:
    """`bwplan run PROBLEM --json` (its defaults: astar, deadlocks) and the same with
    `--planner up:fast-downward-opt` (Fast Downward's astar(lmcut()) through
    unified-planning, the reference), one after the other on each seeded random problem."""
    from blockworld.bench.generate import generate

    configs = {"bwplan run": [], FD: ["--planner", FD]}
    times: dict[str, list[float]] = {name: [] for name in configs}
    same = 0
    with tempfile.TemporaryDirectory() as folder:
        for seed_ in range(seed, seed + problems):
            path = Path(folder, f"r{seed_}.pddl")
            path.write_text(generate(blocks, places, seed_))
            lengths = set()
            for name, options in configs.items():
                start = time.perf_counter()
                out = subprocess.run(
                    [*bwplan(), "run", str(path), "--json", *options],
                    capture_output=True,
                    text=True,
                    check=True,
                )
                times[name].append(time.perf_counter() - start)
                lengths.add(json.loads(out.stdout)["length"])
            same += len(lengths) == 1
            say(f"vs-fd seed {seed_}: " + ", ".join(f"{n} {t[-1]:.2f} s" for n, t in times.items()))
    return Result(
        {
            "bwplan run": median(times["bwplan run"]),
            FD: median(times[FD], reference="bwplan run"),
            "same length": count(same, problems),
        }
    )


def _bench(
    suite: list[Any], planners: list[str], reference: str | None, timeout: float, jobs: int
) -> tuple[dict[str, Figure], list[dict[str, Any]]]:
    """The suite through the planners; per planner: solved (valid plans), wall and CPU
    medians and worst, expanded, memory, length against optimum and bound; against the
    reference, bench's speed-up (median per-problem ratio) and the lengths that agree."""
    from dataclasses import asdict

    from blockworld.bench.report import summarize
    from blockworld.bench.suite import run_suite

    labels = planners + ([reference] if reference and reference not in planners else [])
    records = run_suite(suite, labels, timeout, jobs=jobs)
    figures: dict[str, Figure] = {}
    for row in summarize(records, labels, reference):
        planner = row["planner"]
        mine = [r for r in records if r.planner == planner]
        solved = [r for r in mine if r.status == "solved" and r.valid]
        figures[f"{planner} solved"] = count(len(solved), len(mine))
        figures[f"{planner} wall"] = median(r.seconds for r in mine)
        figures[f"{planner} cpu"] = median(r.cpu for r in mine)
        figures[f"{planner} memory"] = largest((r.memory_mb for r in mine), "MB")
        if solved:
            figures[f"{planner} expanded"] = median((r.expanded or 0 for r in solved), "")
            figures[f"{planner} generated"] = median((r.generated or 0 for r in solved), "")
        known = [r for r in solved if r.optimum is not None]
        if known:
            figures[f"{planner} length = optimum"] = count(
                sum(r.length == r.optimum for r in known), len(known)
            )
        over = [r.length / r.bound for r in solved if r.bound]
        if over:
            figures[f"{planner} length / bound"] = median(over, "x")
        if reference and planner != reference and row.get("speedup") is not None:
            figures[f"{planner} speed-up"] = Figure(row["speedup"], row["both_solved"], "x")
            figures[f"{planner} cpu speed-up"] = Figure(row["cpu_speedup"], row["both_solved"], "x")
            figures[f"{planner} same length"] = count(row["same_length"], row["both_solved"])
    rows = [{k: v for k, v in asdict(r).items() if k != "reason" or v} for r in records]
    return figures, rows


def _random(blocks: int, places: int, problems: int, seed: int) -> list[Any]:
    from blockworld.bench.suite import random_suite

    return random_suite(blocks, places, problems, seed)


def bench_fd(
    blocks: int = 9,
    places: int = 5,
    problems: int = 10,
    seed: int = 1,
    timeout: float = 300.0,
    jobs: int = 2,
) -> Result:
    """`bwplan bench --blocks 9 --places 5 --count 10 --seed 1 --planners astar --reference
    up:fast-downward-opt`."""
    figures, rows = _bench(_random(blocks, places, problems, seed), ["astar"], FD, timeout, jobs)
    return Result(figures, rows)


def bench_ipc(
    planners: str = "astar/deadlocks,towers", timeout: float = 60.0, jobs: int = 2
) -> Result:
    """`bwplan bench --ipc problems/ipc2000-blocks --planners astar/deadlocks,towers
    --reference astar/deadlocks` (one place per block; optimum: half OPTIMAL.md's)."""
    from blockworld.bench.suite import ipc_suite

    labels = planners.split(",")
    suite = ipc_suite([PROBLEMS / "ipc2000-blocks"])
    figures, rows = _bench(suite, labels, labels[0], timeout, jobs)
    return Result(figures, rows)


def bench_finite(
    blocks: int = 12,
    places: int = 6,
    problems: int = 10,
    seed: int = 1,
    timeout: float = 120.0,
    jobs: int = 2,
) -> Result:
    """`bwplan bench --blocks 12 --places 6 --count 10 --planners astar/deadlocks`."""
    figures, rows = _bench(
        _random(blocks, places, problems, seed), ["astar/deadlocks"], None, timeout, jobs
    )
    return Result(figures, rows)


def bench_towers(
    blocks: int = 1000,
    places: str = "1000,100,10",
    problems: int = 5,
    seed: int = 1,
    timeout: float = 60.0,
    jobs: int = 2,
) -> Result:
    """`bwplan bench --planners towers` on 1,000-block problems, for each number of places:
    plan length against the blocks-out-of-position lower bound."""
    figures: dict[str, Figure] = {}
    rows: list[dict[str, Any]] = []
    for p in (int(p) for p in places.split(",")):
        found, runs = _bench(_random(blocks, p, problems, seed), ["towers"], None, timeout, jobs)
        figures.update({f"{p} places: {name}": figure for name, figure in found.items()})
        rows += runs
        say(f"bench-towers: {p} places done")
    return Result(figures, rows)


LARGE = "50x50:10,100x100:10,200x200:5,16x6:20,20x8:20"
# Slaney & Thiebaux's optimal solver (C): random 100-block problems about 26 ms each; every
# IPC-2000 instance up to 50 blocks in at most 12 ms.
ANCHOR = {100: "≈ 26 ms (random 100-block)", 50: "≤ 12 ms (IPC-2000, up to 50 blocks)"}


def bench_large(sizes: str = LARGE, seed: int = 1, timeout: float = 300.0, jobs: int = 1) -> Result:
    """`bwplan bench --planners astar/deadlocks` on each BLOCKSxPLACES:COUNT, and how many
    plans have the length of the initial state's deadlock bound (optimal by that bound
    alone). `--jobs 1` keeps wall times closest to CPU."""
    from blockworld.registry.entries import HEURISTICS

    figures: dict[str, Figure] = {}
    rows: list[dict[str, Any]] = []
    for size in sizes.split(","):
        shape, _, n = size.partition(":")
        blocks, places = map(int, shape.split("x"))
        suite = _random(blocks, places, int(n), seed)
        found, runs = _bench(suite, ["astar/deadlocks"], None, timeout, jobs)
        tight = 0
        for problem, run in zip(suite, runs, strict=True):
            task = _ground(problem.text)
            bound = HEURISTICS.get("deadlocks").make(task.world, task.goal)(task.initial)
            tight += run["status"] == "solved" and bool(run["valid"]) and run["length"] == bound
        found["astar/deadlocks length = root bound"] = count(tight, len(suite))
        figures.update({f"{shape}: {name}": figure for name, figure in found.items()})
        rows += runs
        say(f"bench-large: {shape} done")
    return Result(figures, rows)


def _ground(text: str) -> Any:
    from blockworld.pddl.syntax import parse_pddl
    from blockworld.task.ground import builtin_domain, ground

    return ground(builtin_domain(), parse_pddl(text))


# ------------------------------------------------------------------ tables
def whole_process_table(results: Results) -> str:
    r = results
    vs, bench, ipc = r.of("vs-fd"), r.of("bench-fd"), r.of("bench-ipc")
    finite = r.of("bench-finite", "astar/deadlocks ")
    p, pf, pt = r.params("vs-fd"), r.params("bench-finite"), r.params("bench-towers")
    rows = [
        [
            f"{p['problems']} random {p['blocks']}-block / {p['places']}-place problems (seeds "
            f"{p['seed']}–{p['seed'] + p['problems'] - 1}), `bwplan run` with its defaults vs "
            "`--planner up:fast-downward-opt` (Fast Downward `astar(lmcut())`), one run after "
            "the other",
            "`vs-fd`",
            f"medians {vs.show('bwplan run')} vs {vs.show(FD)}: **{vs.ratio(FD)} faster**, same "
            f"length {vs.show('same length')} (FD {vs.spread(FD, 1)}, bwplan "
            f"{vs.spread('bwplan run', 2)})",
        ],
        [
            "the same through `bwplan bench`",
            "`bench-fd`",
            f"FD {bench.show(FD + ' wall')} wall / {bench.show(FD + ' cpu')} CPU, bwplan "
            f"{bench.show('astar wall')} / {bench.show('astar cpu')}: "
            f"**{number(bench('astar speed-up')['value'], 'x', 0)} faster** wall "
            f"({bench.show('astar cpu speed-up')} CPU), same length "
            f"{bench.show('astar same length')}; bwplan expands a median "
            f"{bench.plain('astar expanded')} nodes",
        ],
        [
            "the 35 IPC-2000 instances (4–17 blocks), one place per block, `astar/deadlocks`",
            "`bench-ipc`",
            f"{ipc.show('astar/deadlocks solved')} solved, length = optimum on "
            f"{ipc.show('astar/deadlocks length = optimum')}, max "
            f"{ipc.high('astar/deadlocks expanded')} expanded, median "
            f"{ipc.show('astar/deadlocks wall', 2)} wall, max "
            f"{ipc.high('astar/deadlocks cpu', 2)} CPU",
        ],
        [
            "the same, `towers`",
            "`bench-ipc`",
            f"{ipc.show('towers solved')} solved, length = optimum on "
            f"{ipc.show('towers length = optimum')}",
        ],
        [
            f"{pf['problems']} random {pf['blocks']}-block / {pf['places']}-place problems, "
            "`astar/deadlocks`",
            "`bench-finite`",
            f"{finite.show('solved')} solved, median {finite.show('wall', 2)} wall / "
            f"{finite.show('cpu', 2)} CPU (max {finite.high('wall', 2)} / "
            f"{finite.high('cpu', 2)}), median {finite.plain('expanded')} expanded",
        ],
    ]
    for k, places in enumerate(pt["places"].split(",")):
        towers = r.of("bench-towers", f"{places} places: towers ")
        what = (
            f"{pt['problems']} random {pt['blocks']:,}-block problems, {int(places):,} places, "
            "`towers`"
            if k == 0
            else f"the same, {int(places):,} places"
        )
        rows.append(
            [
                what,
                "`bench-towers`",
                f"{towers.show('cpu', 2)} CPU ({towers.show('wall', 1)} wall), length "
                f"{towers.show('length / bound', 2)} the lower bound (max "
                f"{towers.high('length / bound', 2)}), valid {towers.show('solved')}",
            ]
        )
    return markdown(["what", "measurement", "result"], rows)


def large_table(results: Results) -> str:
    r, rows = results, []
    for size in r.params("bench-large")["sizes"].split(","):
        shape = size.partition(":")[0]
        blocks, places = shape.split("x")
        f = r.of("bench-large", f"{shape}: astar/deadlocks ")
        rows.append(
            [
                blocks,
                places,
                f.show("solved"),
                f.show("length = root bound"),
                f.show("wall", 2),
                f.high("wall", 2),
                f.show("cpu", 2),
                f.high("cpu", 2),
                f.plain("expanded"),
                f.plain("generated"),
                f.show("memory"),
                ANCHOR.get(int(blocks), "–"),
            ]
        )
    header = [
        "blocks",
        "places",
        "solved, valid",
        "length = root bound",
        "wall median",
        "wall worst",
        "CPU median",
        "CPU worst",
        "expanded median",
        "generated median",
        "memory max",
        "Slaney & Thiébaux (C)",
    ]
    return markdown(header, rows)
