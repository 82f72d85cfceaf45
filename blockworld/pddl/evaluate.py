"""Fact-set semantics of PDDL formulas and effects, for the independent plan validator.

A state is a set of ground facts `(predicate, arg, ...)`. Quantifiers range over the objects
and constants of their type; derived predicates hold in the least fixpoint of their rules
(rules that negate a derived predicate would need stratification, and are refused).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import cast

from ..errors import UsageError
from .check import TypeTable
from .model import (
    And,
    Atom,
    Domain,
    Equals,
    Exists,
    Expression,
    Forall,
    Formula,
    FunctionTerm,
    Imply,
    Increase,
    Not,
    Or,
    Problem,
    TypedName,
    When,
)
from .write import formula_text

Fact = tuple[str, ...]
Bind = dict[str, str]


class Undefined(Exception):
    """A numeric function without a value in the problem's :init."""


@dataclass
class Change:
    """What one action does to a state, all read from the state before it."""

    adds: set[Fact] = field(default_factory=set)
    deletes: set[Fact] = field(default_factory=set)
    cost: float = 0


def ground(atom: Atom | FunctionTerm, bind: Bind) -> Fact:
    name = atom.predicate if isinstance(atom, Atom) else atom.name
    return (name, *(bind.get(a, a) for a in atom.args))


def _negated_atoms(formula: Formula, negated: bool = False) -> Iterator[str]:
    if isinstance(formula, Atom):
        if negated:
            yield formula.predicate
    elif isinstance(formula, (And, Or)):
        for part in formula.parts:
            yield from _negated_atoms(part, negated)
    elif isinstance(formula, Not):
        yield from _negated_atoms(formula.formula, not negated)
    elif isinstance(formula, Imply):
        yield from _negated_atoms(formula.condition, not negated)
        yield from _negated_atoms(formula.consequence, negated)
    elif isinstance(formula, (Exists, Forall)):
        yield from _negated_atoms(formula.formula, negated)


class Semantics:
    def __init__(self, domain: Domain, problem: Problem) -> None:
        self.types = TypeTable(domain)
        self.object_type = {o.name: o.type for o in (*domain.constants, *problem.objects)}
        self.values = {ground(f.function, {}): f.value for f in problem.numeric_init}
        self.rules = domain.derived
        names = {rule.predicate.name for rule in self.rules}
        for rule in self.rules:
            for name in set(_negated_atoms(rule.formula)) & names:
                raise UsageError(
                    f"the validator does not evaluate derived predicate '{name}', "
                    "which a derived rule negates (that needs stratification)"
                )
        self._objects: dict[str, list[str]] = {}

    def objects(self, type_name: str) -> list[str]:
        if type_name not in self._objects:
            self._objects[type_name] = [
                o for o, t in self.object_type.items() if self.types.is_subtype(t, type_name)
            ]
        return self._objects[type_name]

    def bindings(self, variables: tuple[TypedName, ...], bind: Bind) -> Iterator[Bind]:
        choices = [self.objects(v.type) for v in variables]
        for values in itertools.product(*choices):
            yield bind | {v.name: value for v, value in zip(variables, values, strict=False)}

    def value(self, expression: Expression, bind: Bind) -> float:
        if not isinstance(expression, FunctionTerm):
            return expression
        fact = ground(expression, bind)
        if fact not in self.values:
            raise Undefined(f"({' '.join(fact)}) has no value in :init")
        return self.values[fact]

    def closure(self, facts: set[Fact]) -> set[Fact]:
        """The facts and every derived fact they imply."""
        if not self.rules:
            return facts
        facts = set(facts)
        changed = True
        while changed:
            changed = False
            for rule in self.rules:
                head = rule.predicate
                for bind in self.bindings(head.parameters, {}):
                    fact = (head.name, *(bind[p.name] for p in head.parameters))
                    if fact not in facts and self.holds(rule.formula, facts, bind) is None:
                        facts.add(fact)
                        changed = True
        return facts

    def holds(self, formula: Formula, facts: set[Fact], bind: Bind) -> Formula | None:
        """None when the formula holds, else the first part of it that does not."""
        if isinstance(formula, Atom):
            return None if ground(formula, bind) in facts else formula
        if isinstance(formula, And):
            for part in formula.parts:
                failed = self.holds(part, facts, bind)
                if failed is not None:
                    return failed
            return None
        if isinstance(formula, Not):
            return formula if self.holds(formula.formula, facts, bind) is None else None
        if isinstance(formula, Equals):
            same = bind.get(formula.left, formula.left) == bind.get(formula.right, formula.right)
            return None if same else formula
        if isinstance(formula, Or):
            held = any(self.holds(p, facts, bind) is None for p in formula.parts)
            return None if held else formula
        if isinstance(formula, Imply):
            if self.holds(formula.condition, facts, bind) is not None:
                return None
            return self.holds(formula.consequence, facts, bind)
        if isinstance(formula, Exists):
            held = any(
                self.holds(formula.formula, facts, b) is None
                for b in self.bindings(formula.variables, bind)
            )
            return None if held else formula
        assert isinstance(formula, Forall), formula
        held = all(
            self.holds(formula.formula, facts, b) is None
            for b in self.bindings(formula.variables, bind)
        )
        return None if held else formula

    def change(self, effect: Formula, facts: set[Fact], bind: Bind, into: Change) -> Change:
        """Collect the adds, deletes and cost of an effect applied in `facts`."""
        if isinstance(effect, And):
            for part in effect.parts:
                self.change(part, facts, bind, into)
        elif isinstance(effect, Atom):
            into.adds.add(ground(effect, bind))
        elif isinstance(effect, Not):
            into.deletes.add(
                ground(cast(Atom, effect.formula), bind)
            )  # the checker allows atoms only
        elif isinstance(effect, When):
            if self.holds(effect.condition, facts, bind) is None:
                self.change(effect.effect, facts, bind, into)
        elif isinstance(effect, Forall):
            for each in self.bindings(effect.variables, bind):
                self.change(effect.formula, facts, each, into)
        elif isinstance(effect, Increase):
            if effect.function.name == "total-cost":
                into.cost += self.value(effect.value, bind)
            else:
                raise UsageError(
                    f"the validator tracks only total-cost, not '{effect.function.name}'"
                )
        return into


def show(formula: Formula, bind: Bind) -> str:
    """The formula with its variables replaced by the objects bound to them."""
    if isinstance(formula, Atom):
        return "(" + " ".join(ground(formula, bind)) + ")"
    if isinstance(formula, Not):
        return f"(not {show(formula.formula, bind)})"
    if isinstance(formula, Equals):
        return (
            f"(= {bind.get(formula.left, formula.left)} {bind.get(formula.right, formula.right)})"
        )
    free = {k: v for k, v in bind.items() if k in formula_text(formula)}
    given = ", ".join(f"{k} = {v}" for k, v in free.items())
    return formula_text(formula) + (f" with {given}" if given else "")
