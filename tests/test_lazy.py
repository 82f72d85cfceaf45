"""The lazy A* (search/lazy.py) and the children it is given (heuristics/successors.py):
on every reachable state of small problems, incremental values equal full ones (and
estimates are exact or a lower bound at most 1 below), the children offered keep an
optimal move, and the search returns the exact optimum."""

import pytest
from conftest import PROBLEMS

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.heuristics.positions import PositionAnalysis
from blockworld.heuristics.successors import RankedChildren
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import HEURISTICS
from blockworld.search import Limits
from blockworld.search.exact import distances_to_goal
from blockworld.search.lazy import lazy_astar
from blockworld.task.ground import builtin_domain, ground
from blockworld.task.load import load_task
from blockworld.task.world import OPEN
from blockworld.tree import TreeRecorder


def task_for(blocks, places, seed, partial=False):
    domain = builtin_domain()
    return ground(domain, parse_pddl(generate(blocks, places, seed, partial)), check_domain(domain))


# (blocks, places, seed, partial): 3-6 blocks, 2-4 places, complete and partial goals (on
# two places most random goals cannot be reached; these seeds can)
SMALL = [
    (3, 2, 7, False),
    (3, 4, 1, True),
    (4, 2, 29, False),
    (4, 3, 3, True),
    (4, 4, 4, False),
    (5, 2, 12, True),
    (5, 3, 6, False),
    (5, 3, 7, True),
    (5, 4, 8, False),
    (6, 2, 28, False),
    (6, 2, 9, True),
    pytest.param(6, 3, 11, False, marks=pytest.mark.slow),  # the largest: a few seconds
]


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_incremental_values_equal_full_ones_for_every_move(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    analysis = PositionAnalysis(task.world, task.goal)
    checked = 0
    for state in distances_to_goal(task.world, task.initial, task.goal):
        for deadlocks, full in ((True, analysis.bound), (False, analysis.count)):
            children = RankedChildren(analysis, state, deadlocks)
            for move, child in task.world.successors(state):  # every move, offered or not
                value = full(child)
                assert children.evaluate(move, child) == value, (state, move)
                estimate, exact = children.estimate(move, child)
                assert estimate == value if exact else value - 1 <= estimate <= value
                checked += 1
    assert checked  # the problem has moves to check


@pytest.mark.parametrize("blocks,places,seed", [(12, 5, 3), (16, 6, 10), (14, 4, 2)])
def test_incremental_values_equal_full_ones_on_larger_states(blocks, places, seed):
    # Larger deadlock graphs, where the packing case (F + 1 disjoint cycles) decides many
    # values: every move of every state on a seeded random walk, against the full bound.
    task = task_for(blocks, places, seed)
    analysis = PositionAnalysis(task.world, task.goal)
    packed = 0
    for state, children, moves in _random_walk(task, analysis, seed, 40):
        for move, child in moves:
            value = analysis.bound(child)
            estimate, exact = children.estimate(move, child)
            assert estimate == value if exact else value - 1 <= estimate <= value, (state, move)
            assert children.evaluate(move, child) == value, (state, move)
        packed += sum(1 for b in children._packings.values() if b[0])
    assert packed  # the packing case was reached


def _random_walk(task, analysis, seed, steps):
    """(state, its children, its moves) along a seeded random walk from the initial state,
    to a goal state at most; the next state is drawn after the caller has seen these."""
    import random

    rng, state = random.Random(seed), task.initial
    for _ in range(steps):
        moves = list(task.world.successors(state))
        yield state, RankedChildren(analysis, state, True), moves
        if not moves or analysis.bound(state) == 0:
            return
        state = rng.choice(moves)[1]


@pytest.mark.parametrize(
    "blocks,places,seed,partial", SMALL[6:] + [(12, 5, 3, False), (14, 4, 2, False)]
)
def test_the_sets_handed_to_children_are_minimum_feedback_sets(blocks, places, seed, partial):
    # every child's value comes with a set its own expansion starts from: a feedback set of
    # the child's deadlock graph, as small as the minimum (the bound less the must-move count)
    from blockworld.heuristics.feedback import _core

    task = task_for(blocks, places, seed, partial)
    analysis = PositionAnalysis(task.world, task.goal)
    handed = 0
    for _, children, moves in _random_walk(task, analysis, seed, 30):
        for move, child in moves:
            analysis.inherited_sets.pop(child, None)
            children.evaluate(move, child)
            chosen = analysis.inherited_sets.get(child)
            if chosen is None:
                continue  # the child is a goal state or has no must-move block
            towers = analysis.towers(child)
            moving = analysis.must_move(towers)
            out = analysis.graph(towers, moving)[1]
            assert _core(out, moving & ~chosen) == 0, (child, chosen)  # no cycle is left
            assert chosen & ~moving == 0
            assert chosen.bit_count() == analysis.bound(child) - moving.bit_count()
            handed += 1
    assert handed


def _same_class(task, z, w):
    n, wanted = task.world.n, task.goal.entries
    return z >= n and w >= n and wanted[z] == wanted[w] and wanted[z] in (OPEN, 0)


@pytest.mark.parametrize("blocks,places,seed,partial", SMALL)
def test_children_offered_keep_an_optimal_move(blocks, places, seed, partial):
    task = task_for(blocks, places, seed, partial)
    analysis = PositionAnalysis(task.world, task.goal)
    dist = distances_to_goal(task.world, task.initial, task.goal)
    for state, optimum in dist.items():
        offered = dict(RankedChildren(analysis, state, True))
        every = dict(task.world.successors(state))
        assert len(offered) == len(list(RankedChildren(analysis, state, True)))  # each child once
        assert offered.keys() <= every.keys()
        for (x, y, z), child in every.items():
            if (x, y, z) not in offered:  # left out only for a symmetric place
                twin = [(x, y, w) for (b, _, w) in offered if b == x and _same_class(task, z, w)]
                assert twin and dist[every[twin[0]]] == dist[child], (state, (x, y, z))
        if optimum:
            assert min(dist[c] for c in offered.values()) == optimum - 1


LAZY = [
    (3, 2, 7, False),
    (4, 3, 3, True),
    (4, 4, 4, False),
    (5, 2, 12, True),
    pytest.param(5, 3, 6, False, marks=pytest.mark.slow),  # the largest: a few seconds
    (6, 2, 28, False),
    (6, 2, 9, True),
]


@pytest.mark.parametrize("heuristic", ["deadlocks", "in-position"])
@pytest.mark.parametrize("blocks,places,seed,partial", LAZY)
def test_lazy_search_is_optimal_from_every_reachable_state(
    blocks, places, seed, partial, heuristic
):
    task = task_for(blocks, places, seed, partial)
    h = HEURISTICS.get(heuristic).make(task.world, task.goal)
    dist = distances_to_goal(task.world, task.initial, task.goal)
    for state, optimum in dist.items():
        result = lazy_astar(task.world, state, task.goal, h, h.ordered_successors)
        assert result.status == "solved" and len(result.plan) == optimum, state


def test_lazy_search_proves_unsolvable():
    task = load_task(PROBLEMS / "unsolvable.pddl")
    assert solve(task, "astar", "deadlocks").status == "unsolvable"


def test_large_problems_get_optimal_plans_from_few_children():
    # 50 blocks, one place each: the deadlock bound is exact at the root here, so the plan
    # is optimal, and the lazy search evaluates few children (the eager one: ~85,000).
    task = task_for(50, 50, 1)
    bound = HEURISTICS.get("deadlocks").make(task.world, task.goal)
    result = solve(task, "astar", "deadlocks")
    assert result.status == "solved" and result.length == bound(task.initial) == 52
    assert result.generated < 1000


@pytest.mark.parametrize(
    "path", ["paper-example.pddl", "experiment.pddl", "partial-goal.pddl", "larger.pddl"]
)
def test_the_tree_holds_every_node_the_lazy_search_generated(path):
    task = load_task(PROBLEMS / path)
    plain = solve(task, "astar", "deadlocks")
    recorder = TreeRecorder(task.world)
    watched = solve(task, "astar", "deadlocks", observer=recorder)
    assert (plain.plan, plain.expanded, plain.generated) == (
        watched.plan,
        watched.expanded,
        watched.generated,
    )
    tree = recorder.graph()
    assert tree.number_of_nodes() == watched.generated + 1
    expanded = sorted(d["expanded"] for _, d in tree.nodes(data=True) if d["expanded"])
    assert expanded == list(range(1, watched.expanded + 1))
    assert sum(d["on_path"] for _, d in tree.nodes(data=True)) == watched.length + 1


def test_paper_heuristic_keeps_the_eager_search_and_table_one():
    task = load_task(PROBLEMS / "paper-example.pddl")
    result = solve(task, "astar", "paper")
    assert result.plan.paper_notation() == ["MOVE(b3,b2,p2)", "MOVE(b1,p1,b3)"]
    assert result.generated == 18  # every child of every expansion: Table I's rows and more


@pytest.mark.parametrize(
    "limits,status,reason",
    [
        (Limits(max_expansions=20), "limit", "--max-expansions 20"),
        (Limits(timeout=0.2), "timeout", "--timeout 0.2 s"),
    ],
)
def test_limits_stop_the_lazy_search(limits, status, reason):
    task = task_for(16, 6, 10)  # takes thousands of expansions and seconds
    result = solve(task, "astar", "deadlocks", limits)
    assert (result.status, result.plan) == (status, None) and reason in result.reason
    if status == "limit":
        assert result.expanded == 20
