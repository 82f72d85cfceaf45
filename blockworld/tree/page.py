"""The search tree as one self-contained HTML page (canvas, d3 inlined; no server, no internet).

`page_html(tree, world)` takes the networkx tree `TreeRecorder.graph` builds and the World
(names and has-colour colours) and returns the page's text. The tree travels as compact JSON,
one array per attribute rather than one object per node: the root's S(x) entries and, per
node, its parent (array index), its move (index into a table of distinct moves), g, h, the
expansion order and two flags. The page rebuilds every node's B and P from the root's and the
moves (a child differs from its parent by one move), so the file does not repeat vectors.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .record import SearchTree, node_order

if TYPE_CHECKING:
    from ..task.world import World

STATIC = Path(__file__).with_name("static")
D3_VERSION = "7.9.0"  # static/d3.min.js, from the npm package d3 (see static/README.md)
SCRIPTS = (
    "model.js",
    "figure.js",
    "view.js",
    "panel.js",
    "chart.js",
    "main.js",
)  # the page's own, in order
ON_PATH, DUPLICATE = 1, 2  # flag bits


def _number(value: float) -> float | None:
    """h and f as JSON: whole numbers without `.0`; inf (past a deadline) as null."""
    if math.isinf(value):
        return None
    return int(value) if float(value).is_integer() else value


def _move(world: World, rule: str) -> list[int]:
    """`Move(b1,p1,b3)` as location indices [block, from, to] (blocks first, then places)."""
    return [world.index(name) for name in rule[rule.index("(") + 1 : -1].split(",")]


def page_data(tree: SearchTree, world: World) -> dict[str, Any]:
    """The tree as the page reads it (see the module's docstring)."""
    names = sorted(tree.nodes, key=node_order)
    index = {name: i for i, name in enumerate(names)}
    root = tree.nodes[names[0]]
    moves: list[list[int]] = []
    move_of: dict[str, int] = {}
    columns: dict[str, list[float | None]] = {
        key: [] for key in ("parent", "move", "g", "h", "expanded", "flags")
    }
    f_differs = False
    for name in names:
        data = tree.nodes[name]
        rule = data["rule"]
        if rule and rule not in move_of:
            move_of[rule] = len(moves)
            moves.append(_move(world, rule))
        columns["parent"].append(index[data["parent"]] if data["parent"] else -1)
        columns["move"].append(move_of[rule] if rule else -1)
        columns["g"].append(data["g"])
        columns["h"].append(_number(data["h"]))
        columns["expanded"].append(data["expanded"])
        columns["flags"].append(ON_PATH * data["on_path"] + DUPLICATE * data["duplicate"])
        f_differs = f_differs or data["f"] != data["g"] + data["h"]
    numbers = [node_order(name) for name in names]
    graph = tree.graph
    payload = {
        "blocks": list(world.blocks),
        "places": list(world.places),
        "colours": list(world.colours),
        "root": [*root["B"], *root["P"]],
        "moves": moves,
        **columns,
        "recorded": graph.get("nodes_recorded", len(names)),
        "plan_length": graph.get("plan_length"),
        "depth_limit": graph.get("depth_limit"),
    }
    if numbers != list(range(len(names))):  # a --tree-depth cut leaves gaps in the names
        payload["number"] = numbers
    if f_differs:
        payload["f"] = [_number(tree.nodes[name]["f"]) for name in names]
    return payload


def _script(text: str) -> str:
    """Text safe inside a <script> element."""
    return text.replace("</", "<\\/")


def page_html(tree: SearchTree, world: World, title: str = "") -> str:
    """The whole page: template, style, d3, the page's scripts and the tree's data, inline."""
    data = json.dumps(page_data(tree, world), separators=(",", ":"), allow_nan=False)
    parts = {
        "title": _html_text(title or "search tree") + " — bwplan",
        "css": (STATIC / "page.css").read_text(),
        "d3_version": D3_VERSION,
        "d3_licence": (STATIC / "LICENSE.d3").read_text().strip().replace("--", "- -"),
        "d3": _script((STATIC / "d3.min.js").read_text()),
        "data": data.replace("<", "\\u003c"),
        "scripts": _script("\n".join((STATIC / name).read_text() for name in SCRIPTS)),
    }
    template = (STATIC / "page.html").read_text()
    return re.sub(r"\{\{(\w+)\}\}", lambda match: parts[match.group(1)], template)  # one pass


def _html_text(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
