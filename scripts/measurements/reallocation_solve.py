"""How long `hrc.reallocate` takes to give a refused step to another agent
(docs/assignment.md#re-allocation).

Each case: a plan scheduled by the `makespan` policy, stopped when the step a quarter of the
way in (in the executive's order) is about to start; the steps started before then are
fixed, and that step's agent gives it up. The solver is timed in process, `runs` times on the
same question (one CP-SAT worker, a fixed seed: the runs give one answer unless the quarter
second runs out on some; the row says how many runs gave the most common answer). Cases:

- the experiment (4 moves) with `cells/default.toml` (1 + 1) and `cells/team.toml` (2 + 2);
- a random 40-block problem on 8 places (`bwplan generate --blocks 40 --places 8 --seed 1`)
  planned by `towers`, with `cells/team.toml`.

Each row: the moves, the free steps, the makespan before and after, and whether CP-SAT's
answer replaced the list schedule's.
"""

from __future__ import annotations

import time
from collections import Counter
from typing import Any

from .core import PROBLEMS, ROOT, Result, Results, markdown, median, quantile, random_task, say

CASES = (
    ("experiment", "1 + 1", "default.toml"),
    ("experiment", "2 + 2", "team.toml"),
    ("random 40 / 8", "2 + 2", "team.toml"),
)


def reallocation_solve(runs: int = 20, blocks: int = 40, places: int = 8, seed: int = 1) -> Result:
    """Median and p90 solve time per case (module docstring)."""
    figures, rows = {}, []
    for problem, team, cell in CASES:
        key = f"{problem}, {team}"
        say("reallocation", key)
        task, plan = _planned(problem, blocks, places, seed)
        row, seconds = _case(task, plan, cell, runs)
        rows.append({"case": key, "cell": f"cells/{cell}", **row})
        figures[f"{key} median"] = median(seconds, "ms")
        figures[f"{key} p90"] = quantile(seconds, 0.9, "ms")
    return Result(figures, rows)


def _planned(problem: str, blocks: int, places: int, seed: int) -> tuple[Any, Any]:
    from blockworld.api import solve
    from blockworld.task.load import load_task

    if problem == "experiment":
        task = load_task(PROBLEMS / "experiment.pddl")
        return task, solve(task, "astar", "paper").plan
    task = random_task(blocks, places, seed)
    return task, solve(task, "towers").plan


def _case(task: Any, plan: Any, cell_name: str, runs: int) -> tuple[dict[str, Any], list[float]]:
    from blockworld.hrc.cellfile import read_cell_file
    from blockworld.hrc.reallocate import reallocate
    from blockworld.hrc.report import run_policy
    from blockworld.hrc.timeline import execute

    cell = read_cell_file(ROOT / "cells" / cell_name)
    run = run_policy(task, plan, "makespan", cell)
    entries = run.timeline.entries
    order = [e.index for e in entries]
    planned = [(0, 0)] * len(entries)
    for e in entries:
        planned[e.index] = (e.start, e.end)
    at = entries[len(entries) // 4]
    fixed = frozenset(e.index for e in entries if e.start < at.start)
    forbid = frozenset({(at.index, at.agent)})
    seconds: list[float] = []
    answers: Counter[Any] = Counter()
    for _ in range(runs):
        began = time.perf_counter()
        answer = reallocate(
            run.assembly, run.assignment, planned, fixed, forbid, {}, at.start, order=order
        )
        seconds.append((time.perf_counter() - began) * 1000)
        answers[answer] += 1
    for found in answers:
        execute(run.assembly, found.allocation).check()
    usual, times = answers.most_common(1)[0]
    row = {
        "moves": len(entries),
        "free": len(entries) - len(fixed),
        "makespan before": run.timeline.makespan / 1000,
        "makespan after": max(end for _, end in usual.planned) / 1000,
        "to": usual.allocation.agent(at.index),
        "same answer": times,  # all the runs, unless CP-SAT's quarter second ran out on some
        "runs": runs,
    }
    return row, seconds


def solve_table(results: Results) -> str:
    of = results.of("reallocation-solve")
    lines = []
    for row in results.rows("reallocation-solve"):
        key = row["case"]
        lines.append(
            [
                key.split(",")[0] + f" ({row['moves']})",
                key.split(", ")[1],
                f"`{row['cell']}`",
                str(row["free"]),
                f"{row['makespan before']:.1f} s → {row['makespan after']:.1f} s",
                of.show(f"{key} median"),
                of.show(f"{key} p90"),
                f"{row['same answer']}/{row['runs']}",
            ]
        )
    header = ["problem (moves)", "team", "cell file", "free steps", "makespan", "median", "p90"]
    header.append("same answer")
    return markdown(header, lines)
