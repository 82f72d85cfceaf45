"""Every registered planner and heuristic, found through the registry (new ones join in),
cross-checked by bwplan's own pytest plugin (the `bwplan_crosscheck` fixture, see
blockworld/testing/crosscheck.py): on the problem files and on seeded random problems,
every planner solves each problem or proves it unsolvable, every plan passes bwplan's
validator and unified-planning's, the optimal ones (with an admissible heuristic) agree on
the length and the others are no shorter. Admissible heuristics never exceed the optimum."""

import pytest
from conftest import PROBLEMS

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.registry.entries import HEURISTICS, PLANNERS
from blockworld.task.load import load_task

pytestmark = pytest.mark.crosscheck

PLANNER_NAMES = PLANNERS.names()
# keyed by the heuristic's own name, so an alias (st for deadlocks) is tested once
HEURISTIC_INFOS = {
    entry.loaded.name: entry.loaded for entry in HEURISTICS.load_all() if entry.loaded
}
PROBLEM_FILES = sorted(PROBLEMS.glob("*.pddl"))
# Small enough that IDA* with the blind heuristic stays quick; every third goal is partial.
SIZES = [(4, 3), (5, 3), (4, 4), (3, 3), (3, 2)]
SEEDS = range(36)


def configurations(optimal: bool | None = None) -> list[str]:
    """Every planner with every heuristic it can take, as PLANNER/HEURISTIC labels; with
    `optimal`, only those whose plans are (or are not) optimal."""
    found = []
    for name in PLANNER_NAMES:
        planner = PLANNERS.get(name)
        for heuristic in HEURISTIC_INFOS.values() if planner.uses_heuristic else [None]:
            admissible = heuristic is None or heuristic.admissible
            if optimal is None or (planner.optimal and admissible) == optimal:
                found.append(name if heuristic is None else f"{name}/{heuristic.name}")
    return found


@pytest.fixture(scope="module")
def random_problems(tmp_path_factory):
    """Seeded random problem files with their optimal length (A* with the blind heuristic;
    None when it proves them unsolvable, which complete planners must then prove too)."""
    folder = tmp_path_factory.mktemp("random")
    problems = []
    for seed in SEEDS:
        blocks, places = SIZES[seed % len(SIZES)]
        path = folder / f"random-{seed}.pddl"
        path.write_text(generate(blocks, places, seed, partial=seed % 3 == 0))
        reference = solve(load_task(path), "astar", "blind")
        assert reference.status in ("solved", "unsolvable")
        problems.append((path, reference.length))
    assert sum(length is not None for _, length in problems) >= 30
    return problems


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.name)
def test_every_planner_on_the_problem_files(path, bwplan_crosscheck):
    """Every installed planner with its default heuristic; none may be left out."""
    check = bwplan_crosscheck(path)
    assert [run.label for run in check.runs] == PLANNER_NAMES


@pytest.mark.parametrize("seed", SEEDS)
def test_every_configuration_on_random_problems(seed, random_problems, bwplan_crosscheck):
    path, optimum = random_problems[seed]
    check = bwplan_crosscheck(path, planners=configurations())
    assert check.optimum == optimum


@pytest.mark.parametrize(
    "heuristic", [h for h in HEURISTIC_INFOS.values() if h.admissible], ids=lambda h: h.name
)
def test_admissible_heuristics_never_exceed_the_optimum(heuristic, random_problems):
    """Along an optimal plan, h of every state is at most the moves still to go."""
    for path, optimum in (pair for pair in random_problems if pair[1] is not None):
        task = load_task(path)
        world = task.world
        h = heuristic.make(world, task.goal)
        state = task.initial
        moves = solve(task, "astar", "blind").plan.steps
        for done, step in enumerate(moves):
            assert h(state) <= optimum - done, (task.source, done)
            state = world.apply(state, tuple(world.index(arg) for arg in step.args))
        assert h(state) == 0


def test_the_optimal_set_is_not_empty():
    optimal = {label.partition("/")[0] for label in configurations(optimal=True)}
    assert {"astar", "idastar", "ucs", "bfs", "up:fast-downward-opt"} <= optimal
    assert {"towers", "up:fast-downward"} <= set(configurations(optimal=False))
