"""The reader on real-world PDDL: ADL, derived predicates, action costs, any letter case;
undeclared requirements (warnings, or errors with --strict); semantic checks of the new
constructs; the validator on them."""

from pathlib import Path

import pytest
from conftest import run_cli

from blockworld.errors import SemanticError
from blockworld.pddl.check import check_domain, check_problem
from blockworld.pddl.model import (
    And,
    Atom,
    Derived,
    Exists,
    Forall,
    Function,
    FunctionTerm,
    Imply,
    Increase,
    Metric,
    Not,
    NumericFact,
    Or,
    When,
)
from blockworld.pddl.syntax import parse_pddl, parse_plan, read_text
from blockworld.task.plan import Plan, validate

FIXTURES = Path(__file__).parent / "pddl_fixtures"
IPC2000 = Path(__file__).resolve().parent.parent / "problems" / "ipc2000-blocks"


def load(name: str):
    return parse_pddl(read_text(FIXTURES / name), name)


def checked(stem: str):
    domain, problem = load(f"{stem}-domain.pddl"), load(f"{stem}-problem.pddl")
    warnings = []
    check_problem(problem, domain, check_domain(domain, True, warnings), True, warnings)
    assert warnings == []
    return domain, problem


def test_adl_constructs():
    domain, problem = checked("adl")
    assert {(t.name, t.type) for t in domain.types} == {
        ("object", "object"),
        ("portable", "object"),
        ("place", "object"),
        ("thing", "(either portable place)"),
    }
    assert [(c.name, c.type) for c in domain.constants] == [("home", "place")]
    (rule,) = domain.derived
    assert isinstance(rule, Derived) and rule.predicate.name == "reachable"
    assert isinstance(rule.formula, Or) and isinstance(rule.formula.parts[1], Exists)
    move = domain.actions[0]
    assert isinstance(move.precondition.parts[2], Imply)
    universal = move.effect.parts[1]
    assert isinstance(universal, Forall) and isinstance(universal.formula, When)
    assert universal.formula.effect == And(
        (Atom("at", ("?p", "?to")), Not(Atom("at", ("?p", "?from"))))
    )
    noop = domain.actions[-1]
    assert (noop.parameters, noop.precondition, noop.effect) == ((), And(()), And(()))
    assert isinstance(problem.goal.parts[2], Forall)


def test_action_costs():
    domain, problem = checked("costs")
    assert domain.functions == (
        Function("road-length", domain.functions[0].parameters),
        Function("total-cost", ()),
    )
    drive, honk = domain.actions
    assert drive.effect.parts[2] == Increase(
        FunctionTerm("total-cost"), FunctionTerm("road-length", ("?a", "?b"))
    )
    assert honk.effect == Increase(FunctionTerm("total-cost"), 1)
    assert problem.numeric_init == (
        NumericFact(FunctionTerm("road-length", ("a", "b")), 7),
        NumericFact(FunctionTerm("road-length", ("b", "c")), 2.5),
        NumericFact(FunctionTerm("total-cost"), 0),
    )
    assert problem.metric == Metric("minimize", FunctionTerm("total-cost"))


def test_upper_and_mixed_case_read_as_lower_case():
    for stem in ("upper-domain", "upper-problem"):
        text = read_text(FIXTURES / f"{stem}.pddl")
        assert parse_pddl(text) == parse_pddl(text.lower())
    domain, problem = checked("upper")
    assert [a.name for a in domain.actions] == ["move", "pick_up"]
    assert [o.name for o in problem.objects] == ["room_a", "room-b", "ball1", "left"]


def test_ipc2000_blocks_files_read_and_check():
    domain = parse_pddl(read_text(IPC2000 / "domain.pddl"), "domain.pddl")
    types = check_domain(domain, strict=True)
    problems = sorted(IPC2000.glob("probBLOCKS-*.pddl"))
    assert len(problems) >= 30
    for path in problems:
        problem = parse_pddl(read_text(path), str(path))  # (:INIT (CLEAR C) ... (HANDEMPTY))
        check_problem(problem, domain, types, strict=True)
        assert problem.domain_name == "blocks" and problem.init


UNDECLARED = [  # (line, column, requirement) in undeclared-domain.pddl, in file order
    (3, 11, ":typing"),
    (5, 16, ":action-costs"),
    (8, 25, ":negative-preconditions"),
    (8, 38, ":equality"),
    (8, 48, ":disjunctive-preconditions"),
    (9, 19, ":conditional-effects"),
]


def test_undeclared_requirements_warn_once_each_at_first_use():
    warnings = []
    check_domain(load("undeclared-domain.pddl"), warnings=warnings)
    found = [(w.line, w.column, w.message.split("requirement ")[1].split(",")[0]) for w in warnings]
    assert found == UNDECLARED
    assert str(warnings[0]) == (
        "undeclared-domain.pddl:3:11: a type needs requirement :typing, which is not declared"
    )


def test_undeclared_requirement_is_an_error_with_strict():
    with pytest.raises(SemanticError) as caught:
        check_domain(load("undeclared-domain.pddl"), strict=True)
    assert (caught.value.line, caught.value.column) == UNDECLARED[0][:2]


@pytest.mark.slow
def test_cli_warnings_and_strict_errors(tmp_path):
    path = FIXTURES / "undeclared-domain.pddl"
    out = run_cli("fmt", path)
    assert out.returncode == 0
    lines = out.stderr.splitlines()
    assert len(lines) == len(UNDECLARED)
    assert all(line.startswith(f"bwplan: warning: {path}:") for line in lines)
    assert f"{path}:8:38: '=' needs requirement :equality" in lines[3]
    strict = run_cli("fmt", path, "--strict")
    assert strict.returncode == 3 and strict.stdout == ""
    assert strict.stderr.startswith(f"bwplan: error: {path}:3:11: a type needs requirement :typing")
    problem = tmp_path / "problem.pddl"
    problem.write_text(
        "(define (problem p) (:domain undeclared) (:objects a - item)\n"
        "  (:init (q a)) (:goal (not (p a))))"
    )
    run = run_cli("validate", problem, tmp_path / "none", "--domain", path, "--strict")
    assert run.returncode == 3 and f"{path}:3:11:" in run.stderr


BASE = "(define (domain d) (:requirements :adl :action-costs)\n(:predicates (p ?x) (q))\n"


def position(text: str, marker: str) -> tuple[int, int]:
    """Line and column of the last occurrence of marker (an error points at its start)."""
    offset = text.rindex(marker)
    return text.count("\n", 0, offset) + 1, offset - (text.rfind("\n", 0, offset) + 1) + 1


@pytest.mark.parametrize(
    "body, marker, message",
    [
        (
            "(:functions (f ?x))\n(:action a :parameters (?x) :effect (increase (g) 1)))",
            "g)",
            "undeclared function 'g'",
        ),
        (
            "(:functions (f ?x))\n(:action a :parameters (?x) :effect (increase (f) 1)))",
            "f) 1",
            "function 'f' takes 1 argument(s), 0 given",
        ),
        (
            "(:action a :parameters () :precondition (and (forall (?y) (p ?y)) (p ?y))))",
            "?y))))",
            "undeclared variable '?y'",
        ),
        (
            "(:action a :parameters () :effect (forall (?y - thing) (p ?y))))",
            "?y - thing",
            "variable '?y' has undeclared type 'thing'",
        ),
        ("(:derived (r ?x) (p ?x)))", "r ?x", "derived predicate 'r' is not declared"),
        (
            "(:derived (q) (exists (?x) (p ?x)))\n(:action a :parameters () :effect (q)))",
            "q)))",
            "derived predicate 'q' cannot be changed",
        ),
        (
            "(:action a :parameters () :precondition (when (q) (q))))",
            "when",
            "'when' belongs in an effect",
        ),
        ("(:action a :parameters () :effect (or (q) (q))))", "or", "an effect must be"),
        (
            "(:functions (c) - object)\n(:action a :parameters ()))",
            "c)",
            "only numeric functions are supported",
        ),
    ],
)
def test_semantic_errors_of_new_constructs(body, marker, message):
    with pytest.raises(SemanticError) as caught:
        check_domain(parse_pddl(BASE + body, "d.pddl"))
    assert message in caught.value.message
    assert (caught.value.line, caught.value.column) == position(BASE + body, marker)


@pytest.mark.parametrize(
    "init, goal, metric, marker, message",
    [
        ("(= (cost b) 1)", "(q)", "", "b)", "undeclared object or constant 'b'"),
        ("(= (cost a) 1) (= (cost a) 2)", "(q)", "", "= (cost a) 2", "(cost a) is assigned twice"),
        ("", "(exists (?y) (p ?z))", "", "?z", "undeclared variable '?z'"),
        (
            "",
            "(q)",
            "(:metric minimize (total-time))",
            "total-time",
            "undeclared function 'total-time'",
        ),
    ],
)
def test_problem_errors_of_new_constructs(init, goal, metric, marker, message):
    domain = parse_pddl(BASE + "(:functions (cost ?x) (total-cost)))", "d.pddl")
    text = f"(define (problem x) (:domain d) (:objects a)\n(:init {init}) (:goal {goal}) {metric})"
    with pytest.raises(SemanticError) as caught:
        check_problem(parse_pddl(text, "p.pddl"), domain)
    assert message in caught.value.message
    assert (caught.value.line, caught.value.column) == position(text, marker)


def _plan(text: str) -> Plan:
    return Plan(parse_plan(text))


def test_validator_adds_up_action_costs():
    domain, problem = checked("costs")
    verdict = validate(domain, problem, _plan("(drive truck a b) (honk truck) (drive truck b c)"))
    assert verdict.valid and verdict.message.endswith("total-cost 10.5")
    missing = validate(domain, problem, _plan("(drive truck a b) (drive truck b a)"))
    assert not missing.valid and "precondition (road b a) is false" in missing.message


def test_validator_evaluates_adl_and_derived_predicates():
    domain, problem = checked("adl")
    good = validate(
        domain, problem, _plan("(put-in book home) (move-briefcase home office) (take-out book)")
    )
    assert good.valid, good.message
    backwards = validate(domain, problem, _plan("(put-in book home) (move-briefcase office home)"))
    assert backwards.failed_step == 2 and "(reachable office home) is false" in backwards.message
    kept = validate(domain, problem, _plan("(put-in book home) (move-briefcase home office)"))
    assert not kept.valid and "(forall (?p - portable) (not (in ?p)))" in kept.message


@pytest.mark.slow
def test_run_names_the_planners_that_take_other_domains():
    out = run_cli(
        "run", FIXTURES / "upper-problem.pddl", "--domain", FIXTURES / "upper-domain.pddl"
    )
    assert out.returncode == 2
    assert (
        "planner 'astar' cannot take this problem: domain 'gripper-upper' is not the "
        "blockworld shape" in out.stderr
    )
    assert "up:" in out.stderr


def test_type_listed_twice_is_a_subtype_with_a_warning():
    domain = load("types-twice-domain.pddl")
    warnings = []
    types = check_domain(domain, warnings=warnings)
    assert types.is_subtype("area", "surface")
    assert [(w.line, w.column, w.message) for w in warnings] == [
        (5, 17, "type 'area' is declared twice")
    ]
    with pytest.raises(SemanticError, match="type 'area' is declared twice"):
        check_domain(domain, strict=True)
    clash = read_text(FIXTURES / "types-twice-domain.pddl").replace("area - object", "area - crate")
    with pytest.raises(SemanticError, match="declared twice, under 'crate' and 'surface'"):
        check_domain(parse_pddl(clash))


def test_repeated_predicate_parameter_name_is_read_with_a_warning():
    # IPC-2000 Logistics declares (in ?obj ?obj): the names of a declaration bind nothing.
    domain, problem = load("logistics-domain.pddl"), load("logistics-problem.pddl")
    warnings = []
    types = check_domain(domain, warnings=warnings)
    check_problem(problem, domain, types, warnings=warnings)
    assert [str(w) for w in warnings] == [
        "logistics-domain.pddl:8:25: parameter '?obj' of predicate 'in' is declared twice"
    ]
    (inside,) = [p for p in domain.predicates if p.name == "in"]
    assert [p.name for p in inside.parameters] == ["?obj", "?obj"]  # still binary
    with pytest.raises(SemanticError) as caught:
        check_domain(domain, strict=True)
    assert (caught.value.line, caught.value.column, caught.value.message) == (
        8,
        25,
        "parameter '?obj' of predicate 'in' is declared twice",
    )
    steps = (
        "(drive-truck truck1 airport1 office1 city1) (load-truck pkg truck1 office1) "
        "(drive-truck truck1 office1 airport1 city1) (unload-truck pkg truck1 airport1) "
        "(load-airplane pkg plane airport1) (fly-airplane plane airport1 airport2) "
        "(unload-airplane pkg plane airport2) (load-truck pkg truck2 airport2) "
        "(drive-truck truck2 airport2 office2 city2)"
    )
    short = validate(domain, problem, _plan(steps))
    assert not short.valid and "goal" in short.message
    assert validate(domain, problem, _plan(steps + " (unload-truck pkg truck2 office2)")).valid


@pytest.mark.parametrize(
    "declaration, marker",
    [
        ("(:action a :parameters (?x ?x) :effect (q)))", "?x)"),
        ("(:action a :parameters () :effect (forall (?y ?y) (p ?y))))", "?y) (p"),
        ("(:derived (q) (exists (?y ?y) (p ?y))))", "?y) (p"),
    ],
)
def test_repeated_names_that_bind_stay_errors(declaration, marker):
    text = BASE + declaration
    with pytest.raises(SemanticError) as caught:
        check_domain(parse_pddl(text, "d.pddl"))
    assert "is declared twice" in caught.value.message
    assert (caught.value.line, caught.value.column) == position(text, marker)


@pytest.mark.slow
def test_cli_on_a_repeated_predicate_parameter_name(tmp_path):
    domain, problem = FIXTURES / "logistics-domain.pddl", FIXTURES / "logistics-problem.pddl"
    warning = (
        f"bwplan: warning: {domain}:8:25: parameter '?obj' of predicate 'in' is declared twice"
    )
    formatted = run_cli("fmt", domain)
    assert formatted.returncode == 0 and formatted.stderr.splitlines() == [warning]
    assert "    (in ?obj ?obj))" in formatted.stdout
    again = tmp_path / "domain.pddl"
    again.write_text(formatted.stdout)
    assert parse_pddl(read_text(again)) == parse_pddl(read_text(domain))  # positions aside
    strict = run_cli("fmt", domain, "--strict")
    assert strict.returncode == 3 and strict.stdout == ""
    assert strict.stderr.startswith(
        f"bwplan: error: {domain}:8:25: parameter '?obj' of predicate 'in' is declared twice"
    )
    plan = tmp_path / "plan"
    plan.write_text("(drive-truck truck1 airport1 office1 city1)\n")
    invalid = run_cli("validate", problem, plan, "--domain", domain)
    assert invalid.returncode == 10 and invalid.stderr.splitlines()[0] == warning
    assert run_cli("validate", problem, plan, "--domain", domain, "--strict").returncode == 3


@pytest.mark.slow
def test_blockworld_domain_with_a_repeated_predicate_parameter_name_still_runs():
    # The corpus case with --strict is an error; without it the vector planners take it.
    corpus = Path(__file__).parent / "bad_inputs"
    domain = corpus / "domain-repeated-predicate-parameter.pddl"
    out = run_cli("run", corpus / "valid-towers.pddl", "--domain", domain)
    assert out.returncode == 0 and "plan (5 moves" in out.stdout
    assert out.stderr.splitlines() == [
        f"bwplan: warning: {domain}:9:37: parameter '?x' of predicate 'above' is declared twice"
    ]
