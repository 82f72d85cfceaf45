"""What a measurement gives back, and what the tables read.

A measurement returns a `Result`: named figures, each a median over its runs (or a count, a
percentile, a largest value: `stat` says which) with the number of runs, its smallest and
largest sample, and optionally the name of a reference figure of the same measurement, taken
in the same run; the runner adds the ratio figure / reference. `rows` carry per-problem detail
a table lists; `notes` anything else worth keeping (a library's version, a warning).

Nothing here imports blockworld or numpy: the runner imports this module in its own process
before any measurement sets what it needs (camera: one BLAS thread).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
PROBLEMS = ROOT / "problems"


@dataclass(frozen=True)
class Figure:
    value: float
    runs: int
    unit: str = "s"  # s, ms, us, MB, B, x (a ratio), "" (a count or a plain number)
    stat: str = "median"  # median, mean, p25, p75, p90, p99, max, count, total
    low: float | None = None  # smallest and largest sample
    high: float | None = None
    reference: str | None = None  # a figure of the same measurement, taken in the same run

    def as_json(self, ratio: float | None) -> dict[str, Any]:
        data: dict[str, Any] = {
            "value": self.value,
            "stat": self.stat,
            "runs": self.runs,
            "unit": self.unit,
        }
        if self.low is not None:
            data.update(low=self.low, high=self.high)
        if self.reference is not None:
            data.update(reference=self.reference, ratio=ratio)
        return data


@dataclass(frozen=True)
class Result:
    figures: dict[str, Figure]
    rows: list[dict[str, Any]] = field(default_factory=list)
    notes: dict[str, Any] = field(default_factory=dict)

    def as_json(self) -> dict[str, Any]:
        """The figures with their ratios (a reference of value 0 gives no ratio)."""
        figures = {}
        for name, figure in self.figures.items():
            ratio = None
            if figure.reference is not None:
                base = self.figures[figure.reference].value  # KeyError: a misnamed reference
                ratio = figure.value / base if base else None
            figures[name] = figure.as_json(ratio)
        return {"figures": figures, "rows": self.rows, "notes": self.notes}


def median(values: Iterable[float], unit: str = "s", reference: str | None = None) -> Figure:
    found = list(values)
    if not found:
        raise ValueError("no samples")
    return Figure(
        statistics.median(found), len(found), unit, "median", min(found), max(found), reference
    )


def quantile(values: Iterable[float], q: float, unit: str = "s") -> Figure:
    """The sample at rank q (the scripts' rule: index int(q * n) of the sorted samples)."""
    ordered = sorted(values)
    if not ordered:
        raise ValueError("no samples")
    return Figure(
        ordered[min(len(ordered) - 1, int(q * len(ordered)))],
        len(ordered),
        unit,
        f"p{round(q * 100)}",
    )


def largest(values: Iterable[float], unit: str = "s") -> Figure:
    found = list(values)
    return Figure(max(found), len(found), unit, "max", min(found), max(found))


def count(n: int, of: int, unit: str = "") -> Figure:
    """n of `of` (solved 35 of 35): `runs` is the `of`."""
    return Figure(n, of, unit, "count")


def say(*parts: object) -> None:
    """A progress line on stderr (the runner's stdout has the figures)."""
    print(*parts, file=sys.stderr, flush=True)


def bwplan() -> list[str]:
    """The command a user runs: this environment's `bwplan` script (else `python -m
    blockworld`)."""
    script = Path(sys.executable).with_name("bwplan")
    return [str(script)] if script.exists() else [sys.executable, "-m", "blockworld"]


def wall(
    argv: list[str],
    cwd: Path | str | None = None,
    env: dict[str, str] | None = None,
    timeout: float = 600,
) -> float:
    """Wall seconds of one whole process (its output dropped; a failure raises)."""
    start = time.perf_counter()
    subprocess.run(argv, cwd=cwd, env=env, check=True, stdout=subprocess.DEVNULL, timeout=timeout)
    return time.perf_counter() - start


def random_task(blocks: int, places: int, seed: int, partial: bool = False) -> Any:
    """The seeded random problem `bwplan generate` makes, checked and grounded."""
    from blockworld.bench.generate import generate
    from blockworld.pddl.check import check_domain
    from blockworld.pddl.syntax import parse_pddl
    from blockworld.task.ground import builtin_domain, ground

    domain = builtin_domain()
    return ground(domain, parse_pddl(generate(blocks, places, seed, partial)), check_domain(domain))


def sizes(text: str) -> list[tuple[int, int]]:
    """ "9x5,12x6" as [(9, 5), (12, 6)]."""
    return [(int(b), int(p)) for b, p in (size.split("x") for size in text.split(",") if size)]


def load_average() -> float:
    return os.getloadavg()[0]


# ------------------------------------------------------------------ reading a results file
class Results:
    """A results file as the tables read it: `figure(measurement, name)` is one figure's
    JSON (value, stat, runs, unit, low, high, reference, ratio)."""

    def __init__(self, data: Mapping[str, Any], path: str = "results") -> None:
        self.data, self.path = data, path

    def measurement(self, name: str) -> Mapping[str, Any]:
        found = self.data["measurements"].get(name)
        if found is None or "figures" not in found:
            raise MissingMeasurement(name)
        return found

    def figure(self, measurement: str, name: str) -> Mapping[str, Any]:
        return self.measurement(measurement)["figures"][name]

    def of(self, measurement: str, prefix: str = "") -> Figures:
        """The figures of one measurement (named after `prefix`), to format for a table."""
        return Figures(self, measurement, prefix)

    def value(self, measurement: str, name: str) -> float:
        return self.figure(measurement, name)["value"]

    def rows(self, measurement: str) -> list[dict[str, Any]]:
        return self.measurement(measurement)["rows"]

    def params(self, measurement: str) -> Mapping[str, Any]:
        return self.measurement(measurement)["params"]


class Figures:
    """One measurement's figures: `f(name)` the JSON, `f.show(name)` its value as the docs
    write it, `f.high(name)` / `f.low(name)` its largest / smallest sample, `f.ratio(name)`
    its ratio against its reference, `f.plain(name)` the bare number."""

    def __init__(self, results: Results, measurement: str, prefix: str = "") -> None:
        self.results, self.measurement, self.prefix = results, measurement, prefix

    def __call__(self, name: str) -> Mapping[str, Any]:
        return self.results.figure(self.measurement, self.prefix + name)

    def show(self, name: str, digits: int | None = None) -> str:
        return show(self(name), digits)

    def high(self, name: str, digits: int | None = None) -> str:
        return number(self(name)["high"], self(name)["unit"], digits)

    def low(self, name: str, digits: int | None = None) -> str:
        return number(self(name)["low"], self(name)["unit"], digits)

    def spread(self, name: str, digits: int | None = None) -> str:
        return spread(self(name), digits)

    def ratio(self, name: str, digits: int = 1) -> str:
        return number(self(name)["ratio"], "x", digits)

    def plain(self, name: str) -> str:
        return number(self(name)["value"], "")


class MissingMeasurement(KeyError):
    """A table needs a measurement the results file does not have."""


def show(figure: Mapping[str, Any], digits: int | None = None) -> str:
    """A figure as a docs table writes it: 0.142 s, 14.5 ms, 91 B, 18.3×, 35/35."""
    value, unit = figure["value"], figure["unit"]
    if figure["stat"] == "count":
        return f"{value:g}/{figure['runs']}"
    return number(value, unit, digits)


def number(value: float, unit: str, digits: int | None = None) -> str:
    """value in unit: seconds to 3 decimals below 1 s, else 2; ms to 2 below 1 ms, else 1;
    µs to 1; MB whole from 10 MB, else 2; B whole; a plain number whole from 100, else to 3
    significant digits (12.5, 0.881, 363,048)."""
    if unit == "x":
        return f"{value:.{1 if digits is None else digits}f}×"
    if unit == "" and digits is None:
        return f"{value:,.0f}" if float(value).is_integer() or abs(value) >= 100 else f"{value:.3g}"
    if digits is None:
        small = abs(value) < 1
        digits = {"s": 3 if small else 2, "ms": 2 if small else 1, "us": 1}.get(unit, 0)
        if unit == "MB" and abs(value) < 10:
            digits = 2
    text = f"{value:,.{digits}f}"
    return f"{text} {'µs' if unit == 'us' else unit}" if unit else text


def spread(figure: Mapping[str, Any], digits: int | None = None) -> str:
    """low–high of a figure's samples: 1.9–12.2 s."""
    unit = figure["unit"]
    low = number(figure["low"], unit, digits)
    if unit and unit != "x":
        low = low.rsplit(" ", 1)[0]
    return f"{low.rstrip('×')}–{number(figure['high'], unit, digits)}"


def markdown(header: list[str], rows: Iterable[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)
