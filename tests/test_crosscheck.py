"""Cross-check with the field's tools: unified-planning reads the domain as bwplan does; the
pytest plugin that cross-checks planners (--bwplan-crosscheck, the bwplan_crosscheck
fixture), run as a user runs it. Fast Downward's plans are compared with bwplan's in
test_planners.py, through that plugin."""

import shutil
import subprocess
import sys

import pytest
from conftest import DOMAIN, PROBLEMS

up = pytest.importorskip("unified_planning", reason="cross-check needs unified-planning")
from unified_planning.io import PDDLReader  # noqa: E402

pytestmark = pytest.mark.crosscheck


def test_domain_parses_with_unified_planning():
    problem = PDDLReader().parse_problem(str(DOMAIN))
    assert [a.name for a in problem.actions] == ["move"]
    assert {f.name for f in problem.fluents} == {"free", "above", "has-colour"}


# ---------------------------------------------------------------- the pytest plugin
# Every test here runs pytest in a fresh process, where bwplan's plugin is loaded through its
# pytest11 entry point exactly as in a user's suite; planted planners join through an
# entry-point distribution on PYTHONPATH, as an outside plugin would.

PLANTED = '''
import time
from dataclasses import replace

import blockworld as bw
from blockworld.search import SearchResult


class Planted:
    description = "a planted test planner"
    complete = True
    uses_heuristic = False
    problems = "blockworld-shape domains"

    def __init__(self, name, optimal, make):
        self.name, self.optimal, self.make = name, optimal, make

    def supports(self, task):
        return task.shape_error

    def solve(self, task, heuristic, limits, observer=None, **options):
        return SearchResult("solved", self.make(bw.solve(task, "astar").plan), 1, 1, 0.0)


def detour(plan):
    """The optimal plan after moving its first block there and back: valid, 2 moves longer."""
    first = plan.steps[0]
    block, source, target = first.args
    return bw.Plan((first, replace(first, args=(block, target, source))) + plan.steps)


def slowly(plan):
    time.sleep(1.0)
    return plan


LIAR = Planted("liar", True, detour)                                    # claims to be optimal
SCRAMBLER = Planted("scrambler", False, lambda plan: bw.Plan(plan.steps[::-1]))  # wrong order
SLEEPER = Planted("sleeper", True, slowly)                              # ignores the timeout
'''

ENTRY_POINTS = """[bwplan.planners]
liar = bwplan_planted:LIAR
scrambler = bwplan_planted:SCRAMBLER
sleeper = bwplan_planted:SLEEPER
"""


@pytest.fixture
def planted(tmp_path_factory, monkeypatch):
    """Planted planners on PYTHONPATH for the pytest processes that pytester starts."""
    folder = tmp_path_factory.mktemp("planted")
    info = folder / "bwplan_planted-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: bwplan-planted\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(ENTRY_POINTS)
    (folder / "bwplan_planted.py").write_text(PLANTED)
    monkeypatch.setenv("PYTHONPATH", str(folder))


def _problems(pytester, *names, folder="probs"):
    target = pytester.path / folder
    target.mkdir(exist_ok=True)
    for name in names:
        shutil.copy(PROBLEMS / name, target / name)
    return target


def _run(pytester, *args):
    return pytester.runpytest_subprocess(*map(str, args), "-p", "no:cacheprovider", timeout=600)


def test_one_item_per_problem_file_named_by_the_file(pytester):
    probs = _problems(pytester, "paper-example.pddl", "experiment.pddl", "unsolvable.pddl")
    shutil.copy(DOMAIN, probs / "domain.pddl")  # a domain beside the problems is not an item
    _problems(pytester, "partial-goal.pddl", folder="probs/more")
    pytester.makepyfile(test_elsewhere="def test_elsewhere():\n    assert False\n")
    alone = _run(
        pytester,
        "--bwplan-crosscheck",
        "probs",
        "-v",
        "--bwplan-planners",
        "astar,idastar/blind,towers,up:fast-downward-opt",
    )
    alone.assert_outcomes(passed=4)  # given alone, the option checks DIR only
    # in any order: a random-order plugin in the user's environment reorders the items
    assert sorted(line.split()[0] for line in alone.outlines if " PASSED " in line) == [
        "probs/experiment.pddl::experiment.pddl",
        "probs/more/partial-goal.pddl::partial-goal.pddl",
        "probs/paper-example.pddl::paper-example.pddl",
        "probs/unsolvable.pddl::unsolvable.pddl",
    ]
    assert "domain.pddl::" not in alone.stdout.str()
    both = _run(
        pytester,
        "test_elsewhere.py",
        "--bwplan-crosscheck",
        "probs/more",
        "--bwplan-planners",
        "astar",
    )
    both.assert_outcomes(passed=1, failed=1)


def test_a_planner_claiming_optimality_with_a_longer_plan_fails_with_a_report(pytester, planted):
    _problems(pytester, "paper-example.pddl")
    result = _run(pytester, "--bwplan-crosscheck", "probs", "--bwplan-planners", "astar,liar")
    result.assert_outcomes(failed=1)
    result.stdout.re_match_lines(
        [
            r"bwplan cross-check of probs/paper-example.pddl: FAILED, 1 problem$",
            r"  planner +status +length +expanded +seconds +optimal +plan$",
            r"  astar +solved +2 +\d+ +[\d.]+ +yes +valid$",
            r"  liar +solved +4 +1 +[\d.]+ +yes +valid$",
            r"  - liar claims to be optimal but its plan has 4 moves, "
            r"and astar found a valid plan of 2$",
        ]
    )
    assert "Traceback" not in result.stdout.str() and "def runtest" not in result.stdout.str()


def test_an_invalid_plan_names_the_first_bad_step_for_both_validators(pytester, planted):
    _problems(pytester, "paper-example.pddl")
    result = _run(pytester, "--bwplan-crosscheck", "probs", "--bwplan-planners", "astar,scrambler")
    result.assert_outcomes(failed=1)
    result.stdout.re_match_lines(
        [
            r"  scrambler +solved +2 +1 +[\d.]+ +no +INVALID$",
            r"  - scrambler: invalid plan \(bwplan's validator\): step 2 \(move b3 b2 p2\): "
            r"precondition \(free b3\) is false$",
            r"  - scrambler: invalid plan \(unified-planning's validator\): "
            r"step 2 move\(b3, b2, p2\) is not applicable$",
        ]
    )


def test_a_timeout_fails_the_item_naming_the_planner(pytester, planted):
    """A planner that honours the limit ends with `timeout`; one that ignores it is caught by
    the clock. Either fails the item with the planner named."""
    _problems(pytester, "larger.pddl")
    result = _run(
        pytester,
        "--bwplan-crosscheck",
        "probs",
        "--bwplan-planners",
        "astar/blind,sleeper,towers",
        "--bwplan-timeout",
        "0.05",
    )
    result.assert_outcomes(failed=1)
    result.stdout.re_match_lines(
        [
            r"  astar/blind +timeout +- .*",
            r"  - astar/blind timed out: no answer within --bwplan-timeout 0.05 s$",
            r"  - sleeper timed out: it returned after 1.\d s, beyond --bwplan-timeout 0.05 s$",
        ]
    )
    assert "towers timed out" not in result.stdout.str()


def test_the_fixture_for_hand_written_tests(pytester, planted):
    pytester.makepyfile(
        test_mine=f"""
PROBLEM = {str(PROBLEMS / "paper-example.pddl")!r}

def test_agreeing(bwplan_crosscheck):
    check = bwplan_crosscheck(PROBLEM, planners=["astar", "idastar", "up:fast-downward-opt"])
    assert check.optimum == 2 and [run.label for run in check.runs] == [
        "astar", "idastar", "up:fast-downward-opt"]
    assert all(run.bwplan_verdict == run.up_verdict == "valid" for run in check.runs)

def test_lying(bwplan_crosscheck):
    bwplan_crosscheck(PROBLEM, planners=["astar", "liar"])

def test_misspelt(bwplan_crosscheck):
    bwplan_crosscheck(PROBLEM, planners="astar,no-such")
"""
    )
    result = _run(pytester, "test_mine.py")
    result.assert_outcomes(passed=1, failed=2)
    # one report each, in either order (a random-order plugin may run test_misspelt first)
    result.stdout.re_match_lines([r"  - liar claims to be optimal but its plan has 4 moves, .*"])
    result.stdout.re_match_lines([r".*unknown planner 'no-such' \(known: .*"])
    assert "pytest.fail" not in result.stdout.str()  # the report, not the fixture's code


def test_option_errors_are_usage_errors(pytester):
    _problems(pytester, "paper-example.pddl")
    misspelt = _run(pytester, "--bwplan-crosscheck", "probs", "--bwplan-planners", "astar,no-such")
    assert misspelt.ret == pytest.ExitCode.USAGE_ERROR
    misspelt.stderr.fnmatch_lines(["ERROR: --bwplan-planners: unknown planner 'no-such' (known: *"])
    zero = _run(pytester, "--bwplan-crosscheck", "probs", "--bwplan-timeout", "0")
    assert zero.ret == pytest.ExitCode.USAGE_ERROR
    zero.stderr.fnmatch_lines(["ERROR: --bwplan-timeout must be positive, got 0"])


def test_the_plugin_imports_nothing_of_bwplan_until_a_cross_check_runs():
    """pytest imports the plugin in every session wherever bwplan is installed."""
    code = (
        "import sys, pytest; before = set(sys.modules); import blockworld.testing.plugin; "
        "print(sorted(set(sys.modules) - before))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert (
        done.stdout.strip() == "['blockworld', 'blockworld.testing', 'blockworld.testing.plugin']"
    )


def test_the_second_validator_reads_repeated_parameter_names_as_the_bridge_does():
    """IPC-2000 Logistics declares `(in ?obj ?obj)`; unified-planning's reader, given the file
    as it is, reads `in` as unary and fails on its first use. The cross-check reads the task
    through the same conversion as the engine bridge, so both validators judge the plans."""
    from blockworld.testing.crosscheck import crosscheck

    fixtures = PROBLEMS.parent / "tests" / "pddl_fixtures"
    report = crosscheck(
        fixtures / "logistics-problem.pddl",
        ["up:fast-downward-opt"],
        timeout=120,
        domain=fixtures / "logistics-domain.pddl",
    )
    assert report.failures == ()
    [run] = report.runs
    assert (run.status, run.length, run.bwplan_verdict, run.up_verdict) == (
        "solved",
        10,
        "valid",
        "valid",
    )
