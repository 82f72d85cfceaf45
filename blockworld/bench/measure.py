"""One benchmark run: `bwplan run --json` in a fresh process, timed and measured as a whole.

Whole-process figures, as a user would see them: wall time from spawn to exit (start-up and
imports included, as for any other planner), CPU time and peak resident memory from the
kernel's accounting of the finished child (`os.wait4`), which also covers the processes the
child ran and waited for (Fast Downward under unified-planning). The problem travels as text,
so a run needs no shared file system (the dask executor may run it on another machine).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from typing import Any

# A run that ignores its --timeout is killed this long after it.
GRACE_SECONDS = 10.0


@dataclass(frozen=True)
class RunSpec:
    problem: str  # name
    text: str  # PDDL problem text (blockworld domain)
    planner: str  # label: planner or planner/heuristic
    timeout: float


@dataclass
class Measured:
    status: str  # solved | unsolvable | timeout | limit | error
    plan: list[list[str]] | None  # [[block, from, to], ...] by name
    expanded: int | None
    generated: int | None
    seconds: float  # whole-process wall time
    cpu: float  # user + system CPU time of the process and its waited-for children
    memory_mb: float  # peak resident set size
    reason: str = ""


def planner_and_heuristic(label: str) -> tuple[str, str | None]:
    """`astar/paper` -> ("astar", "paper"); `up:fast-downward-opt` -> (that, None)."""
    planner, _, heuristic = label.partition("/")
    return planner, heuristic or None


def command(label: str, problem_path: str, timeout: float) -> list[str]:
    planner, heuristic = planner_and_heuristic(label)
    args = [
        sys.executable,
        "-m",
        "blockworld",
        "run",
        problem_path,
        "--planner",
        planner,
        "--json",
        "--timeout",
        f"{timeout:g}",
    ]
    return args + (["--heuristic", heuristic] if heuristic else [])


def _kill_group(process: subprocess.Popen[Any]) -> None:
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def run(spec: RunSpec) -> Measured:
    """Run one planner on one problem in its own process (its own session, killed whole)."""
    with tempfile.TemporaryDirectory(prefix="bwplan-bench-") as tmp:
        problem_path = os.path.join(tmp, f"{spec.problem}.pddl")
        with open(problem_path, "w") as handle:
            handle.write(spec.text)
        with (
            open(os.path.join(tmp, "out"), "w+") as out,
            open(os.path.join(tmp, "err"), "w+") as err,
        ):
            start = time.perf_counter()
            process = subprocess.Popen(
                command(spec.planner, problem_path, spec.timeout),
                stdout=out,
                stderr=err,
                start_new_session=True,
                cwd=tmp,
            )
            killer = threading.Timer(spec.timeout + GRACE_SECONDS, _kill_group, (process,))
            killer.start()
            try:
                _, wait_status, usage = os.wait4(process.pid, 0)
            finally:
                killer.cancel()
            seconds = time.perf_counter() - start
            process.returncode = os.waitstatus_to_exitcode(wait_status)
            out.seek(0), err.seek(0)
            stdout, stderr = out.read(), err.read()
    cpu = usage.ru_utime + usage.ru_stime
    memory = usage.ru_maxrss / 1024  # kilobytes on Linux
    if process.returncode < 0:
        return Measured(
            "timeout",
            None,
            None,
            None,
            seconds,
            cpu,
            memory,
            f"killed {GRACE_SECONDS:g} s after its --timeout",
        )
    try:
        data = json.loads(stdout)
    except json.JSONDecodeError:
        lines = stderr.strip().splitlines() or [f"exit code {process.returncode}, no output"]
        return Measured("error", None, None, None, seconds, cpu, memory, lines[0])
    return Measured(
        data["status"],
        data["plan"] if data["status"] == "solved" else None,
        data.get("expanded"),
        data.get("generated"),
        seconds,
        cpu,
        memory,
        data.get("reason", ""),
    )
