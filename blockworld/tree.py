"""The search tree as the paper draws it (Fig. 3) and tabulates it (Table I).

`TreeRecorder` is a search observer: during the search it only appends what it hears to
lists (cheap), and `graph()` builds the networkx DiGraph afterwards. Node names are
Table I's: the root is `pn`, the k-th generated node is `nk`. Every generated node is
recorded, re-generated duplicates included (flagged `duplicate=True`, never expanded), so
the tree has the search's generated count + 1 nodes.

Node attributes: rule, B, P (tuples), g, h, f, parent (name, "" for the root), expanded
(expansion order from 1; 0 = never expanded), on_path, moved (the moved block, "" for the
root), duplicate. Edge attributes: rule, on_path. GraphML, GEXF and DOT cannot hold tuples,
so files store vectors as text `(0,3,1)`; `read_tree` reads any export back to this form.
"""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import UsageError

if TYPE_CHECKING:
    from .world import World

ROOT = "pn"
FORMATS = (".graphml", ".gexf", ".json", ".dot", ".svg", ".png")
TABLE_FORMATS = ("text", "markdown", "csv", "latex")
TABLE_HEADER = ("Rule", "Node Name", "B", "P", "Parent Node", "g", "h", "f")
DUPLICATE_NOTE = "* re-generated duplicate: its state was already reached with an equal or lower g"


def node_name(node: int) -> str:
    return ROOT if node == 0 else f"n{node}"


def vector_text(values) -> str:
    return "(" + ",".join(str(int(v)) for v in values) + ")"


def vector_from_text(text: str) -> tuple[int, ...]:
    inner = text.strip().strip("()")
    return tuple(int(v) for v in inner.split(",")) if inner else ()


class TreeRecorder:
    """Implements the `SearchObserver` protocol of `blockworld.search.core`."""

    def __init__(self, world: World):
        self.world = world
        self.nodes: list[tuple] = []         # (node, parent, move, state, g, h, duplicate)
        self.expansions: dict[int, int] = {}  # node -> expansion order
        self.path: list[int] = []             # node ids of the solution, root first

    def generated(self, node, parent, move, state, g, h, duplicate) -> None:
        self.nodes.append((node, parent, move, state, g, h, duplicate))

    def expanded(self, node, order) -> None:
        self.expansions[node] = order

    def solved(self, path) -> None:
        self.path = list(path)

    def graph(self, max_depth: int | None = None):
        """The recorded tree as a networkx DiGraph, levels deeper than `max_depth` left out."""
        import networkx as nx

        world, on_path = self.world, set(self.path)
        tree = nx.DiGraph(nodes_recorded=len(self.nodes), blocks=",".join(world.blocks),
                          places=",".join(world.places))
        depth: dict[int, int] = {}
        rules: dict = {}  # move -> (rule, moved block); moves repeat across the tree
        vectors: dict = {}
        nodes, edges = [], []
        for node, parent, move, state, g, h, duplicate in self.nodes:
            depth[node] = 0 if parent is None else depth[parent] + 1
            if max_depth is not None and depth[node] > max_depth:
                continue
            if move not in rules:
                rules[move] = _rule(world, move)
            rule, moved = rules[move]
            if state not in vectors:  # duplicates and reopened states share their vectors
                b, p = world.vectors(state)
                vectors[state] = tuple(b.tolist()), tuple(p.tolist())
            b, p = vectors[state]
            name = node_name(node)
            parent_name = "" if parent is None else node_name(parent)
            nodes.append((name, {"rule": rule, "B": b, "P": p,
                                 "g": int(g), "h": float(h), "f": float(g + h),
                                 "parent": parent_name, "expanded": self.expansions.get(node, 0),
                                 "on_path": node in on_path, "moved": moved,
                                 "duplicate": bool(duplicate)}))
            if parent is not None:
                edges.append((parent_name, name, {"rule": rule,
                                                  "on_path": node in on_path and parent in on_path}))
        tree.add_nodes_from(nodes)
        tree.add_edges_from(edges)
        if self.path:
            tree.graph["plan_length"] = len(self.path) - 1
        if max_depth is not None:
            tree.graph["depth_limit"] = max_depth
        return tree


def _rule(world: World, move) -> tuple[str, str]:
    """`Move(b1,p1,b3)` and the moved block's name; empty for the root."""
    if move is None:
        return "", ""
    block, source, target = world.move_names(move)
    return f"Move({block},{source},{target})", block


# ------------------------------------------------------------------ files
def _text_attributes(data: dict) -> dict:
    return {k: vector_text(v) if isinstance(v, tuple) else v for k, v in data.items()}


def _with_text_vectors(tree):
    """A copy whose tuple attributes are `(0,3,1)` text, for formats without lists."""
    import networkx as nx

    copy = nx.DiGraph(**tree.graph)
    copy.add_nodes_from((n, _text_attributes(d)) for n, d in tree.nodes(data=True))
    copy.add_edges_from((u, v, _text_attributes(d)) for u, v, d in tree.edges(data=True))
    return copy


def _dot_value(value) -> str:
    text = vector_text(value) if isinstance(value, tuple) else str(value)
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _dot_attributes(data: dict) -> str:
    return ", ".join(f"{key}={_dot_value(value)}" for key, value in data.items())


def dot_text(tree) -> str:
    """DOT for Graphviz: the recorded attributes plus `label`/`shape`/`style` for display."""
    lines = ["digraph search_tree {", '  node [fontname="Helvetica"];']
    for name, data in tree.nodes(data=True):
        label = (f"{name}\\nB={vector_text(data['B'])} P={vector_text(data['P'])}\\n"
                 f"g={data['g']} h={data['h']:g} f={data['f']:g}")
        display = {"label": label, "shape": "box" if data["parent"] else "ellipse",
                   "style": "bold" if data["on_path"] else ("dashed" if data["duplicate"] else "solid")}
        attributes = _dot_attributes(data) + ", " + ", ".join(
            f'{k}="{v}"' for k, v in display.items())
        lines.append(f'  "{name}" [{attributes}];')
    for parent, child, data in tree.edges(data=True):
        lines.append(f'  "{parent}" -> "{child}" [{_dot_attributes(data)}, label={_dot_value(data["rule"])}];')
    lines.append("}")
    return "\n".join(lines) + "\n"


def export_text(tree, suffix: str) -> str:
    """The tree in a data format (.graphml, .gexf, .json, .dot) as text."""
    import networkx as nx

    if suffix == ".json":
        return json.dumps(nx.node_link_data(tree, edges="edges"), indent=1) + "\n"
    if suffix == ".dot":
        return dot_text(tree)
    lines = (nx.generate_graphml if suffix == ".graphml" else nx.generate_gexf)(_with_text_vectors(tree))
    return "\n".join(lines) + "\n"


def check_path(path: str | Path) -> str:
    """The format suffix of a tree file name, or a usage error naming the choices."""
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise UsageError(f"cannot write a tree to '{path}': the extension must be one of "
                         + ", ".join(FORMATS))
    return suffix


def export(tree, path: str | Path) -> None:
    """Write the tree to `path`; the extension chooses the format (see FORMATS)."""
    from .output import write_atomic

    suffix = check_path(path)
    if suffix in (".svg", ".png"):
        from .render import draw_tree
        write_atomic(path, draw_tree(tree, suffix[1:]))
    else:
        write_atomic(path, export_text(tree, suffix))


def _boolean(value) -> bool:
    return value if isinstance(value, bool) else value == "True"  # DOT holds only text


def _vector(value) -> tuple[int, ...]:
    return tuple(value) if isinstance(value, list) else vector_from_text(value)  # JSON: a list


_TYPES = {"g": int, "expanded": int, "h": float, "f": float, "on_path": _boolean,
          "duplicate": _boolean, "B": _vector, "P": _vector}
_FORMAT_FIELDS = {"label", "shape", "style", "id"}  # GEXF's and Graphviz's own fields


def _typed(data: dict) -> dict:
    result = {}
    for key, value in data.items():
        if key in _FORMAT_FIELDS:
            continue
        if isinstance(value, str) and len(value) >= 2 and value[0] == value[-1] == '"':
            value = value[1:-1].replace('\\"', '"').replace("\\\\", "\\")  # pydot keeps DOT quotes
        result[key] = _TYPES.get(key, str)(value)
    return result


def read_tree(path: str | Path):
    """Read an exported tree back into the form `TreeRecorder.graph` builds.

    DOT needs `pydot` (networkx's DOT reader; not a bwplan dependency).
    """
    import networkx as nx

    suffix = Path(path).suffix.lower()
    if suffix == ".json":
        raw = nx.node_link_graph(json.loads(Path(path).read_text()), edges="edges")
    elif suffix == ".dot":
        raw = nx.nx_pydot.read_dot(path)
    else:
        raw = (nx.read_graphml if suffix == ".graphml" else nx.read_gexf)(path)
    tree = nx.DiGraph()
    tree.add_nodes_from((str(n), _typed(d)) for n, d in raw.nodes(data=True))
    tree.add_edges_from((str(u), str(v), _typed(d)) for u, v, d in raw.edges(data=True))
    return tree


# ------------------------------------------------------------------ Table I
def _number(value: float) -> str:
    return f"{value:g}"


def table_rows(tree, depth: int = 1) -> list[tuple[str, ...]]:
    """Table I's rows for the nodes up to `depth` levels below the root, in generation order."""
    rows = []
    for name, data in sorted(tree.nodes(data=True), key=lambda item: _order(item[0])):
        if data["g"] > depth:
            continue
        is_root = not data["parent"]
        rows.append(("Parent Node" if is_root else data["rule"],
                     name + ("*" if data["duplicate"] else ""),
                     vector_text(data["B"]), vector_text(data["P"]),
                     "0" if is_root else data["parent"],
                     str(data["g"]), _number(data["h"]), _number(data["f"])))
    return rows


def _order(name: str) -> int:
    return 0 if name == ROOT else int(name[1:])


def _latex_escape(text: str) -> str:
    for char in "\\&%$#_{}":
        text = text.replace(char, "\\" + char)
    return text


def format_table(rows: list[tuple[str, ...]], fmt: str = "text") -> str:
    """Table I as text (aligned columns), markdown, csv or latex."""
    has_duplicates = any(row[1].endswith("*") for row in rows)
    if fmt == "csv":
        out = io.StringIO()
        csv.writer(out, lineterminator="\n").writerows([TABLE_HEADER, *rows])
        return out.getvalue()
    if fmt == "markdown":
        lines = ["| " + " | ".join(TABLE_HEADER) + " |",
                 "|" + "|".join("---" for _ in TABLE_HEADER) + "|"]
        lines += ["| " + " | ".join(row) + " |" for row in rows]
    elif fmt == "latex":
        lines = [r"\begin{tabular}{lllllrrr}", r"\hline",
                 " & ".join(TABLE_HEADER[:2]) + r" & $B_s$ & $P_s$ & "
                 + " & ".join(TABLE_HEADER[4:]) + r" \\", r"\hline"]
        lines += [" & ".join(_latex_escape(cell) for cell in row) + r" \\" for row in rows]
        lines += [r"\hline", r"\end{tabular}"]
    elif fmt == "text":
        widths = [max(len(row[i]) for row in [TABLE_HEADER, *rows]) for i in range(len(TABLE_HEADER))]
        lines = ["  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip()
                 for row in [TABLE_HEADER, *rows]]
        lines.insert(1, "  ".join("-" * w for w in widths))
    else:
        raise UsageError(f"unknown table format '{fmt}' (choose from {', '.join(TABLE_FORMATS)})")
    if has_duplicates:
        lines += ["", _latex_escape(DUPLICATE_NOTE) if fmt == "latex" else DUPLICATE_NOTE]
    return "\n".join(lines) + "\n"
