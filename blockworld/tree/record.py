"""Recording the search tree: a search observer, and the networkx DiGraph built from it.

`TreeRecorder` is a search observer: during the search it only appends what it hears to
lists (cheap), and `graph()` builds the networkx DiGraph afterwards. Node names are
Table I's: the root is `pn`, the k-th generated node is `nk`. Every generated node is
recorded, re-generated duplicates included (flagged `duplicate=True`, never expanded), so
the tree has the search's generated count + 1 nodes.

Node attributes: rule, B, P (tuples), g, h, f, parent (name, "" for the root), expanded
(expansion order from 1; 0 = never expanded), on_path, moved (the moved block, "" for the
root), duplicate. Edge attributes: rule, on_path. Graph attributes: nodes_recorded, blocks and
places (names, comma-separated), colours (a list by block number: the `has-colour` name, ""
for none), plan_length (when solved), depth_limit (when cut). Files store vectors as text
`(0,3,1)` and the colours as `green,cyan,red` where a format has no lists (see `formats`).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import TYPE_CHECKING, Literal, Protocol, TypedDict

if TYPE_CHECKING:
    from ..task.world import Move, State, World

ROOT = "pn"


class NodeData(TypedDict):
    """A node's attributes (see the module's docstring)."""

    rule: str
    B: tuple[int, ...]
    P: tuple[int, ...]
    g: int
    h: float
    f: float
    parent: str
    expanded: int
    on_path: bool
    moved: str
    duplicate: bool


class EdgeData(TypedDict):
    rule: str
    on_path: bool


class TreeData(TypedDict, total=False):
    """The graph's attributes; each may be missing in a tree read back (GEXF keeps none)."""

    nodes_recorded: int
    blocks: str  # names, comma-separated
    places: str
    colours: list[str]  # by block number, "" for none
    plan_length: int
    depth_limit: int


class NodeView(Protocol):
    def __getitem__(self, name: str, /) -> NodeData: ...
    def __iter__(self) -> Iterator[str]: ...
    def __call__(self, *, data: Literal[True]) -> Iterable[tuple[str, NodeData]]: ...


class EdgeView(Protocol):
    def __call__(self, *, data: Literal[True]) -> Iterable[tuple[str, str, EdgeData]]: ...


class SearchTree(Protocol):
    """The search tree as `TreeRecorder.graph` builds it and `formats.read_tree` reads it
    back: a networkx DiGraph (networkx has no types), of which bwplan reads this much."""

    @property
    def nodes(self) -> NodeView: ...
    @property
    def edges(self) -> EdgeView: ...
    @property
    def graph(self) -> TreeData: ...
    def successors(self, name: str, /) -> Iterator[str]: ...
    def number_of_nodes(self) -> int: ...
    def __iter__(self) -> Iterator[str]: ...


def node_name(node: int) -> str:
    return ROOT if node == 0 else f"n{node}"


def node_order(name: str) -> int:
    """The generation order in a node name: pn -> 0, n7 -> 7."""
    return 0 if name == ROOT else int(name[1:])


def vector_text(values: Iterable[float]) -> str:
    return "(" + ",".join(str(int(v)) for v in values) + ")"


def vector_from_text(text: str) -> tuple[int, ...]:
    inner = text.strip().strip("()")
    return tuple(int(v) for v in inner.split(",")) if inner else ()


class TreeRecorder:
    """Implements the `SearchObserver` protocol of `blockworld.search.core`."""

    def __init__(self, world: World) -> None:
        self.world = world
        # (node, parent, move, state, g, h, duplicate)
        self.nodes: list[tuple[int, int | None, Move | None, State, int, float, bool]] = []
        self.expansions: dict[int, int] = {}  # node -> expansion order
        self.path: list[int] = []  # node ids of the solution, root first

    def generated(
        self,
        node: int,
        parent: int | None,
        move: Move | None,
        state: State,
        g: int,
        h: float,
        duplicate: bool,
    ) -> None:
        self.nodes.append((node, parent, move, state, g, h, duplicate))

    def expanded(self, node: int, order: int) -> None:
        self.expansions[node] = order

    def solved(self, path: Iterable[int]) -> None:
        self.path = list(path)

    def graph(self, max_depth: int | None = None) -> SearchTree:
        """The recorded tree as a networkx DiGraph, levels deeper than `max_depth` left out."""
        import networkx as nx

        world, on_path = self.world, set(self.path)
        tree = nx.DiGraph(
            nodes_recorded=len(self.nodes),
            blocks=",".join(world.blocks),
            places=",".join(world.places),
            colours=[colour or "" for colour in world.colours],
        )
        depth: dict[int, int] = {}
        rules: dict[
            Move | None, tuple[str, str]
        ] = {}  # move -> (rule, moved block); moves repeat across the tree
        vectors: dict[State, tuple[tuple[int, ...], tuple[int, ...]]] = {}
        nodes, edges = [], []
        for node, parent, move, state, g, h, duplicate in self.nodes:
            depth[node] = 0 if parent is None else depth[parent] + 1
            if max_depth is not None and depth[node] > max_depth:
                continue
            if move not in rules:
                rules[move] = _rule(world, move)
            rule, moved = rules[move]
            if state not in vectors:  # duplicates and reopened states share their vectors
                vb, vp = world.vectors(state)
                vectors[state] = tuple(vb.tolist()), tuple(vp.tolist())
            b, p = vectors[state]
            name = node_name(node)
            parent_name = "" if parent is None else node_name(parent)
            nodes.append(
                (
                    name,
                    {
                        "rule": rule,
                        "B": b,
                        "P": p,
                        "g": int(g),
                        "h": float(h),
                        "f": float(g + h),
                        "parent": parent_name,
                        "expanded": self.expansions.get(node, 0),
                        "on_path": node in on_path,
                        "moved": moved,
                        "duplicate": bool(duplicate),
                    },
                )
            )
            if parent is not None:
                edges.append(
                    (
                        parent_name,
                        name,
                        {"rule": rule, "on_path": node in on_path and parent in on_path},
                    )
                )
        tree.add_nodes_from(nodes)
        tree.add_edges_from(edges)
        if self.path:
            tree.graph["plan_length"] = len(self.path) - 1
        if max_depth is not None:
            tree.graph["depth_limit"] = max_depth
        built: SearchTree = tree
        return built


def _rule(world: World, move: Move | None) -> tuple[str, str]:
    """`Move(b1,p1,b3)` and the moved block's name; empty for the root."""
    if move is None:
        return "", ""
    block, source, target = world.move_names(move)
    return f"Move({block},{source},{target})", block
