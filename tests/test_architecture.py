"""The package's import graph: one-way, as ARCHITECTURE.md draws it.

Every `import`/`from ... import` in blockworld/, at module level or inside a function, is an
edge; the walk reads the source with `ast`, so lazy imports count too.
"""
import ast
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "blockworld"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            found.add(target)
            # `from . import x` names submodules
            found.update(f"{target}.{alias.name}" for alias in node.names)
    return found


def _graph() -> nx.DiGraph:
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph = nx.DiGraph()
    graph.add_nodes_from(modules)
    for name, path in modules.items():
        for target in _imports(path):
            if target in modules and target != name:
                graph.add_edge(name, target)
    return graph, {name: _imports(path) for name, path in modules.items()}


GRAPH, RAW = _graph()


def _within(name: str, part: str) -> bool:
    return name == part or name.startswith(part + ".")


def test_no_import_circle_between_modules():
    # a package's __init__ re-exporting its own submodules is not a circle between parts
    edges = [(a, b) for a, b in GRAPH.edges if not (b.startswith(a + ".") or a.startswith(b + "."))]
    cycles = list(nx.simple_cycles(nx.DiGraph(edges)))
    assert cycles == []


def test_no_circle_between_parts():
    part = lambda name: ".".join(name.split(".")[:2])  # noqa: E731  blockworld.X
    parts = nx.DiGraph((part(a), part(b)) for a, b in GRAPH.edges if part(a) != part(b))
    assert list(nx.simple_cycles(parts)) == []


def test_nothing_imports_cli():
    # `python -m blockworld` (__main__) is the command line's other door, not a library module
    offenders = [a for a, b in GRAPH.edges if _within(b, "blockworld.cli")
                 and not _within(a, "blockworld.cli") and a != "blockworld.__main__"]
    assert offenders == []


@pytest.mark.parametrize("part, forbidden", [
    ("blockworld.search", ("networkx", "matplotlib", "unified_planning", "blockworld.cell",
                           "blockworld.tree", "blockworld.cli", "bwplan_up")),
    ("blockworld.pddl", ("blockworld.task", "blockworld.search",
                         "blockworld.heuristics", "blockworld.planners", "blockworld.tree",
                         "blockworld.hrc", "blockworld.cell", "blockworld.bench", "blockworld.cli",
                         "blockworld.api", "blockworld.registry")),
    ("blockworld.hrc", ("blockworld.cell", "blockworld.cli", "blockworld.bench")),
    ("blockworld.task", ("blockworld.search", "blockworld.heuristics", "blockworld.planners",
                         "blockworld.tree", "blockworld.hrc", "blockworld.cell", "blockworld.bench",
                         "blockworld.cli", "blockworld.registry")),
    ("blockworld.storage", ("blockworld.task", "blockworld.pddl", "blockworld.search",
                            "blockworld.hrc", "blockworld.cell", "blockworld.registry")),
    ("blockworld.heuristics", ("blockworld.search", "blockworld.planners", "blockworld.cli",
                               "networkx", "matplotlib")),
])
def test_part_does_not_import(part, forbidden):
    found = sorted((name, target) for name, targets in RAW.items() if _within(name, part)
                   for target in targets if any(_within(target, f) for f in forbidden))
    assert found == []


def test_blockworld_never_imports_plugins():
    assert sorted(n for n, targets in RAW.items() if any(_within(t, "bwplan_up") for t in targets)) == []


def test_every_folder_says_what_it_is():
    for init in PACKAGE.rglob("__init__.py"):
        doc = ast.get_docstring(ast.parse(init.read_text()))
        assert doc, f"{init.relative_to(PACKAGE.parent)} has no docstring"
        if init.parent != PACKAGE:
            assert "import" in doc, f"{init.relative_to(PACKAGE.parent)} does not say what it may import"


def test_nothing_in_the_library_imports_the_test_aids():
    # blockworld.testing (the cross-check, the pytest plugin) sits on the library, not in it
    offenders = [a for a, b in GRAPH.edges if _within(b, "blockworld.testing")
                 and not _within(a, "blockworld.testing")]
    assert offenders == []


def test_the_package_imports_its_public_names_only_for_type_checkers():
    # `import blockworld` stays cheap: everything it names is imported on first use
    tree = ast.parse((PACKAGE / "__init__.py").read_text())
    top_level = [node for node in tree.body if isinstance(node, (ast.Import, ast.ImportFrom))]
    assert [alias.name for node in top_level for alias in node.names] == []
