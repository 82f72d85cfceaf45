"""IDA*: optimal in linear memory, the observer protocol, limits."""

import itertools

from conftest import PROBLEMS

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.heuristics.paper import make_paper
from blockworld.search import Limits
from blockworld.search.idastar import ida_star
from blockworld.task.load import load_task


class Recorder:
    def __init__(self):
        self.parents, self.expansions, self.path = {}, [], None

    def generated(self, node, parent, move, state, g, h, duplicate):
        assert node not in self.parents  # ids are generation numbers, never reused
        self.parents[node] = parent

    def expanded(self, node, order):
        self.expansions.append((node, order))

    def solved(self, path):
        self.path = path


def test_plan_is_optimal_and_memory_is_the_path(write):
    task = load_task(write("r.pddl", generate(5, 4, seed=11)))
    ida = ida_star(task.world, task.initial, task.goal, make_paper(task.world, task.goal))
    optimum = solve(task, "astar", "blind").length
    assert ida.status == "solved" and len(ida.plan) == optimum
    assert ida.stored <= optimum + 1  # states kept: the current path only


def test_observer_hears_a_tree_whose_solution_is_a_chain_of_parents():
    task = load_task(PROBLEMS / "experiment.pddl")
    recorder = Recorder()
    result = ida_star(
        task.world, task.initial, task.goal, make_paper(task.world, task.goal), observer=recorder
    )
    assert recorder.parents[0] is None and len(recorder.parents) == result.generated + 1
    assert [order for _, order in recorder.expansions] == list(range(1, result.expanded + 1))
    path = recorder.path
    assert path[0] == 0 and len(path) == len(result.plan) + 1
    assert all(recorder.parents[child] == parent for parent, child in itertools.pairwise(path))


def test_expansion_limit_and_unsolvable():
    task = load_task(PROBLEMS / "larger.pddl")
    limited = solve(task, "idastar", "blind", Limits(max_expansions=50))
    assert (limited.status, limited.expanded, limited.plan) == ("limit", 50, None)
    assert solve(load_task(PROBLEMS / "unsolvable.pddl"), "idastar").status == "unsolvable"
