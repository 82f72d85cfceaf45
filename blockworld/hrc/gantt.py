"""The timeline as a Gantt chart: one lane per agent, one bar per action (PNG or SVG)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

from ..errors import UsageError
from ..storage.files import write_atomic
from ..task.colours import fill
from ..task.world import World
from .cellfile import LEGACY, label
from .timeline import Timeline

FORMATS = {".png": "png", ".svg": "svg"}


def _fill(world: World, block: str) -> str:
    return fill(world.colours[world.blocks.index(block)])


def draw(
    timeline: Timeline,
    world: World,
    path: str | Path,
    title: str,
    agents: Sequence[str] = tuple(LEGACY),
) -> None:
    """Write the chart to `path`, a lane per agent of `agents` (top to bottom); the suffix
    (.png or .svg) picks the format."""
    fmt = FORMATS.get(Path(path).suffix.lower())
    if fmt is None:
        raise UsageError(f"--gantt {path}: the file must end in .png or .svg")
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from matplotlib.patches import Patch

    lanes = {agent: row for row, agent in enumerate(reversed(agents))}
    end = max(timeline.makespan, 1) / 1000
    width_in = max(7.0, min(16.0, 2.5 + 0.9 * len(timeline.entries)))
    inches_per_second = (width_in - 2.2) / (end * 1.02)
    figure, axes = plt.subplots(figsize=(width_in, 2.0 + 0.5 * len(lanes)))
    for number, entry in enumerate(timeline.entries, 1):
        start, width = entry.start / 1000, (entry.end - entry.start) / 1000
        row = lanes[entry.agent]
        axes.barh(
            row,
            width,
            left=start,
            height=0.6,
            color=_fill(world, entry.action.block),
            edgecolor="black",
            linewidth=0.8,
            hatch="//" if entry.action.kind == "stack" else None,
        )
        move = f"{entry.action.block}\u2192{entry.action.target}"
        # the move under the step number when the bar is wide enough (about 0.075 in a letter)
        text = (
            f"{number}\n{move}"
            if width * inches_per_second > 0.075 * len(move) + 0.06
            else str(number)
        )
        axes.text(
            start + width / 2,
            row,
            text,
            ha="center",
            va="center",
            fontsize=7,
            linespacing=1.1,
            bbox={
                "boxstyle": "round,pad=0.15",
                "facecolor": "white",
                "edgecolor": "none",
                "alpha": 0.85,
            },
        )
    axes.set_yticks(list(lanes.values()), [label(a) for a in lanes])
    axes.set_ylim(-0.6, len(lanes) - 0.4)
    axes.set_xlim(0, end * 1.02)
    axes.set_xlabel("time (s)")
    axes.grid(axis="x", linestyle=":", linewidth=0.6)
    axes.set_axisbelow(True)
    axes.set_title(title, fontsize=9, loc="left")
    axes.legend(
        handles=[
            Patch(facecolor="white", edgecolor="black", label="place"),
            Patch(facecolor="white", edgecolor="black", hatch="//", label="stack"),
        ],
        loc="upper left",
        bbox_to_anchor=(1.0, 1.0),
        fontsize=8,
        frameon=False,
    )
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format=fmt, dpi=150)
    plt.close(figure)
    write_atomic(path, buffer.getvalue())
