"""`bwplan planners`, `generate` and `compare`; an outside plugin distribution, working and
broken."""

import json
import os
import shutil
import subprocess
import sys

import pytest
from conftest import PROBLEMS, run_cli
from plugin_helpers import environment, runner

from blockworld.registry.entries import HEURISTICS, PLANNERS
from blockworld.results import Comparison, ComparisonRow
from blockworld.task.load import load_task

ENTRY_POINTS = """[bwplan.planners]
broken = bwplan_broken_plugin:PLANNER
mine = bwplan_good_plugin:PLANNER

[bwplan.heuristics]
missing = bwplan_no_such_module:HEURISTIC
"""


@pytest.fixture
def outside_plugins(tmp_path):
    """A throwaway distribution on PYTHONPATH: one good planner, one that fails to import,
    one heuristic whose module does not exist. Returns a runner for `bwplan` with it."""
    info = tmp_path / "bwplan_test_plugins-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        "Metadata-Version: 2.1\nName: bwplan-test-plugins\nVersion: 0.1\n"
    )
    (info / "entry_points.txt").write_text(ENTRY_POINTS)
    (tmp_path / "bwplan_broken_plugin.py").write_text("raise ImportError('needs libfoo')\n")
    (tmp_path / "bwplan_good_plugin.py").write_text(
        "from blockworld.planners.builtin import AStar\n"
        "PLANNER = AStar('mine', 'an outside A*', True, True, True)\n"
    )
    return runner(environment(tmp_path))


@pytest.mark.slow
def test_a_broken_plugin_is_reported_and_the_others_work(outside_plugins):
    listed = outside_plugins("planners", "--json")
    assert listed.returncode == 0, listed.stderr
    data = json.loads(listed.stdout)
    planners = {p["name"]: p for p in data["planners"]}
    heuristics = {h["name"]: h for h in data["heuristics"]}
    assert planners["broken"]["distribution"] == "bwplan-test-plugins"
    assert planners["broken"]["error"] == "ImportError: needs libfoo"
    assert heuristics["missing"]["error"].startswith("ModuleNotFoundError")
    assert planners["mine"]["error"] is None and planners["mine"]["optimal"] is True
    assert planners["astar"]["distribution"] == "bwplan" and heuristics["paper"]["error"] is None

    text = outside_plugins("planners").stdout
    assert "failed to load: ImportError: needs libfoo" in text and "an outside A*" in text

    mine = outside_plugins("run", PROBLEMS / "paper-example.pddl", "--planner", "mine", "--json")
    assert mine.returncode == 0 and json.loads(mine.stdout)["length"] == 2
    broken = outside_plugins("run", PROBLEMS / "paper-example.pddl", "--planner", "broken")
    assert broken.returncode == 2
    assert "planner 'broken' from bwplan-test-plugins failed to load: ImportError" in broken.stderr


@pytest.mark.slow
def test_planners_lists_every_registered_name_with_its_properties():
    data = json.loads(run_cli("planners", "--json").stdout)
    planners = {p["name"]: p for p in data["planners"]}
    assert set(planners) == set(PLANNERS.names())
    listed = {h["name"]: h for h in data["heuristics"]}
    # every entry point is listed, under its heuristic's own name or as one of its aliases
    assert set(listed) | {a for h in listed.values() for a in h["aliases"]} == {
        e.name for e in HEURISTICS.load_all()
    }
    assert listed["deadlocks"]["aliases"] == ["st"] and listed["deadlocks"]["default"]
    assert [name for name, h in listed.items() if h["default"]] == ["deadlocks"]
    assert [name for name, p in planners.items() if p["default"]] == ["astar"]
    text = run_cli("planners").stdout
    assert "deadlocks*" in text and "(alias: st)" in text and "astar*" in text
    for name, listing in planners.items():
        planner = PLANNERS.get(name)
        assert (listing["optimal"], listing["complete"], listing["uses_heuristic"]) == (
            planner.optimal,
            planner.complete,
            planner.uses_heuristic,
        )
        assert listing["problems"] == planner.problems
    assert planners["up:fast-downward-opt"]["distribution"] == "bwplan-up"


@pytest.mark.slow
def test_generate_is_seeded_and_writes_a_loadable_problem(tmp_path):
    first = run_cli("generate", "--blocks", "6", "--places", "4", "--seed", "5")
    again = run_cli("generate", "--blocks", "6", "--places", "4", "--seed", "5")
    other = run_cli("generate", "--blocks", "6", "--places", "4", "--seed", "6")
    assert first.returncode == 0 and first.stdout == again.stdout != other.stdout
    path = tmp_path / "random.pddl"
    partial = run_cli("generate", "-n", "6", "-m", "4", "--seed", "5", "--partial", "-o", path)
    assert partial.returncode == 0 and partial.stdout == ""
    task = load_task(path)
    assert (task.world.n, task.world.m) == (6, 4)
    assert any(v is None for v in task.goal.vectors(task.world)[0])
    assert "M^-N / (k1! ... kM!)" in run_cli("generate", "--help").stdout


@pytest.mark.slow
def test_compare_table_and_json():
    out = run_cli(
        "compare",
        PROBLEMS / "experiment.pddl",
        "--planners",
        "astar,idastar/blind,towers,up:fast-downward-opt",
    )
    assert out.returncode == 0, out.stderr
    header, *rows = out.stdout.splitlines()
    assert header.split()[:5] == ["planner", "status", "length", "expanded", "seconds"]
    assert [row.split()[:3] for row in rows] == [
        ["astar", "solved", "4"],
        ["idastar/blind", "solved", "4"],
        ["towers", "solved", rows[2].split()[2]],
        ["up:fast-downward-opt", "solved", "4"],
    ]
    data = json.loads(
        run_cli("compare", PROBLEMS / "unsolvable.pddl", "--planners", "astar,bfs", "--json").stdout
    )
    assert [(r["planner"], r["status"], r["length"], r["optimal"]) for r in data] == [
        ("astar", "unsolvable", None, True),
        ("bfs", "unsolvable", None, True),
    ]
    assert {"expanded", "generated", "seconds", "valid"} <= data[0].keys()


@pytest.mark.slow
def test_compare_marks_planners_that_cannot_take_the_problem(write):
    from test_up_bridge import HAND_DOMAIN, HAND_PROBLEM

    write("domain.pddl", HAND_DOMAIN)
    data = json.loads(
        run_cli(
            "compare",
            write("swap.pddl", HAND_PROBLEM),
            "--planners",
            "astar,up:fast-downward-opt",
            "--json",
        ).stdout
    )
    assert (data[0]["status"], data[1]["status"], data[1]["length"]) == ("unsupported", "solved", 6)
    assert "not the blockworld shape" in data[0]["reason"]


@pytest.mark.slow
def test_compare_unknown_names_are_usage_errors():
    out = run_cli("compare", PROBLEMS / "paper-example.pddl", "--planners", "astar,nope")
    assert (
        out.returncode == 2 and "unknown planner 'nope'" in out.stderr and "idastar" in out.stderr
    )
    out = run_cli("compare", PROBLEMS / "paper-example.pddl", "--planners", "astar/nope")
    assert (
        out.returncode == 2 and "unknown heuristic 'nope'" in out.stderr and "blind" in out.stderr
    )


@pytest.mark.slow
def test_compare_timeout_is_a_finite_number():
    for value in ("nan", "inf"):
        out = run_cli(
            "compare", PROBLEMS / "paper-example.pddl", "--planners", "astar", "--timeout", value
        )
        assert out.returncode == 2 and out.stdout == "", out.stderr
        assert f"Invalid value for '--timeout': '{value}' is not a finite number." in out.stderr


def _row(planner, status, length, optimal=True, valid=True):
    return ComparisonRow(
        planner, status, length, None, None, 0.0, valid if length else None, optimal
    )


def disagreement(rows):
    return Comparison.of(rows).disagreement


def test_disagreements_are_found():
    assert (
        disagreement(
            [_row("a", "solved", 4), _row("b", "solved", 4), _row("c", "solved", 6, False)]
        )
        is None
    )
    assert (
        disagreement([_row("a", "solved", 4), _row("b", "solved", 5)])
        == "optimal planners disagree: a 4, b 5"
    )
    assert (
        disagreement([_row("a", "unsolvable", None), _row("b", "solved", 5)])
        == "optimal planners disagree: a unsolvable, b 5"
    )
    assert disagreement([_row("a", "timeout", None), _row("b", "solved", 5)]) is None
    assert disagreement([_row("a", "solved", 4, valid=False)]) == "invalid plans from a"


@pytest.mark.slow
def test_the_entry_point_scan_is_cached_and_redone_when_an_install_changes(tmp_path):
    """The scan is kept in the private cache; a distribution added to a folder on sys.path
    (its mtime changes) is seen by the next run, one removed is gone."""
    cache, site = tmp_path / "cache", tmp_path / "site"
    site.mkdir()
    env = {
        **os.environ,
        "XDG_CACHE_HOME": str(cache),
        "PYTHONPATH": os.pathsep.join(filter(None, [str(site), os.environ.get("PYTHONPATH")])),
    }

    def planners():
        out = subprocess.run(
            [sys.executable, "-m", "blockworld", "planners", "--json"],
            capture_output=True,
            text=True,
            env=env,
        )
        assert out.returncode == 0, out.stderr
        return {p["name"] for p in json.loads(out.stdout)["planners"]}

    before = planners()
    assert list((cache / "bwplan").glob("entry-points-*.json")), "the scan was not cached"
    info = site / "bwplan_late-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: bwplan-late\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[bwplan.planners]\nlate = bwplan_late:PLANNER\n")
    (site / "bwplan_late.py").write_text(
        "from blockworld.planners.builtin import AStar\n"
        "PLANNER = AStar('late', 'installed later', True, True, True)\n"
    )
    os.utime(
        site, ns=(os.stat(site).st_atime_ns, os.stat(site).st_mtime_ns + 10**9)
    )  # coarse clocks
    assert planners() == before | {"late"}
    shutil.rmtree(info)
    os.utime(site, ns=(os.stat(site).st_atime_ns, os.stat(site).st_mtime_ns + 2 * 10**9))
    assert planners() == before


@pytest.mark.slow
def test_the_entry_point_cache_is_one_bounded_file_per_environment(tmp_path):
    """Runs started from many folders (each puts its own folder first on sys.path) share one
    cache file, which remembers a bounded few layouts."""
    from blockworld.registry.entries import PATH_SETS_KEPT

    cache = tmp_path / "cache"
    env = {**os.environ, "XDG_CACHE_HOME": str(cache)}
    for k in range(PATH_SETS_KEPT + 2):
        here = tmp_path / f"folder{k}"
        here.mkdir()
        out = subprocess.run(
            [sys.executable, "-m", "blockworld", "planners", "--json"],
            cwd=here,
            capture_output=True,
            text=True,
            env=env,
            timeout=120,
        )
        assert out.returncode == 0, out.stderr
    files = list((cache / "bwplan").glob("entry-points-*.json"))
    assert len(files) == 1, files
    layouts = json.loads(files[0].read_text())["layouts"]
    assert len(layouts) == PATH_SETS_KEPT
    assert layouts[0]["key"][0][0] == str(tmp_path / f"folder{PATH_SETS_KEPT + 1}")  # newest first
