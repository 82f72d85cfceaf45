"""Write a model back as canonical PDDL: fixed section order, two-space indentation, lower
case, one declaration or fact a line, formulas on one line when they fit.

Reading what this writes gives an equal model (positions aside): `bwplan fmt` relies on it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from .model import (
    Action,
    And,
    Atom,
    Derived,
    Domain,
    Equals,
    Exists,
    Expression,
    Forall,
    Formula,
    Function,
    FunctionTerm,
    Imply,
    Increase,
    Not,
    NumericFact,
    Or,
    Predicate,
    Problem,
    Requirement,
    TypedName,
    When,
)

WIDTH = 90  # a formula longer than this is broken over lines


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def _expression(value: Expression) -> str:
    return str(value) if isinstance(value, FunctionTerm) else _number(value)


def typed_list(names: tuple[TypedName, ...]) -> list[str]:
    """Runs of one type as `a b - t`; the type `object` is left implicit only at the end,
    where it cannot be mistaken for the type of names before it."""
    groups: list[tuple[str, list[str]]] = []
    for typed in names:
        if groups and groups[-1][0] == typed.type:
            groups[-1][1].append(typed.name)
        else:
            groups.append((typed.type, [typed.name]))
    parts = []
    for number, (type_name, members) in enumerate(groups):
        last = number == len(groups) - 1
        suffix = "" if last and type_name == "object" else f" - {type_name}"
        parts.append(" ".join(members) + suffix)
    return parts


def _variables(names: tuple[TypedName, ...]) -> str:
    return "(" + " ".join(typed_list(names)) + ")"


def _children(formula: Formula) -> tuple[str, tuple[Formula, ...]]:
    """The head text and the sub-formulas of a compound formula."""
    if isinstance(formula, And):
        return "and", formula.parts
    if isinstance(formula, Or):
        return "or", formula.parts
    if isinstance(formula, Not):
        return "not", (formula.formula,)
    if isinstance(formula, Imply):
        return "imply", (formula.condition, formula.consequence)
    if isinstance(formula, When):
        return "when", (formula.condition, formula.effect)
    if isinstance(formula, Exists):
        return f"exists {_variables(formula.variables)}", (formula.formula,)
    assert isinstance(formula, Forall), formula
    return f"forall {_variables(formula.variables)}", (formula.formula,)


def formula_text(formula: Formula) -> str:
    """The formula on one line."""
    if isinstance(formula, Atom):
        return str(formula)
    if isinstance(formula, Equals):
        return f"(= {formula.left} {formula.right})"
    if isinstance(formula, Increase):
        return f"(increase {formula.function} {_expression(formula.value)})"
    head, parts = _children(formula)
    return "(" + " ".join((head, *map(formula_text, parts))) + ")"


def _formula_lines(formula: Formula, indent: int) -> str:
    """The formula starting at column `indent`, broken over lines when it is too long."""
    flat = formula_text(formula)
    if indent + len(flat) <= WIDTH or isinstance(formula, (Atom, Equals, Increase)):
        return flat
    head, parts = _children(formula)
    inner = indent + 2
    body = "\n".join(" " * inner + _formula_lines(p, inner) for p in parts)
    return f"({head}\n{body})"


def _section(keyword: str, lines: list[str]) -> str:
    """`(:keyword item)`, or the keyword on its own line and the items one a line under it."""
    if len(lines) <= 1:
        return f"  ({' '.join((keyword, *lines))})"
    return f"  ({keyword}\n" + "\n".join("    " + line for line in lines) + ")"


def _declaration(predicate: Predicate | Function) -> str:
    return "(" + " ".join((predicate.name, *typed_list(predicate.parameters))) + ")"


def _derived(rule: Derived) -> str:
    return f"  (:derived {_declaration(rule.predicate)}\n    {_formula_lines(rule.formula, 4)})"


def _action(action: Action) -> str:
    lines = [f"  (:action {action.name}", f"    :parameters {_variables(action.parameters)}"]
    for keyword, formula in ((":precondition", action.precondition), (":effect", action.effect)):
        if formula != And(()):
            indent = 4 + len(keyword) + 1
            lines.append(f"    {keyword} {_formula_lines(formula, indent)}")
    return "\n".join(lines) + ")"


def _requirements(requirements: Sequence[Requirement]) -> list[tuple[int, str]]:
    if not requirements:
        return []
    return [
        (
            requirements[0].pos.line,
            "  (:requirements " + " ".join(r.name for r in requirements) + ")",
        )
    ]


def _first_line(items: Sequence[Any]) -> int:
    return items[0].pos.line if items else 0


def _with_comments(units: list[tuple[int, str]], comments: Iterable[tuple[int, str]]) -> str:
    """Join the sections; each comment goes before the first section that starts after it
    (a comment inside a section moves to before the next one), the rest at the end."""
    pending = list(comments)
    out: list[str] = []
    for anchor, text in units:
        indent = text[: len(text) - len(text.lstrip(" "))]
        while pending and anchor and pending[0][0] < anchor:
            out.append(indent + pending.pop(0)[1])
        out.append(text)
    out[-1] += ")"
    out.extend(comment for _, comment in pending)
    return "\n".join(out) + "\n"


def write_domain(domain: Domain) -> str:
    units = [
        (domain.pos.line, f"(define (domain {domain.name})"),
        *_requirements(domain.requirements),
    ]
    if domain.types:
        units.append((_first_line(domain.types), _section(":types", typed_list(domain.types))))
    if domain.constants:
        units.append(
            (_first_line(domain.constants), _section(":constants", typed_list(domain.constants)))
        )
    units.append(
        (
            _first_line(domain.predicates),
            _section(":predicates", [_declaration(p) for p in domain.predicates]),
        )
    )
    if domain.functions:
        units.append(
            (
                _first_line(domain.functions),
                _section(":functions", [f"{_declaration(f)} - {f.type}" for f in domain.functions]),
            )
        )
    units.extend((rule.pos.line, _derived(rule)) for rule in domain.derived)
    units.extend((action.pos.line, _action(action)) for action in domain.actions)
    return _with_comments(units, domain.comments)


def _numeric_fact(fact: NumericFact) -> str:
    return f"(= {fact.function} {_number(fact.value)})"


def write_problem(problem: Problem) -> str:
    units = [
        (problem.pos.line, f"(define (problem {problem.name})"),
        (problem.domain_pos.line, f"  (:domain {problem.domain_name})"),
        *_requirements(problem.requirements),
    ]
    if problem.objects:
        units.append(
            (_first_line(problem.objects), _section(":objects", typed_list(problem.objects)))
        )
    init: list[Atom | NumericFact] = [*problem.init, *problem.numeric_init]
    units.append(
        (
            min((f.pos.line for f in init), default=0),
            _section(":init", [*map(str, problem.init), *map(_numeric_fact, problem.numeric_init)]),
        )
    )
    units.append((problem.goal.pos.line, f"  (:goal {_formula_lines(problem.goal, 9)})"))
    if problem.metric is not None:
        metric = problem.metric
        units.append(
            (metric.pos.line, f"  (:metric {metric.direction} {_expression(metric.expression)})")
        )
    return _with_comments(units, problem.comments)


def write_pddl(model: Domain | Problem) -> str:
    """Canonical PDDL text for a domain or a problem."""
    return write_domain(model) if isinstance(model, Domain) else write_problem(model)
