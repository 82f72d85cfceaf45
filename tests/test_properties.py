"""Property tests. Reading: random token streams and random edits of the files in problems/
read cleanly or fail with an InputError, never another exception (scripts/fuzz.py runs the
same with many more examples). Planning: on random problems every plan returned validates,
the optimal planners agree on the length, and on problems that cannot be solved every
complete planner says so. Planners are found through the registry; families (up:, run by
external engines) are left to the cross-check tests."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aids.pddl_fuzz import mutated_files, read_clean, tokens
from blockworld.api import solve
from blockworld.bench.generate import generate, problem_text
from blockworld.pddl.syntax import parse_pddl
from blockworld.registry.entries import PLANNERS
from blockworld.search import Limits
from blockworld.task.ground import builtin_domain, ground
from blockworld.task.plan import validate_task

READING = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PLANNING = settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
LIMITS = Limits(timeout=30)

PLANNER_NAMES = [name for name in PLANNERS.names() if ":" not in name]
COMPLETE = [name for name in PLANNER_NAMES if PLANNERS.get(name).complete]
OPTIMAL = [name for name in PLANNER_NAMES if PLANNERS.get(name).optimal]


@READING
@given(tokens)
def test_random_token_streams_read_cleanly_or_fail_cleanly(text):
    read_clean(text)


@READING
@given(mutated_files())
def test_random_edits_of_valid_files_read_cleanly_or_fail_cleanly(text):
    read_clean(text)


def _task(text):
    return ground(builtin_domain(), parse_pddl(text, "random.pddl"), warnings=[])


def _plan_length(task, name):
    result = solve(task, name, "paper", LIMITS)
    assert result.status in ("solved", "unsolvable"), (name, result.status)
    if result.status == "solved":
        verdict = validate_task(task, result.plan)
        assert verdict.valid, (name, verdict.message)
    return result.length


@PLANNING
@given(st.integers(1, 4), st.integers(1, 3), st.integers(0, 10**6), st.booleans())
def test_plans_validate_and_optimal_planners_agree(blocks, places, seed, partial):
    task = _task(generate(blocks, places, seed, partial))
    lengths = {name: _plan_length(task, name) for name in PLANNER_NAMES}
    optimal = {lengths[name] for name in OPTIMAL}
    assert len(optimal) == 1, lengths
    (best,) = optimal
    for name in COMPLETE:  # complete: finds a plan exactly when there is one
        assert (lengths[name] is None) == (best is None), (name, lengths)
        if best is not None:
            assert lengths[name] >= best, (name, lengths)


@st.composite
def unsolvable_problems(draw):
    """One place: no block can ever be put down, so a tower cannot change its order. Or two
    places, a tower of two on the first and a block on the second that must go under them."""
    if draw(st.booleans()):
        blocks = [f"b{i}" for i in range(1, draw(st.integers(2, 5)) + 1)]
        order = draw(st.permutations(blocks))
        goal = draw(st.permutations(blocks).filter(lambda g: g != order))
        below = ["p1", *goal[:-1]]
        facts = [f"(above {lower} {block})" for lower, block in zip(below, goal, strict=False)]
        return problem_text("one-place", [list(order)], facts, blocks, ["p1"])
    first, second, third = draw(st.permutations(["b1", "b2", "b3"]))
    return problem_text(
        "two-places",
        [[first, second], [third]],
        [f"(above p1 {third})", f"(above {third} {second})"],
        ["b1", "b2", "b3"],
        ["p1", "p2"],
    )


@PLANNING
@given(unsolvable_problems())
def test_unsolvable_problems_are_reported_unsolvable_by_every_complete_planner(text):
    task = _task(text)
    for name in COMPLETE:
        result = solve(task, name, "paper", LIMITS)
        assert (result.status, result.plan) == ("unsolvable", None), (name, result.status)


def test_the_registry_offers_planners_to_test():
    # Guards the properties above against an empty or broken registry.
    assert {"astar", "bfs", "ucs", "idastar"} <= set(OPTIMAL) and set(OPTIMAL) <= set(COMPLETE)
