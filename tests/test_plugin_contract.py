"""`blockworld.plugin`, the plugin contract: every promised name resolves and is described, the
built-ins keep it, importing it is cheap, bwplan refuses a result that breaks it, and the
PDDL-text entry point reads as `bw.load` does."""

import inspect
import os
import subprocess
import sys
import textwrap
import typing

import pytest
from conftest import PROBLEMS, ROOT

import blockworld as bw
import blockworld.plugin as plugin
from blockworld import api, results
from blockworld.registry.entries import ASSIGNERS, HEURISTICS, OBSERVERS, PLANNERS, ROBOTS
from blockworld.search import core, status

PROTOCOLS = (plugin.Planner, plugin.PlannerFamily, plugin.Assigner, plugin.Observer)


def test_every_promised_name_resolves_and_is_described_in_the_docstring():
    assert len(plugin.__all__) == len(set(plugin.__all__))
    for name in plugin.__all__:
        getattr(plugin, name)
        described = f"`{name}`" in plugin.__doc__ or f"`{name}(" in plugin.__doc__
        assert described, f"blockworld.plugin's docstring omits {name}"
    assert set(plugin.__all__) <= set(dir(plugin))
    with pytest.raises(AttributeError, match="no attribute 'Nothing'"):
        plugin.Nothing  # noqa: B018


@pytest.mark.parametrize("protocol", PROTOCOLS, ids=lambda p: p.__name__)
def test_each_protocol_member_says_what_it_is(protocol):
    assert inspect.getdoc(protocol)
    members = [name for name in vars(protocol) if not name.startswith("_")]
    assert members
    for name in members:
        member = vars(protocol)[name]
        doc = member.fget.__doc__ if isinstance(member, property) else member.__doc__
        assert doc, f"{protocol.__name__}.{name} has no docstring"


def test_the_status_type_is_defined_once_and_a_search_result_carries_it():
    assert bw.Status is plugin.Status is results.Status is status.Status
    assert typing.get_args(plugin.Status) == ("solved", "unsolvable", "timeout", "limit")
    assert core.SearchResult.__annotations__["status"] == "Status"
    assert plugin.SearchResult is core.SearchResult and plugin.Limits is bw.Limits


def _builtins(registry):
    return [entry for entry in registry.load_all() if entry.distribution == "bwplan"]


@pytest.mark.parametrize(
    "registry, kind",
    [
        (PLANNERS, plugin.Planner),
        (HEURISTICS, plugin.HeuristicSpec),
        (ASSIGNERS, plugin.Assigner),
        (ROBOTS, plugin.RobotPlugin),
        (OBSERVERS, plugin.Observer),
    ],
    ids=lambda value: getattr(value, "kind", None) or getattr(value, "__name__", ""),
)
def test_the_builtins_keep_the_contract(registry, kind):
    entries = _builtins(registry)
    assert entries and all(entry.error is None for entry in entries)
    assert [e.name for e in entries if not isinstance(e.loaded, kind)] == []


def test_the_bridge_is_a_planner_family():
    (entry,) = [e for e in PLANNERS.load_all() if e.distribution == "bwplan-up"]
    assert isinstance(entry.loaded, plugin.PlannerFamily)
    assert not isinstance(entry.loaded, plugin.Planner)


def test_importing_the_contract_imports_nothing_and_no_name_brings_a_heavy_package():
    code = textwrap.dedent(
        """
        import sys
        import blockworld.plugin as plugin
        print(sorted(m for m in sys.modules if m.split(".")[0] in ("blockworld", "lark")))
        for name in plugin.__all__:
            getattr(plugin, name)
        heavy = ("unified_planning", "networkx", "cv2", "matplotlib", "ortools", "starlette",
                 "asyncua", "numpy")
        print(sorted({m.split(".")[0] for m in sys.modules} & set(heavy)))
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["['blockworld', 'blockworld.plugin']", "[]"]


class _Broken:
    """A planner whose `solve` returns what it is given: a stand-in for a plugin's slip."""

    description, problems = "returns what it is given", "any"
    optimal = complete = uses_heuristic = False

    def __init__(self, name, answer):
        self.name, self.answer = name, answer

    def supports(self, task):
        return None

    def solve(self, task, heuristic, limits, observer=None, **options):
        return self.answer


@pytest.mark.parametrize(
    "answer, message",
    [
        ({"status": "solved"}, "returned dict, not a SearchResult"),
        (
            plugin.SearchResult("done", None),
            "returned status 'done', not one of solved, unsolvable, timeout, limit",
        ),
        (plugin.SearchResult("solved", None), "returned status 'solved' without a plan"),
    ],
)
def test_a_result_that_breaks_the_contract_is_reported_as_the_planners(
    monkeypatch, answer, message
):
    monkeypatch.setattr(api.PLANNERS, "get", lambda name: _Broken(name, answer))
    with pytest.raises(bw.BwplanError) as raised:
        bw.solve(bw.load(PROBLEMS / "paper-example.pddl"), "broken")
    assert str(raised.value) == f"planner 'broken' broke the plugin contract: {message}"
    assert raised.value.exit_code == plugin.ExitCode.INTERNAL


def test_a_result_that_keeps_it_is_taken_as_given(monkeypatch):
    steps = (
        plugin.PlanStep("move", ("b3", "b2", "p2")),
        plugin.PlanStep("move", ("b1", "p1", "b3")),
    )
    kept = plugin.SearchResult("solved", plugin.Plan(steps), None, None, 0.5)
    monkeypatch.setattr(api.PLANNERS, "get", lambda name: _Broken(name, kept))
    result = bw.solve(bw.load(PROBLEMS / "paper-example.pddl"), "kept")
    assert (result.status, result.length, result.expanded, result.seconds) == (
        "solved",
        2,
        None,
        0.5,
    )


def test_load_text_reads_as_load_does():
    path = PROBLEMS / "experiment.pddl"
    from_file = bw.load(path)
    from_text = plugin.load_text(path.read_text(), "experiment")
    assert from_text.source == "experiment"
    assert from_text.vectors() == from_file.vectors()


def test_load_text_takes_a_domain_text(tmp_path):
    folder = PROBLEMS / "ipc2000-blocks"
    problem = folder / "probBLOCKS-4-0.pddl"
    task = plugin.load_text(problem.read_text(), "p", (folder / "domain.pddl").read_text())
    assert task.world is None and task.shape_error == bw.load(problem).shape_error
    assert task.problem.objects == bw.load(problem).problem.objects


@pytest.mark.parametrize(
    "problem, domain, message",
    [
        (
            "(define (problem p) (:domain other) (:objects b1 - block) (:init) (:goal (and)))",
            None,
            "t:1:30: problem is for domain 'other': give its text as `domain`",
        ),
        ("(define (domain d))", None, "t:1:17: expected a problem text, found a domain"),
        ("(define (problem p)", None, "t:1:20:"),
        (
            "(define (problem p) (:domain d) (:objects b1) (:init) (:goal (and)))",
            "(define (problem q) (:domain d) (:objects b1) (:init) (:goal (and)))",
            "t (domain):1:18: expected a domain text, found a problem",
        ),
    ],
)
def test_load_text_errors_name_the_text(problem, domain, message):
    with pytest.raises(bw.InputError) as raised:
        plugin.load_text(problem, "t", domain)
    assert str(raised.value).startswith(message)


USES_OF_THE_BUILTINS = """\
from blockworld import plugin
from blockworld.cell.robots.sim import SIM
from blockworld.cell.robots.ur import UR
from blockworld.heuristics.deadlocks import DEADLOCK, IN_POSITION
from blockworld.heuristics.paper import BLIND, PAPER, PAPER_PRINTED
from blockworld.heuristics.parking import PARKING
from blockworld.hrc.assign import ALTERNATE, FASTEST, HUMAN, MAKESPAN, ROBOT, TRIAL1, TRIAL2
from blockworld.observe.camera import CAMERA
from blockworld.planners.anytime import ANYTIME
from blockworld.planners.builtin import ASTAR, BFS, GBFS, IDASTAR, UCS, WASTAR
from blockworld.planners.towers import TOWERS

planners: list[plugin.Planner] = [ASTAR, WASTAR, UCS, GBFS, BFS, IDASTAR, TOWERS, ANYTIME]
heuristics: list[plugin.HeuristicSpec] = [PAPER, PAPER_PRINTED, BLIND, IN_POSITION, DEADLOCK,
                                          PARKING]
assigners: list[plugin.Assigner] = [TRIAL1, TRIAL2, HUMAN, ROBOT, ALTERNATE, FASTEST, MAKESPAN]
robots: list[plugin.RobotPlugin] = [SIM, UR]
observers: list[plugin.Observer] = [CAMERA]
"""


@pytest.mark.slow
def test_mypy_finds_every_builtin_of_the_contracts_type(tmp_path):
    """The built-ins, as the registry names them, typed by their kind's contract: mypy
    --strict accepts them, and refuses one that is not of the kind (so the check is real)."""
    check = tmp_path / "kept.py"
    mypy = [sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "cache")]
    env = {**os.environ, "MYPYPATH": str(ROOT)}
    check.write_text(USES_OF_THE_BUILTINS)
    done = subprocess.run(
        [*mypy, str(check)], capture_output=True, text=True, cwd=ROOT, env=env, timeout=600
    )
    assert done.returncode == 0, done.stdout
    check.write_text(USES_OF_THE_BUILTINS + "wrong: plugin.Planner = TRIAL1\n")
    done = subprocess.run(
        [*mypy, str(check)], capture_output=True, text=True, cwd=ROOT, env=env, timeout=600
    )
    assert done.returncode == 1 and 'variable has type "Planner"' in done.stdout, done.stdout
