"""Who may import whom across the repository's folders: scripts/ and blockworld/ never import
a module of tests/ nor put tests/ on sys.path (the aids both share live in scripts/aids/), and
blockworld/ imports nothing of scripts/ (an installed bwplan has no scripts/)."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TESTS = {path.stem for path in (ROOT / "tests").glob("*.py")} | {"tests"}
SCRIPTS = {path.stem for path in (ROOT / "scripts").glob("*.py")} | {
    path.name for path in (ROOT / "scripts").iterdir() if (path / "__init__.py").exists()
}
PATH_CHANGES = {("path", "insert"), ("path", "append"), ("path", "extend"), ("site", "addsitedir")}


def offences(source: str, forbidden: set[str], folder: str = "tests") -> list[str]:
    """Where `source` imports a top-level module in `forbidden`, or puts a path naming
    `folder` on sys.path (sys.path.insert/append/extend, site.addsitedir, an assignment to
    sys.path, a PYTHONPATH in an environment)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        names = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        found += [f"line {node.lineno}: imports {n}" for n in names if n.split(".")[0] in forbidden]
        target = None
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            owner = node.func.value
            owner_name = (
                owner.attr if isinstance(owner, ast.Attribute) else getattr(owner, "id", "")
            )
            if (owner_name, node.func.attr) in PATH_CHANGES:
                target = node
        elif isinstance(node, ast.Assign | ast.AugAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any("sys.path" in ast.unparse(t) for t in targets):
                target = node
        elif isinstance(node, ast.Dict):
            if any(isinstance(k, ast.Constant) and k.value == "PYTHONPATH" for k in node.keys):
                target = node
        if target is not None and _names(target, folder):
            found.append(f"line {node.lineno}: puts {folder}/ on the path")
    return found


def _names(node: ast.AST, folder: str) -> bool:
    return any(
        isinstance(child, ast.Constant)
        and isinstance(child.value, str)
        and folder in child.value.replace("\\", "/").strip("/").split("/")
        for child in ast.walk(node)
    )


def _sources(folder: str) -> list[Path]:
    return sorted(p for p in (ROOT / folder).rglob("*.py") if "vendor" not in p.parts)


@pytest.mark.parametrize("folder", ["scripts", "blockworld"])
def test_nothing_imports_tests(folder):
    bad = {
        str(path.relative_to(ROOT)): found
        for path in _sources(folder)
        if (found := offences(path.read_text(encoding="utf-8"), TESTS))
    }
    assert not bad, bad


def test_blockworld_imports_nothing_of_scripts():
    bad = {
        str(path.relative_to(ROOT)): found
        for path in _sources("blockworld")
        if (found := offences(path.read_text(encoding="utf-8"), SCRIPTS, folder="scripts"))
    }
    assert not bad, bad


def test_the_check_finds_what_it_looks_for():
    assert {"camera_helpers", "conftest", "tests"} <= TESTS and "aids" in SCRIPTS
    assert offences("from camera_helpers import experiment\n", TESTS)
    assert offences("import tests.conftest\n", TESTS)
    assert offences("import sys\nsys.path.insert(0, str(ROOT / 'tests'))\n", TESTS)
    assert offences("import site\nsite.addsitedir('../tests/')\n", TESTS)
    assert offences("import sys\nsys.path += ['tests']\n", TESTS)
    assert offences("run(env={'PYTHONPATH': 'tests'})\n", TESTS)
    assert offences("from aids.cell import Cell\n", SCRIPTS, folder="scripts")
    clean = "import sys\nfrom aids.cell import Cell\nsys.path.insert(0, 'scripts')\nx = 'tests'\n"
    assert offences(clean, TESTS) == []
