"""Pictures of a bench run (matplotlib): a cactus plot and plan length against the optimum.

Left, the cactus plot planners are compared with: for each planner, how many problems it
solved (with a valid plan) within a given whole-process wall time, on a log time axis; a
line further up and to the left is better. Right, each solved problem's plan length against
its optimum where one is known — from OPTIMAL.md, else the length the bench's optimal
planners (optimal with an admissible heuristic, or with none) all found — else against the
bound (blocks that must move at least once, a lower bound on the optimum); points on the
diagonal are optimal (or meet the bound), points above it are longer.
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

from ..errors import UsageError
from ..storage.files import write_atomic
from .measure import planner_and_heuristic

FORMATS = {".png": "png", ".svg": "svg"}
MARKERS = "osD^vP*Xh<>"


def check_path(path: str | Path) -> str:
    """The picture format for `path`, or a usage error: checked before any run starts."""
    fmt = FORMATS.get(Path(path).suffix.lower())
    if fmt is None:
        raise UsageError(f"--plot {path}: the file must end in .png or .svg")
    return fmt


def proven_optimal(label: str) -> bool:
    """Whether a bench label's plans are optimal: an optimal planner with an admissible
    heuristic (its own default when the label names none), or one that takes none."""
    from ..registry.entries import DEFAULT_HEURISTIC, HEURISTICS, PLANNERS

    name, heuristic = planner_and_heuristic(label)
    planner = PLANNERS.get(name)
    if not planner.optimal:
        return False
    return not planner.uses_heuristic or HEURISTICS.get(heuristic or DEFAULT_HEURISTIC).admissible


def optima(records: Any) -> dict[str, int]:
    """Each problem's optimal length where it is known: OPTIMAL.md's, else the one length
    every proven-optimal run found (none when they disagree, which `bench` reports)."""
    found: dict[str, set[int]] = {}
    optimal = {label: proven_optimal(label) for label in {r.planner for r in records}}
    for r in records:
        if r.optimum is not None:
            found[r.problem] = {r.optimum}
        elif optimal[r.planner] and r.status == "solved" and r.valid and r.length is not None:
            found.setdefault(r.problem, set()).add(r.length)
    return {problem: lengths.pop() for problem, lengths in found.items() if len(lengths) == 1}


def _solved(records: Any, planner: str) -> list[Any]:
    return [
        r
        for r in records
        if r.planner == planner
        and r.status == "solved"
        and r.valid is not False
        and r.length is not None
    ]


def _cactus(ax: Any, records: Any, planners: list[str], problems: int, colours: Any) -> None:
    longest = max((r.seconds for r in records), default=1.0)
    for planner, colour, marker in zip(planners, colours, MARKERS * len(planners), strict=False):
        times = sorted(r.seconds for r in _solved(records, planner))
        label = f"{planner} ({len(times)}/{problems})"
        if not times:
            ax.plot([], [], color=colour, marker=marker, label=label)
            continue
        # a step up at each solved problem's time, held to the longest run of the bench
        ax.step(
            [*times, longest],
            [*range(1, len(times) + 1), len(times)],
            where="post",
            color=colour,
            linewidth=1.6,
            label=label,
        )
        ax.plot(
            times,
            range(1, len(times) + 1),
            linestyle="none",
            marker=marker,
            markersize=4,
            color=colour,
        )
    ax.axhline(problems, color="#999999", linestyle=":", linewidth=1)
    ax.set_xscale("log")
    _plain_seconds(ax, min((r.seconds for r in records if r.seconds > 0), default=longest), longest)
    ax.set_ylim(0, problems + 0.5)
    ax.set_xlabel("whole-process wall time (s, log scale)")
    ax.set_ylabel("problems solved")
    ax.set_title("Problems solved within a time", fontsize=10, loc="left")
    ax.grid(which="both", linestyle=":", linewidth=0.5)
    ax.legend(fontsize=8, loc="lower right")


def _plain_seconds(ax: Any, shortest: float, longest: float) -> None:
    """Log-axis labels as 0.5, 1, 2 rather than 5x10^-1; the 2s and 5s between powers of ten
    too when the times span two decades or less (else only the powers are labelled)."""
    from matplotlib.ticker import FuncFormatter

    few_decades = longest <= 100 * shortest

    def minor(value: Any, _: Any) -> Any:
        leading = round(value / 10 ** math.floor(math.log10(value) + 1e-9))
        return f"{value:g}" if few_decades and leading in (2, 5) else ""

    ax.xaxis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    ax.xaxis.set_minor_formatter(FuncFormatter(minor))


def _quality(ax: Any, records: Any, planners: list[str], colours: Any) -> None:
    from matplotlib.lines import Line2D

    known_optima = optima(records)
    spread = 0.5 / max(len(planners), 1)  # side by side, so equal points stay visible
    largest, any_bound = 1, False
    for number, (planner, colour, marker) in enumerate(
        zip(planners, colours, MARKERS * len(planners), strict=False)
    ):
        offset = (number - (len(planners) - 1) / 2) * spread
        for known in (True, False):
            points = [
                (known_optima[r.problem] if known else r.bound, r.length)
                for r in _solved(records, planner)
                if (r.problem in known_optima) == known and (known or r.bound is not None)
            ]
            if not points:
                continue
            any_bound |= not known
            largest = max(largest, *(max(x, y) for x, y in points))
            ax.plot(
                [x + offset for x, _ in points],
                [y for _, y in points],
                linestyle="none",
                marker=marker,
                markersize=5,
                color=colour,
                markerfacecolor=colour if known else "none",
            )
    ax.plot([0, largest + 1], [0, largest + 1], color="#999999", linestyle="--", linewidth=1)
    ax.set_xlim(0, largest + 1)
    ax.set_ylim(0, largest + 1)
    ax.set_xlabel("optimum (filled)" + (", or bound where unknown (hollow)" if any_bound else ""))
    ax.set_ylabel("plan length (moves)")
    ax.set_title("Plan length against the optimum", fontsize=10, loc="left")
    ax.grid(linestyle=":", linewidth=0.5)
    ax.legend(
        handles=[
            Line2D([], [], color=c, marker=m, linestyle="none", label=p)
            for p, c, m in zip(planners, colours, MARKERS * len(planners), strict=False)
        ],
        fontsize=8,
        loc="upper left",
    )


def figure(records: Any, planners: list[str], title: str = "") -> Any:
    """The two panels for `records`, one line and one marker per planner (a Figure)."""
    # without the plot extra an ImportError: the command line names the pip install
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    problems = len({r.problem for r in records})
    colours = [f"C{i % 10}" for i in range(len(planners))]
    result = Figure(figsize=(10, 4), layout="constrained")
    cactus, quality = result.subplots(1, 2)
    _cactus(cactus, records, planners, problems, colours)
    _quality(quality, records, planners, colours)
    for ax in (cactus, quality):
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    quality.xaxis.set_major_locator(MaxNLocator(integer=True))
    if title:
        result.suptitle(title, fontsize=10)
    return result


def draw(records: Any, planners: list[str], path: str | Path, title: str = "") -> None:
    """Write the picture of `records` to `path`; its suffix (.png or .svg) picks the format."""
    fmt = check_path(path)
    buffer = io.BytesIO()
    figure(records, planners, title).savefig(buffer, format=fmt, dpi=100)
    write_atomic(path, buffer.getvalue())
