"""The paper's A*: Table I's neighbours, eq. 7, the worked example, the experiment."""

from fractions import Fraction

import pytest
from conftest import PROBLEMS

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.heuristics.paper import make_paper, make_paper_printed
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.task.plan import Plan, validate

# Table I, row n6 corrected from the misprint P = (0,1,2,0) to (0,0,2,1).
TABLE_I = {
    ("b1", "p1", "b3"): ((0, 3, 1), (0, 0, 2, 0), Fraction(1)),
    ("b3", "b2", "b1"): ((3, 0, 0), (1, 0, 2, 0), Fraction(2)),
    ("b3", "b2", "p2"): ((0, 0, 0), (1, 3, 2, 0), Fraction(1)),
    ("b3", "b2", "p4"): ((0, 0, 0), (1, 0, 2, 3), Fraction(2)),
    ("b1", "p1", "p2"): ((0, 3, 0), (0, 1, 2, 0), Fraction(3, 2)),
    ("b1", "p1", "p4"): ((0, 3, 0), (0, 0, 2, 1), Fraction(2)),
}


def test_initial_neighbours_are_table_one():
    task = load_task(PROBLEMS / "paper-example.pddl")
    world, h = task.world, make_paper(task.world, task.goal)
    rows = {}
    for move, child in world.successors(task.initial):
        b, p = world.vectors(child)
        rows[world.move_names(move)] = (tuple(b.tolist()), tuple(p.tolist()), Fraction(h(child)))
    assert rows == TABLE_I


def test_printed_heuristic_is_the_unhalved_sum():
    task = load_task(PROBLEMS / "paper-example.pddl")
    paper, printed = make_paper(task.world, task.goal), make_paper_printed(task.world, task.goal)
    values = {task.world.move_names(m): printed(c) for m, c in task.world.successors(task.initial)}
    assert [values[rule] for rule in TABLE_I] == [2, 4, 2, 4, 3, 4]
    for _, child in task.world.successors(task.initial):
        assert printed(child) == 2 * paper(child)


def test_paper_example_plan():
    result = solve(load_task(PROBLEMS / "paper-example.pddl"))
    assert result.status == "solved"
    assert result.plan.paper_notation() == ["MOVE(b3,b2,p2)", "MOVE(b1,p1,b3)"]


def test_experiment_plan_has_four_moves_and_reaches_the_goal():
    task = load_task(PROBLEMS / "experiment.pddl")
    result = solve(task)
    assert result.length == 4
    assert validate(task.domain, task.problem, result.plan).valid


def test_partial_goal():
    task = load_task(PROBLEMS / "partial-goal.pddl")
    result = solve(task)
    assert result.length == 3
    assert validate(task.domain, task.problem, result.plan).valid


def test_unsolvable_is_proven():
    result = solve(load_task(PROBLEMS / "unsolvable.pddl"))
    assert (result.status, result.plan) == ("unsolvable", None)


def test_expansion_limit_stops_cleanly():
    result = solve(
        load_task(PROBLEMS / "larger.pddl"), heuristic="blind", limits=Limits(max_expansions=10)
    )
    assert (result.status, result.expanded, result.plan) == ("limit", 10, None)


def test_timeout_stops_cleanly(write):
    path = write("big.pddl", generate(12, 4, seed=3))
    result = solve(load_task(path), heuristic="blind", limits=Limits(timeout=0.2))
    assert (
        result.status == "timeout" and 0.2 <= result.seconds < 30
    )  # not a timing test: blind search here runs for hours


@pytest.mark.parametrize("seed", range(20))
def test_random_plans_are_valid_and_optimal_against_breadth_first(write, seed):
    task = load_task(write("r.pddl", generate(5, 3, seed, partial=seed % 3 == 0)))
    astar, bfs = solve(task), solve(task, "bfs")
    assert astar.status == bfs.status == "solved"
    assert astar.length == bfs.length
    assert validate(task.domain, task.problem, astar.plan).valid


def test_validator_names_the_first_failing_step():
    task = load_task(PROBLEMS / "paper-example.pddl")
    plan = solve(task).plan
    reversed_plan = Plan(tuple(reversed(plan.steps)))
    verdict = validate(task.domain, task.problem, reversed_plan)
    assert not verdict.valid and verdict.failed_step == 2
    assert verdict.message == "step 2 (move b3 b2 p2): precondition (free b3) is false"
