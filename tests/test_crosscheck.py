"""Cross-check with the field's tools: unified-planning reads every file, Fast Downward
(through unified-planning) finds plans of the same optimal length as bwplan."""
import pytest

from blockworld.generate import generate
from blockworld.plan import Plan, validate
from blockworld.pddl.model import PlanStep
from blockworld.solve import load_task, solve
from conftest import DOMAIN, PROBLEMS

up = pytest.importorskip("unified_planning", reason="cross-check needs unified-planning")
from unified_planning.io import PDDLReader  # noqa: E402
from unified_planning.shortcuts import OneshotPlanner, get_environment  # noqa: E402

pytestmark = pytest.mark.crosscheck
get_environment().credits_stream = None


def fast_downward(problem_path):
    """Status and plan of Fast Downward's optimal configuration on a problem file."""
    problem = PDDLReader().parse_problem(str(DOMAIN), str(problem_path))
    with OneshotPlanner(name="fast-downward-opt") as planner:
        result = planner.solve(problem)
    if result.plan is None:
        return result.status.name, None
    steps = tuple(PlanStep(a.action.name, tuple(str(p) for p in a.actual_parameters))
                  for a in result.plan.actions)
    return result.status.name, Plan(steps)


def test_domain_parses_with_unified_planning():
    problem = PDDLReader().parse_problem(str(DOMAIN))
    assert [a.name for a in problem.actions] == ["move"]
    assert {f.name for f in problem.fluents} == {"free", "above", "has-colour"}


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.pddl")), ids=lambda p: p.name)
def test_problem_files_agree_with_fast_downward(path):
    task = load_task(path)
    ours = solve(task)
    status, theirs = fast_downward(path)
    if ours.status == "unsolvable":
        assert theirs is None and status == "UNSOLVABLE_PROVEN"
        return
    assert ours.status == "solved" and theirs is not None
    assert ours.length == theirs.cost
    assert validate(task.domain, task.problem, theirs).valid  # our validator agrees with FD


@pytest.mark.parametrize("seed", range(20))
def test_random_problems_agree_with_fast_downward(tmp_path, seed):
    path = tmp_path / f"random-{seed}.pddl"
    path.write_text(generate(6, 4, seed, partial=seed % 4 == 0))
    task = load_task(path)
    ours = solve(task)
    _, theirs = fast_downward(path)
    assert ours.status == "solved" and theirs is not None
    assert validate(task.domain, task.problem, ours.plan).valid
    assert ours.length == theirs.cost
