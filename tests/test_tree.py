"""The search tree recorder, its exports, Table I, and the Fig. 3 pictures."""

import csv
import io
import json

import networkx as nx
import pytest
from conftest import PROBLEMS, run_cli

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.tree import TreeRecorder, export, format_table, read_tree, table_rows
from blockworld.tree.record import vector_text

PAPER = PROBLEMS / "paper-example.pddl"
# Table I by rule: B, P, parent (row n6 corrected from the misprint P = (0,1,2,0)), and the
# heuristic values the paper prints after it (eq. 7 without its 1/2).
TABLE_I = {
    "Parent Node": ("(0,3,0)", "(1,0,2,0)", "0", 4),
    "Move(b1,p1,b3)": ("(0,3,1)", "(0,0,2,0)", "pn", 2),
    "Move(b3,b2,b1)": ("(3,0,0)", "(1,0,2,0)", "pn", 4),
    "Move(b3,b2,p2)": ("(0,0,0)", "(1,3,2,0)", "pn", 2),
    "Move(b3,b2,p4)": ("(0,0,0)", "(1,0,2,3)", "pn", 4),
    "Move(b1,p1,p2)": ("(0,3,0)", "(0,1,2,0)", "pn", 3),
    "Move(b1,p1,p4)": ("(0,3,0)", "(0,0,2,1)", "pn", 4),
}


def record(path, planner="astar", heuristic="paper", limits=Limits()):
    task = load_task(path)
    recorder = TreeRecorder(task.world)
    result = solve(task, planner, heuristic, limits, observer=recorder)
    return task, result, recorder


def expected_rows(heuristic):
    """Table I's rows with g, h, f; `paper` halves the printed h (eq. 7 as written)."""
    scale = 1 if heuristic == "paper-printed" else 0.5
    rows = {}
    for rule, (b, p, parent, printed) in TABLE_I.items():
        g = 0 if parent == "0" else 1
        h = printed * scale
        rows[rule] = (b, p, parent, f"{g}", f"{h:g}", f"{g + h:g}")
    return rows


def by_rule(rows):
    return {row[0]: (row[2], row[3], row[4], row[5], row[6], row[7]) for row in rows}


@pytest.mark.parametrize("heuristic", ["paper", "paper-printed"])
def test_table_one_is_reproduced(heuristic):
    _, _, recorder = record(PAPER, heuristic=heuristic)
    rows = table_rows(recorder.graph(), depth=1)
    assert len(rows) == 7
    assert by_rule(rows) == expected_rows(heuristic)


def test_table_one_from_the_command_line(bwplan):
    out = bwplan("run", PAPER, "--table", "--heuristic", "paper-printed", "--table-format", "csv")
    assert out.returncode == 0, out.stderr
    table = out.stdout[out.stdout.index("Rule,") :]
    header, *rows = list(csv.reader(io.StringIO(table)))
    assert header == ["Rule", "Node Name", "B", "P", "Parent Node", "g", "h", "f"]
    assert by_rule(rows) == expected_rows("paper-printed")
    assert [row[1] for row in rows] == ["pn", "n1", "n2", "n3", "n4", "n5", "n6"]


def test_table_formats_hold_the_same_rows():
    _, _, recorder = record(PAPER)
    rows = table_rows(recorder.graph(), depth=2)
    assert any(row[1].endswith("*") for row in rows)  # depth 2 holds re-generated duplicates
    markdown = format_table(rows, "markdown").splitlines()
    assert markdown[0] == "| Rule | Node Name | B | P | Parent Node | g | h | f |"
    assert markdown[2 : 2 + len(rows)] == ["| " + " | ".join(row) + " |" for row in rows]
    latex = format_table(rows, "latex")
    assert latex.startswith(r"\begin{tabular}") and latex.count(r" \\") == len(rows) + 1
    text = format_table(rows, "text").splitlines()
    assert [line.split()[:2] for line in text[2 : 2 + len(rows)]] == [
        (["Parent", "Node"] if row[0] == "Parent Node" else [row[0], row[1]]) for row in rows
    ]
    assert text[-1].startswith("* re-generated duplicate")


@pytest.mark.parametrize(
    "path,planner,heuristic",
    [
        (PAPER, "astar", "paper"),
        (PROBLEMS / "experiment.pddl", "astar", "paper"),
        (PROBLEMS / "experiment.pddl", "gbfs", "paper"),
        (PROBLEMS / "partial-goal.pddl", "bfs", "paper"),
        (PROBLEMS / "larger.pddl", "astar", "paper-printed"),
        (PROBLEMS / "unsolvable.pddl", "astar", "blind"),
    ],
)
def test_one_node_per_generated_node_plus_the_root(path, planner, heuristic):
    task, result, recorder = record(path, planner, heuristic)
    check_counts(result, recorder.graph())


def test_a_search_stopped_by_a_limit_keeps_its_tree():
    _, result, recorder = record(
        PROBLEMS / "larger.pddl", "astar", "blind", Limits(max_expansions=40)
    )
    assert result.status == "limit"
    tree = recorder.graph()
    check_counts(result, tree)
    assert "plan_length" not in tree.graph and not any(
        d["on_path"] for _, d in tree.nodes(data=True)
    )


def check_counts(result, tree):
    assert tree.number_of_nodes() == result.generated + 1
    assert nx.is_arborescence(tree) or tree.number_of_nodes() == 1
    expanded = [d["expanded"] for _, d in tree.nodes(data=True) if d["expanded"]]
    assert sorted(expanded) == list(range(1, result.expanded + 1))
    assert not any(d["expanded"] for _, d in tree.nodes(data=True) if d["duplicate"])
    if result.status == "solved":
        path_nodes = [n for n, d in tree.nodes(data=True) if d["on_path"]]
        assert len(path_nodes) == result.length + 1
        rules = [
            tree.nodes[n]["rule"] for n in sorted(path_nodes, key=lambda n: tree.nodes[n]["g"])
        ]
        assert [r.upper() for r in rules[1:]] == [s.upper() for s in result.plan.paper_notation()]


def test_duplicates_repeat_a_state_reached_no_later():
    _, _, recorder = record(PROBLEMS / "experiment.pddl")
    tree = recorder.graph()
    first_g = {}
    for name in sorted(tree, key=lambda n: 0 if n == "pn" else int(n[1:])):
        data = tree.nodes[name]
        state = (data["B"], data["P"])
        if data["duplicate"]:
            assert first_g[state] <= data["g"]
        else:
            first_g.setdefault(state, data["g"])


@pytest.mark.parametrize("planner", ["astar", "gbfs", "wastar", "bfs"])
def test_the_observer_changes_nothing(write, planner):
    for seed in range(4):
        task = load_task(write("r.pddl", generate(5, 3, seed, partial=seed % 2 == 1)))
        plain = solve(task, planner)
        watched = solve(task, planner, observer=TreeRecorder(task.world))
        assert (plain.status, plain.plan, plain.expanded, plain.generated) == (
            watched.status,
            watched.plan,
            watched.expanded,
            watched.generated,
        )


def as_text(data):
    return {k: vector_text(v) if isinstance(v, tuple) else v for k, v in data.items()}


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # pydot's use of pyparsing
@pytest.mark.parametrize("suffix", [".graphml", ".gexf", ".json", ".dot"])
def test_exports_read_back_by_networkx(tmp_path, suffix):
    _, _, recorder = record(PAPER)  # 19 nodes, duplicates among them (pydot reads slowly)
    tree = recorder.graph()
    path = tmp_path / f"tree{suffix}"
    export(tree, path)
    if suffix == ".json":
        raw = nx.node_link_graph(json.loads(path.read_text()), edges="edges")
    elif suffix == ".dot":
        raw = nx.nx_pydot.read_dot(path)
    else:
        raw = (nx.read_graphml if suffix == ".graphml" else nx.read_gexf)(path)
    assert set(raw.nodes) == set(tree.nodes)
    assert set((u, v) for u, v, *_ in raw.edges) == set(tree.edges)
    for name, data in tree.nodes(data=True):
        stored = raw.nodes[name]
        if suffix == ".dot":  # DOT has only strings, kept in their quotes by pydot
            assert {k: stored[k] for k in data} == {k: f'"{v}"' for k, v in as_text(data).items()}
        elif suffix == ".json":
            assert {k: stored[k] for k in data} == {
                k: list(v) if isinstance(v, tuple) else v for k, v in data.items()
            }
        else:
            assert {k: stored[k] for k in data} == as_text(data)
    back = read_tree(path)
    assert dict(back.nodes(data=True)) == dict(tree.nodes(data=True))
    assert {(u, v): d for u, v, d in back.edges(data=True)} == {
        (u, v): d for u, v, d in tree.edges(data=True)
    }


def test_tree_command_exports_with_depth_limit(bwplan, tmp_path):
    path = tmp_path / "tree.json"
    out = bwplan("tree", PAPER, path, "--tree-depth", "1", "--heuristic", "paper")  # Fig. 3
    assert out.returncode == 0, out.stderr
    assert "MOVE(" not in out.stdout
    tree = read_tree(path)
    assert sorted(tree) == sorted(["pn"] + [f"n{k}" for k in range(1, 7)])
    assert max(d["g"] for _, d in tree.nodes(data=True)) == 1


def test_table_and_json_do_not_mix(bwplan):
    out = bwplan("run", PAPER, "--table", "--json")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr == "bwplan: error: --table prints text; it cannot be combined with --json\n"


def test_unknown_tree_format_is_a_usage_error_and_writes_nothing(bwplan, tmp_path):
    path = tmp_path / "tree.txt"
    out = bwplan("run", PAPER, "--tree", path)
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.startswith("bwplan: error: cannot write a tree to")
    assert not path.exists()


@pytest.mark.parametrize("suffix", [pytest.param(".png", marks=pytest.mark.slow), ".svg"])
def test_pictures_are_written_and_valid(tmp_path, suffix):
    path = tmp_path / f"fig3{suffix}"
    if suffix == ".png":  # once through the command line, once through the library
        out = run_cli("run", PAPER, "--tree", path, "--heuristic", "paper")  # Fig. 3's tree
        assert out.returncode == 0, out.stderr
    else:
        export(record(PAPER)[2].graph(), path)
    data = path.read_bytes()
    if suffix == ".png":
        from PIL import Image

        assert data.startswith(b"\x89PNG\r\n\x1a\n")
        with Image.open(path) as image:
            image.verify()
            assert image.size[0] > 1000 and image.size[1] > 300
    else:
        import xml.etree.ElementTree as ET

        assert ET.fromstring(data).tag == "{http://www.w3.org/2000/svg}svg"


def test_a_wide_tree_is_cut_around_the_solution_path():
    from blockworld.tree.render import ROOT, _children, _notes, _width_units, select

    _, result, recorder = record(PROBLEMS / "experiment.pddl")
    tree = recorder.graph()
    kept = select(tree, max_columns=18)
    assert {n for n, d in tree.nodes(data=True) if d["on_path"]} <= kept
    assert len(kept) < tree.number_of_nodes()
    assert _width_units(ROOT, kept, _children(tree)) <= 18
    assert all(tree.nodes[n]["parent"] in kept for n in kept if n != ROOT)
    assert any(note.startswith("Too wide to read") for note in _notes(tree, kept))
    small = record(PAPER)[2].graph()
    assert select(small, 18) == set(small) and _notes(small, set(small)) == []
    cut = recorder.graph(max_depth=1)
    assert _notes(cut, select(cut, 18)) == [
        f"Cut at depth 1 (--tree-depth): {result.generated + 1 - cut.number_of_nodes()} "
        "deeper nodes not drawn."
    ]


@pytest.mark.parametrize("planner", ["bfs", "astar"])
def test_root_is_on_the_solution_path_when_it_is_the_goal(write, planner):
    task = load_task(
        write(
            "done.pddl",
            """(define (problem done) (:domain blockworld)
      (:objects b1 - block p1 p2 - place)
      (:init (above p1 b1) (free b1) (free p2))
      (:goal (above p1 b1)))""",
        )
    )
    recorder = TreeRecorder(task.world)
    result = solve(task, planner, observer=recorder)
    assert (result.status, result.length) == ("solved", 0)
    assert recorder.graph().nodes["pn"]["on_path"]


def _svg_blocks(data: bytes) -> dict[str, dict[str, str]]:
    """Each block's group id in a tree SVG -> the style of its square (fill, stroke, ...)."""
    import xml.etree.ElementTree as ET

    svg = "{http://www.w3.org/2000/svg}"
    blocks = {}
    for group in ET.fromstring(data).iter(f"{svg}g"):
        if group.get("id", "").startswith("block-"):
            (square,) = group.iter(f"{svg}path")
            blocks[group.get("id")] = dict(
                part.strip().split(": ") for part in square.get("style").split(";")
            )
    return blocks


@pytest.mark.slow
def test_blocks_are_painted_in_their_colours_and_the_moved_one_outlined(tmp_path):
    path = tmp_path / "fig3.svg"
    out = run_cli("tree", PAPER, path, "--tree-depth", "1", "--heuristic", "paper")
    assert out.returncode == 0, out.stderr
    blocks = _svg_blocks(path.read_bytes())
    # Fig. 3: seven nodes of three blocks each; b1 green, b2 cyan, b3 red (has-colour facts)
    assert len(blocks) == 21
    paint = {"b1": "#008000", "b2": "#00ffff", "b3": "#ff0000"}
    assert all(style["fill"] == paint[gid.rsplit("-", 1)[1]] for gid, style in blocks.items())
    outlined = sorted(
        gid
        for gid, style in blocks.items()
        if (style["stroke"], style["stroke-width"]) == ("#111111", "2")
    )
    # n1-n3 move b1, n4-n6 move b3; the root moves nothing
    assert outlined == sorted(
        ["block-n1-b1", "block-n2-b1", "block-n3-b1", "block-n4-b3", "block-n5-b3", "block-n6-b3"]
    )
    assert all(
        style["stroke-width"] == "0.5" for gid, style in blocks.items() if gid not in outlined
    )


def test_blocks_without_a_colour_matplotlib_knows_are_grey(write):
    task = load_task(
        write(
            "plain.pddl",
            """(define (problem plain) (:domain blockworld)
      (:objects b1 b2 - block p1 p2 - place teal-ish - colour)
      (:init (above p1 b1) (above b1 b2) (has-colour b2 teal-ish))
      (:goal (above p2 b2)))""",
        )
    )
    recorder = TreeRecorder(task.world)
    solve(task, "astar", observer=recorder)
    tree = recorder.graph()
    assert tree.graph["colours"] == ["", "teal-ish"]
    from blockworld.tree.render import draw_tree

    blocks = _svg_blocks(draw_tree(tree, "svg"))
    assert blocks and {style["fill"] for style in blocks.values()} == {"#d9d9d9"}


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # pydot's use of pyparsing
@pytest.mark.parametrize("suffix", [".graphml", ".json", ".dot"])
def test_graph_attributes_read_back(tmp_path, suffix):
    tree = record(PAPER)[2].graph(max_depth=1)
    assert tree.graph["colours"] == ["green", "cyan", "red"]
    path = tmp_path / f"tree{suffix}"
    export(tree, path)
    assert read_tree(path).graph == tree.graph
    picture = tmp_path / "again.svg"
    export(read_tree(path), picture)  # a tree read back draws in its colours again
    assert {style["fill"] for style in _svg_blocks(picture.read_bytes()).values()} == {
        "#008000",
        "#00ffff",
        "#ff0000",
    }


def test_gexf_keeps_no_graph_attributes(tmp_path):
    path = tmp_path / "tree.gexf"
    export(record(PAPER)[2].graph(), path)
    assert read_tree(path).graph == {}  # as documented: names, colours, plan length are lost
