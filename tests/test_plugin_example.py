"""The example plugin distribution of docs/plugins.md (`docs/examples/bwplan-example`): what its
plugins declare holds (checked against exact searches), and installed as a user installs it,
bwplan lists and runs its planner, heuristic and policy."""

import json
import sys

import pytest
from conftest import PROBLEMS
from hypothesis import given, settings
from plugin_helpers import EXAMPLE, environment, install, runner
from test_towers import problems

import blockworld as bw
from blockworld.hrc.actions import assembly
from blockworld.hrc.cellfile import default_cell_file, read_cell_file
from blockworld.hrc.timeline import execute
from blockworld.plugin import Limits, Task
from blockworld.search import breadth_first
from blockworld.search.exact import distances_to_goal
from blockworld.task.ground import builtin_domain


@pytest.fixture(scope="module")
def example():
    """The example's modules, imported from the repository (not installed)."""
    sys.path.insert(0, str(EXAMPLE))
    try:
        from bwplan_example import balanced, hill, misplaced
    finally:
        sys.path.remove(str(EXAMPLE))
    return hill, misplaced, balanced


def _task(world, initial, goal):
    # the vectors are all a vector planner reads (Task.vectors); the model is not needed
    return Task(builtin_domain(), None, world, initial, goal)


@settings(max_examples=80, deadline=None)
@given(problems())
def test_misplaced_is_admissible_and_consistent(example, problem):
    _, misplaced, _ = example
    world, initial, goal = problem
    h = misplaced.MISPLACED.make(world, goal)
    distance = distances_to_goal(world, initial, goal)
    for state, moves in distance.items():
        assert h(state) <= moves
        for _, child in world.successors(state):
            assert abs(h(state) - h(child)) <= 1
    assert misplaced.MISPLACED.admissible


@settings(max_examples=150, deadline=None)
@given(problems())
def test_ehc_finds_a_valid_plan_exactly_when_one_exists(example, problem):
    """Complete, as it declares: a plan whenever breadth-first search finds one (never
    shorter), and a proof of unsolvability otherwise."""
    hill, misplaced, _ = example
    world, initial, goal = problem
    found = hill.EHC.solve(
        _task(world, initial, goal), misplaced.MISPLACED.make(world, goal), Limits()
    )
    exact = breadth_first(world, initial, goal)
    assert found.status == exact.status
    if found.status == "solved":
        state = initial
        for move in found.plan:
            assert move in dict(world.successors(state))
            state = world.apply(state, move)
        assert goal.satisfied_by(world, state) and len(found.plan) >= len(exact.plan)
    assert hill.EHC.complete and not hill.EHC.optimal


def test_ehc_stops_at_its_limits_and_refuses_what_it_cannot_take(example):
    hill, misplaced, _ = example
    task = bw.load(PROBLEMS / "larger.pddl")
    h = misplaced.MISPLACED.make(task.world, task.goal)
    stopped = hill.EHC.solve(task, h, Limits(max_expansions=1))
    assert (stopped.status, stopped.plan) == ("limit", None)
    assert stopped.reason == "reached --max-expansions 1"
    with pytest.raises(bw.UsageError, match="takes no option weight"):
        hill.EHC.solve(task, h, Limits(), weight=2)
    with pytest.raises(bw.UsageError, match="needs a heuristic"):
        hill.EHC.solve(task, None, Limits())
    ipc = bw.load(PROBLEMS / "ipc2000-blocks" / "probBLOCKS-4-0.pddl")
    assert hill.EHC.supports(ipc) == ipc.shape_error is not None


@pytest.mark.parametrize("cell", [None, "cells/constrained.toml"])
def test_balanced_honours_the_cell_and_evens_out_the_work(example, cell):
    _, _, balanced = example
    task = bw.load(PROBLEMS / "experiment.pddl")
    plan = bw.solve(task).plan
    cells = default_cell_file() if cell is None else read_cell_file(PROBLEMS.parent / cell)
    work = assembly(task, plan, cells)
    if cell is None:
        allocation = balanced.BALANCED.assign(work)
        execute(work, allocation).check()  # every step applicable, allowed, in a valid order
        busy = {"human": 0, "robot": 0}
        for index, human in enumerate(allocation.human):
            given = "human" if human else "robot"
            durations = work.durations[index]
            # no agent that may do it had less work so far (ties: the quicker one)
            for other in work.allowed(index):
                assert (busy[given], durations[given]) <= (busy[other], durations[other])
            busy[given] += durations[given]
    else:  # the operator must do half the actions; the balance gives fewer
        with pytest.raises(bw.UsageError, match="policy 'balanced' cannot honour the cell"):
            balanced.BALANCED.assign(work)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A runner for `bwplan` with the example installed as docs/plugins.md says."""
    return runner(environment(install(EXAMPLE, tmp_path_factory.mktemp("example"))))


@pytest.mark.slow
def test_the_installed_example_is_listed_with_its_declarations(installed):
    listed = installed("planners", "--json")
    assert listed.returncode == 0, listed.stderr
    data = json.loads(listed.stdout)
    (ehc,) = [p for p in data["planners"] if p["name"] == "ehc"]
    assert ehc["distribution"] == "bwplan-example" and ehc["error"] is None
    assert (ehc["optimal"], ehc["complete"], ehc["uses_heuristic"]) == (False, True, True)
    (misplaced,) = [h for h in data["heuristics"] if h["name"] == "misplaced"]
    assert misplaced["admissible"] is True and misplaced["distribution"] == "bwplan-example"
    text = installed("planners").stdout
    assert "ehc " in text and "bwplan-example  enforced hill-climbing" in text


@pytest.mark.slow
def test_the_installed_planner_and_heuristic_run_through_bwplan(installed, tmp_path):
    plan_file = tmp_path / "sas_plan"
    problem = PROBLEMS / "experiment.pddl"
    run = installed(
        "run", problem, "--planner", "ehc", "--heuristic", "misplaced", "--json",
        "--plan-file", plan_file,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    found = json.loads(run.stdout)
    assert (found["status"], found["planner"], found["heuristic"]) == ("solved", "ehc", "misplaced")
    assert installed("validate", problem, plan_file).returncode == 0
    unsolvable = installed("run", PROBLEMS / "unsolvable.pddl", "--planner", "ehc")
    assert unsolvable.returncode == 10, unsolvable.stderr
    stopped = installed("run", PROBLEMS / "larger.pddl", "--planner", "ehc", "--max-expansions", 1)
    assert stopped.returncode == 11 and "reached --max-expansions 1" in stopped.stdout
    ipc = installed("run", PROBLEMS / "ipc2000-blocks" / "probBLOCKS-4-0.pddl", "--planner", "ehc")
    assert ipc.returncode == 2
    assert "planner 'ehc' cannot take this problem: domain" in ipc.stderr
    compared = installed(
        "compare", PROBLEMS / "larger.pddl", "--planners", "astar,astar/misplaced,ehc/misplaced",
        "--json",
    )  # fmt: skip
    assert compared.returncode == 0, compared.stderr
    rows = {row["planner"]: row for row in json.loads(compared.stdout)}
    assert rows["astar/misplaced"]["length"] == rows["astar"]["length"]
    assert rows["ehc/misplaced"]["valid"] and not rows["ehc/misplaced"]["optimal"]


@pytest.mark.slow
def test_the_installed_policy_assigns_through_bwplan(installed):
    done = installed("assign", PROBLEMS / "experiment.pddl", "--policy", "balanced", "--json")
    assert done.returncode == 0, done.stderr
    assignment = json.loads(done.stdout)
    assert assignment["policy"] == "balanced"
    assert [step["agent"] for step in assignment["assignment"]] == [
        "robot", "human", "robot", "robot",
    ]  # fmt: skip
    refused = installed(
        "assign", PROBLEMS / "experiment.pddl", "--policy", "balanced",
        "--cell", PROBLEMS.parent / "cells" / "constrained.toml",
    )  # fmt: skip
    assert refused.returncode == 2 and "policy 'balanced' cannot honour the cell" in refused.stderr
