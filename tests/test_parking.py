"""The `parking` bound (heuristics/parking.py): never above the exact distance on every
reachable state of small problems, never below `deadlocks`, above it where a block has
nowhere to wait; its lazy children's values equal the full bound; the search is optimal."""

import pytest

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.heuristics.parking import ParkingAnalysis, ParkingChildren
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import HEURISTICS
from blockworld.search.exact import distances_to_goal
from blockworld.search.lazy import lazy_astar
from blockworld.task.ground import builtin_domain, ground


def task_for(text):
    domain = builtin_domain()
    return ground(domain, parse_pddl(text), check_domain(domain))


# (blocks, places, seed, partial, states it raises above `deadlocks`, measured)
EXACT = [
    (5, 3, 4, False, 440),
    (5, 4, 3, False, 264),
    (5, 3, 5, True, 24),
    (4, 3, 3, True, 0),
    (3, 4, 6, True, 0),
    (6, 3, 1, False, 7727),
]


@pytest.mark.parametrize("blocks,places,seed,partial,raised", EXACT)
def test_admissible_and_above_deadlocks_on_every_reachable_state(
    blocks, places, seed, partial, raised
):
    task = task_for(generate(blocks, places, seed, partial))
    dist = distances_to_goal(task.world, task.initial, task.goal)
    assert len(dist) > 1
    parking = HEURISTICS.get("parking").make(task.world, task.goal)
    deadlocks = HEURISTICS.get("deadlocks").make(task.world, task.goal)
    above = 0
    for state, optimum in dist.items():
        value, base = parking(state), deadlocks(state)
        assert base <= value <= optimum, (task.world.towers(state), base, value, optimum)
        above += value > base
    assert above == raised


WAITING = """(define (problem nowhere-to-wait) (:domain blockworld)
  (:objects b1 b2 b3 b4 b5 b6 - block p1 p2 p3 p4 - place)
  (:init (above p1 b4) (above p2 b2) (above p3 b6) (above b6 b1) (above p4 b3) (above b3 b5))
  (:goal (and (above p1 b4) (above b4 b6) (above b6 b5) (above b5 b2) (above p2 b1)
              (free p3) (above p4 b3))))"""


def test_a_block_with_nowhere_to_wait_moves_three_times_or_another_moves_twice():
    # b1 -> p2 needs b2 gone, b2 -> b5 needs b5 on b6, b6 -> b4 needs b1 gone: one of them
    # must wait, and every tower top it could wait on is needed before it can go home.
    task = task_for(WAITING)
    deadlocks = HEURISTICS.get("deadlocks").make(task.world, task.goal)
    parking = HEURISTICS.get("parking").make(task.world, task.goal)
    assert (deadlocks(task.initial), parking(task.initial)) == (5, 6)
    assert solve(task, "bfs").length == solve(task, "astar", "parking").length == 6


@pytest.mark.parametrize(
    "blocks,places,seed,partial",
    [(5, 3, 4, False), pytest.param(5, 4, 3, False, marks=pytest.mark.slow), (5, 3, 5, True)],
)
def test_lazy_children_values_equal_the_full_bound(blocks, places, seed, partial):
    task = task_for(generate(blocks, places, seed, partial))
    analysis = ParkingAnalysis(task.world, task.goal)
    for state in distances_to_goal(task.world, task.initial, task.goal):
        children = ParkingChildren(analysis, state)
        for move, child in task.world.successors(state):
            value = analysis.parking_bound(child)
            estimate, exact = children.estimate(move, child)
            assert estimate == value if exact else estimate <= value
            assert children.evaluate(move, child) == value, (state, move)


@pytest.mark.parametrize(
    "blocks,places,seed,partial",
    [
        (5, 3, 4, False),
        pytest.param(5, 4, 3, False, marks=pytest.mark.slow),
        (4, 3, 3, True),
        (5, 3, 5, True),
    ],
)
def test_lazy_search_is_optimal_from_every_reachable_state(blocks, places, seed, partial):
    task = task_for(generate(blocks, places, seed, partial))
    h = HEURISTICS.get("parking").make(task.world, task.goal)
    for state, optimum in distances_to_goal(task.world, task.initial, task.goal).items():
        result = lazy_astar(task.world, state, task.goal, h, h.ordered_successors)
        assert result.status == "solved" and len(result.plan) == optimum, state


@pytest.mark.parametrize("seed", range(4))
def test_optimal_lengths_agree_with_deadlocks_on_larger_problems(seed):
    task = task_for(generate(12, 4, seed))
    lengths = {
        name: solve(task, "astar", name, timeout=120).length for name in ("parking", "deadlocks")
    }
    assert len(set(lengths.values())) == 1 and None not in lengths.values(), lengths
