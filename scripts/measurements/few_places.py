"""Few places: whole-process runs of `bwplan run` on seeded random problems with few places,
optimal and anytime (docs/few-places.md#figures)."""

from __future__ import annotations

import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import Figure, Result, Results, count, largest, markdown, median, say

BWPLAN = [sys.executable, "-m", "blockworld"]
# each size BLOCKSxPLACES, then :anytime and :KEY=VALUE settings of its own (seeds, timeout, cpu)
SIZES = "18x4,20x6,24x6,30x8,40x10:timeout=90:cpu=20,60x15:anytime:seeds=5"


def few_places(
    sizes: str = SIZES,
    seeds: int = 20,
    timeout: float = 60.0,
    cpu: float = 10.0,
    anytime_timeout: float = 30.0,
    max_memory: float = 2048.0,
) -> Result:
    """For each size, seeded random problems (`bwplan generate`, seeds 1..seeds) each run by
    `bwplan run PROBLEM --json` in its own process with --timeout and --max-memory, an
    optimal run also stopped after `cpu` CPU seconds (RLIMIT_CPU: a bound a loaded machine
    keeps), an anytime run given `anytime_timeout` seconds; every plan checked by bwplan's
    validator. Per size: solved (optimal, or for anytime: proven optimal; an unsolved run
    counts with the time it was stopped at), wall and CPU seconds, peak memory (the largest
    process, from wait4), and for anytime the gap (L - LB) / LB between the plan and the
    proven lower bound."""
    figures: dict[str, Figure] = {}
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as folder:
        for spec in sizes.split(","):
            shape, *options = spec.split(":")
            blocks, places = map(int, shape.split("x"))
            anytime = "anytime" in options
            settings = dict(o.split("=") for o in options if "=" in o)
            n = int(settings.get("seeds", seeds))
            limit = float(settings.get("timeout", anytime_timeout if anytime else timeout))
            cpu_limit = None if anytime else float(settings.get("cpu", cpu))
            mine = []
            for seed in range(1, n + 1):
                problem = Path(folder, f"random-{blocks}-{places}-{seed}.pddl")
                generate = ["generate", "-n", str(blocks), "-m", str(places), "--seed", str(seed)]
                subprocess.run([*BWPLAN, *generate, "-o", str(problem)], check=True)
                row = _one(problem, anytime, limit, max_memory, cpu_limit)
                row.update(
                    blocks=blocks,
                    places=places,
                    seed=seed,
                    anytime=anytime,
                    timeout=limit,
                    cpu_limit=cpu_limit,
                )
                say(json.dumps(row))
                mine.append(row)
            rows += mine
            figures.update(_figures(shape, mine, anytime))
    return Result(figures, rows)


def _figures(shape: str, rows: list[dict[str, Any]], anytime: bool) -> dict[str, Figure]:
    good = [r for r in rows if r["status"] == "solved" and r["valid"]]
    solved = sum(bool(r["proven_optimal"]) for r in good) if anytime else len(good)
    found = {
        f"{shape} solved": count(solved, len(rows)),
        f"{shape} wall": median(r["wall"] for r in rows),
        f"{shape} cpu": median(r["cpu"] for r in rows),
        f"{shape} memory": largest((r["memory_mb"] for r in rows), "MB"),
    }
    gaps = [(r["length"] - r["lower_bound"]) / r["lower_bound"] for r in good if anytime]
    if gaps:
        found[f"{shape} gap"] = median(gaps, "")
    return found


def _run(
    command: list[str], timeout: float, cpu: float | None
) -> tuple[int, bytes, float, float, float]:
    """(exit code, stdout, wall s, CPU s, peak MB) of one whole process; killed past
    `timeout` wall seconds, or past `cpu` CPU seconds."""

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
        seconds = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        text = out.read()
    return child.returncode, text, seconds, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def _one(
    problem: Path, anytime: bool, timeout: float, memory: float, cpu_limit: float | None
) -> dict[str, Any]:
    import blockworld as bw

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
    code, text, seconds, cpu, peak = _run(command, timeout + 30, cpu_limit)
    row: dict[str, Any] = {
        "problem": problem.stem,
        "exit": code,
        "wall": seconds,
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


def _valid(task: Any, plan: list[list[str]]) -> bool:
    """The plan through a sas_plan file and bwplan's validator (reads it as a user's file)."""
    import blockworld as bw

    with tempfile.NamedTemporaryFile("w", suffix=".plan", delete=False) as file:
        file.write("".join(f"(move {' '.join(step)})\n" for step in plan))
    try:
        return bw.validate(task, file.name).valid
    finally:
        os.unlink(file.name)


def few_places_table(results: Results) -> str:
    rows_of: dict[tuple[int, int], list[dict[str, Any]]] = {}
    for row in results.rows("few-places"):
        rows_of.setdefault((row["blocks"], row["places"]), []).append(row)
    lines = []
    for (blocks, places), rows in rows_of.items():
        f = results.of("few-places", f"{blocks}x{places} ")
        anytime = rows[0]["anytime"]
        unsolved = "" if anytime or f("solved")["value"] == len(rows) else " (unsolved)"
        mode = f"anytime, {rows[0]['timeout']:g} s" if anytime else "optimal"
        try:
            g = f("gap")
            gap = f"median {g['value']:.1%}, max {g['high']:.1%}"
        except KeyError:
            gap = "no plan" if anytime else "-"
        lines.append(
            [
                str(blocks),
                str(places),
                mode,
                str(len(rows)),
                f"{f('solved')['value']:g}/{len(rows)}",
                f"{f('wall')['value']:.2f} s",
                f"{f('wall')['high']:.1f} s{unsolved}",
                f"{f('cpu')['value']:.2f} s",
                f"{f('cpu')['high']:.1f} s{unsolved}",
                f"{f('memory')['value']:.0f} MB",
                gap,
            ]
        )
    header = [
        "blocks",
        "places",
        "mode",
        "seeds",
        "solved",
        "median wall",
        "worst wall",
        "median CPU",
        "worst CPU",
        "peak memory",
        "anytime gap",
    ]
    return markdown(header, lines)
