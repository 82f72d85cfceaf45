"""The package's shape and its import graph: one-way, as docs/architecture.md draws it.

Every `import`/`from ... import` in blockworld/, at module level, inside a function or under
`if TYPE_CHECKING:`, is an edge of the graph the layering and circle rules read: the walk reads
the source with `ast`, so lazy imports count, and so do the type checker's (a lower module that
needs a higher one's shape takes a Protocol instead). The heavy-package rules read what can run
(`TYPE_CHECKING` imports never do); the start-up rule reads module-level imports only: those are
what `bwplan` pays for before a command runs.
"""

import ast
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "blockworld"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path, which: str = "all") -> set[str]:
    """The modules `path` imports: "all", "run-time" (not under TYPE_CHECKING) or "top-level"."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    tree = ast.parse(path.read_text())
    nodes = {"all": ast.walk, "run-time": _run_time, "top-level": _top_level}[which](tree)
    for node in nodes:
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


def _is_type_checking(node: ast.AST) -> bool:
    return (
        isinstance(node, ast.If)
        and isinstance(node.test, ast.Name)
        and node.test.id == "TYPE_CHECKING"
    )


def _run_time(tree: ast.Module):
    """Every node that can run: `if TYPE_CHECKING:` blocks are for type checkers only (an
    annotation naming a type is no import at run time, and no edge)."""
    pending = [tree]
    while pending:
        node = pending.pop()
        yield node
        pending += [child for child in ast.iter_child_nodes(node) if not _is_type_checking(child)]


def _top_level(tree: ast.Module):
    """Statements run on import: the module's body and the branches of its `if`/`try`
    (`if TYPE_CHECKING:` blocks are skipped: they never run)."""
    pending = list(tree.body)
    while pending:
        node = pending.pop()
        if isinstance(node, ast.If):
            if not _is_type_checking(node):
                pending += node.body + node.orelse
        elif isinstance(node, ast.Try):
            pending += (
                node.body
                + node.orelse
                + node.finalbody
                + [statement for handler in node.handlers for statement in handler.body]
            )
        else:
            yield node


MODULES = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
ALL = {name: _imports(path) for name, path in MODULES.items()}  # TYPE_CHECKING ones too
RAW = {name: _imports(path, "run-time") for name, path in MODULES.items()}
ON_IMPORT = {name: _imports(path, "top-level") for name, path in MODULES.items()}
GRAPH = nx.DiGraph()
GRAPH.add_nodes_from(MODULES)
GRAPH.add_edges_from(
    (name, target)
    for name, targets in ALL.items()
    for target in targets
    if target in MODULES and target != name
)

# The heavy packages, each behind an extra, and the parts allowed to import them (lazily,
# where a command needs them).
HEAVY = {
    "ortools": ("blockworld.hrc",),
    "matplotlib": (
        "blockworld.tree",
        "blockworld.hrc",
        "blockworld.bench",
        "blockworld.task.colours",
    ),
    "starlette": ("blockworld.cell",),
    "uvicorn": ("blockworld.cell",),
    "asyncua": ("blockworld.cell",),
    "cv2": ("blockworld.observe",),
    "dask": ("blockworld.bench",),
    "distributed": ("blockworld.bench",),
}
# Parts that use the public layer (api, results); everything else lies beneath it.
FRONT_ENDS = (
    "blockworld.cli",
    "blockworld.cell",
    "blockworld.testing",
    "blockworld.bench",
    "blockworld.observe",
    "blockworld.__main__",
)


def test_the_root_holds_the_public_layer_and_the_parts_only():
    modules = sorted(p.stem for p in PACKAGE.glob("*.py"))
    assert len(modules) <= 6
    assert set(modules) <= {"__init__", "__main__", "api", "errors", "plugin", "results"}


def test_no_part_or_root_module_has_the_name_of_a_public_function():
    # importing it would rebind `bw.NAME` to the module
    import blockworld.api

    names = {p.stem for p in PACKAGE.glob("*.py")} | {
        p.parent.name for p in PACKAGE.glob("*/__init__.py")
    }
    assert names & set(blockworld.api.__all__) == set()


def _public_types(path: Path) -> set[str]:
    """The public classes and type aliases (a CapWords name assigned) a module defines."""
    names = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ClassDef):
            names.add(node.name)
        elif (
            isinstance(node, ast.Assign)
            and len(node.targets) == 1
            and isinstance(node.targets[0], ast.Name)
        ):
            names.add(node.targets[0].id)
    return {n for n in names if n[:1].isupper() and not n.isupper()}


def test_one_word_one_thing_no_two_modules_define_a_type_of_one_name():
    where: dict[str, list[str]] = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        for name in _public_types(path):
            where.setdefault(name, []).append(_module_name(path))
    assert {name: modules for name, modules in where.items() if len(modules) > 1} == {}


def test_only_the_front_ends_use_the_public_layer():
    layer = ("blockworld.api", "blockworld.results")
    users = sorted(
        {
            a
            for a, b in GRAPH.edges
            if any(_within(b, x) for x in layer)
            and not any(_within(a, x) for x in layer + FRONT_ENDS + ("blockworld",))
        }
    )
    assert users == []


def test_the_result_types_and_errors_stand_alone():
    # reading a result or an error costs nothing: results imports the plan type and the status
    # type, errors nothing
    assert {b for a, b in GRAPH.edges if a == "blockworld.results"} <= {
        "blockworld.task.plan",
        "blockworld.search.status",
    }
    assert {t for t in ALL["blockworld.errors"] if t.startswith("blockworld")} == set()


@pytest.mark.parametrize("package", sorted(HEAVY))
def test_a_heavy_package_is_imported_only_by_its_parts(package):
    found = sorted(
        name
        for name, targets in RAW.items()
        if any(_within(t, package) for t in targets)
        and not any(_within(name, part) for part in HEAVY[package])
    )
    assert found == []


def test_the_command_line_starts_without_heavy_packages():
    """What `bwplan` imports before a command runs (module-level imports, followed through
    the package) names no heavy package and not unified-planning: they load inside the
    command that needs them."""
    heavy = set(HEAVY) | {"unified_planning", "networkx", "bwplan_up"}
    seen, pending, found = set(), ["blockworld.cli", "blockworld.__main__"], []
    while pending:
        name = pending.pop()
        if name in seen or name not in ON_IMPORT:
            continue
        seen.add(name)
        for target in ON_IMPORT[name]:
            if target.split(".")[0] in heavy:
                found.append((name, target))
            parts = target.split(".")
            # importing a.b.c runs a/__init__, a/b/__init__ and a/b/c
            pending += [".".join(parts[:i]) for i in range(1, len(parts) + 1)]
    assert found == []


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
    offenders = [
        a
        for a, b in GRAPH.edges
        if _within(b, "blockworld.cli")
        and not _within(a, "blockworld.cli")
        and a != "blockworld.__main__"
    ]
    assert offenders == []


@pytest.mark.parametrize(
    "part, forbidden",
    [
        (
            "blockworld.search",
            (
                "networkx",
                "matplotlib",
                "unified_planning",
                "blockworld.cell",
                "blockworld.tree",
                "blockworld.cli",
                "bwplan_up",
            ),
        ),
        (
            "blockworld.pddl",
            (
                "blockworld.task",
                "blockworld.search",
                "blockworld.heuristics",
                "blockworld.planners",
                "blockworld.tree",
                "blockworld.hrc",
                "blockworld.cell",
                "blockworld.bench",
                "blockworld.cli",
                "blockworld.api",
                "blockworld.registry",
            ),
        ),
        ("blockworld.hrc", ("blockworld.cell", "blockworld.cli", "blockworld.bench")),
        (
            "blockworld.task",
            (
                "blockworld.search",
                "blockworld.heuristics",
                "blockworld.planners",
                "blockworld.tree",
                "blockworld.hrc",
                "blockworld.cell",
                "blockworld.bench",
                "blockworld.cli",
                "blockworld.registry",
            ),
        ),
        (
            "blockworld.storage",
            (
                "blockworld.task",
                "blockworld.pddl",
                "blockworld.search",
                "blockworld.hrc",
                "blockworld.cell",
                "blockworld.registry",
            ),
        ),
        (
            "blockworld.heuristics",
            (
                "blockworld.search",
                "blockworld.planners",
                "blockworld.cli",
                "networkx",
                "matplotlib",
            ),
        ),
        # the cell by role: session -> doors -> run -> robots; pages -> robots; export -> run
        (
            "blockworld.cell.run",
            (
                "blockworld.cell.doors",
                "blockworld.cell.pages",
                "blockworld.cell.session",
                "blockworld.cell.export",
                "starlette",
                "uvicorn",
                "asyncua",
            ),
        ),
        ("blockworld.cell.doors", ("blockworld.cell.session", "blockworld.cell.export")),
        (
            "blockworld.cell.robots",
            (
                "blockworld.cell.run",
                "blockworld.cell.doors",
                "blockworld.cell.pages",
                "blockworld.cell.session",
                "blockworld.cell.export",
                "blockworld.api",
            ),
        ),
        (
            "blockworld.cell.pages",
            (
                "blockworld.cell.run",
                "blockworld.cell.doors",
                "blockworld.cell.session",
                "blockworld.cell.export",
            ),
        ),
        (
            "blockworld.cell.export",
            (
                "blockworld.cell.session",
                "blockworld.cell.doors.http",
                "blockworld.cell.doors.opcua",
                "starlette",
                "asyncua",
            ),
        ),
        # observers know the task model and the cell file, not the executive
        (
            "blockworld.observe",
            (
                "blockworld.cell",
                "blockworld.cli",
                "blockworld.search",
                "blockworld.planners",
                "blockworld.tree",
                "blockworld.bench",
            ),
        ),
    ],
)
def test_part_does_not_import(part, forbidden):
    found = sorted(
        (name, target)
        for name, targets in ALL.items()
        if _within(name, part)
        for target in targets
        if any(_within(target, f) for f in forbidden)
    )
    assert found == []


# Distributions in the repository that stand outside the package: they may use the public
# layer (`blockworld`) and the plugin contract (`blockworld.plugin`), nothing else of bwplan.
OUTSIDE = {
    "the unified-planning bridge": PACKAGE.parent / "plugins" / "bwplan-up" / "bwplan_up",
    "the plugin example": PACKAGE.parent / "docs" / "examples" / "bwplan-example",
}


@pytest.mark.parametrize("distribution", sorted(OUTSIDE))
def test_outside_distributions_import_only_blockworld_and_its_plugin_contract(distribution):
    import blockworld
    import blockworld.plugin

    public = {"blockworld", "blockworld.plugin"} | {
        f"{module.__name__}.{name}"
        for module in (blockworld, blockworld.plugin)
        for name in module.__all__
    }
    files = sorted(OUTSIDE[distribution].rglob("*.py"))
    assert files
    found = sorted(
        (str(path.relative_to(PACKAGE.parent)), target)
        for path in files
        for target in _imports(path)
        if _within(target, "blockworld") and target not in public
    )
    assert found == []


def test_the_plugin_contract_sits_on_top_and_imports_nothing_on_import():
    """`blockworld.plugin` names the parts for type checkers and imports each name on first
    use, so importing it is cheap and no part imports it: a part that did would close a circle
    through the contract's own imports of the parts."""
    contract = PACKAGE / "plugin.py"
    top_level = [
        alias.name
        for node in _top_level(ast.parse(contract.read_text()))
        if isinstance(node, (ast.Import, ast.ImportFrom))
        for alias in node.names
    ]
    assert set(top_level) <= {
        "annotations",
        "TYPE_CHECKING",
        "Any",
        "Protocol",
        "runtime_checkable",
        "_imported",  # from the package's __init__, which imports nothing
    }
    users = sorted(
        _module_name(path)
        for path in PACKAGE.rglob("*.py")
        if path != contract and any(_within(t, "blockworld.plugin") for t in _imports(path))
    )
    assert users == []


def test_blockworld_never_imports_plugins():
    assert (
        sorted(n for n, targets in ALL.items() if any(_within(t, "bwplan_up") for t in targets))
        == []
    )


def test_every_folder_says_what_it_is():
    for init in PACKAGE.rglob("__init__.py"):
        doc = ast.get_docstring(ast.parse(init.read_text()))
        assert doc, f"{init.relative_to(PACKAGE.parent)} has no docstring"
        if init.parent != PACKAGE:
            assert "import" in doc, (
                f"{init.relative_to(PACKAGE.parent)} does not say what it may import"
            )


def test_nothing_in_the_library_imports_the_test_aids():
    # blockworld.testing (the cross-check, the pytest plugin) sits on the library, not in it
    offenders = [
        a
        for a, b in GRAPH.edges
        if _within(b, "blockworld.testing") and not _within(a, "blockworld.testing")
    ]
    assert offenders == []


def test_the_package_imports_its_public_names_only_for_type_checkers():
    # `import blockworld` stays cheap: everything it names is imported on first use
    tree = ast.parse((PACKAGE / "__init__.py").read_text())
    top_level = [node for node in tree.body if isinstance(node, (ast.Import, ast.ImportFrom))]
    assert [alias.name for node in top_level for alias in node.names] == []


def test_opencv_is_imported_only_where_a_frame_is_read():
    # the camera extra: `import cv2` inside functions only, and only in observe/
    top_level, elsewhere = [], []
    for path in PACKAGE.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import) and any(a.name == "cv2" for a in node.names):
                name = _module_name(path)
                if node in tree.body:
                    top_level.append(name)
                if not _within(name, "blockworld.observe"):
                    elsewhere.append(name)
    assert top_level == [] and elsewhere == []


def test_the_architecture_page_names_every_part_and_every_extra():
    import tomllib

    page = (PACKAGE.parent / "docs" / "architecture.md").read_text()
    parts = [p.parent for p in PACKAGE.glob("*/__init__.py")]
    parts += [p.parent for p in (PACKAGE / "cell").glob("*/__init__.py")]
    named = [str(p.relative_to(PACKAGE)) + "/" for p in parts]
    assert [n for n in named if f"`{n}`" not in page] == []
    modules = [p.name for p in PACKAGE.glob("*.py")] + ["cell/session.py"]
    assert [m for m in modules if f"`{m}`" not in page] == []
    extras = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    assert [e for e in extras if f"| `{e}` |" not in page] == []
