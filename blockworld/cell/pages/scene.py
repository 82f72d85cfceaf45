"""The digital twin's scene: the cell's geometry from the cell file, as one JSON-ready dict
(GET /api/scene), and the tool poses of a robot step.

Lengths in metres in the frame of `[layout.places]` (z up): the legacy robot's base frame, the
frame of the poses the `ur` driver sends, so the twin's robot reaches the same poses as a real
one. Each robot of a team stands on its `base` (x, y, z, yaw) in that frame; the legacy robot,
and a robot without a base, on its origin. A cell file without
a `[layout]` gets a row of places 0.30 m in front of the robot, 0.08 m apart (cells/ur3e.toml's
five places for problems/experiment.pddl), narrower for many places so the row stays within
the UR3e's reach; places a layout leaves out go on with that row.
"""

from __future__ import annotations

from typing import Any

from ...hrc.cellfile import LAYOUT_DEFAULTS, CellFile, block_width, is_operator
from ...task.world import World
from ..robots import kinematics
from ..robots.base import RobotMove
from ..robots.ur import poses

ROW_X = 0.30  # m, the default row's distance in front of the robot
ROW_SPACING = 0.08  # m, between neighbouring places of the default row
ROW_SPAN = 0.60  # m, the longest default row (its ends stay within reach)
BLOCK_HEIGHT = 0.05  # m, the default block height
HOME = (0.20, 0.0, 0.28)  # m, where the tool waits between steps (between the robot and the places)


def default_places(names: tuple[str, ...] | list[str]) -> dict[str, list[float]]:
    """A row of places along y, centred in front of the robot."""
    m = len(names)
    spacing = min(ROW_SPACING, ROW_SPAN / (m - 1)) if m > 1 else ROW_SPACING
    return {
        name: [ROW_X, round((k - (m - 1) / 2) * spacing, 4), 0.0] for k, name in enumerate(names)
    }


def layout_for(world: World, cell: CellFile) -> dict[str, Any]:
    """The cell file's layout with a position for every place of the problem."""
    if cell.layout:
        layout = dict(cell.layout)
        row = default_places(world.places)
        layout["places"] = {p: cell.layout["places"].get(p, row[p]) for p in world.places}
        return layout
    layout = {key: value for key, value in LAYOUT_DEFAULTS.items() if value is not None}
    layout["places"] = default_places(world.places)
    layout["block_height"] = BLOCK_HEIGHT
    layout["block_width"] = block_width(layout["places"])
    return layout


def scene(world: World, cell: CellFile) -> dict[str, Any]:
    """Everything the twin's page draws that does not change during a run."""
    layout = layout_for(world, cell)
    keys = (
        "block_height",
        "block_width",
        "approach_height",
        "tool_orientation",
        "speed",
        "approach_speed",
        "suction_seconds",
    )
    return {
        "places": [
            {"name": p, "number": k + 1, "position": layout["places"][p]}
            for k, p in enumerate(world.places)
        ],
        **{key: layout[key] for key in keys},
        "layout": "cell file" if cell.layout else "default",
        "agents": agents(cell),
        "robot": {
            "model": "UR3e",
            "d": list(kinematics.D),
            "a": list(kinematics.A),
            "alpha": list(kinematics.ALPHA),
            "tool": kinematics.TOOL,
            "rest": list(kinematics.REST),
            "home": list(HOME),  # in each robot's own base frame
        },
    }


def agents(cell: CellFile) -> list[dict[str, Any]]:
    """The team in the file's order: each agent's name, kind, label, (robots) base pose, and
    the blocks it cannot handle and places it cannot reach (the pages say why a step has no
    one else to go to)."""
    return [
        {
            "name": a.name,
            "kind": a.kind,
            "label": a.label,
            "base": None if is_operator(a) else list(a.base or (0.0, 0.0, 0.0, 0.0)),
            "cannot_handle": sorted(a.cannot_handle),
            "cannot_reach": sorted(a.cannot_reach),
        }
        for a in cell.agents.values()
    ]


def step_poses(move: RobotMove, layout: dict[str, Any]) -> dict[str, list[float]]:
    """The tool tip's four poses of a robot step (above and at the block, above and at the
    target), the same as the `ur` driver's URScript program moves to."""
    return poses(move, layout)
