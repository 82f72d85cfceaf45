"""The IPC-2000 blocks suite through unified-planning: engine `bwplan` against
`fast-downward-opt`, in one run.

Each instance is read once by unified-planning's PDDL reader (not timed), then solved by
each engine in turn through `OneshotPlanner(name=...)`; the time is the wall time of the
`solve` call (Fast Downward's includes starting its process, as any unified-planning user
pays it). Every plan is checked by unified-planning's validator and its length against
OPTIMAL.md. With --repeat R each engine solves each instance R times and the median counts.

    python scripts/up_bench.py [--timeout 30] [--repeat 1] [--markdown]
"""

from __future__ import annotations

import argparse
import re
import statistics
import time
from pathlib import Path
from typing import Any

from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.io import PDDLReader
from unified_planning.shortcuts import OneshotPlanner, PlanValidator, get_environment

import bwplan_up  # noqa: F401  (adds the bwplan engine to unified-planning's factory)

FOLDER = Path(__file__).resolve().parent.parent / "problems" / "ipc2000-blocks"
ENGINES = ("bwplan", "fast-downward-opt")


def optimal_lengths() -> dict[str, int]:
    cells = re.findall(r"\|\s*(\d+-\d+)\s*\|\s*(\d+)\s*(?=\|)", (FOLDER / "OPTIMAL.md").read_text())
    return {name: int(length) for name, length in cells}


def run(problem: Any, engine: str, timeout: float) -> tuple[float, str, int | None, bool]:
    """(seconds, status, plan length, plan valid by unified-planning's validator)."""
    start = time.perf_counter()
    with OneshotPlanner(name=engine) as planner:
        result = planner.solve(problem, timeout=timeout)
    seconds = time.perf_counter() - start
    if result.status not in (Status.SOLVED_OPTIMALLY, Status.SOLVED_SATISFICING):
        return seconds, result.status.name, None, False
    with PlanValidator(problem_kind=problem.kind, plan_kind=result.plan.kind) as validator:
        valid = validator.validate(problem, result.plan).status.name == "VALID"
    return seconds, result.status.name, len(result.plan.actions), valid


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds per solve")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = parser.parse_args()
    get_environment().credits_stream = None
    best = optimal_lengths()
    names = sorted(best, key=lambda k: tuple(map(int, k.split("-"))))
    rows: list[list[str]] = []
    times: dict[str, list[float]] = {e: [] for e in ENGINES}
    solved: dict[str, list[bool]] = {e: [] for e in ENGINES}
    for name in names:
        problem = PDDLReader().parse_problem(
            str(FOLDER / "domain.pddl"), str(FOLDER / f"probBLOCKS-{name}.pddl")
        )
        row = [name, str(best[name])]
        for engine in ENGINES:
            runs = [run(problem, engine, args.timeout) for _ in range(args.repeat)]
            seconds = statistics.median(r[0] for r in runs)
            _, status, length, valid = runs[-1]
            ok = length == best[name] and valid
            times[engine].append(seconds)
            solved[engine].append(ok)
            verdict = (
                str(length)
                if ok
                else "timeout"
                if status == "TIMEOUT"
                else status
                if length is None
                else f"{length} ({'valid' if valid else 'INVALID'})"
            )
            row += [f"{seconds:.3f}", verdict]
        rows.append(row)
        if not args.markdown:
            print("  ".join(f"{cell:>10}" for cell in row), flush=True)
    if args.markdown:
        print(
            "| instance | optimal | bwplan s | bwplan length | fast-downward-opt s "
            "| fast-downward-opt length |"
        )
        print("|---|---|---|---|---|---|")
        for row in rows:
            print("| " + " | ".join(row) + " |")
    print()
    for engine in ENGINES:
        capped = "" if all(solved[engine]) else f" (at least: timeouts count {args.timeout:g} s)"
        print(
            f"{engine}: {sum(solved[engine])} of {len(names)} solved optimally, total "
            f"{sum(times[engine]):.2f} s{capped}, median {statistics.median(times[engine]):.3f} s"
        )
    both = [i for i in range(len(names)) if all(solved[e][i] for e in ENGINES)]
    if both:
        totals = {e: sum(times[e][i] for i in both) for e in ENGINES}
        print(
            f"on the {len(both)} instances both solve: bwplan {totals['bwplan']:.2f} s, "
            f"fast-downward-opt {totals['fast-downward-opt']:.2f} s "
            f"({totals['fast-downward-opt'] / totals['bwplan']:.1f}x)"
        )


if __name__ == "__main__":
    main()
