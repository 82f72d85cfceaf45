"""The public API, `import blockworld as bw`: its docstring examples, lazy imports, errors,
types (a user's code checked with mypy --strict against them; the package's own mypy --strict
run is a step of .ci/run) and the API reference (pdoc, no warnings)."""

import doctest
import inspect
import json
import os
import subprocess
import sys

import pytest
from conftest import PROBLEMS, ROOT

import blockworld as bw
from blockworld import api

FUNCTIONS = ["load", "solve", "validate", "compare", "assign", "list_planners", "list_heuristics"]
ERRORS = [
    "BwplanError",
    "UsageError",
    "MissingExtra",
    "PluginLoadError",
    "OutputError",
    "InputError",
    "ParseError",
    "SemanticError",
    "StateError",
]


def _python(code: str, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env=env, timeout=120
    )


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_public_function_has_a_docstring_example_that_runs(name, monkeypatch):
    function = getattr(bw, name)
    assert function is getattr(api, name)
    tests = doctest.DocTestFinder().find(function, name, globs={})
    examples = sum(len(test.examples) for test in tests)
    assert examples >= 2, f"bw.{name} has no docstring example"
    monkeypatch.chdir(ROOT)  # the examples read problems/ as the documented commands do
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for test in tests:
        runner.run(test)
    assert runner.summarize(verbose=False) == (0, examples)


def test_all_lists_the_documented_names_and_each_resolves():
    assert set(FUNCTIONS) | set(ERRORS) <= set(bw.__all__)
    for name in bw.__all__:
        value = getattr(bw, name)
        if name != "Status":  # a type alias, Literal["solved", ...]: Result.status says it
            assert inspect.getdoc(value), f"bw.{name} has no docstring"
    assert all(issubclass(getattr(bw, name), bw.BwplanError) for name in ERRORS)
    assert issubclass(bw.ParseError, bw.InputError) and issubclass(
        bw.PluginLoadError, bw.UsageError
    )
    assert "load" in dir(bw) and not hasattr(bw, "no_such_name")


@pytest.mark.slow
def test_import_is_lazy_and_no_module_hides_a_public_function():
    """`import blockworld` imports nothing else of bwplan; no module or part directly in the
    package has the name of a public function (importing it would rebind the name), so once
    every module is imported (as the CLI and the registry do) the public names are still
    the functions."""
    code = """
import sys, blockworld as bw
print(sorted(m for m in sys.modules if m.split('.')[0] in ('blockworld', 'lark', 'numpy', 'click')))
import importlib, pkgutil
for found in pkgutil.walk_packages(bw.__path__, 'blockworld.'):
    if found.name != 'blockworld.__main__':  # runs the command line
        importlib.import_module(found.name)
from blockworld.registry.entries import HEURISTICS, PLANNERS
PLANNERS.load_all(); HEURISTICS.load_all()
from blockworld import api
print(all(getattr(bw, name) is getattr(api, name) for name in api.__all__))
print(sorted(set(api.__all__) & {m.name for m in pkgutil.iter_modules(bw.__path__)}))
"""
    done = _python(code)
    assert done.returncode == 0, done.stderr
    modules, functions, shared = done.stdout.splitlines()
    assert modules == "['blockworld']"
    assert functions == "True" and shared == "[]"


@pytest.mark.slow
def test_solve_follows_the_default_heuristic_of_bwplan_run():
    """heuristic=None is whatever `bwplan run` uses, not a name fixed in the API."""
    task = bw.load(PROBLEMS / "paper-example.pddl")
    cli = json.loads(
        subprocess.run(
            [sys.executable, "-m", "blockworld", "run", PROBLEMS / "paper-example.pddl", "--json"],
            capture_output=True,
            text=True,
            timeout=120,
        ).stdout
    )
    assert bw.solve(task).heuristic == cli["heuristic"]


def test_solve_and_compare_take_the_heuristic_a_planner_uses():
    task = bw.load(PROBLEMS / "paper-example.pddl")
    assert bw.solve(task, "bfs").heuristic is None
    assert bw.solve(task, heuristic="blind").heuristic == "blind"
    rows = bw.compare(task, "astar,ucs").rows
    assert [(row.planner, row.length) for row in rows] == [("astar", 2), ("ucs", 2)]


def test_limits_end_the_search_cleanly():
    task = bw.load(PROBLEMS / "larger.pddl")
    stopped = bw.solve(task, "astar", "blind", max_expansions=50)
    assert (stopped.status, stopped.plan, stopped.length) == ("limit", None, None)
    assert "max-expansions 50" in stopped.reason
    assert bw.solve(task, "bfs", timeout=0.01).status == "timeout"


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda task: bw.solve(task, "no-such-planner"), "unknown planner 'no-such-planner'"),
        (lambda task: bw.solve(task, heuristic="no-such"), "unknown heuristic 'no-such'"),
        (lambda task: bw.solve(task, timeout=0), "timeout must be positive"),
        (lambda task: bw.compare(task, ["astar", "bfs/blind"]), "planner 'bfs' takes no heuristic"),
        (
            lambda task: bw.assign(task, bw.Plan(bw.solve(task).plan.steps[::-1])),
            "cannot assign an invalid plan: step 2",
        ),
        (lambda task: bw.assign(task, bw.solve(task).plan, "no-such-policy"), "unknown assigner"),
    ],
)
def test_usage_errors(call, message):
    task = bw.load(PROBLEMS / "paper-example.pddl")
    with pytest.raises(bw.UsageError) as raised:
        call(task)
    assert message in str(raised.value)


def test_input_errors_name_the_file(tmp_path):
    with pytest.raises(bw.InputError) as missing:
        bw.load(tmp_path / "missing.pddl")
    assert str(missing.value).startswith(f"{tmp_path / 'missing.pddl'}: cannot read file")
    broken = tmp_path / "broken.pddl"
    broken.write_text("(define (problem x)\n  (:domain blockworld)\n  (:objects b1 - block)\n")
    with pytest.raises(bw.ParseError) as parse:
        bw.load(broken)
    assert parse.value.source == str(broken) and parse.value.line >= 3
    cell = tmp_path / "cell.toml"
    cell.write_text("[human]\nplace = -1\n")
    task = bw.load(PROBLEMS / "paper-example.pddl")
    with pytest.raises(bw.InputError, match="cell.toml"):
        bw.assign(task, bw.solve(task).plan, cell=cell)


def test_validate_reads_plan_files(tmp_path):
    task = bw.load(PROBLEMS / "paper-example.pddl")
    plan_file = tmp_path / "sas_plan"
    plan_file.write_text(bw.solve(task).plan.to_sas())
    assert bw.validate(task, plan_file) == bw.Validation(True, "plan valid: 2 steps reach the goal")
    plan_file.write_text("(move b3 b2 p9)\n")
    with pytest.raises(bw.SemanticError, match="unknown object 'p9'"):
        bw.validate(task, str(plan_file))


@pytest.mark.slow
def test_listings_match_bwplan_planners():
    listed = json.loads(
        subprocess.run(
            [sys.executable, "-m", "blockworld", "planners", "--json"],
            capture_output=True,
            text=True,
            timeout=120,
        ).stdout
    )
    assert [p.name for p in bw.list_planners()] == [p["name"] for p in listed["planners"]]
    assert {h.name: h.admissible for h in bw.list_heuristics()} == {
        h["name"]: h["admissible"] for h in listed["heuristics"]
    }


def test_assignment_is_timed_step_after_step():
    task = bw.load(PROBLEMS / "experiment.pddl")
    assignment = bw.assign(task, bw.solve(task).plan, "trial2")
    assert assignment.total_seconds == 39.0 and assignment.schedule == "by rule"
    assert [step.start for step in assignment.steps][1:] == [step.end for step in assignment.steps][
        :-1
    ]


@pytest.mark.slow
def test_assignment_matches_the_cli_report():
    task = bw.load(PROBLEMS / "experiment.pddl")
    assignment = bw.assign(task, bw.solve(task).plan, "trial2")
    cli = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "run",
            PROBLEMS / "experiment.pddl",
            "--assign",
            "trial2",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert str(assignment) in cli.stdout


USER_CODE = """\
import blockworld as bw


def shortest(path: str) -> int:
    task: bw.Task = bw.load(path)
    result: bw.Result = bw.solve(task, "astar", timeout=10.0, max_expansions=10_000)
    status: bw.Status = result.status
    if result.plan is None or result.length is None:
        raise bw.UsageError(f"no plan: {status}")
    verdict: bw.Validation = bw.validate(task, result.plan)
    comparison: bw.Comparison = bw.compare(task, ["astar", "towers"])
    row: bw.ComparisonRow = comparison.rows[0]
    assignment: bw.Assignment = bw.assign(task, result.plan, "makespan")
    step: bw.AssignedStep = assignment.steps[0]
    planners: list[bw.PlannerInfo] = bw.list_planners()
    limits: bw.Limits = bw.Limits(timeout=5.0)
    heuristics: list[bw.HeuristicInfo] = bw.list_heuristics()
    try:
        bw.load("missing.pddl")
    except bw.InputError as err:
        print(err.line, err.source)
    print(verdict.valid, row.optimal, step.agent, planners[0].optimal, heuristics[0].admissible)
    return result.length + (result.expanded or 0)
"""


# As for an installed bwplan: errors inside the package are its own business (silent), the
# user's file is checked with --strict against the types the package exports.
USER_FLAGS = ["--strict", "--follow-imports", "silent"]


@pytest.mark.slow
def test_a_users_code_passes_mypy_strict_against_the_public_types(tmp_path):
    """A user's code that uses every public name, checked with --strict; a wrong use is
    caught, so the types are real. (The package itself is checked by `mypy` in .ci/run.)"""
    env = {
        **os.environ,
        "MYPYPATH": str(ROOT),
    }  # the editable install is an import hook mypy cannot follow
    mypy = [sys.executable, "-m", "mypy", "--cache-dir", str(tmp_path / "cache")]
    (tmp_path / "mypy.ini").write_text("[mypy]\n")  # not the repository's configuration
    user = tmp_path / "user.py"
    user.write_text(USER_CODE)
    checked = subprocess.run(
        mypy + USER_FLAGS + [str(user)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=300,
    )
    assert checked.returncode == 0, checked.stdout
    user.write_text(USER_CODE + "\nlength: int = bw.solve(bw.load('x')).length\n")
    wrong = subprocess.run(
        mypy + USER_FLAGS + [str(user)],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=300,
    )
    assert wrong.returncode == 1, wrong.stdout
    assert 'Incompatible types in assignment (expression has type "int | None"' in wrong.stdout


def test_py_typed_is_shipped():
    assert (ROOT / "blockworld" / "py.typed").is_file()
    assert '"py.typed"' in (ROOT / "pyproject.toml").read_text()


@pytest.mark.slow
def test_api_reference_builds_without_warnings(tmp_path):
    """The API page's build command; pdoc's warnings (names that do not resolve, unreadable
    annotations) make it fail. Every public name gets its entry, and no internal module."""
    done = subprocess.run(
        [sys.executable, "docs/build_api.py", str(tmp_path)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    assert done.returncode == 0 and done.stderr == "", done.stderr
    page = (tmp_path / "blockworld.html").read_text()
    for name in bw.__all__:
        assert f'id="{name}"' in page, name
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "blockworld.html",
        "index.html",
        "search.js",
    ]
    assert "Submodules" not in page and "plan valid: 2 steps reach the goal" in page


def _api_section() -> str:
    """The API page's walk-through: its first part, up to the reference's build command."""
    text = (ROOT / "docs" / "api.md").read_text()
    return text[: text.index("\n## Cross-checking planners")]


def _plugin_section() -> str:
    text = (ROOT / "docs" / "api.md").read_text()
    return text[text.index("\n## Cross-checking planners") :]


def _fenced(section: str, language: str) -> list[str]:
    blocks, current = [], None
    for line in section.splitlines():
        if line.startswith("```"):
            if current is None and line[3:].strip() == language:
                current = []
            elif current is not None:
                blocks.append("\n".join(current) + "\n")
                current = None
        elif current is not None:
            current.append(line)
    return blocks


def test_the_api_page_python_example_runs_as_written(monkeypatch, capsys):
    (walk_through,) = _fenced(_api_section(), "python")
    monkeypatch.chdir(ROOT)
    exec(compile(walk_through, "docs/api.md", "exec"), {})
    printed = capsys.readouterr().out
    for comment in (
        "solved 4 4",
        "plan valid: 4 steps reach the goal",
        "12.4",
        "['MOVE(b6,b3,p4)', 'MOVE(b8,b5,p5)'",
    ):
        assert comment in printed
    assert "def test_mine(bwplan_crosscheck)" in _fenced(_plugin_section(), "python")[0]


def test_the_readme_python_example_runs_as_written(monkeypatch, capsys):
    (example,) = _fenced((ROOT / "README.md").read_text(), "python")
    monkeypatch.chdir(ROOT)
    exec(compile(example, "README.md", "exec"), {})
    assert "['MOVE(b6,b3,p4)', 'MOVE(b8,b5,p5)'" in capsys.readouterr().out


@pytest.mark.crosscheck
def test_the_api_page_plugin_examples_run_as_written(pytester):
    """The fixture example as a test file, and the two `pytest --bwplan-crosscheck` lines, in
    a scratch folder holding a copy of problems/."""
    import shutil

    shutil.copytree(PROBLEMS, pytester.path / "problems")
    (fixture_example,) = _fenced(_plugin_section(), "python")
    pytester.makepyfile(test_readme=fixture_example)
    pytester.runpytest_subprocess("test_readme.py", timeout=600).assert_outcomes(passed=1)
    commands = [
        line.split("  #")[0].split() for line in _fenced(_plugin_section(), "sh")[0].splitlines()
    ]
    assert [command[:2] for command in commands] == [["pytest", "--bwplan-crosscheck"]] * 2
    for command in commands:
        pytester.runpytest_subprocess(*command[1:], timeout=600).assert_outcomes(passed=5)
