"""The unified-planning bridge (plugins/bwplan-up): members, conversion, grounding, other
domains."""

import pytest
from conftest import PROBLEMS

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.errors import UsageError
from blockworld.registry.entries import PLANNERS
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.task.plan import validate_task
from blockworld.task.unified import domain_text
from bwplan_up.convert import engine_counts

pytestmark = pytest.mark.crosscheck

# The 4-operator blocks world (a hand and a table): not the blockworld shape.
HAND_DOMAIN = """(define (domain hand-blocks) (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))"""
HAND_PROBLEM = """(define (problem swap) (:domain hand-blocks) (:objects a b c)
  (:init (clear c) (on c b) (on b a) (ontable a) (handempty))
  (:goal (and (on a b) (on b c))))"""


def test_members_are_the_installed_oneshot_engines():
    names = PLANNERS.names()
    assert {"up:fast-downward", "up:fast-downward-opt"} <= set(names)
    assert not any("[" in name for name in names)  # meta-engines are left out
    optimal, satisficing = PLANNERS.get("up:fast-downward-opt"), PLANNERS.get("up:fast-downward")
    assert (optimal.optimal, optimal.complete, optimal.uses_heuristic) == (True, True, False)
    assert (satisficing.optimal, satisficing.complete) == (False, False)


def test_derived_free_facts_are_given_to_the_engine(write):
    text = (PROBLEMS / "paper-example.pddl").read_text()
    task = load_task(write("p.pddl", text.replace("(free b1) (free b3) (free p2) (free p4)", "")))
    result = solve(task, "up:fast-downward-opt")
    assert result.status == "solved" and result.length == 2
    assert validate_task(task, result.plan).valid


def test_other_domains_go_to_the_engine_and_not_to_vector_planners(write):
    write("domain.pddl", HAND_DOMAIN)
    task = load_task(write("swap.pddl", HAND_PROBLEM))
    with pytest.raises(UsageError, match="not the blockworld shape"):
        solve(task, "astar")
    result = solve(task, "up:fast-downward-opt")
    assert result.status == "solved" and result.length == 6
    assert result.plan.steps[0].action == "unstack"
    assert validate_task(task, result.plan).valid


class _NoEquality:
    """An engine class that claims neither equality nor negative preconditions."""

    @staticmethod
    def supports(kind):
        return not (kind.has_equalities() or kind.has_negative_conditions())


class _NothingSupported:
    @staticmethod
    def supports(kind):
        return False


def test_engines_lacking_equality_get_the_problem_grounded(monkeypatch):
    task = load_task(PROBLEMS / "partial-goal.pddl")
    planner = PLANNERS.get("up:fast-downward-opt")
    monkeypatch.setattr(planner, "_engine_class", _NoEquality)
    assert planner.supports(task) is None
    problem, compiled = planner.prepare(task)
    assert compiled and not problem.kind.has_equalities()
    result = planner.solve(task)
    assert result.status == "solved" and len(result.plan.steps) == 3
    assert {step.action for step in result.plan.steps} == {
        "move"
    }  # mapped back to the lifted action
    assert validate_task(task, result.plan).valid


def test_unsupported_problems_are_reported_before_solving(monkeypatch):
    task = load_task(PROBLEMS / "paper-example.pddl")
    planner = PLANNERS.get("up:fast-downward")
    monkeypatch.setattr(planner, "_engine_class", _NothingSupported)
    assert "does not support its features even after grounding" in planner.supports(task)
    with pytest.raises(UsageError, match="cannot take this problem"):
        planner.solve(task)


def test_limits_the_engine_cannot_honour_are_usage_errors():
    task = load_task(PROBLEMS / "paper-example.pddl")
    with pytest.raises(UsageError, match="takes --timeout"):
        solve(task, "up:fast-downward-opt", limits=Limits(max_expansions=5))


def test_statistics_come_from_the_engine_log():
    log = (
        "[t=0.01s, 11404 KB] Expanded until last jump: 0 state(s).\n"
        "[t=0.02s, 11404 KB] Expanded 6 state(s).\n[t=0.02s, 11404 KB] Generated 89 state(s).\n"
    )
    assert engine_counts(log) == {"expanded": 6, "generated": 89}
    assert engine_counts("solution found") == {"expanded": None, "generated": None}


def test_engine_timeout_maps_to_timeout(write):
    # 22 blocks: far beyond what Fast Downward's optimal configuration solves in a second.
    task = load_task(write("hard.pddl", generate(22, 6, seed=3)))
    result = solve(task, "up:fast-downward-opt", limits=Limits(timeout=1))
    assert (result.status, result.plan, result.reason) == ("timeout", None, "reached --timeout 1 s")


def test_files_unified_planning_cannot_read_are_unsupported_not_a_crash():
    fixtures = PROBLEMS.parent / "tests" / "pddl_fixtures"
    task = load_task(fixtures / "adl-problem.pddl", fixtures / "adl-domain.pddl")
    with pytest.raises(UsageError, match="unified-planning cannot read it"):
        solve(task, "up:fast-downward")


def test_the_plugin_brings_an_optimal_and_a_satisficing_engine():
    from importlib import metadata

    requires = metadata.requires("bwplan-up") or []
    assert any(r.startswith("up-fast-downward") for r in requires)
    names = PLANNERS.names()
    assert {"up:fast-downward-opt", "up:fast-downward"} <= set(names)
    assert (
        PLANNERS.get("up:fast-downward-opt").optimal
        and not PLANNERS.get("up:fast-downward").optimal
    )


def test_with_no_engine_installed_the_listing_and_the_error_name_the_package(monkeypatch):
    from blockworld.api import list_planners
    from bwplan_up import FAMILY

    monkeypatch.setattr(type(FAMILY), "members", lambda self: [])
    up = [listing for listing in list_planners() if listing.name.startswith("up:")]
    assert len(up) == 1 and "pip install up-fast-downward" in up[0].description
    with pytest.raises(UsageError, match="pip install up-fast-downward"):
        PLANNERS.get("up:fast-downward-opt")


def test_repeated_predicate_parameter_names_reach_the_engine_as_distinct_names():
    # unified-planning's reader keeps one parameter per name and would read (in ?obj ?obj),
    # IPC-2000 Logistics' declaration, as unary; the bridge renames the second one.
    fixtures = PROBLEMS.parent / "tests" / "pddl_fixtures"
    task = load_task(fixtures / "logistics-problem.pddl", fixtures / "logistics-domain.pddl")
    assert [w.message for w in task.warnings] == [
        "parameter '?obj' of predicate 'in' is declared twice"
    ]
    assert "(in ?obj ?obj-2)" in domain_text(task)
    result = solve(task, "up:fast-downward-opt", limits=Limits(timeout=60))
    assert result.status == "solved" and len(result.plan.steps) == 10
    assert validate_task(task, result.plan).valid
