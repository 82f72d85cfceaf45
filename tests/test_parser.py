"""The lark parser and the semantic checker: models built, errors at their exact positions."""

import pytest
from conftest import DOMAIN, PROBLEMS

from blockworld.errors import ParseError, SemanticError
from blockworld.pddl.check import check_domain, check_problem
from blockworld.pddl.model import And, Atom, Equals, Not
from blockworld.pddl.syntax import parse_pddl, parse_plan
from blockworld.task.ground import builtin_domain, builtin_domain_text


def test_shipped_domain_is_the_repository_domain():
    assert builtin_domain_text() == DOMAIN.read_text()


def test_domain_model():
    domain = builtin_domain()
    assert domain.name == "blockworld"
    assert [r.name for r in domain.requirements] == [
        ":strips",
        ":typing",
        ":equality",
        ":negative-preconditions",
    ]
    assert {(t.name, t.type) for t in domain.types} == {
        ("location", "object"),
        ("colour", "object"),
        ("block", "location"),
        ("place", "location"),
    }
    (move,) = domain.actions
    assert [(p.name, p.type) for p in move.parameters] == [
        ("?x", "block"),
        ("?y", "location"),
        ("?z", "location"),
    ]
    assert move.precondition == And(
        (
            Atom("free", ("?x",)),
            Atom("free", ("?z",)),
            Atom("above", ("?y", "?x")),
            Not(Equals("?x", "?z")),
        )
    )
    assert move.effect.parts[0] == Atom("above", ("?z", "?x"))


def test_keywords_and_names_are_case_insensitive():
    upper = builtin_domain_text().upper().replace("(DOMAIN BLOCKWORLD)", "(domain BlockWorld)")
    assert parse_pddl(upper) == builtin_domain()


def test_comments_and_positions():
    problem = parse_pddl((PROBLEMS / "paper-example.pddl").read_text(), "ex.pddl")
    first = problem.init[0]
    assert str(first) == "(above p1 b1)"
    assert (first.pos.line, first.pos.column) == (10, 11)


def test_plan_file_grammar():
    steps = parse_plan("(move b3 b2 p2)\n(MOVE B1 P1 B3)\n; cost = 2 (unit cost)\n")
    assert [str(s) for s in steps] == ["(move b3 b2 p2)", "(move b1 p1 b3)"]


@pytest.mark.parametrize(
    "text, line, column, message",
    [
        ("(define (domain d)\n  (:predicates (p ?x)\n", 2, 22, "unexpected end of file"),
        ("(define (domain d) (:requirements :strips)) )", 1, 45, "unexpected ')'"),
        ("(define (domain d)\n  (:predicate (p))\n)", 2, 4, "unexpected ':predicate'"),
        ("(define (domain d) (:types - t))", 1, 28, "'- t' follows no name"),
        ("(define (problem p) (:domain d) (:init (free a)))", 1, 18, "no (:goal"),
        ("(define (domain d) (:types a # b))", 1, 30, "unexpected character '#'"),
    ],
)
def test_syntax_errors_at_their_position(text, line, column, message):
    with pytest.raises(ParseError) as caught:
        parse_pddl(text, "bad.pddl")
    err = caught.value
    assert (err.source, err.line, err.column) == ("bad.pddl", line, column)
    assert message in err.message
    assert str(err).startswith(f"bad.pddl:{line}:{column}: ")
    assert err.context.splitlines()[-1] == " " * (column - 1) + "^"


PROBLEM = """(define (problem p) (:domain blockworld)
  (:objects b1 b2 - block p1 - place)
  (:init (above p1 b1) (above b1 b2) (free b2))
  (:goal (and (above p1 b2))))"""


@pytest.mark.parametrize(
    "old, new, line, column, message",
    [
        (
            "(above b1 b2) (free b2)",
            "(above b1 b2) (free b3)",
            3,
            44,
            "undeclared object or constant 'b3'",
        ),
        ("(free b2))", "(clear b2))", 3, 39, "undeclared predicate 'clear'"),
        ("(above b1 b2) (free", "(above b1) (free", 3, 25, "takes 2 argument(s), 1 given"),
        ("(above p1 b1) (above", "(above b1 p1) (above", 3, 20, "'p1' is of type 'place'"),
        ("b1 b2 - block", "b1 b1 - block", 2, 16, "object 'b1' is declared twice"),
        ("p1 - place", "p1 - table", 2, 27, "undeclared type 'table'"),
        ("(:domain blockworld)", "(:domain blocks)", 1, 30, "problem is for domain 'blocks'"),
        (
            "(:goal (and (above p1 b2)))",
            "(:goal (and (above p1 b2) (above p1 b9)))",
            4,
            39,
            "undeclared object or constant 'b9'",
        ),
    ],
)
def test_semantic_errors_at_their_position(old, new, line, column, message):
    assert old in PROBLEM
    problem = parse_pddl(PROBLEM.replace(old, new), "p.pddl")
    with pytest.raises(SemanticError) as caught:
        check_problem(problem, builtin_domain())
    err = caught.value
    assert message in err.message
    assert (err.line, err.column) == (line, column)


def test_requirement_used_but_not_declared_warns_or_fails_with_strict():
    domain = parse_pddl(builtin_domain_text().replace(" :negative-preconditions", ""), "d.pddl")
    warnings = []
    check_domain(domain, warnings=warnings)
    (warning,) = warnings
    assert "needs requirement :negative-preconditions" in warning.message
    assert (warning.line, warning.column) == (14, 59)
    with pytest.raises(SemanticError) as caught:
        check_domain(domain, strict=True)
    assert "needs requirement :negative-preconditions" in caught.value.message
    assert (caught.value.line, caught.value.column) == (14, 59)


def test_unknown_requirement():
    text = builtin_domain_text().replace(":strips", ":stripes")
    with pytest.raises(SemanticError, match="unknown requirement ':stripes'"):
        check_domain(parse_pddl(text, "d.pddl"))


def test_undeclared_variable_in_action():
    text = builtin_domain_text().replace("(free ?y) (not", "(free ?w) (not")
    with pytest.raises(SemanticError) as caught:
        check_domain(parse_pddl(text, "d.pddl"))
    assert "undeclared variable '?w'" in caught.value.message
    assert caught.value.line == 15
