"""Plans chosen for the cell's time (`--objective makespan`), measured on held-out problems.

    python scripts/makespan_objective.py [--problems N] [--large N] [--json FILE]

Three parts, each a list of rows (one per problem and team):

- `named`: the experiment with min_operator_share = 0.5, with and without
  one_agent_per_tower, and larger.pddl, with the default cell, 10 s each;
- `small`: random problems of 4 to 8 blocks on 5 places (`bench.generate`, seeds from 5000 on:
  none of them is a test's), for the default cell's operator and robot (1+1) and for two of
  each (2+2, the default durations), 10 s each;
- `large`: random problems of 12, 16 and 20 blocks on 5 places, 1+1, 60 s each.

The limits are CPU seconds of this process: bwplan's deadlines read `time.monotonic`, which
this script points at `time.process_time` before it starts, so a busy machine (the run
shares its cores) slows the run down without cutting the searches short; `seconds` is CPU
time, `wall_seconds` the wall time beside it.

Each row: whether the search proved its plan optimal and how long it took, the makespan and
the proven bound, the plan's moves, and the fewest-moves plan (A* with deadlocks) scheduled by
the `makespan` policy beside it. Every chosen schedule is replayed by the timeline checker
inside `choose`; the plan is validated here once more. Rows print as they come (stderr); the
summary prints at the end, and `--json` writes rows and summary.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
SEED = 5000  # held out: the tests use seeds below 1100
SMALL = (4, 5, 6, 7, 8)
LARGE = (12, 16, 20)
PLACES = 5


def _cells() -> dict[str, Any]:
    from blockworld.hrc.cellfile import CellFile, default_cell_file

    default = default_cell_file()
    agents = {}
    for name, like in (("human", "human"), ("robot", "robot"), ("human2", "human")):
        agents[name] = dataclasses.replace(default.agents[like], name=name)
    agents["robot2"] = dataclasses.replace(default.agents["robot"], name="robot2")
    share = dataclasses.replace(default, min_operator_share=0.5)
    return {
        "1+1": default,
        "2+2": CellFile("<two operators, two robots>", agents),
        "1+1, share 0.5": share,
        "1+1, share 0.5, one_agent_per_tower off": dataclasses.replace(
            share, one_agent_per_tower=False
        ),
    }


def measure(task: Any, cell: Any, limit: float) -> dict[str, Any]:
    """One problem with one cell: the choice within `limit` seconds and its reference."""
    import blockworld as bw
    from blockworld.hrc.objective import choose
    from blockworld.task.plan import validate_task

    began, cpu = time.perf_counter(), time.process_time()
    fewest = bw.solve(task, timeout=limit).plan
    choice = choose(task, cell, fewest, max(0.5, limit - (time.process_time() - cpu)))
    row: dict[str, Any] = {
        "proven": choice.proven,
        "seconds": round(time.process_time() - cpu, 3),
        "wall_seconds": round(time.perf_counter() - began, 3),
        "bound": choice.lower_bound / 1000,
        "expanded": choice.expanded,
    }
    if choice.run is not None:
        assert validate_task(task, choice.run.assembly.plan).valid
        row.update(moves=choice.run.assembly.n, makespan=choice.run.timeline.makespan / 1000)
    if choice.fewest is not None:
        row.update(
            fewest_moves=choice.fewest.assembly.n,
            fewest_makespan=choice.fewest.timeline.makespan / 1000,
            fewest_status=choice.fewest.assignment.status,
        )
    return row


def _random(blocks: int, seed: int, folder: Path) -> Any:
    from blockworld.bench.generate import generate
    from blockworld.task.load import load_task

    path = folder / f"r{blocks}-{PLACES}-{seed}.pddl"
    path.write_text(generate(blocks, PLACES, seed))
    return load_task(path)


def _say(part: str, name: str, team: str, row: dict[str, Any]) -> None:
    shown = ", ".join(f"{k} {v}" for k, v in row.items())
    print(f"{part} {name} {team}: {shown}", file=sys.stderr, flush=True)


def run(problems: int, large: int, small_limit: float, large_limit: float) -> list[dict[str, Any]]:
    from blockworld.task.load import load_task

    cells = _cells()
    rows: list[dict[str, Any]] = []

    def add(part: str, name: str, team: str, blocks: int, task: Any, limit: float) -> None:
        row = {"part": part, "problem": name, "team": team, "blocks": blocks}
        row.update(measure(task, cells[team], limit))
        rows.append(row)
        _say(part, name, team, row)

    experiment = load_task(ROOT / "problems" / "experiment.pddl")
    for team in ("1+1, share 0.5", "1+1, share 0.5, one_agent_per_tower off"):
        add("named", "experiment.pddl", team, experiment.world.n, experiment, small_limit)
    larger = load_task(ROOT / "problems" / "larger.pddl")
    add("named", "larger.pddl", "1+1", larger.world.n, larger, small_limit)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for blocks in SMALL:
            for k in range(problems):
                task = _random(blocks, SEED + k, folder)
                for team in ("1+1", "2+2"):
                    add("small", f"{blocks}/{PLACES} #{k}", team, blocks, task, small_limit)
        for blocks in LARGE:
            for k in range(large):
                task = _random(blocks, SEED + k, folder)
                add("large", f"{blocks}/{PLACES} #{k}", "1+1", blocks, task, large_limit)
    return rows


def summary(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per part, size and team: proofs, time, gap, and how often and by how much the plan
    chosen for time beats the fewest-moves plan scheduled by `makespan`."""
    groups: dict[tuple[str, int, str], list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault((row["part"], row["blocks"], row["team"]), []).append(row)
    found = []
    for (part, blocks, team), group in groups.items():
        both = [r for r in group if "makespan" in r and "fewest_makespan" in r]
        saved = [r["fewest_makespan"] - r["makespan"] for r in both]
        share = [100 * s / r["fewest_makespan"] for s, r in zip(saved, both, strict=True)]
        better = [k for k, s in enumerate(saved) if s > 1e-9]
        gaps = [100 * (r["makespan"] - r["bound"]) / r["bound"] for r in group if "makespan" in r]
        found.append(
            _rounded(
                {
                    "part": part,
                    "blocks": blocks,
                    "team": team,
                    "problems": len(group),
                    "proven": sum(r["proven"] for r in group),
                    "median_seconds": statistics.median(r["seconds"] for r in group),
                    "median_wall_seconds": statistics.median(r["wall_seconds"] for r in group),
                    "largest_seconds": max(r["seconds"] for r in group),
                    "with_plan": sum("makespan" in r for r in group),
                    "median_gap_percent": statistics.median(gaps) if gaps else None,
                    "largest_gap_percent": max(gaps) if gaps else None,
                    "sooner": len(better),
                    "median_saving_s": statistics.median(saved[k] for k in better) if better else 0,
                    "largest_saving_s": max(saved[k] for k in better) if better else 0,
                    "median_saving_percent": statistics.median(share[k] for k in better)
                    if better
                    else 0,
                    "largest_saving_percent": max(share[k] for k in better) if better else 0,
                    "with_extra_moves": sum(
                        both[k]["moves"] > both[k]["fewest_moves"] for k in better
                    ),
                    "most_extra_moves": max(
                        (both[k]["moves"] - both[k]["fewest_moves"] for k in better), default=0
                    ),
                }
            )
        )
    return found


def _rounded(row: dict[str, Any]) -> dict[str, Any]:
    return {k: round(v, 2) if isinstance(v, float) else v for k, v in row.items()}


def machine() -> dict[str, Any]:
    return {
        "cores": os.cpu_count(),
        "load_average": os.getloadavg(),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=20, help="random problems per small size")
    parser.add_argument("--large", type=int, default=5, help="random problems per large size")
    parser.add_argument("--small-limit", type=float, default=10.0, help="seconds (named, small)")
    parser.add_argument("--large-limit", type=float, default=60.0, help="seconds (large)")
    parser.add_argument("--json", type=Path, help="write the rows and the summary here")
    args = parser.parse_args()
    time.monotonic = time.process_time  # the limits in CPU seconds (module docstring)
    before = machine()
    began = time.process_time()
    rows = run(args.problems, args.large, args.small_limit, args.large_limit)
    table = summary(rows)
    after = machine()
    for line in table:
        print(json.dumps(line))
    if args.json:
        payload = {
            "machine": before,
            "load_average_after": after["load_average"],
            "cpu_seconds": round(time.process_time() - began, 1),
            "parameters": vars(args) | {"json": str(args.json)},
            "summary": table,
            "rows": rows,
        }
        args.json.write_text(json.dumps(payload, indent=1) + "\n")


if __name__ == "__main__":
    main()
