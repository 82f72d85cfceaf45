"""The bench's output: the per-run table, the summary (medians, ratios), CSV and JSON."""

from __future__ import annotations

import csv
import io
import json
import statistics
from dataclasses import asdict, fields
from pathlib import Path
from typing import Any

from ..storage.files import write_atomic

RUN_COLUMNS = [
    ("problem", 24),
    ("planner", 22),
    ("status", 10),
    ("length", 6),
    ("bound", 5),
    ("optimum", 7),
    ("expanded", 9),
    ("generated", 10),
    ("seconds", 8),
    ("memory_mb", 9),
]


def _median(values: Any) -> Any:
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def _max(values: Any) -> Any:
    values = [v for v in values if v is not None]
    return max(values) if values else None


def _ratio(a: Any, b: Any) -> Any:
    return a / b if a is not None and b else None


def summarize(records: Any, planners: list[str], reference: str | None) -> list[dict[str, Any]]:
    """Per planner: counts and medians; against the reference, over the problems both
    solved: the speed-up (median per-problem ratio of the reference's whole-process time to
    this planner's; above 1 is faster) and how often the lengths agree. Plan quality against
    the lower bound and the optimum where known."""
    by_key = {(r.problem, r.planner): r for r in records}
    problems = list(dict.fromkeys(r.problem for r in records))
    summary = []
    for planner in planners:
        mine = [by_key[p, planner] for p in problems]
        solved = [r for r in mine if r.status == "solved"]
        row = {
            "planner": planner,
            "runs": len(mine),
            "solved": len(solved),
            "invalid": sum(r.valid is False for r in mine),
            "median_seconds": _median(r.seconds for r in mine),
            "median_cpu": _median(r.cpu for r in mine),
            "median_memory_mb": _median(r.memory_mb for r in mine),
            "median_expanded": _median(r.expanded for r in solved),
            "median_length_over_bound": _median(_ratio(r.length, r.bound) for r in solved),
            "max_length_over_bound": _max(_ratio(r.length, r.bound) for r in solved),
            "median_length_over_optimum": _median(_ratio(r.length, r.optimum) for r in solved),
            "max_length_over_optimum": _max(_ratio(r.length, r.optimum) for r in solved),
        }
        if reference is not None:
            both = [
                (r, by_key[r.problem, reference])
                for r in solved
                if by_key[r.problem, reference].status == "solved"
            ]
            row.update(
                {
                    "reference": reference,
                    "both_solved": len(both),
                    "same_length": sum(r.length == ref.length for r, ref in both),
                    "speedup": _median(_ratio(ref.seconds, r.seconds) for r, ref in both),
                    "cpu_speedup": _median(_ratio(ref.cpu, r.cpu) for r, ref in both),
                }
            )
        summary.append(row)
    return summary


def _cell(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3g}" if value < 1000 else f"{value:.0f}"
    return str(value)


def format_runs(records: Any) -> str:
    lines = ["  ".join(f"{name:<{width}}" for name, width in RUN_COLUMNS)]
    for record in records:
        values = asdict(record)
        lines.append(
            "  ".join(f"{_cell(values[name])[:width]:<{width}}" for name, width in RUN_COLUMNS)
        )
    return "\n".join(lines)


def format_summary(summary: list[dict[str, Any]]) -> str:
    lines = []
    for row in summary:
        text = (
            f"{row['planner']}: solved {row['solved']}/{row['runs']}"
            + (f", INVALID PLANS {row['invalid']}" if row["invalid"] else "")
            + f"; median {_cell(row['median_seconds'])} s wall, {_cell(row['median_cpu'])} s cpu, "
            f"{_cell(row['median_memory_mb'])} MB, {_cell(row['median_expanded'])} expanded"
        )
        if row["median_length_over_bound"] is not None:
            text += (
                f"; length/bound median {_cell(row['median_length_over_bound'])}"
                f" max {_cell(row['max_length_over_bound'])}"
            )
        if row["median_length_over_optimum"] is not None:
            text += (
                f"; length/optimum median {_cell(row['median_length_over_optimum'])}"
                f" max {_cell(row['max_length_over_optimum'])}"
            )
        if row.get("reference") and row["reference"] != row["planner"]:
            text += (
                f"; vs {row['reference']} on {row['both_solved']} both solved: speed-up x"
                f"{_cell(row['speedup'])} (cpu x{_cell(row['cpu_speedup'])}), "
                f"same length {row['same_length']}/{row['both_solved']}"
            )
        lines.append(text)
    return "\n".join(lines)


def write_outputs(
    directory: str | Path, records: Any, summary: Any, config: dict[str, Any]
) -> None:
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    names = [f.name for f in fields(records[0])] if records else []
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=names, lineterminator="\n")
    writer.writeheader()
    writer.writerows(asdict(r) for r in records)
    write_atomic(directory / "runs.csv", buffer.getvalue())
    payload = {"config": config, "runs": [asdict(r) for r in records], "summary": summary}
    write_atomic(directory / "bench.json", json.dumps(payload, indent=2) + "\n")
