"""--max-expansions, --timeout and --max-memory end every search cleanly; Ctrl-C too.

Every registered planner is tried (families, such as up:, keep their own engines' limits and
are tried with --timeout only); `towers`, which solves the shared problem at once, is also
tried on problems it works on for seconds, in both of its regimes. A limit must end the run
with status limit or timeout, the statistics so far and exit 11, or with a plan that
validates; an optimal planner cannot solve the problem below within the limits, so for those
the limit must be what ended it.
"""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import run_cli

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.registry.entries import PLANNERS
from blockworld.search import Limits
from blockworld.search.core import _rss_mb
from blockworld.task.load import load_task
from blockworld.task.plan import validate_task

SEARCHERS = [name for name in PLANNERS.names() if ":" not in name]
FAMILY_MEMBERS = [name for name in PLANNERS.names() if ":" in name]


@pytest.fixture(scope="module")
def hard(tmp_path_factory):
    """12 blocks on 4 places: far beyond a blind search of a few seconds."""
    path = tmp_path_factory.mktemp("hard") / "hard.pddl"
    path.write_text(generate(12, 4, seed=5))
    return path


def _heuristic(name):
    return "blind" if PLANNERS.get(name).uses_heuristic else "paper"


def _check_stopped(task, name, result, status, reason):
    if result.status == "solved":  # a fast non-optimal planner may finish first
        assert not PLANNERS.get(name).optimal
        assert validate_task(task, result.plan).valid
        return
    assert (result.status, result.plan) == (status, None)
    assert reason in result.reason


@pytest.mark.parametrize(
    "limits, status, reason",
    [
        (Limits(max_expansions=50), "limit", "--max-expansions 50"),
        (Limits(timeout=0.3), "timeout", "--timeout 0.3 s"),
    ],
    ids=["max-expansions", "timeout"],
)
@pytest.mark.parametrize("name", SEARCHERS)
def test_expansion_and_time_limits(name, limits, status, reason, hard):
    task = load_task(hard)
    result = solve(task, name, _heuristic(name), limits)
    _check_stopped(task, name, result, status, reason)
    if result.status == "limit":
        assert result.expanded == 50 and result.generated > 50
    elif result.status == "timeout":
        assert result.expanded > 0 and result.seconds >= 0.3


@pytest.mark.parametrize("name", SEARCHERS)
def test_a_deadline_passed_before_the_first_state_is_a_timeout_not_a_proof(name, hard):
    """Past the deadline the heuristic answers inf (so that a long expansion ends at once);
    a search that then runs out of states has proven nothing."""
    task = load_task(hard)
    result = solve(task, name, None, Limits(timeout=1e-9))
    if result.status == "solved":  # the anytime planner always has its first plan
        assert validate_task(task, result.plan).valid
        return
    assert (result.status, result.plan) == ("timeout", None)
    assert "--timeout" in result.reason


@pytest.mark.parametrize("name", SEARCHERS)
def test_max_memory(name, hard):
    task = load_task(hard)
    ceiling = _rss_mb() + 10  # ten more megabytes than the process holds now
    result = solve(task, name, _heuristic(name), Limits(timeout=3, max_memory_mb=ceiling))
    if result.status == "timeout":  # a planner in linear memory (IDA*) never reaches it
        assert _rss_mb() < ceiling
        return
    _check_stopped(task, name, result, "limit", f"--max-memory {ceiling:g} MB")


@pytest.mark.crosscheck
@pytest.mark.parametrize("name", FAMILY_MEMBERS)
def test_family_members_honour_the_timeout(name, tmp_path):
    # An optimal engine cannot prove 12 blocks on 4 places in a second; a satisficing one may.
    path = tmp_path / "hard.pddl"
    path.write_text(generate(12, 4, seed=5))
    out = run_cli("run", path, "--planner", name, "--timeout", "1", "--json")
    data = json.loads(out.stdout)
    assert (out.returncode, data["status"]) in ((11, "timeout"), (11, "limit"), (0, "solved")), (
        out.stderr
    )


@pytest.mark.parametrize(
    "option, value, status",
    [
        ("--max-expansions", "100", "limit"),
        ("--timeout", "0.5", "timeout"),
        ("--max-memory", "1", "limit"),
    ],
)
def test_a_limit_exits_11_with_the_statistics_so_far(bwplan, option, value, status, hard, tmp_path):
    plan = tmp_path / "sas_plan"
    out = bwplan("run", hard, "--heuristic", "blind", option, value, "--json", "--plan-file", plan)
    assert out.returncode == 11, out.stderr
    data = json.loads(out.stdout)
    assert (data["status"], data["plan"], data["length"]) == (status, [], None)
    assert option in data["reason"]
    assert data["generated"] >= data["expanded"] >= 0 and data["seconds"] >= 0
    if option == "--max-expansions":
        assert data["expanded"] == 100
    assert not plan.exists()


@pytest.fixture(scope="module")
def towers_tasks():
    """Problems `towers` works on for a second or more: 2,000 blocks on 5 places (375,799
    moves), and 4,000 blocks on 2 places (4,001 states of the path examined, O(n) each)."""
    from blockworld.pddl.syntax import parse_pddl
    from blockworld.task.ground import builtin_domain, ground

    return {
        places: ground(
            builtin_domain(),
            parse_pddl(generate(blocks, places, seed=1, colours=False), "<generated>"),
        )
        for blocks, places in ((2000, 5), (4000, 2))
    }


@pytest.mark.parametrize("places", [5, 2], ids=["builder", "two-places"])
@pytest.mark.parametrize(
    "limits, status, reason",
    [
        (Limits(max_expansions=1000), "limit", "--max-expansions 1000"),
        (Limits(timeout=0.2), "timeout", "--timeout 0.2 s"),
    ],
    ids=["max-expansions", "timeout"],
)
def test_towers_honours_expansion_and_time_limits(towers_tasks, places, limits, status, reason):
    result = solve(towers_tasks[places], "towers", None, limits)
    assert (result.status, result.plan) == (status, None) and reason in result.reason
    if status == "limit":
        assert result.expanded == result.generated == 1000
    else:  # stopped, not solved: the whole run takes a second or more
        assert result.expanded > 0 and result.seconds >= 0.2


_MEMORY_PROBE = """
import json, sys
from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.pddl.syntax import parse_pddl
from blockworld.search import Limits
from blockworld.search.core import _rss_mb
from blockworld.task.ground import builtin_domain, ground
task = ground(builtin_domain(), parse_pddl(generate(2000, 5, seed=1, colours=False), "<generated>"))
ceiling = _rss_mb() + 10
result = solve(task, "towers", None, Limits(max_memory_mb=ceiling))
json.dump({"ceiling": ceiling, "status": result.status, "plan": result.plan is not None,
           "reason": result.reason, "expanded": result.expanded}, sys.stdout)
"""


@pytest.mark.slow
def test_towers_honours_the_memory_limit(towers_tasks):
    # In a process of its own: after hundreds of tests this one's heap holds freed memory
    # that a 375,799-move plan can fill without the resident size growing at all.
    done = subprocess.run(
        [sys.executable, "-c", _MEMORY_PROBE], capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-2000:]
    data = json.loads(done.stdout)  # the plan alone takes several times the ten megabytes
    assert (data["status"], data["plan"]) == ("limit", False)
    assert f"--max-memory {data['ceiling']:g} MB" in data["reason"] and data["expanded"] > 0
    # the two-place search holds no more than the path's states: a ceiling already passed
    passed = solve(towers_tasks[2], "towers", None, Limits(max_memory_mb=_rss_mb() / 2))
    assert (passed.status, passed.expanded) == ("limit", 0)


def test_towers_limit_from_the_command_line(bwplan, tmp_path):
    path = tmp_path / "big.pddl"
    path.write_text(generate(300, 3, seed=7, colours=False))  # thousands of moves
    out = bwplan("run", path, "--planner", "towers", "--max-expansions", "100", "--json")
    assert out.returncode == 11, out.stderr
    data = json.loads(out.stdout)
    assert (data["status"], data["expanded"], data["length"]) == ("limit", 100, None)


def _interrupted(args, cwd):
    """Start bwplan, let it search, press Ctrl-C (SIGINT to its process group)."""
    process = subprocess.Popen(
        [sys.executable, "-m", "blockworld", *map(str, args)],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    time.sleep(4)  # start-up, parsing and grounding take well under a second
    assert process.poll() is None, process.communicate()
    os.killpg(process.pid, signal.SIGINT)
    stdout, stderr = process.communicate(timeout=60)
    return process.returncode, stdout, stderr


@pytest.mark.slow
@pytest.mark.parametrize("planner", ["astar", "idastar"])
def test_ctrl_c_exits_130_with_a_message_and_no_partial_files(planner, hard, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    code, stdout, stderr = _interrupted(
        [
            "run",
            hard,
            "--planner",
            planner,
            "--heuristic",
            "blind",
            "--timeout",
            "120",
            "--plan-file",
            out / "sas_plan",
            "--tree",
            out / "tree.json",
        ],
        tmp_path,
    )
    assert (code, stderr) == (130, "bwplan: interrupted\n")
    assert stdout == "" and list(out.iterdir()) == []
