"""The `towers` planner: valid plans whenever a plan exists, honest failure otherwise."""

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.bench.suite import plan_is_valid
from blockworld.pddl.syntax import parse_pddl
from blockworld.planners.towers import Unsolvable, out_of_position, towers_plan
from blockworld.search import breadth_first
from blockworld.task.ground import builtin_domain, ground
from blockworld.task.world import OPEN, Goal, World


def random_entries(rng, n, m):
    entries, tops = [0] * (n + m), list(range(n, n + m))
    for block in rng.sample(range(n), n):
        spot = rng.randrange(m)
        entries[tops[spot]], tops[spot] = block + 1, block
    return entries


@st.composite
def problems(draw):
    """Up to 5 blocks and 4 places; goals complete, partial, or with free facts (which can
    make them unreachable)."""
    n, m = draw(st.integers(1, 5)), draw(st.integers(1, 4))
    rng = random.Random(draw(st.integers(0, 2**32)))
    world = World(
        tuple(f"b{i}" for i in range(1, n + 1)),
        tuple(f"p{i}" for i in range(1, m + 1)),
        (None,) * n,
    )
    goal = random_entries(rng, n, m)
    keep = draw(st.sampled_from([1.0, 0.6, 0.3]))
    goal = [v if rng.random() < keep else (0 if rng.random() < 0.2 else OPEN) for v in goal]
    return world, world.encode(random_entries(rng, n, m)), Goal(tuple(goal))


def names(world, moves):
    return [list(world.move_names(move)) for move in moves]


@settings(max_examples=200, deadline=None)
@given(problems())
def test_valid_plan_exactly_when_breadth_first_finds_one(problem):
    world, initial, goal = problem
    exact = breadth_first(world, initial, goal)
    try:
        plan = towers_plan(world, initial, goal)
    except Unsolvable:
        assert exact.status == "unsolvable"
        return
    assert exact.status == "solved"
    assert plan_is_valid(world, initial, goal, names(world, plan))
    assert out_of_position(world, initial, goal) <= len(exact.plan) <= len(plan)


def task_of(text):
    return ground(builtin_domain(), parse_pddl(text, "<generated>"))


@pytest.mark.parametrize("blocks, places", [(300, 300), (300, 30), (300, 3)])
def test_large_problems_are_solved_with_valid_plans(blocks, places):
    task = task_of(generate(blocks, places, seed=7, colours=False))
    result = solve(task, "towers")
    assert result.status == "solved"
    steps = [list(step.args) for step in result.plan.steps]
    assert plan_is_valid(task.world, task.initial, task.goal, steps)
    bound = out_of_position(task.world, task.initial, task.goal)
    assert bound <= result.length
    if places == blocks:  # a free place is always at hand: each block moves at most twice
        assert result.length <= 2 * bound


def test_a_clear_block_gives_up_a_final_looking_place_when_another_block_needs_it():
    # p1: b1 b4, p2: b2, p3: b3. Goal: b1 on p1 and b2 on p2, both clear, b3 clear. b4 can
    # only stand on p3 then, so b3 (clear on p3, as if final) must move and come back on b4.
    world = World(("b1", "b2", "b3", "b4"), ("p1", "p2", "p3"), (None,) * 4)
    initial = world.encode([4, 0, 0, 0, 1, 2, 3])
    goal = Goal((0, 0, 0, OPEN, 1, 2, OPEN))
    plan = towers_plan(world, initial, goal)
    assert plan_is_valid(world, initial, goal, names(world, plan))
    assert len(plan) == len(breadth_first(world, initial, goal).plan) == 3


def test_goal_leaving_too_few_places_is_reported_unsolvable():
    world = World(("b1", "b2", "b3"), ("p1", "p2", "p3"), (None,) * 3)
    initial = world.encode([0, 0, 0, 1, 2, 3])
    with pytest.raises(Unsolvable, match="1 of them to stay clear, with 0 places"):
        towers_plan(world, initial, Goal((0, 0, 0, 1, 2, 0)))  # p3 free: b3 has nowhere to go
