"""The compact state table and open list behind the searches."""

import random

import pytest

from blockworld.bench.generate import generate
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.search.store import OpenList, StateTable
from blockworld.task.ground import builtin_domain, ground


def task_for(blocks, places, seed):
    domain = builtin_domain()
    return ground(
        domain, parse_pddl(generate(blocks, places, seed, colours=False)), check_domain(domain)
    )


@pytest.mark.parametrize("blocks,places", [(3, 4), (10, 5), (15, 15), (300, 4)])
def test_keys_round_trip_and_follow_moves(blocks, places):
    task = task_for(blocks, places, blocks)
    world, table = task.world, StateTable(task.world, task.initial)
    key = table.key(task.initial)
    assert table.state(key) == task.initial
    for move, child in list(world.successors(task.initial))[:50]:
        assert table.child_key(key, move) == table.key(child)
        assert table.state(table.child_key(key, move)) == child


def test_records_keep_g_closed_flag_and_the_path_back():
    task = task_for(6, 4, 3)
    world, table = task.world, StateTable(task.world, task.initial)
    rng = random.Random(0)
    key, state, moves, seen = table.key(task.initial), task.initial, [], {task.initial}
    table.record(key, 0, None)
    for g in range(1, 8):  # a walk that never comes back to a state
        move, state = rng.choice([(m, c) for m, c in world.successors(state) if c not in seen])
        seen.add(state)
        key = table.child_key(key, move)
        table.record(key, g, move)
        moves.append(move)
    table.close(key)
    assert table.g(key) == 7 and table.is_closed(key)
    plan, keys = table.path(key)
    assert list(plan) == moves and keys[0] == table.key(task.initial) and keys[-1] == key
    table.record(key, 5, moves[-1])  # reached more cheaply: open again
    assert table.g(key) == 5 and not table.is_closed(key)


def test_open_list_pops_lowest_key_first_in_first_out():
    frontier = OpenList()
    for key, item in [((2, 1), 10), ((1, 5), 11), ((2, 1), 12), ((1, 5), 13), ((0, 9), 14)]:
        frontier.push(key, item)
    popped = []
    while frontier:
        popped.append(frontier.pop()[1])
    assert popped == [14, 11, 13, 10, 12]
