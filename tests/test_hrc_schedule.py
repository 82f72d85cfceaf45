"""The makespan policy against brute force, and the timeline's invariants on random problems."""

import itertools

import pytest

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.hrc.actions import assembly
from blockworld.hrc.assign import Allocation
from blockworld.hrc.cellfile import parse_cell_file
from blockworld.hrc.report import run_policy
from blockworld.hrc.timeline import execute
from blockworld.task.load import load_task

# Durations that make parallel work pay off (with Table II's means the robot is faster at all).
SPLIT = "[human]\nplace = 4.0\nstack = 5.5\n[robot]\nplace = 3.0\nstack = 6.5\n"
POLICIES = ("trial1", "trial2", "human", "robot", "alternate", "fastest", "makespan")


def random_task(write, blocks, places, seed, planner="astar"):
    task = load_task(write(f"r{blocks}-{places}-{seed}.pddl", generate(blocks, places, seed)))
    return task, solve(task, planner, "paper").plan  # the sizes below were chosen with eq. 7


def valid_order(work, order) -> bool:
    """Replay with the MOVE preconditions on the raw S(x) entries; the goal must hold at the end."""
    world, entries = work.world, list(work.world.decode(work.task.initial))
    for i in order:
        x, y, z = work.actions[i].move
        if entries[y] != x + 1 or entries[x] != 0 or entries[z] != 0 or x == z:
            return False
        entries[y], entries[z] = 0, x + 1
    return work.task.goal.satisfied_by(world, world.encode(entries))


def brute_force_makespan(work) -> int:
    """Least makespan over every valid order and every assignment, each action as early as
    its agent and the earlier actions sharing a location with it allow."""
    touches = [set(a.move) for a in work.actions]
    agents_ok = [
        [a for a in ("human", "robot") if work.refusal(i, a) is None] for i in range(work.n)
    ]
    assignments = [
        agents
        for agents in itertools.product(*agents_ok)
        if sum(a == "human" for a in agents) >= work.min_operator_actions
    ]
    best = None
    for order in itertools.permutations(range(work.n)):
        if not valid_order(work, order):
            continue
        waits = [[j for j in order[:k] if touches[i] & touches[j]] for k, i in enumerate(order)]
        for agents in assignments:
            end, free = {}, {"human": 0, "robot": 0}
            for i, before in zip(order, waits, strict=False):
                ready = max([end[j] for j in before], default=0)
                end[i] = free[agents[i]] = (
                    max(ready, free[agents[i]]) + work.durations[i][agents[i]]
                )
            makespan = max(end.values())
            best = makespan if best is None else min(best, makespan)
    return best


# Plans of 3 to 6 moves; on the first seven the operator and the robot can work in parallel.
CASES = [
    (4, 5, 0),
    (4, 5, 3),
    (5, 5, 5),
    (5, 5, 9),
    (5, 6, 3),
    (5, 6, 6),
    (5, 6, 9),
    (4, 3, 1),
    (5, 4, 8),
]


@pytest.mark.parametrize("blocks, places, seed", CASES)
def test_makespan_is_optimal_against_brute_force(write, blocks, places, seed):
    task, plan = random_task(write, blocks, places, seed)
    assert 3 <= plan.cost <= 6
    for extra in (
        "",
        "\n[constraints]\nmin_operator_share = 0.5\n",
        'cannot_handle = ["b1", "b3"]\n',
    ):
        cell = parse_cell_file(SPLIT + extra, "split.toml")
        outcome = run_policy(task, plan, "makespan", cell)
        assert outcome.assignment.status == "optimal"
        assert outcome.timeline.makespan == brute_force_makespan(assembly(task, plan, cell))


def test_makespan_beats_or_equals_every_sequential_policy(write):
    task, plan = random_task(write, 5, 5, 9)
    cell = parse_cell_file(SPLIT, "split.toml")
    results = {name: run_policy(task, plan, name, cell).timeline for name in POLICIES}
    best_sequential = min(results[name].total for name in POLICIES if name != "makespan")
    assert results["fastest"].total == best_sequential
    assert results["makespan"].makespan < best_sequential  # parallel work pays off here


def test_twelve_moves_are_solved_to_optimality(write):
    task, plan = random_task(write, 10, 6, 2, "gbfs")  # a quick plan, not an optimal one
    assert plan.cost >= 12
    outcome = run_policy(task, plan, "makespan", parse_cell_file(SPLIT, "split.toml"))
    assert outcome.assignment.status == "optimal"
    assert outcome.timeline.makespan < outcome.timeline.total


@pytest.mark.parametrize("seed", range(5))
def test_timeline_invariants_hold_for_every_policy(write, seed):
    task, plan = random_task(write, 6, 4, 100 + seed)
    reach = 'cannot_reach = ["p2"]\n'
    for cell_text in (SPLIT, SPLIT.replace("stack = 5.5\n", "stack = 5.5\n" + reach)):
        cell = parse_cell_file(cell_text, "cell.toml")
        for name in POLICIES:
            try:
                outcome = run_policy(task, plan, name, cell)  # execute(...).check() inside
            except Exception as err:
                assert "cannot reach p2" in str(err)
                continue
            entries = outcome.timeline.entries
            assert sorted(e.index for e in entries) == list(range(plan.cost))
            if reach in cell_text:
                p2 = task.world.index("p2")
                assert not any(e.agent == "human" and p2 in e.towers for e in entries)


def test_the_timeline_reports_broken_schedules(write):
    task, plan = random_task(write, 4, 3, 2)
    work = assembly(task, plan, parse_cell_file(SPLIT, "split.toml"))
    n = work.n
    together = Allocation("bad", (True,) * n, (0,) * n)
    violations = " ".join(execute(work, together).violations)
    assert "the human does two things at once" in violations
    assert "which it depends on, has ended" in violations
    backwards = Allocation("bad", (True,) * n, tuple(range(n * 10000, 0, -10000)))
    violations = execute(work, backwards).violations
    assert any("cannot run" in v for v in violations) and any(
        "not a valid plan" in v for v in violations
    )
