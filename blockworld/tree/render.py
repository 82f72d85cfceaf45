"""Pictures of the search tree in the style of the paper's Fig. 3 (matplotlib).

The parent is an oval, every child a rectangle with its rule above it, its towers (each
block in its `has-colour` colour where matplotlib knows the name, grey otherwise; the moved
block with a thick dark outline), its B and P vectors (the moved block's entry in blue) and
g, h, f. In SVG each block is a group with the id `block-NODE-BLOCK` (`block-n1-b1`). The
solution path is drawn in orange; re-generated duplicates are dashed and grey. A tree wider
than `MAX_WIDTH` is cut — the solution path first, then the shallowest, lowest-f
nodes — with "+N more" stubs and a red note saying what is missing.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import TYPE_CHECKING

from ..task.colours import fill, ink
from .record import ROOT, NodeData, SearchTree, node_order

if TYPE_CHECKING:
    from matplotlib.axes import Axes

MAX_WIDTH = 30.0  # inches: wider trees are cut
PATH = "#d9730d"  # solution path
MOVED = "#1f5fbf"  # the moved block's B and P entries (the paper highlights it in blue)
OUTLINE = "#111111"  # the moved block's outline
OUTLINE_WIDTH = 2.0  # points; other blocks have 0.5
GREY = "#8a8a8a"
FONT = 7.5  # points
MONO_ADVANCE = 0.602  # DejaVu Sans Mono: character advance in em
GAP = 0.22  # inches between neighbouring boxes
STUB = 0.75  # width of a "+N more" box, in columns


def _children(tree: SearchTree) -> dict[str, list[str]]:
    return {name: sorted(tree.successors(name), key=node_order) for name in tree}


def _width_units(node: str, kept: set[str], children: dict[str, list[str]]) -> float:
    """Columns a kept node's subtree takes: its kept children's, plus a stub for hidden ones."""
    shown = [c for c in children[node] if c in kept]
    units = sum(_width_units(c, kept, children) for c in shown)
    if len(shown) < len(children[node]):
        units += STUB
    return max(1.0, units)


def select(tree: SearchTree, max_columns: int) -> set[str]:
    """The nodes to draw: the solution path, then by depth, f and generation, while they fit."""
    children = _children(tree)
    nodes = tree.nodes
    ranked = sorted(
        tree, key=lambda n: (not nodes[n]["on_path"], nodes[n]["g"], nodes[n]["f"], node_order(n))
    )
    kept: set[str] = set()
    for name in ranked:
        if name != ROOT and nodes[name]["parent"] not in kept:
            continue
        kept.add(name)
        if name != ROOT and _width_units(ROOT, kept, children) > max_columns:
            kept.discard(name)
            break
    return kept


def _towers(b: Sequence[int], p: Sequence[int]) -> list[list[int]]:
    towers = []
    for block in p:
        tower = []
        while block:
            tower.append(block)
            block = b[block - 1]
        towers.append(tower)
    return towers


class _Sizes:
    """Box geometry (inches) for the tree's numbers of blocks and places."""

    def __init__(self, tree: SearchTree) -> None:
        root = tree.nodes[ROOT]
        self.m = len(root["P"])
        places, blocks = tree.graph.get("places", ""), tree.graph.get("blocks", "")
        self.places = places.split(",") if places else [f"p{i + 1}" for i in range(self.m)]
        self.blocks = blocks.split(",") if blocks else []
        colours = tree.graph.get("colours", [])
        self.fills = [fill(c) for c in colours] if len(colours) == len(root["B"]) else []
        self.char = FONT * MONO_ADVANCE / 72
        entries = max(len(root["B"]), self.m)
        text_width = (3 + (len(str(len(root["B"]))) + 1) * entries) * self.char  # "B=(0,3,1)"
        self.width = max(1.35, text_width + 0.2, 0.3 * self.m + 0.2)
        self.column = self.width + GAP
        self.max_columns = max(3, int(MAX_WIDTH // self.column))
        self.slot = (self.width - 0.16) / self.m
        self.square = min(0.2, self.slot * 0.75)
        self.rule = 0.2  # the rule's text above a child

    def fit(self, tallest: int) -> None:
        """Heights, once the tallest tower among the drawn nodes is known."""
        self.towers = max(1, tallest) * self.square + 0.14
        self.height = 0.2 + self.towers + 3 * 0.15 + 0.08
        self.level = self.height + self.rule + 0.42

    def block_fill(self, block: int) -> str:
        return self.fills[block - 1] if self.fills else fill(None)

    def block_label(self, block: int) -> str:
        """The block's name when it fits in its square, else its number."""
        name = self.blocks[block - 1] if self.blocks else ""
        return name if 0 < len(name) <= 3 else str(block)

    def block_name(self, block: int) -> str:
        return self.blocks[block - 1] if self.blocks else f"b{block}"


def _layout(
    kept: set[str], children: dict[str, list[str]], column: float
) -> tuple[dict[str, float], dict[str, tuple[float, int]], float]:
    """x of each box's centre (a tidy tree: leaves left to right, parents over their children)
    and of each "+N more" stub, with the picture's width."""
    x: dict[str, float] = {}
    stubs: dict[str, tuple[float, int]] = {}

    def place(node: str, left: float) -> float:
        shown = [c for c in children[node] if c in kept]
        hidden = len(children[node]) - len(shown)
        cursor = left
        for child in shown:
            cursor = place(child, cursor)
        centres = [x[c] for c in shown]
        if hidden:
            centres.append(cursor + STUB * column / 2)
            cursor += STUB * column
        span = max(cursor - left, column)
        if not shown:  # a leaf, or only a stub below it: both centred in the node's column
            centres = [left + span / 2]
        if hidden:
            stubs[node] = (centres[-1], hidden)
        x[node] = (centres[0] + centres[-1]) / 2
        return left + span

    return x, stubs, place(ROOT, 0.0)


def _vector_line(
    ax: Axes, x: float, y: float, label: str, values: Sequence[int], highlight: int, char: float
) -> None:
    """`B=(0,3,1)` centred at x, the entry equal to `highlight` in blue and bold."""
    pieces = [[f"{label}=(", "black"]]
    for i, v in enumerate(values):
        for text, colour in (
            (str(int(v)), MOVED if highlight and v == highlight else "black"),
            ("," if i < len(values) - 1 else ")", "black"),
        ):
            if colour == pieces[-1][1]:
                pieces[-1][0] += text  # one text object per run of one colour: faster to draw
            else:
                pieces.append([text, colour])
    left = x - sum(len(t) for t, _ in pieces) * char / 2
    for text, colour in pieces:
        ax.text(
            left,
            y,
            text,
            family="DejaVu Sans Mono",
            fontsize=FONT,
            color=colour,
            ha="left",
            va="center",
            weight="bold" if colour == MOVED else "normal",
        )
        left += len(text) * char


def _draw_node(
    ax: Axes,
    name: str,
    data: NodeData,
    parent: NodeData | None,
    cx: float,
    top: float,
    sizes: _Sizes,
) -> None:
    from matplotlib.patches import Ellipse, Rectangle

    w, h = sizes.width, sizes.height
    colour = PATH if data["on_path"] else (GREY if data["duplicate"] else "black")
    style = "--" if data["duplicate"] else "-"
    width = 2.2 if data["on_path"] else 0.8
    if name == ROOT:
        ax.add_patch(
            Ellipse(
                (cx, top - h / 2),
                w * 1.25,
                h * 1.12,
                fill=True,
                facecolor="#f4f4f4",
                edgecolor=colour,
                linewidth=width,
            )
        )
    else:
        ax.add_patch(
            Rectangle(
                (cx - w / 2, top - h),
                w,
                h,
                facecolor="white" if not data["duplicate"] else "#f7f7f7",
                edgecolor=colour,
                linewidth=width,
                linestyle=style,
            )
        )
        ax.text(
            cx,
            top + sizes.rule / 2,
            data["rule"],
            ha="center",
            va="center",
            fontsize=FONT,
            color=colour,
            weight="bold" if data["on_path"] else "normal",
        )
    tag = name + (" (duplicate)" if data["duplicate"] else "")
    order = f"#{data['expanded']}" if data["expanded"] else ""
    if name == ROOT:  # the oval has no corners: name and order centred on top
        ax.text(
            cx,
            top - 0.06,
            f"{tag}  {order}".strip(),
            ha="center",
            va="center",
            fontsize=FONT - 0.5,
            weight="bold",
            color=colour,
        )
    else:
        ax.text(
            cx - w / 2 + 0.06,
            top - 0.1,
            tag,
            ha="left",
            va="center",
            fontsize=FONT - 0.5,
            weight="bold",
            color=colour,
        )
        ax.text(
            cx + w / 2 - 0.06,
            top - 0.1,
            order,
            ha="right",
            va="center",
            fontsize=FONT - 0.5,
            color=GREY,
        )
    moved = _moved_number(data, parent)
    _draw_towers(ax, name, data, cx, top - 0.2 - sizes.towers, sizes, moved)
    y = top - 0.2 - sizes.towers - 0.1
    _vector_line(ax, cx, y, "B", data["B"], moved, sizes.char)
    _vector_line(ax, cx, y - 0.15, "P", data["P"], moved, sizes.char)
    ax.text(
        cx,
        y - 0.3,
        f"g={data['g']}  h={data['h']:g}  f={data['f']:g}",
        ha="center",
        va="center",
        fontsize=FONT,
        family="DejaVu Sans Mono",
    )


def _moved_number(data: NodeData, parent: NodeData | None) -> int:
    """The moved block's number: the entry that became non-zero since the parent."""
    if parent is None:
        return 0
    for now, before in zip(data["B"] + data["P"], parent["B"] + parent["P"], strict=False):
        if now and now != before:
            return int(now)
    return 0


def _draw_towers(
    ax: Axes, name: str, data: NodeData, cx: float, base: float, sizes: _Sizes, moved: int
) -> None:
    from matplotlib.patches import Rectangle

    left = cx - sizes.slot * sizes.m / 2
    s = sizes.square
    for p, tower in enumerate(_towers(data["B"], data["P"])):
        mid = left + (p + 0.5) * sizes.slot
        ax.plot(
            [mid - sizes.slot * 0.42, mid + sizes.slot * 0.42],
            [base + 0.1, base + 0.1],
            color="#444444",
            linewidth=1.2,
            solid_capstyle="butt",
        )
        ax.text(
            mid,
            base + 0.04,
            sizes.places[p],
            ha="center",
            va="center",
            fontsize=FONT - 2,
            color=GREY,
        )
        for level, block in enumerate(tower):
            y = base + 0.1 + level * s
            face, is_moved = sizes.block_fill(block), block == moved
            label = sizes.block_label(block)
            ax.add_patch(
                Rectangle(
                    (mid - s / 2, y),
                    s,
                    s,
                    facecolor=face,
                    edgecolor=OUTLINE if is_moved else "#555555",
                    linewidth=OUTLINE_WIDTH if is_moved else 0.5,
                    zorder=3 if is_moved else 2,  # the thick outline on top
                    gid=f"block-{name}-{sizes.block_name(block)}",
                )
            )
            ax.text(
                mid,
                y + s / 2,
                label,
                ha="center",
                va="center",
                fontsize=FONT - 2.5,
                color=ink(face),
                weight="bold" if is_moved else "normal",
                zorder=4,
            )


def draw_tree(tree: SearchTree, fmt: str = "png") -> bytes:
    """The tree (as `TreeRecorder.graph` builds it) as a PNG or SVG picture."""
    # without the plot extra an ImportError: the command line names the pip install
    from matplotlib.figure import Figure

    children = _children(tree)
    sizes = _Sizes(tree)
    kept = select(tree, sizes.max_columns)
    sizes.fit(max(len(t) for n in kept for t in _towers(tree.nodes[n]["B"], tree.nodes[n]["P"])))
    x, stubs, width = _layout(kept, children, sizes.column)
    levels = max(tree.nodes[n]["g"] for n in kept) + 1
    notes = _notes(tree, kept)
    header = 0.55 + 0.16 * len(notes)
    height = header + levels * sizes.level - 0.3
    fig = Figure(figsize=(width + 0.4, height))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(-0.2, width + 0.2)
    ax.set_ylim(0, height)
    ax.axis("off")
    top_of = {
        n: height - header - tree.nodes[n]["g"] * sizes.level - (0.1 if n == ROOT else 0)
        for n in kept
    }
    for name in kept:
        data = tree.nodes[name]
        parent = tree.nodes[data["parent"]] if data["parent"] else None
        if parent is not None:
            on_path = data["on_path"] and parent["on_path"]
            ax.plot(
                [x[data["parent"]], x[name]],
                [top_of[data["parent"]] - sizes.height, top_of[name] + sizes.rule],
                color=PATH if on_path else "#777777",
                linewidth=2.2 if on_path else 0.7,
                zorder=0,
            )
        _draw_node(ax, name, data, parent, x[name], top_of[name], sizes)
    for above, (cx, hidden) in stubs.items():
        _draw_stub(
            ax,
            x[above],
            top_of[above] - sizes.height,
            cx,
            top_of[above] - sizes.level,
            hidden,
            sizes,
        )
    ax.text(
        0, height - 0.22, _title(tree), ha="left", va="center", fontsize=FONT + 1.5, weight="bold"
    )
    ax.text(
        0,
        height - 0.42,
        "oval: the initial node   rule above each box   thick outline: the "
        "moved block (its B, P entries in blue)"
        "   orange: solution path   dashed: re-generated duplicate   #k: k-th expansion",
        ha="left",
        va="center",
        fontsize=FONT,
        color="#333333",
    )
    for i, note in enumerate(notes):
        ax.text(
            0,
            height - 0.6 - 0.16 * i,
            note,
            ha="left",
            va="center",
            fontsize=FONT + 0.5,
            color="#c00000",
            weight="bold",
        )
    buffer = io.BytesIO()
    fig.savefig(buffer, format=fmt, dpi=130)
    return buffer.getvalue()


def _title(tree: SearchTree) -> str:
    nodes = tree.nodes
    expanded = sum(1 for n in tree if nodes[n]["expanded"])
    moves = tree.graph.get("plan_length")
    solved = "no plan" if moves is None else f"a {moves}-move plan"
    return f"Search tree: {tree.number_of_nodes()} nodes, {expanded} expanded, {solved}"


def _notes(tree: SearchTree, kept: set[str]) -> list[str]:
    notes = []
    recorded = tree.graph.get("nodes_recorded", tree.number_of_nodes())
    if "depth_limit" in tree.graph and recorded > tree.number_of_nodes():
        notes.append(
            f"Cut at depth {tree.graph['depth_limit']} (--tree-depth): "
            f"{recorded - tree.number_of_nodes()} deeper nodes not drawn."
        )
    if len(kept) < tree.number_of_nodes():
        notes.append(
            f"Too wide to read: {len(kept)} of {tree.number_of_nodes()} nodes drawn "
            "(solution path first, then by depth and f); '+N more' boxes stand for the "
            "rest. Export .graphml or .json for the whole tree."
        )
    return notes


def _draw_stub(
    ax: Axes, px: float, py: float, cx: float, top: float, hidden: int, sizes: _Sizes
) -> None:
    from matplotlib.patches import Rectangle

    w = STUB * sizes.column - GAP
    ax.plot(
        [px, cx], [py, top + sizes.rule], color="#bbbbbb", linewidth=0.7, linestyle=":", zorder=0
    )
    ax.add_patch(
        Rectangle(
            (cx - w / 2, top - 0.45),
            w,
            0.45,
            facecolor="#fafafa",
            edgecolor="#bbbbbb",
            linestyle=":",
            linewidth=0.8,
        )
    )
    ax.text(cx, top - 0.225, f"+{hidden} more", ha="center", va="center", fontsize=FONT, color=GREY)
