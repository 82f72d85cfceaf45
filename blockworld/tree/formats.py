"""The search tree in files: GraphML, GEXF, JSON, DOT (data), SVG/PNG (pictures) and HTML (a page
to explore, see page.py), read back (the data formats).

GraphML, GEXF and DOT cannot hold tuples or lists, so these files store vectors as text
`(0,3,1)` and the colours as `green,cyan,red`; `read_tree` reads any export back to the form
`TreeRecorder.graph` builds (GEXF loses the graph attributes: see `read_tree`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import UsageError
from .record import EdgeData, NodeData, SearchTree, vector_from_text, vector_text

if TYPE_CHECKING:
    from ..task.world import World

FORMATS = (".graphml", ".gexf", ".json", ".dot", ".svg", ".png", ".html")


def _text_attributes(data: NodeData | EdgeData) -> dict[str, object]:
    return {k: vector_text(v) if isinstance(v, tuple) else v for k, v in data.items()}


def _graph_attributes(tree: SearchTree) -> dict[str, object]:
    """The graph's attributes with lists as comma-separated text (the colours)."""
    return {k: ",".join(v) if isinstance(v, list) else v for k, v in tree.graph.items()}


def _with_text_vectors(tree: SearchTree) -> SearchTree:
    """A copy whose tuple attributes are `(0,3,1)` text, for formats without lists (so no
    longer NodeData's types: only networkx's writers read it)."""
    import networkx as nx

    copy = nx.DiGraph(**_graph_attributes(tree))
    copy.add_nodes_from((n, _text_attributes(d)) for n, d in tree.nodes(data=True))
    copy.add_edges_from((u, v, _text_attributes(d)) for u, v, d in tree.edges(data=True))
    written: SearchTree = copy
    return written


def _dot_value(value: object) -> str:
    text = vector_text(value) if isinstance(value, tuple) else str(value)
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _dot_attributes(data: NodeData | EdgeData) -> str:
    return ", ".join(f"{key}={_dot_value(value)}" for key, value in data.items())


def dot_text(tree: SearchTree) -> str:
    """DOT for Graphviz: the recorded attributes plus `label`/`shape`/`style` for display."""
    lines = [
        "digraph search_tree {",
        *(f"  {key}={_dot_value(value)};" for key, value in _graph_attributes(tree).items()),
        '  node [fontname="Helvetica"];',
    ]
    for name, data in tree.nodes(data=True):
        label = (
            f"{name}\\nB={vector_text(data['B'])} P={vector_text(data['P'])}\\n"
            f"g={data['g']} h={data['h']:g} f={data['f']:g}"
        )
        display = {
            "label": label,
            "shape": "box" if data["parent"] else "ellipse",
            "style": "bold" if data["on_path"] else ("dashed" if data["duplicate"] else "solid"),
        }
        attributes = (
            _dot_attributes(data) + ", " + ", ".join(f'{k}="{v}"' for k, v in display.items())
        )
        lines.append(f'  "{name}" [{attributes}];')
    for parent, child, edge in tree.edges(data=True):
        lines.append(
            f'  "{parent}" -> "{child}" '
            f"[{_dot_attributes(edge)}, label={_dot_value(edge['rule'])}];"
        )
    lines.append("}")
    return "\n".join(lines) + "\n"


def export_text(tree: SearchTree, suffix: str) -> str:
    """The tree in a data format (.graphml, .gexf, .json, .dot) as text."""
    import networkx as nx

    if suffix == ".json":
        return json.dumps(nx.node_link_data(tree, edges="edges"), indent=1) + "\n"
    if suffix == ".dot":
        return dot_text(tree)
    lines = (nx.generate_graphml if suffix == ".graphml" else nx.generate_gexf)(
        _with_text_vectors(tree)
    )
    return "\n".join(lines) + "\n"


def check_path(path: str | Path) -> str:
    """The format suffix of a tree file name, or a usage error naming the choices."""
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise UsageError(
            f"cannot write a tree to '{path}': the extension must be one of " + ", ".join(FORMATS)
        )
    return suffix


def export(tree: SearchTree, path: str | Path, world: World | None = None, title: str = "") -> None:
    """Write the tree to `path`; the extension chooses the format (see FORMATS).

    `.html` needs the World the tree was searched in (its names and has-colour colours);
    `title` heads the page.
    """
    from ..storage.files import write_atomic

    suffix = check_path(path)
    if suffix == ".html":
        if world is None:
            raise UsageError(f"cannot write '{path}': an .html tree needs the problem's World")
        from .page import page_html

        write_atomic(path, page_html(tree, world, title))
    elif suffix in (".svg", ".png"):
        from .render import draw_tree

        write_atomic(path, draw_tree(tree, suffix[1:]))
    else:
        write_atomic(path, export_text(tree, suffix))


# A value as networkx's readers give it: text (DOT, and what GraphML or GEXF could not type),
# or a number, a flag or a list (JSON); each converter makes it the type TreeRecorder gives.
def _scalar(value: object) -> str | int | float:
    if isinstance(value, (str, int, float)):
        return value
    raise ValueError(f"not a number or text: {str(value)[:40]!r}")


def _whole(value: object) -> int:
    return int(_scalar(value))


def _real(value: object) -> float:
    return float(_scalar(value))


def _boolean(value: object) -> bool:
    return value if isinstance(value, bool) else value == "True"  # DOT holds only text


def _vector(value: object) -> tuple[int, ...]:
    if isinstance(value, list):  # JSON: a list
        return tuple(int(_scalar(v)) for v in value)
    return vector_from_text(str(value))


_TYPES: dict[str, Callable[[object], object]] = {
    "g": _whole,
    "expanded": _whole,
    "h": _real,
    "f": _real,
    "on_path": _boolean,
    "duplicate": _boolean,
    "B": _vector,
    "P": _vector,
}
_FORMAT_FIELDS = {"label", "shape", "style", "id"}  # GEXF's and Graphviz's own fields


def _names(value: object) -> list[str]:
    return (
        [str(v) for v in value] if isinstance(value, list) else str(value).split(",")
    )  # JSON: a list


# The graph attributes `TreeRecorder.graph` sets; GEXF keeps none of them.
_GRAPH_TYPES: dict[str, Callable[[object], object]] = {
    "nodes_recorded": _whole,
    "plan_length": _whole,
    "depth_limit": _whole,
    "blocks": str,
    "places": str,
    "colours": _names,
}


def _unquoted(value: object) -> object:
    if isinstance(value, str) and len(value) >= 2 and value[0] == value[-1] == '"':
        return value[1:-1].replace('\\"', '"').replace("\\\\", "\\")  # pydot keeps DOT quotes
    return value


def _typed(data: Mapping[str, object]) -> dict[str, object]:
    return {
        key: _TYPES.get(key, str)(_unquoted(value))
        for key, value in data.items()
        if key not in _FORMAT_FIELDS
    }


def _graph_typed(data: Mapping[str, object]) -> dict[str, object]:
    return {
        key: _GRAPH_TYPES[key](_unquoted(value))
        for key, value in data.items()
        if key in _GRAPH_TYPES
    }


def read_tree(path: str | Path) -> SearchTree:
    """Read an exported tree back into the form `TreeRecorder.graph` builds.

    GEXF files (as networkx writes them) hold no graph attributes, so a tree read from one
    has no block and place names, colours or plan length. DOT needs `pydot` (networkx's DOT
    reader; not a bwplan dependency).
    """
    import networkx as nx

    suffix = Path(path).suffix.lower()
    if suffix == ".json":
        raw = nx.node_link_graph(json.loads(Path(path).read_text()), edges="edges")
    elif suffix == ".dot":
        raw = nx.nx_pydot.read_dot(path)
    else:
        raw = (nx.read_graphml if suffix == ".graphml" else nx.read_gexf)(path)
    # networkx's DOT reader puts the graph's own `key=value;` attributes under "graph"
    tree = nx.DiGraph(**_graph_typed(raw.graph.get("graph", {}) if suffix == ".dot" else raw.graph))
    tree.add_nodes_from((str(n), _typed(d)) for n, d in raw.nodes(data=True))
    tree.add_edges_from((str(u), str(v), _typed(d)) for u, v, d in raw.edges(data=True))
    read: SearchTree = tree
    return read
