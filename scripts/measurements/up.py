"""The IPC-2000 blocks suite through unified-planning: engine `bwplan` against
`fast-downward-opt` in one run (docs/unified-planning.md#performance)."""

from __future__ import annotations

import re
import statistics
import time
from typing import Any

from .core import PROBLEMS, Figure, Result, Results, count, markdown, median, say

FOLDER = PROBLEMS / "ipc2000-blocks"
ENGINES = ("bwplan", "fast-downward-opt")


def up_bench(timeout: float = 30.0, repeat: int = 1) -> Result:
    """Each instance is read once by unified-planning's PDDL reader (not timed), then solved
    by each engine in turn through `OneshotPlanner(name=...)`; the time is the wall time of
    the `solve` call (Fast Downward's includes starting its process, as a unified-planning
    user pays it). Every plan is checked by unified-planning's validator and its length
    against OPTIMAL.md. With `repeat` R each engine solves each instance R times and the
    median counts."""
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import get_environment

    import bwplan_up  # noqa: F401  (adds the bwplan engine to unified-planning's factory)

    get_environment().credits_stream = None
    best = _optimal_lengths()
    names = sorted(best, key=lambda k: tuple(map(int, k.split("-"))))
    rows: list[dict[str, Any]] = []
    for name in names:
        problem = PDDLReader().parse_problem(
            str(FOLDER / "domain.pddl"), str(FOLDER / f"probBLOCKS-{name}.pddl")
        )
        row: dict[str, Any] = {"instance": name, "optimal": best[name]}
        for engine in ENGINES:
            runs = [_solve(problem, engine, timeout) for _ in range(repeat)]
            _, status, length, valid = runs[-1]
            row[engine] = {
                "seconds": statistics.median(r[0] for r in runs),
                "status": status,
                "length": length,
                "valid": valid,
                "optimal": length == best[name] and valid,
            }
        rows.append(row)
        say(f"up-bench {name}: " + ", ".join(f"{e} {row[e]['seconds']:.3f} s" for e in ENGINES))
    figures: dict[str, Figure] = {}
    for engine in ENGINES:
        mine = [row[engine] for row in rows]
        figures[f"{engine} solved optimally"] = count(sum(m["optimal"] for m in mine), len(mine))
        figures[f"{engine} total"] = Figure(
            sum(m["seconds"] for m in mine), len(mine), "s", "total"
        )
        figures[f"{engine} seconds"] = median(m["seconds"] for m in mine)
    both = [row for row in rows if all(row[e]["optimal"] for e in ENGINES)]
    if both:
        for engine in ENGINES:
            figures[f"{engine} total, both solved"] = Figure(
                sum(row[engine]["seconds"] for row in both), len(both), "s", "total",
                reference=None if engine == "bwplan" else "bwplan total, both solved",
            )  # fmt: skip
    return Result(figures, rows)


def _optimal_lengths() -> dict[str, int]:
    cells = re.findall(r"\|\s*(\d+-\d+)\s*\|\s*(\d+)\s*(?=\|)", (FOLDER / "OPTIMAL.md").read_text())
    return {name: int(length) for name, length in cells}


def _solve(problem: Any, engine: str, timeout: float) -> tuple[float, str, int | None, bool]:
    """(seconds, status, plan length, plan valid by unified-planning's validator)."""
    from unified_planning.engines import PlanGenerationResultStatus as Status
    from unified_planning.shortcuts import OneshotPlanner, PlanValidator

    start = time.perf_counter()
    with OneshotPlanner(name=engine) as planner:
        result = planner.solve(problem, timeout=timeout)
    seconds = time.perf_counter() - start
    if result.status not in (Status.SOLVED_OPTIMALLY, Status.SOLVED_SATISFICING):
        return seconds, result.status.name, None, False
    with PlanValidator(problem_kind=problem.kind, plan_kind=result.plan.kind) as validator:
        valid = validator.validate(problem, result.plan).status.name == "VALID"
    return seconds, result.status.name, len(result.plan.actions), valid


def up_table(results: Results) -> str:
    rows = []
    for row in results.rows("up-bench"):
        cells = [row["instance"], str(row["optimal"])]
        for engine in ENGINES:
            got = row[engine]
            verdict = (
                str(got["length"])
                if got["optimal"]
                else "timeout"
                if got["status"] == "TIMEOUT"
                else got["status"]
                if got["length"] is None
                else f"{got['length']} ({'valid' if got['valid'] else 'INVALID'})"
            )
            cells += [f"{got['seconds']:.3f}", verdict]
        rows.append(cells)
    header = ["instance", "optimal"] + [f"{e} {c}" for e in ENGINES for c in ("s", "length")]
    return markdown(header, rows)
