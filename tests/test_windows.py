"""Re-planning windows of a plan (planners/windows.py): never longer, always valid by bwplan's
independent validator, never below the exact optimum, optimal when one window is the whole
plan, and shorter than its input where a window has a shortcut."""

import pytest
from test_anytime import SMALL, task_for

from blockworld.heuristics.positions import PositionAnalysis
from blockworld.planners.descent import descend
from blockworld.planners.shorten import shorten
from blockworld.planners.towers import towers_plan
from blockworld.planners.windows import improve
from blockworld.search.exact import distances_to_goal
from blockworld.task.plan import Plan, validate_task


def _valid(task, moves):
    return validate_task(task, Plan.from_moves(task.world, tuple(moves))).valid


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_windows_keep_plans_valid_and_never_below_the_optimum(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    world, initial, goal = task.world, task.initial, task.goal
    plan = tuple(towers_plan(world, initial, goal))
    better = improve(world, initial, goal, plan, widths=(3, 5), budget=50, seconds=None)
    assert _valid(task, better)
    optimum = distances_to_goal(world, initial, goal)[initial]
    assert optimum <= len(better) <= len(plan)


@pytest.mark.parametrize(
    "blocks,places,seed",
    [(5, 3, 6), (6, 3, 11), (6, 4, 2), pytest.param(7, 3, 4, marks=pytest.mark.slow)],
)
def test_one_window_over_the_whole_plan_makes_it_optimal(blocks, places, seed):
    # complete goals: the plan's last state is the goal state itself, so the search over
    # the whole window is the problem's own optimal search
    task = task_for(blocks, places, seed)
    world, initial, goal = task.world, task.initial, task.goal
    plan = tuple(towers_plan(world, initial, goal))
    better = improve(world, initial, goal, plan, widths=(len(plan),), budget=None, seconds=None)
    assert _valid(task, better)
    assert len(better) == distances_to_goal(world, initial, goal)[initial]


def test_windows_shorten_a_descent_plan_to_a_proven_optimum():
    # 30 blocks on 8 places: the descent plan has 44 moves; re-planned windows bring it to
    # the deadlock bound at the start, so the result is optimal
    task = task_for(30, 8, 1)
    world, initial, goal = task.world, task.initial, task.goal
    plan = shorten(world, initial, goal, tuple(descend(world, initial, goal, float("inf"))))
    better = improve(world, initial, goal, plan, seconds=None)
    assert _valid(task, better)
    bound = PositionAnalysis(world, goal).bound(initial)
    assert bound < len(plan) and len(better) == bound


def test_out_of_time_leaves_the_plan_as_it_is():
    task = task_for(18, 4, 3)
    world, initial, goal = task.world, task.initial, task.goal
    plan = shorten(world, initial, goal, tuple(towers_plan(world, initial, goal)))
    assert improve(world, initial, goal, plan, lambda: True) == plan
