"""The measurements behind the docs' figures, as one tool.

    python scripts/measure.py run --list                      # every measurement: its doc, its time
    python scripts/measure.py run --out results.json          # the quick ones
    python scripts/measure.py run startup camera -p runs=5 --out results.json
    python scripts/measure.py run --all --out results.json    # every one (about an hour)
    python scripts/measure.py compare old.json new.json       # figure by figure, with ratios
    python scripts/measure.py table camera results.json       # the docs table, in Markdown

`run` runs each measurement in a fresh process, one after the other, and writes one JSON
document: the machine (cores, load average, Python, package versions, git commit) and per
measurement its parameters, its load average before and after, and its figures: medians
(or counts, percentiles) with the number of runs, the smallest and largest sample, and the
ratio against the reference measured in the same run where it has one. The file is written
again after each measurement, so a long run interrupted keeps what it finished.

Exit codes: 0 done; 1 a measurement failed (its error is in the results, the others ran);
2 bad usage or input (nothing run, nothing written).
"""

from __future__ import annotations

import argparse
import datetime
import importlib.metadata
import json
import math
import multiprocessing
import os
import platform
import subprocess
import sys
import time
import traceback
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from measurements import BY_NAME, MEASUREMENTS, TABLES, TABLES_BY_NAME, tables_of
from measurements.core import ROOT, MissingMeasurement, Result, Results, number, show, spread

FORMAT = "bwplan-measure/1"
PACKAGES = (
    "bwplan",
    "unified-planning",
    "lark",
    "networkx",
    "numpy",
    "click",
    "starlette",
    "uvicorn",
    "asyncua",
    "opencv-python-headless",
    "selenium",
    "up-fast-downward",
    "ortools",
    "hypothesis",
)


class Refused(Exception):
    """Bad usage or input: one line, exit 2."""


# ------------------------------------------------------------------ run
def machine() -> dict[str, Any]:
    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(
                ["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=10
            )
        except (OSError, subprocess.TimeoutExpired):
            return None
        return done.stdout.strip() if done.returncode == 0 else None

    packages = {}
    for name in PACKAGES:
        try:
            packages[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            pass
    status = git("status", "--porcelain", "--untracked-files=no")
    return {
        "cpus": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
        "python": platform.python_version(),
        "implementation": platform.python_implementation(),
        "platform": platform.platform(),
        "packages": packages,
        "commit": git("rev-parse", "HEAD"),
        "dirty": None if status is None else bool(status),
    }


def parse_params(pairs: list[str], chosen: list[str]) -> dict[str, dict[str, Any]]:
    """-p KEY=VALUE (every chosen measurement that has KEY) or NAME.KEY=VALUE, each value
    read as its default's type."""
    params = {name: BY_NAME[name].defaults() for name in chosen}
    for pair in pairs:
        key, equals, text = pair.partition("=")
        if not equals:
            raise Refused(f"-p {pair}: expected KEY=VALUE")
        name, dot, key = key.rpartition(".") if "." in key else ("", "", key)
        targets = [name] if dot else [n for n in chosen if key in params[n]]
        if dot and name not in params:
            raise Refused(f"-p {pair}: {name!r} is not among the measurements run")
        if not targets or key not in params[targets[0]]:
            has = "; ".join(f"{n}: {', '.join(params[n]) or 'none'}" for n in (targets or chosen))
            raise Refused(f"-p {pair}: no such parameter (parameters: {has})")
        for target in targets:
            params[target][key] = _typed(params[target][key], text, pair)
    return params


def _typed(default: Any, text: str, pair: str) -> Any:
    try:
        if isinstance(default, bool):
            if text.lower() not in ("true", "false", "1", "0", "yes", "no"):
                raise ValueError
            return text.lower() in ("true", "1", "yes")
        if isinstance(default, int):
            return int(text)
        if isinstance(default, float):
            value = float(text)
            if not math.isfinite(value):
                raise ValueError
            return value
    except ValueError:
        raise Refused(f"-p {pair}: expected {type(default).__name__}") from None
    return text


def execute(name: str, params: dict[str, Any]) -> dict[str, Any]:
    """One measurement, in this (fresh) process: its result, or its error."""
    try:
        result = BY_NAME[name].function()(**params)
        if not isinstance(result, Result):
            raise TypeError(
                f"{BY_NAME[name].target} returned {type(result).__name__}, not a Result"
            )
        return result.as_json()
    except Exception as err:  # reported in the results; the next measurement runs
        return {
            "error": f"{type(err).__name__}: {err}".splitlines()[0],
            "traceback": traceback.format_exc(),
        }


def write(path: Path, document: dict[str, Any]) -> None:
    temporary = path.with_name(path.name + ".part")
    temporary.write_text(json.dumps(document, indent=1) + "\n")
    os.replace(temporary, path)


def run(args: argparse.Namespace) -> int:
    if args.list:
        print(listing())
        return 0
    unknown = [n for n in args.names if n not in BY_NAME]
    if unknown:
        raise Refused(f"no measurement {', '.join(map(repr, unknown))} (run --list lists them)")
    chosen = args.names or [m.name for m in MEASUREMENTS if args.all or m.quick]
    skipped = {}
    for name in list(chosen):
        missing = BY_NAME[name].missing()
        if missing and args.names:
            raise Refused(f"{name} needs {'; '.join(missing)}")
        if missing:
            skipped[name] = f"needs {'; '.join(missing)}"
            chosen.remove(name)
            print(f"skipped {name}: {skipped[name]}", file=sys.stderr)
    params = parse_params(args.param, chosen)
    out = Path(args.out) if args.out else None
    if out is not None and (out.is_dir() or not out.parent.is_dir()):
        raise Refused(
            f"--out {args.out}: " + ("a folder" if out.is_dir() else f"no folder {out.parent}")
        )
    document: dict[str, Any] = {
        "format": FORMAT,
        "started": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "machine": machine(),
        "measurements": {},
        "skipped": skipped,
    }
    failed = 0
    spawn = multiprocessing.get_context("spawn")
    for name in chosen:
        measurement = BY_NAME[name]
        print(f"{name}: {measurement.about} (about {_duration(measurement.seconds)})", flush=True)
        before, start = os.getloadavg()[0], time.perf_counter()
        try:
            with ProcessPoolExecutor(1, mp_context=spawn) as pool:
                found = pool.submit(execute, name, params[name]).result()
        except BrokenProcessPool:  # killed (out of memory, a signal): no result to report
            found = {"error": "its process died", "traceback": ""}
        entry = {
            "about": measurement.about,
            "doc": measurement.doc,
            "params": params[name],
            "seconds": round(time.perf_counter() - start, 3),
            "load_average": [round(before, 2), round(os.getloadavg()[0], 2)],
            **found,
        }
        document["measurements"][name] = entry
        if "error" in found:
            failed += 1
            print(found["traceback"], file=sys.stderr)
            print(f"  FAILED: {found['error']}", flush=True)
        else:
            for line in figure_lines(found["figures"]):
                print("  " + line, flush=True)
        if out is not None:
            write(out, document)
    document["machine"]["load_average_at_end"] = [round(x, 2) for x in os.getloadavg()]
    if out is not None:
        write(out, document)
        print(f"wrote {out}")
    return 1 if failed else 0


def figure_lines(figures: dict[str, Any]) -> list[str]:
    """One line a figure: value (stat of runs, low–high), ratio against its reference."""
    lines = []
    for name, f in figures.items():
        if f["stat"] == "count":
            line = f"{name}: {shown(f)}"
        else:
            spread_ = f", {spread(f)}" if f.get("low") is not None and f["runs"] > 1 else ""
            line = f"{name}: {shown(f)} ({f['stat']} of {f['runs']}{spread_})"
        if f.get("reference"):
            ratio = "-" if f["ratio"] is None else number(f["ratio"], "x", 2)
            line += f", {ratio} {f['reference']}"
        lines.append(line)
    return lines


def shown(f: dict[str, Any]) -> str:
    return show(f, 3 if f["unit"] == "s" else None)


def _duration(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} min"


def listing() -> str:
    lines = [f"{'name':<14} {'time':>7}  {'quick':<5}  feeds", ""]
    for m in MEASUREMENTS:
        tables = ", ".join(f"table {t.name}" for t in tables_of(m.name))
        feeds = m.doc + (f" ({tables})" if tables else "")
        needs = f"; needs {', '.join(m.needs)}" if m.needs else ""
        lines.append(
            f"{m.name:<14} {_duration(m.seconds):>7}  {'yes' if m.quick else '':<5}  {feeds}"
        )
        lines.append(f"{'':<30}{m.about}{needs}")
    lines.append("")
    lines.append("parameters: python scripts/measure.py run NAME --list-params")
    return "\n".join(lines)


# ------------------------------------------------------------------ reading results
def load(path: str) -> dict[str, Any]:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise Refused(f"{path}: {getattr(err, 'strerror', None) or err}") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise Refused(f"{path}:{err.lineno}:{err.colno}: {err.msg}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise Refused(f"{path}: not a results file of measure.py (format {FORMAT})")
    if not isinstance(data.get("measurements"), dict):
        raise Refused(f"{path}:measurements: missing")
    for name, entry in data["measurements"].items():
        figures = entry.get("figures", {}) if isinstance(entry, dict) else None
        if not isinstance(figures, dict) or not all(
            isinstance(f, dict)
            and isinstance(f.get("value"), int | float)
            and isinstance(f.get("runs"), int)
            for f in figures.values()
        ):
            raise Refused(f"{path}:measurements.{name}: figures need a value and runs")
    return data


# ------------------------------------------------------------------ compare
def compare(args: argparse.Namespace) -> int:
    old, new = load(args.old), load(args.new)
    if not args.threshold >= 0:
        raise Refused(f"--threshold {args.threshold}: expected a number >= 0")
    print(f"old: {args.old}: {_summary(old)}")
    print(f"new: {args.new}: {_summary(new)}")
    rows: list[tuple[str, str, str, str, str]] = []
    flagged = 0
    for name in dict.fromkeys([*old["measurements"], *new["measurements"]]):
        a, b = old["measurements"].get(name), new["measurements"].get(name)
        if a is None or b is None or "figures" not in a or "figures" not in b:
            where = "old" if b is None else "new" if a is None else "both"
            what = "error" if (a and "error" in a) or (b and "error" in b) else f"only in {where}"
            rows.append((name, what, "", "", ""))
            continue
        note = "" if a.get("params") == b.get("params") else " (parameters differ)"
        rows.append((name + note, "", "", "", ""))
        for figure in dict.fromkeys([*a["figures"], *b["figures"]]):
            fa, fb = a["figures"].get(figure), b["figures"].get(figure)
            pairs = [(figure, fa, fb, None)]
            if (fa or {}).get("reference") or (fb or {}).get("reference"):
                reference = (fb or fa)["reference"]
                pairs.append((f"{figure} / {reference}", fa, fb, "ratio"))
            for label, x, y, key in pairs:
                ratio, flag = _change(x, y, key, args.threshold)
                flagged += flag == "!"
                rows.append((
                    "  " + label,
                    _cell(x, key),
                    _cell(y, key),
                    "-" if ratio is None else f"{ratio:.2f}",
                    flag,
                ))  # fmt: skip
    width = max(len(r[0]) for r in rows)
    print(f"\n{'':<{width}}  {'old':>12}  {'new':>12}  {'new/old':>7}")
    for label, a_, b_, ratio, flag in rows:
        print(f"{label:<{width}}  {a_:>12}  {b_:>12}  {ratio:>7}  {flag}".rstrip())
    print(f"\n{flagged} figure(s) changed by more than {args.threshold:.0%} (marked !)")
    return 0


def _change(x: Any, y: Any, key: str | None, threshold: float) -> tuple[float | None, str]:
    if x is None or y is None:
        return None, "new" if x is None else "gone"
    a, b = (x.get("ratio"), y.get("ratio")) if key else (x["value"], y["value"])
    if a is None or b is None:
        return None, ""
    if a == 0:
        return (1.0, "") if b == 0 else (None, "!")
    ratio = b / a
    return ratio, "!" if ratio > 1 + threshold or ratio < 1 / (1 + threshold) else ""


def _cell(f: Any, key: str | None) -> str:
    if f is None:
        return "-"
    if key:
        return "-" if f.get("ratio") is None else number(f["ratio"], "x", 2)
    return shown(f)


def _summary(data: dict[str, Any]) -> str:
    m = data.get("machine", {})
    commit = (m.get("commit") or "?")[:10] + (" (dirty)" if m.get("dirty") else "")
    load = m.get("load_average") or ["?"]
    return f"{data.get('started', '?')}, commit {commit}, {m.get('cpus', '?')} cpus, load {load[0]}"


# ------------------------------------------------------------------ table
def table(args: argparse.Namespace) -> int:
    if args.list or args.name is None:
        for t in TABLES:
            print(f"{t.name:<14} {t.doc}  (from {', '.join(t.measurements)})")
        return 0
    found = TABLES_BY_NAME.get(args.name)
    if found is None:
        raise Refused(f"no table {args.name!r} (table --list lists them)")
    if args.results is None:
        needs = " ".join(found.measurements)
        raise Refused(f"table {args.name}: give the results file (of run {needs} --out FILE)")
    data = load(args.results)
    try:
        print(found.render()(Results(data, args.results)))
    except MissingMeasurement as err:
        raise Refused(
            f"{args.results}: no results of {err.args[0]!r}; the table {found.name} needs "
            f"{', '.join(found.measurements)} (run {' '.join(found.measurements)} --out FILE)"
        ) from None
    except KeyError as err:
        raise Refused(
            f"{args.results}: the table {found.name} needs the figure {err.args[0]!r}"
        ) from None
    return 0


# ------------------------------------------------------------------ main
def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="measure.py",
        description=__doc__.split("\n\n")[0],
        epilog=__doc__.split("\n\n", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    commands = top.add_subparsers(dest="command", required=True)
    r = commands.add_parser("run", help="run measurements, write their figures as JSON")
    r.add_argument(
        "names", nargs="*", metavar="NAME", help="measurements (default: the quick ones)"
    )
    r.add_argument("--all", action="store_true", help="every measurement, slow ones too")
    r.add_argument("--list", action="store_true", help="list the measurements and what they feed")
    r.add_argument(
        "--list-params", action="store_true", help="the parameters of the named measurements"
    )
    r.add_argument(
        "-p",
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a parameter (NAME.KEY=VALUE for one measurement)",
    )
    r.add_argument("--out", metavar="FILE", help="write the results here (JSON)")
    r.set_defaults(handler=run)
    c = commands.add_parser("compare", help="two results files side by side, with ratios")
    c.add_argument("old")
    c.add_argument("new")
    c.add_argument(
        "--threshold",
        type=float,
        default=0.2,
        help="mark changes beyond this fraction (default 0.2)",
    )
    c.set_defaults(handler=compare)
    t = commands.add_parser("table", help="print a docs table from a results file")
    t.add_argument("name", nargs="?", metavar="NAME")
    t.add_argument("results", nargs="?", metavar="RESULTS.json")
    t.add_argument("--list", action="store_true", help="list the tables and their docs pages")
    t.set_defaults(handler=table)
    return top


def list_params(names: list[str]) -> str:
    lines = []
    for name in names or [m.name for m in MEASUREMENTS]:
        defaults = BY_NAME[name].defaults()
        shown_ = ", ".join(f"{k}={v}" for k, v in defaults.items()) or "none"
        lines.append(f"{name}: {shown_}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        if args.command == "run" and args.list_params:
            unknown = [n for n in args.names if n not in BY_NAME]
            if unknown:
                raise Refused(
                    f"no measurement {', '.join(map(repr, unknown))} (run --list lists them)"
                )
            print(list_params(args.names))
            return 0
        return args.handler(args)
    except Refused as err:
        print(f"measure.py: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
