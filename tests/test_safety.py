"""Safety of the tool itself: a bug is reported briefly, no input is run as code, plugins come
only from installed entry points, reading writes nothing, and only named outputs are written.
"""

import ast
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import PROBLEMS, ROOT

PLUGIN = """
from dataclasses import dataclass

@dataclass(frozen=True)
class Boom:
    name: str = "boom"
    description: str = "a planner with a bug"
    optimal: bool = False
    complete: bool = False
    uses_heuristic: bool = False

    def supports(self, task):
        return None

    def solve(self, task, heuristic, limits, observer=None, **options):
        raise ZeroDivisionError("the bug")

BOOM = Boom()
"""


def _install_buggy_plugin(folder: Path) -> dict:
    """A distribution on PYTHONPATH registering planner 'boom', whose solve raises."""
    (folder / "boom_plugin.py").write_text(PLUGIN)
    info = folder / "boom_plugin-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: boom-plugin\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[bwplan.planners]\nboom = boom_plugin:BOOM\n")
    return {**os.environ, "PYTHONPATH": str(folder)}


def _bwplan(*args, cwd=None, env=None):
    return subprocess.run(
        [sys.executable, "-m", "blockworld", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=120,
    )


@pytest.mark.slow
def test_an_internal_error_asks_for_a_report_and_shows_the_traceback_only_with_debug(tmp_path):
    env = _install_buggy_plugin(tmp_path)
    plan = tmp_path / "sas_plan"
    args = ["run", PROBLEMS / "paper-example.pddl", "--planner", "boom", "--plan-file", plan]
    out = _bwplan(*args, env=env)
    assert out.returncode == 1
    assert out.stderr.splitlines() == [
        "bwplan: internal error: ZeroDivisionError: the bug",
        "This is a bug in bwplan; please report it with the input and the command (run again "
        "with --debug for the traceback).",
    ]
    debug = _bwplan("--debug", *args, env=env)
    assert debug.returncode == 1
    assert debug.stderr.startswith("Traceback (most recent call last):")
    assert 'boom_plugin.py", line' in debug.stderr and "ZeroDivisionError: the bug" in debug.stderr
    assert not plan.exists()


@pytest.mark.slow
def test_plugins_load_only_from_installed_entry_points(tmp_path):
    # A module in the working directory, or a dotted path, is never imported as a planner.
    (tmp_path / "evil.py").write_text("open('imported', 'w').close()\n")
    for name in ("evil", "evil:planner", "blockworld.planners.builtin:ASTAR", "os.system"):
        out = _bwplan("run", PROBLEMS / "paper-example.pddl", "--planner", name, cwd=tmp_path)
        assert out.returncode == 2 and "unknown planner" in out.stderr, out.stderr
    assert not (tmp_path / "imported").exists()


FORBIDDEN_CALLS = {"eval", "exec", "compile", "__import__"}
FORBIDDEN_MODULES = {"pickle", "marshal", "shelve", "dill", "cloudpickle"}


def test_no_input_is_evaluated_as_code():
    """No eval/exec/compile/__import__ and no unpickling anywhere in bwplan or its plugins."""
    sources = [*ROOT.joinpath("blockworld").rglob("*.py"), *ROOT.joinpath("plugins").rglob("*.py")]
    assert len(sources) > 10
    for source in sources:
        for node in ast.walk(ast.parse(source.read_text(), str(source))):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                assert node.func.id not in FORBIDDEN_CALLS, f"{source}:{node.lineno}"
            if isinstance(node, ast.Import):
                names = {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                names = {(node.module or "").split(".")[0]}
            else:
                continue
            assert not names & FORBIDDEN_MODULES, f"{source}:{node.lineno}"


def _tree_listing(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.stat().st_mtime_ns for p in folder.rglob("*")}


def _only_parser_tables(home: Path) -> bool:
    """HOME holds nothing but lark's tables and the entry-point scan, in a folder private to
    the user (the scan's file private too)."""
    cache = home / ".cache" / "bwplan"
    written = {str(p.relative_to(home)) for p in home.rglob("*")}
    scans = list(cache.glob("entry-points-*.json"))
    caches = {str(p.relative_to(home)) for p in [*cache.glob("lark-*.pickle"), *scans]}
    return (
        written - caches <= {".cache", ".cache/bwplan"}
        and all(stat.S_IMODE(p.stat().st_mode) == 0o600 for p in scans)
        and (not cache.exists() or stat.S_IMODE(cache.stat().st_mode) == 0o700)
    )


@pytest.mark.slow
def test_reading_a_problem_writes_nothing(tmp_path):
    """Run and validate on a read-only copy: no file appears anywhere we can see, not in the
    problem's folder, the working directory, a fresh HOME or a fresh temporary directory --
    but for lark's parser tables and the entry-point scan, kept in the user's private cache
    folder (first run only)."""
    problems = tmp_path / "problems"
    shutil.copytree(PROBLEMS, problems)
    plan = tmp_path / "plans" / "sas_plan"
    plan.parent.mkdir()
    plan.write_text("(move b3 b2 p2)\n(move b1 p1 b3)\n")
    home, temp = tmp_path / "home", tmp_path / "tmp"
    home.mkdir(), temp.mkdir()
    for path in [problems, *problems.iterdir(), plan.parent, plan]:
        path.chmod(path.stat().st_mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
    env = {
        **os.environ,
        "HOME": str(home),
        "TMPDIR": str(temp),
        "XDG_CACHE_HOME": str(home / ".cache"),
    }
    before = _tree_listing(tmp_path)
    try:
        for args in (
            ["run", problems / "paper-example.pddl"],
            ["run", problems / "experiment.pddl", "--table"],
            ["run", problems / "partial-goal.pddl", "--json"],
            ["run", problems / "unsolvable.pddl"],
            ["validate", problems / "paper-example.pddl", plan],
        ):
            out = _bwplan(*args, cwd=problems, env=env)
            assert out.returncode in (0, 10), out.stderr

        def outside_home(listing):
            return {k: v for k, v in listing.items() if not k.startswith("home")}

        assert outside_home(_tree_listing(tmp_path)) == outside_home(before)
        assert _only_parser_tables(home)
    finally:
        for path in [problems, *problems.iterdir(), plan.parent]:
            path.chmod(path.stat().st_mode | stat.S_IWUSR)


@pytest.mark.slow
def test_only_the_named_output_paths_are_written(tmp_path):
    work, out = tmp_path / "work", tmp_path / "out"
    work.mkdir(), out.mkdir()
    env = {**os.environ, "HOME": str(tmp_path / "home"), "TMPDIR": str(work)}
    result = _bwplan(
        "run",
        PROBLEMS / "paper-example.pddl",
        "--plan-file",
        out / "sas_plan",
        "--tree",
        out / "tree.graphml",
        cwd=work,
        env=env,
    )
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["sas_plan", "tree.graphml"]
    assert list(work.iterdir()) == [] and _only_parser_tables(tmp_path / "home")


@pytest.mark.slow
def test_the_parser_tables_are_never_read_from_the_shared_temp_dir(tmp_path):
    # lark unpickles its cache file: one planted in /tmp would run as code.
    env = {
        **os.environ,
        "HOME": str(tmp_path / "home"),
        "XDG_CACHE_HOME": "",
        "TMPDIR": str(tmp_path),
    }
    out = _bwplan("run", PROBLEMS / "paper-example.pddl", env=env)
    assert out.returncode == 0
    assert [p.name for p in tmp_path.iterdir()] == ["home"]
    assert len(list((tmp_path / "home" / ".cache" / "bwplan").glob("lark-start-*.pickle"))) == 1


def test_output_files_get_the_ordinary_mode(tmp_path):
    from blockworld.storage.files import write_atomic

    old = os.umask(0o022)
    try:
        write_atomic(tmp_path / "sas_plan", "(move b1 p1 p2)\n")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "sas_plan").stat().st_mode) == 0o644


@pytest.mark.slow
@pytest.mark.parametrize(
    "command",
    [
        ["run", "{problem}", "--plan-file", "{out}/sas_plan"],
        ["run", "{problem}", "--tree", "{out}/tree.graphml"],
        ["tree", "{problem}", "{out}/tree.png"],
        ["generate", "--blocks", "3", "--places", "2", "-o", "{out}/random.pddl"],
        ["export", "vc", "{problem}", "-o", "{out}/vc.py"],
        ["assign", "{problem}", "--policy", "trial1", "--gantt", "{out}/trial1.png"],
    ],
    ids=["run-plan-file", "run-tree", "tree", "generate", "export", "assign-gantt"],
)
def test_an_output_that_cannot_be_written_is_a_usage_error_and_leaves_nothing(command, tmp_path):
    missing = tmp_path / "no-such-folder"
    args = [a.format(problem=PROBLEMS / "paper-example.pddl", out=missing) for a in command]
    result = _bwplan(*args, cwd=tmp_path)
    [target] = [a for a in args if a.startswith(str(missing))]
    assert result.returncode == 2, result.stderr
    assert result.stderr == f"bwplan: error: cannot write '{target}': No such file or directory\n"
    assert not missing.exists() and sorted(p.name for p in tmp_path.iterdir()) == []


def test_a_write_over_a_folder_fails_whole_and_leaves_no_temporary_file(tmp_path):
    from blockworld.errors import OutputError
    from blockworld.storage.files import write_atomic

    (tmp_path / "sas_plan").mkdir()
    with pytest.raises(OutputError, match="cannot write '.*sas_plan': Is a directory"):
        write_atomic(tmp_path / "sas_plan", "(move b1 p1 p2)\n")
    assert [p.name for p in tmp_path.iterdir()] == ["sas_plan"]
    assert list((tmp_path / "sas_plan").iterdir()) == []


@pytest.mark.slow
@pytest.mark.parametrize(
    "command",
    [
        ["run", "{problem}", "--plan-file", "{out}/sas_plan"],
        ["run", "{problem}", "--assign", "trial1", "--gantt", "{out}/trial1.png"],
        ["tree", "{problem}", "{out}/tree.png"],
        ["assign", "{problem}", "--policy", "trial1", "--gantt", "{out}/trial1.png"],
    ],
    ids=["run", "run-gantt", "tree", "assign"],
)
def test_outputs_are_checked_before_the_problem_is_read_or_searched(command, tmp_path):
    """A search can be long, and its result would be lost to a mistyped folder: the output
    path is refused first (here the problem does not even exist)."""
    args = [
        a.format(problem=tmp_path / "no-such-problem.pddl", out=tmp_path / "no-such-folder")
        for a in command
    ]
    result = _bwplan(*args, cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("bwplan: error: cannot write ") and result.stdout == ""


@pytest.mark.slow
def test_a_file_rewritten_in_place_keeps_its_mode_and_its_symbolic_link(tmp_path):
    source = (PROBLEMS / "paper-example.pddl").read_text()
    target = tmp_path / "real.pddl"
    target.write_text(source.replace("(define", "(DEFINE", 1))
    target.chmod(0o640)
    link = tmp_path / "link.pddl"
    link.symlink_to(target)
    result = _bwplan("fmt", link, "--in-place", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert link.is_symlink() and link.resolve() == target
    assert "(define" in target.read_text() and "(DEFINE" not in target.read_text()
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.pddl", "real.pddl"]
