"""The in-position and deadlock (st) heuristics: admissible against true optima, equal lengths."""

import pytest
from conftest import IPC_DIR

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.bench.ipc import convert_file, instance_name, read_optimal
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import HEURISTICS
from blockworld.search.exact import distances_to_goal
from blockworld.task.ground import builtin_domain, ground
from blockworld.task.plan import validate

ORDERED = ["paper", "in-position", "st"]  # each dominates the one before


def task_for(text):
    domain = builtin_domain()
    return ground(domain, parse_pddl(text), check_domain(domain))


@pytest.mark.parametrize(
    "blocks,places,seed,partial",
    [
        (3, 3, 0, False),
        (4, 3, 1, False),
        (4, 3, 2, False),
        (4, 3, 3, True),
        (5, 3, 4, False),
        (5, 3, 5, True),
        (3, 4, 6, True),
    ],
)
def test_admissible_and_dominating_on_every_reachable_state(blocks, places, seed, partial):
    task = task_for(generate(blocks, places, seed, partial))
    dist = distances_to_goal(task.world, task.initial, task.goal)
    assert len(dist) > 1
    hs = [HEURISTICS.get(name).make(task.world, task.goal) for name in ORDERED]
    exact = 0
    for state, optimum in dist.items():
        values = [h(state) for h in hs]
        assert values == sorted(values) and values[-1] <= optimum
        exact += values[-1] == optimum
    assert exact > len(dist) // 2  # st is tight on most states of these small problems


@pytest.mark.parametrize("seed", range(6))
def test_optimal_lengths_agree_across_heuristics(seed):
    task = task_for(generate(5, 4, 100 + seed, partial=seed % 2 == 1))
    lengths = {name: solve(task, "astar", name).length for name in ORDERED}
    lengths["bfs"] = solve(task, "bfs").length
    assert len(set(lengths.values())) == 1, lengths


SWAP = """(define (problem swap) (:domain blockworld)
  (:objects a b - block p1 p2 p3 - place)
  (:init (above p1 b) (above b a))
  (:goal (and (above p1 a) (above a b))))"""


def test_block_above_its_own_goal_chain_must_come_back():
    # b must leave p1 for a to get there, and a must leave b first: both move twice.
    task = task_for(SWAP)
    st = HEURISTICS.get("st").make(task.world, task.goal)
    in_position = HEURISTICS.get("in-position").make(task.world, task.goal)
    assert (in_position(task.initial), st(task.initial)) == (2, 4)
    assert solve(task, "bfs").length == 4


IPC_UP_TO_9 = sorted(IPC_DIR.glob("probBLOCKS-[4-9]-*.pddl"))


@pytest.mark.parametrize("path", IPC_UP_TO_9, ids=lambda p: instance_name(p))
def test_converted_ipc_instances_take_half_the_4_operator_optimum(path):
    optimum = read_optimal(IPC_DIR / "OPTIMAL.md")[instance_name(path)]
    task = task_for(convert_file(path).text)
    st = HEURISTICS.get("st").make(task.world, task.goal)
    result = solve(task, "astar", "st")
    assert result.length == optimum // 2
    assert st(task.initial) <= result.length
    assert validate(task.domain, task.problem, result.plan).valid
