"""Few places: the table of docs/few-places.md, from whole-process runs of `bwplan run`.

For each size BLOCKSxPLACES it writes seeded random problems (`bwplan generate`, seeds
1..N), runs `bwplan run PROBLEM --json` on each in its own process (with --timeout and
--max-memory), validates every plan with bwplan's independent validator, and prints one
line per size: solved (optimal, or for an anytime size: proven optimal), median and worst
wall and CPU seconds (an unsolved run counts with the time it was stopped at), peak memory
(the largest process, from wait4), and for anytime sizes the median and largest gap
(L - LB) / LB between the plan and the proven lower bound. Wall times on a shared machine
are loaded ones: the load average is printed.

Usage:
  python scripts/bench_fewplaces.py [--seeds 20] [--timeout 60] [--max-memory 2048]
      [--sizes 18x4,20x6,24x6,30x8,40x10,60x15:anytime] [--anytime-timeout 30]
      [--cpu-limit SECONDS] [--out FILE.json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import blockworld as bw

BWPLAN = [sys.executable, "-m", "blockworld"]


def run(
    command: list[str], timeout: float, cpu: float | None = None
) -> tuple[int, bytes, float, float, float]:
    """(exit code, stdout, wall s, CPU s, peak MB) of one whole process; killed past timeout
    wall seconds, or past `cpu` CPU seconds (RLIMIT_CPU: a bound a loaded machine keeps)."""

    def limit() -> None:
        if cpu is not None:
            resource.setrlimit(resource.RLIMIT_CPU, (math.ceil(cpu), math.ceil(cpu) + 1))

    start = time.perf_counter()
    with tempfile.TemporaryFile() as out:
        child = subprocess.Popen(command, stdout=out, stderr=subprocess.DEVNULL, preexec_fn=limit)
        deadline = start + timeout
        while True:
            pid, status, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() > deadline:
                child.kill()
            time.sleep(0.01)
        wall = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        text = out.read()
    return child.returncode, text, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def one(
    problem: Path, anytime: bool, timeout: float, memory: float, cpu_limit: float | None
) -> dict:
    command = [
        *BWPLAN,
        "run",
        str(problem),
        "--json",
        "-q",
        "--timeout",
        f"{timeout:g}",
        "--max-memory",
        f"{memory:g}",
    ]
    if anytime:
        command.append("--anytime")
    code, text, wall, cpu, peak = run(command, timeout + 30, None if anytime else cpu_limit)
    row = {
        "problem": problem.stem,
        "exit": code,
        "wall": wall,
        "cpu": cpu,
        "memory_mb": peak,
        "status": None,
        "length": None,
        "valid": None,
        "lower_bound": None,
        "proven_optimal": None,
    }
    try:
        payload = json.loads(text)
    except ValueError:
        return row
    row.update(
        status=payload["status"],
        length=payload.get("length"),
        lower_bound=payload.get("lower_bound"),
        proven_optimal=payload.get("proven_optimal"),
    )
    if payload.get("plan"):
        row["valid"] = _valid(bw.load(problem), payload["plan"])
    return row


def _valid(task, plan: list[list[str]]) -> bool:
    """The plan through a sas_plan file and bwplan's validator (reads it as a user's file)."""
    with tempfile.NamedTemporaryFile("w", suffix=".plan", delete=False) as file:
        file.write("".join(f"(move {' '.join(step)})\n" for step in plan))
    try:
        return bw.validate(task, file.name).valid
    finally:
        os.unlink(file.name)


def line(blocks: int, places: int, rows: list[dict], anytime: bool) -> str:
    if anytime:
        good = [r for r in rows if r["status"] == "solved" and r["valid"]]
        solved = sum(bool(r["proven_optimal"]) for r in good)
        gaps = [(r["length"] - r["lower_bound"]) / r["lower_bound"] for r in good]
        gap = (
            f"median {statistics.median(gaps):.1%}, max {max(gaps):.1%} ({len(good)} plans)"
            if gaps
            else "no plan"
        )
    else:
        solved = sum(r["status"] == "solved" and bool(r["valid"]) for r in rows)
        gap = "-"
    wall, cpu = sorted(r["wall"] for r in rows), sorted(r["cpu"] for r in rows)
    unsolved = "" if solved == len(rows) or anytime else " (some unsolved)"
    return (
        f"| {blocks} | {places} | {'anytime' if anytime else 'optimal'} | {solved}/{len(rows)} "
        f"| {statistics.median(wall):.2f} s | {wall[-1]:.2f} s{unsolved} "
        f"| {statistics.median(cpu):.2f} s | {cpu[-1]:.2f} s{unsolved} "
        f"| {max(r['memory_mb'] for r in rows):.0f} MB | {gap} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="18x4,20x6,24x6,30x8,40x10,60x15:anytime")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--anytime-timeout", type=float, default=30.0)
    parser.add_argument("--max-memory", type=float, default=2048.0)
    parser.add_argument(
        "--cpu-limit",
        type=float,
        help="also stop an optimal run after this many CPU seconds (on a loaded "
        "machine wall time says little); --timeout stays the wall bound",
    )
    parser.add_argument("--out", help="write every run as JSON here")
    args = parser.parse_args()
    results, lines = [], []
    print(f"load average at start {os.getloadavg()[0]:.1f} ({os.cpu_count()} cores)", flush=True)
    with tempfile.TemporaryDirectory() as folder:
        for size in args.sizes.split(","):
            shape, _, mode = size.partition(":")
            blocks, places = map(int, shape.split("x"))
            anytime = mode == "anytime"
            rows = []
            for seed in range(1, args.seeds + 1):
                problem = Path(folder, f"random-{blocks}-{places}-{seed}.pddl")
                subprocess.run(
                    [
                        *BWPLAN,
                        "generate",
                        "-n",
                        str(blocks),
                        "-m",
                        str(places),
                        "--seed",
                        str(seed),
                        "-o",
                        str(problem),
                    ],
                    check=True,
                )
                row = one(
                    problem,
                    anytime,
                    args.anytime_timeout if anytime else args.timeout,
                    args.max_memory,
                    args.cpu_limit,
                )
                row.update(blocks=blocks, places=places, seed=seed, anytime=anytime)
                print(json.dumps(row), file=sys.stderr, flush=True)
                rows.append(row)
            results += rows
            lines.append(line(blocks, places, rows, anytime))
            print(lines[-1], flush=True)
    print(f"load average at end {os.getloadavg()[0]:.1f}")
    print(
        "| blocks | places | mode | solved | median wall | worst wall | median CPU | worst CPU "
        "| peak memory | anytime gap |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(lines))
    if args.out:
        Path(args.out).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
