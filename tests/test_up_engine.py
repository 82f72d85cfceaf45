"""The unified-planning engine `bwplan` (plugins/bwplan-up): problems read by
unified-planning's own PDDL reader, solved through `OneshotPlanner(name="bwplan")`, every
plan checked by unified-planning's validator, lengths against independent optima (the
IPC-2000 table, bwplan's own A*, Fast Downward)."""

import itertools
import random
import re
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import PROBLEMS, ROOT
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.environment import Environment
from unified_planning.exceptions import UPUnsupportedProblemTypeError
from unified_planning.io import PDDLReader
from unified_planning.shortcuts import OneshotPlanner, PlanValidator, get_environment

import blockworld as bw
import bwplan_up  # noqa: F401  (adds the engine to the factory)
from blockworld.bench.generate import generate
from bwplan_up.engine import BwplanEngine

IPC = PROBLEMS / "ipc2000-blocks"
FIXTURES = ROOT / "tests" / "pddl_fixtures"
MOVE_DOMAIN = ROOT / "blockworld" / "data" / "blockworld.pddl"


def optimal_lengths() -> dict[str, int]:
    cells = re.findall(r"\|\s*(\d+-\d+)\s*\|\s*(\d+)\s*(?=\|)", (IPC / "OPTIMAL.md").read_text())
    return {name: int(length) for name, length in cells}


OPTIMAL = optimal_lengths()
get_environment().credits_stream = None  # Fast Downward's credits would fill the output


def read(domain, problem):
    """A problem as unified-planning reads it (paths or PDDL text)."""
    if isinstance(domain, Path):
        return PDDLReader().parse_problem(str(domain), str(problem))
    return PDDLReader().parse_problem_string(domain, problem)


def solve(problem, name="bwplan", timeout=None):
    with OneshotPlanner(name=name) as planner:
        return planner.solve(problem, timeout=timeout)


def assert_valid(problem, plan):
    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        verdict = validator.validate(problem, plan)
    assert verdict.status.name == "VALID", verdict


def test_the_ipc_instances_are_the_shared_ones():
    assert len(OPTIMAL) == 35 == len(list(IPC.glob("probBLOCKS-*.pddl")))


@pytest.mark.parametrize("name", sorted(OPTIMAL, key=lambda k: tuple(map(int, k.split("-")))))
def test_ipc2000_instances_are_solved_optimally(name):
    problem = read(IPC / "domain.pddl", IPC / f"probBLOCKS-{name}.pddl")
    assert BwplanEngine.supports(problem)
    result = solve(problem)
    assert result.status == Status.SOLVED_OPTIMALLY
    assert len(result.plan.actions) == OPTIMAL[name]
    assert {a.action.name for a in result.plan.actions} <= {
        "pick-up",
        "put-down",
        "stack",
        "unstack",
    }
    assert_valid(problem, result.plan)


PROBLEM_FILES = [p for p in sorted(PROBLEMS.glob("*.pddl"))]


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.name)
def test_project_problems_match_bwplan_run(path):
    task = bw.load(path)
    reference = bw.solve(task)
    problem = read(MOVE_DOMAIN, path)
    result = solve(problem)
    if reference.status == "unsolvable":
        assert result.status == Status.UNSOLVABLE_PROVEN and result.plan is None
        return
    assert result.status == Status.SOLVED_OPTIMALLY
    assert len(result.plan.actions) == reference.length
    assert_valid(problem, result.plan)


def generated(blocks, places, seed, partial):
    """What `bwplan generate` writes for these arguments."""
    return generate(blocks, places, seed, partial)


# The same world with every name changed, above's arguments swapped, MOVE's parameters
# reordered, and the inequality written the other way round.
RENAMED_MOVE_DOMAIN = """(define (domain stacking)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types spot hue - object cube site - spot)
  (:predicates (open ?s - spot) (rests ?c - cube ?s - spot) (tint ?c - cube ?h - hue))
  (:action shift :parameters (?to - spot ?c - cube ?from - spot)
    :precondition (and (rests ?c ?from) (open ?to) (not (= ?to ?c)) (open ?c))
    :effect (and (not (open ?to)) (not (rests ?c ?from)) (rests ?c ?to) (open ?from))))"""


def renamed(text):
    text = re.sub(r"\(above ([^\s()]+) ([^\s()]+)\)", r"(rests \2 \1)", text)
    text = re.sub(r"\(has-colour ([^\s()]+) ([^\s()]+)\)", r"(tint \1 \2)", text)
    return (
        text.replace("(free ", "(open ")
        .replace("- block", "- cube")
        .replace("- place", "- site")
        .replace("- colour", "- hue")
        .replace("(:domain blockworld)", "(:domain stacking)")
    )


@pytest.mark.parametrize("seed", range(8))
def test_random_problems_with_places_match_bwplan_run(seed, write):
    blocks, places, partial = 4 + seed % 4, 3 + seed % 3, seed % 2 == 1
    text = generated(blocks, places, seed, partial)
    reference = bw.solve(bw.load(write("random.pddl", text)))
    for problem in (read(MOVE_DOMAIN.read_text(), text), read(RENAMED_MOVE_DOMAIN, renamed(text))):
        assert BwplanEngine.supports(problem)
        result = solve(problem)
        if reference.status == "unsolvable":
            assert result.status == Status.UNSOLVABLE_PROVEN
            continue
        assert result.status == Status.SOLVED_OPTIMALLY
        assert len(result.plan.actions) == reference.length
        assert_valid(problem, result.plan)


# The four-operator world with every name changed, on's arguments as (below, top), stack's
# and unstack's parameters swapped, a type, and the inequality some versions carry.
RENAMED_HAND_DOMAIN = """(define (domain gripping)
  (:requirements :strips :typing :equality)
  (:types brick)
  (:predicates (carries ?b - brick) (under ?low - brick ?high - brick) (free-hand)
               (top ?b - brick) (floor ?b - brick))
  (:action drop :parameters (?b - brick) :precondition (carries ?b)
    :effect (and (not (carries ?b)) (top ?b) (free-hand) (floor ?b)))
  (:action unpile :parameters (?low - brick ?b - brick)
    :precondition (and (under ?low ?b) (top ?b) (free-hand) (not (= ?b ?low)))
    :effect (and (carries ?b) (top ?low) (not (top ?b)) (not (free-hand)) (not (under ?low ?b))))
  (:action lift :parameters (?b - brick)
    :precondition (and (top ?b) (floor ?b) (free-hand))
    :effect (and (not (floor ?b)) (not (top ?b)) (not (free-hand)) (carries ?b)))
  (:action pile :parameters (?low - brick ?b - brick) :precondition (and (carries ?b) (top ?low))
    :effect (and (not (carries ?b)) (not (top ?low)) (top ?b) (free-hand) (under ?low ?b))))"""


def hand_problem(rng, n):
    """A random four-operator problem, renamed domain, with a random partial goal of on,
    ontable, clear, handempty and sometimes holding facts."""
    blocks = [f"k{i}" for i in range(n)]
    towers = [[] for _ in range(n)]
    for block in rng.sample(blocks, n):
        towers[rng.randrange(n)].append(block)
    init = ["(free-hand)"]
    for tower in filter(None, towers):
        init += [f"(floor {tower[0]})", f"(top {tower[-1]})"]
        init += [f"(under {low} {high})" for low, high in itertools.pairwise(tower)]
    goal_towers = [[] for _ in range(n)]
    for block in rng.sample(blocks, n):
        goal_towers[rng.randrange(n)].append(block)
    facts = []
    for tower in filter(None, goal_towers):
        facts += [f"(floor {tower[0]})", f"(top {tower[-1]})"]
        facts += [f"(under {low} {high})" for low, high in itertools.pairwise(tower)]
    goal = rng.sample(facts, rng.randint(1, min(4, len(facts))))
    if rng.random() < 0.25:
        goal.append("(free-hand)")
    elif rng.random() < 0.2:
        goal = [f for f in goal if "k0" not in f] + ["(carries k0)"]
    return (
        f"(define (problem g) (:domain gripping) (:objects {' '.join(blocks)} - brick)"
        f" (:init {' '.join(init)}) (:goal (and {' '.join(goal)})))"
    )


@pytest.mark.crosscheck
@pytest.mark.parametrize("seed", range(12))
def test_four_operator_partial_goals_match_fast_downward(seed):
    """Partial goals with clear, ontable, handempty and holding facts: a plan may end with
    a block in the hand, one step short of twice the moves; Fast Downward's optimum is the
    independent reference."""
    problem = read(RENAMED_HAND_DOMAIN, hand_problem(random.Random(seed), 3 + seed % 3))
    assert BwplanEngine.supports(problem)
    result, reference = solve(problem), solve(problem, "fast-downward-opt")
    if reference.status == Status.UNSOLVABLE_PROVEN:
        assert result.status == Status.UNSOLVABLE_PROVEN
        return
    # Fast Downward's optimal configuration reports a plan found with no search (the goal
    # holds at the start) as satisficing; its lengths are optimal either way.
    assert reference.status in (Status.SOLVED_OPTIMALLY, Status.SOLVED_SATISFICING)
    assert result.status == Status.SOLVED_OPTIMALLY
    assert len(result.plan.actions) == len(reference.plan.actions)
    assert_valid(problem, result.plan)


HAND_TEXT = (IPC / "domain.pddl").read_text()


def small_hand(goal, init="(clear a) (on a b) (ontable b) (clear c) (ontable c) (handempty)"):
    return read(
        HAND_TEXT,
        f"(define (problem t) (:domain BLOCKS) (:objects a b c) "
        f"(:init {init}) (:goal (and {goal})))",
    )


@pytest.mark.parametrize(
    "goal, length",
    [
        ("(clear b)", 1),  # unstack a, and keep it
        ("(clear b) (handempty)", 2),  # unstack a, put it down
        ("(holding b)", 3),  # a off b, then pick b up
        ("(ontable a)", 2),
        ("(on b c) (ontable a)", 4),
        ("(on a c) (on c b)", 6),
        ("(holding a) (handempty)", None),  # one hand cannot do both
        ("(on a b) (on c b)", None),
    ],
)
def test_four_operator_goal_kinds(goal, length):
    problem = small_hand(goal)
    result = solve(problem)
    if length is None:
        assert result.status == Status.UNSOLVABLE_PROVEN
        return
    assert result.status == Status.SOLVED_OPTIMALLY and len(result.plan.actions) == length
    assert_valid(problem, result.plan)


@pytest.mark.parametrize(
    "init, message",
    [
        ("(clear a) (on a b) (ontable b) (clear c) (ontable c)", "hand is not empty"),
        ("(holding c) (clear a) (on a b) (ontable b)", "hand is not empty"),
        ("(clear a) (on a b) (clear c) (ontable c) (handempty)", "block b stands on nothing"),
        ("(clear a) (on a b) (ontable b) (ontable c) (handempty)", r"clear\(c\) is false"),
    ],
)
def test_states_that_are_not_physical_are_refused(init, message):
    problem = small_hand("(on b c)", init)
    assert not BwplanEngine.supports(problem)
    with pytest.raises(UPUnsupportedProblemTypeError, match=message):
        solve(problem)


def test_missing_free_facts_are_refused_not_derived():
    """unified-planning reads a fluent not given as false; bwplan does not guess otherwise."""
    text = (PROBLEMS / "paper-example.pddl").read_text()
    problem = read(MOVE_DOMAIN.read_text(), re.sub(r"\(free \w+\)", "", text))
    with pytest.raises(UPUnsupportedProblemTypeError, match=r"free\(\w+\) is false, but nothing"):
        solve(problem)


def logistics():
    """IPC-2000 Logistics; the competition's domain declares `(in ?obj ?obj)`, which
    unified-planning's reader misreads, so it is read as the bridge gives it."""
    text = (FIXTURES / "logistics-domain.pddl").read_text()
    return read(
        text.replace("(in ?obj ?obj)", "(in ?obj ?in)"),
        (FIXTURES / "logistics-problem.pddl").read_text(),
    )


@pytest.mark.crosscheck
def test_logistics_is_not_supported_and_the_factory_choice_is_unchanged():
    problem = logistics()
    assert BwplanEngine.supports(problem.kind)  # a kind cannot tell it from a blocks world
    assert not BwplanEngine.supports(problem)
    assert "actions" in BwplanEngine.why_not(problem)
    with pytest.raises(UPUnsupportedProblemTypeError, match="bwplan cannot take problem"):
        solve(problem)
    factory = get_environment().factory
    assert factory.preference_list.index("bwplan") > factory.preference_list.index("fast-downward")
    without = Environment().factory  # a factory bwplan was never added to
    with (
        factory.OneshotPlanner(problem_kind=problem.kind) as chosen,
        without.OneshotPlanner(problem_kind=problem.kind) as reference,
    ):
        assert chosen.name == reference.name != "bwplan"
    with factory.OneshotPlanner(problem_kind=problem.kind) as chosen:
        result = chosen.solve(problem)
    assert result.status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY)


def test_timeout_ends_with_timeout_status():
    text = generated(60, 8, 3, False)
    problem = read(MOVE_DOMAIN.read_text(), text)
    result = solve(problem, timeout=0.05)
    assert result.status == Status.TIMEOUT and result.plan is None


@pytest.mark.slow
def test_importing_the_plugin_first_registers_the_engine_when_unified_planning_comes():
    """This module imports unified-planning first (the engine is added at once); the
    other order, in a fresh process: the engine is added once unified-planning is imported."""
    assert get_environment().factory.engines.count("bwplan") == 1
    code = (
        "import bwplan_up, sys; assert 'unified_planning' not in sys.modules; "
        "from unified_planning.shortcuts import get_environment; "
        "print(get_environment().factory.engines.count('bwplan'))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.stdout.strip() == "1", out.stderr


def python_blocks(path):
    return re.findall(r"^```python\n(.*?)^```", path.read_text(), re.S | re.M)


@pytest.mark.slow
def test_the_docs_page_example_runs_and_prints_what_it_says():
    """docs/unified-planning.md: each ```python block runs from the repository root in a
    fresh process (bwplan_up imported before unified-planning, as written), and every
    `print(...)  # shown` line prints what its comment shows."""
    blocks = python_blocks(ROOT / "docs" / "unified-planning.md")
    assert blocks
    for code in blocks:
        shown = [m.group(1) for m in re.finditer(r"^\s*print\(.*\)\s+#\s(.*)$", code, re.M)]
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300
        )
        assert out.returncode == 0, out.stderr
        assert out.stdout.splitlines() == shown
