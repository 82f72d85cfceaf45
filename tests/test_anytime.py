"""The anytime planner (planners/anytime.py), its lower bound (search/lazy.py's popped keys
under an upper bound) and the plan shortening it starts from (planners/shorten.py): on
small problems the bound never exceeds the exact optimum, a proof of optimality is right,
and every plan is valid by bwplan's independent validator."""

import json

import pytest

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.planners.shorten import replay, shorten
from blockworld.planners.towers import towers_plan
from blockworld.registry.entries import HEURISTICS
from blockworld.search import Limits
from blockworld.search.exact import distances_to_goal
from blockworld.search.lazy import lazy_astar
from blockworld.task.ground import builtin_domain, ground
from blockworld.task.plan import validate_task

# (blocks, places, seed, partial): 3-6 blocks, 2-4 places, complete and partial goals
SMALL = [
    (4, 2, 29, False),
    (4, 3, 3, True),
    (5, 3, 6, False),
    (5, 3, 7, True),
    (5, 4, 8, False),
    (6, 2, 28, False),
    (6, 3, 11, False),
    (6, 4, 2, True),
]


def task_for(blocks, places, seed, partial=False):
    domain = builtin_domain()
    return ground(domain, parse_pddl(generate(blocks, places, seed, partial)), check_domain(domain))


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_lower_bound_never_exceeds_the_optimum_at_any_cut(blocks, places, seed, partial):
    # Stop the lazy A* after k expansions, for every k until it solves: the bound it reports
    # is at most the exact optimum, and with an upper bound above the optimum too.
    task = task_for(blocks, places, seed, partial)
    optimum = distances_to_goal(task.world, task.initial, task.goal)[task.initial]
    h = HEURISTICS.get("deadlocks").make(task.world, task.goal)
    for upper in (float("inf"), optimum + 1, optimum + 3):
        k = 1
        while True:
            found = lazy_astar(
                task.world,
                task.initial,
                task.goal,
                h,
                h.ordered_successors,
                Limits(max_expansions=k),
                upper=upper,
            )
            assert found.extra["lower_bound"] <= optimum
            if found.status == "solved":
                assert len(found.plan) == optimum == found.extra["lower_bound"]
                break
            assert found.status == "limit"
            k += 1


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_an_upper_bound_at_the_optimum_proves_no_shorter_plan(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    optimum = distances_to_goal(task.world, task.initial, task.goal)[task.initial]
    h = HEURISTICS.get("deadlocks").make(task.world, task.goal)
    found = lazy_astar(task.world, task.initial, task.goal, h, h.ordered_successors, upper=optimum)
    assert found.status == "unsolvable" and found.extra["lower_bound"] == optimum


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_anytime_returns_the_optimum_proven_and_valid(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    optimum = distances_to_goal(task.world, task.initial, task.goal)[task.initial]
    result = solve(task, "anytime")
    assert result.status == "solved" and result.length == optimum
    assert (result.lower_bound, result.proven_optimal) == (optimum, True)
    assert validate_task(task, result.plan).valid
    assert solve(task, "astar").length == result.length  # optimal planners agree


@pytest.mark.parametrize("blocks,places,seed", [(10, 3, 1), (12, 4, 2), (14, 4, 5)])
def test_anytime_at_a_limit_keeps_a_valid_plan_and_a_lower_bound(blocks, places, seed):
    task = task_for(blocks, places, seed)
    h0 = HEURISTICS.get("deadlocks").make(task.world, task.goal)(task.initial)
    result = solve(task, "anytime", limits=Limits(max_expansions=3))
    assert result.status == "solved" and validate_task(task, result.plan).valid
    lower = result.lower_bound
    assert h0 <= lower <= result.length
    assert result.proven_optimal == (lower == result.length)
    if not result.proven_optimal:
        assert "not proven optimal" in result.reason
    full = solve(task, "astar")  # the bound is below the optimum, the plan not shorter
    assert lower <= full.length <= result.length


@pytest.mark.parametrize(
    "blocks,places,seed,partial", SMALL + [(12, 4, 2, False), (16, 5, 3, True)]
)
def test_shortened_towers_plans_stay_plans(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    plan = tuple(towers_plan(task.world, task.initial, task.goal))
    short = shorten(task.world, task.initial, task.goal, plan)
    assert len(short) <= len(plan)
    assert replay(task.world, task.initial, task.goal, list(short))
    from blockworld.task.plan import Plan

    assert validate_task(task, Plan.from_moves(task.world, short)).valid


def test_cli_anytime_prints_the_bound(bwplan, tmp_path):
    problem = tmp_path / "p.pddl"
    problem.write_text(generate(12, 4, 2))
    cut = bwplan("run", problem, "--anytime", "--max-expansions", "2")
    assert cut.returncode == 0, cut.stderr
    assert "optimum \u2265" in cut.stdout or "proven optimal" in cut.stdout
    full = bwplan("run", problem, "--anytime", "--json")
    payload = json.loads(full.stdout)
    assert payload["proven_optimal"] is True and payload["lower_bound"] == payload["length"]
    text = bwplan("run", problem, "--anytime").stdout.splitlines()
    assert text[-2] == f"length {payload['length']}, proven optimal"
    wrong = bwplan("run", problem, "--anytime", "--planner", "bfs")
    assert wrong.returncode == 2 and "--anytime" in wrong.stderr


# ---------------------------------------------------------------- the descent (planners/descent.py)
@pytest.mark.parametrize(
    "blocks,places,seed,partial",
    SMALL + [(18, 4, 1, False), (18, 4, 2, True), (30, 8, 3, False), (40, 10, 4, True)],
)
def test_the_descent_plan_is_valid_and_between_the_bound_and_the_towers_plan(
    blocks, places, seed, partial
):
    from blockworld.planners.descent import descend
    from blockworld.task.plan import Plan

    task = task_for(blocks, places, seed, partial)
    world, initial, goal = task.world, task.initial, task.goal
    towers = towers_plan(world, initial, goal)
    found = descend(world, initial, goal, upper=len(towers) + 1)
    if places < 3:  # towers searches those exactly: nothing to descend
        assert found is None
        return
    assert found is not None and len(found) <= len(towers)
    assert validate_task(task, Plan.from_moves(world, tuple(found))).valid
    bound = HEURISTICS.get("deadlocks").make(world, goal)(initial)
    assert len(found) >= bound
    if blocks <= 6:
        assert len(found) >= distances_to_goal(world, initial, goal)[initial]
    # a descent that cannot beat the incumbent gives up instead of returning a longer plan
    assert descend(world, initial, goal, upper=bound) is None


def test_anytime_starts_from_the_shorter_of_the_towers_and_the_descent_plans():
    task = task_for(40, 10, 1)
    towers = shorten(
        task.world, task.initial, task.goal, tuple(towers_plan(task.world, task.initial, task.goal))
    )
    result = solve(
        task, "anytime", limits=Limits(max_expansions=1)
    )  # the search phases barely start
    assert result.plan is not None and validate_task(task, result.plan).valid
    assert result.length < len(towers)
