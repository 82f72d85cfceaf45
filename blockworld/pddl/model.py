"""Immutable PDDL model: what the parser builds and the checker and grounder read.

Every node keeps the source position of the token that names it (`pos`), excluded from
equality, so that a model parsed from two differently formatted files compares equal.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


@dataclass(frozen=True)
class Pos:
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.line}:{self.column}"


NOWHERE = Pos(0, 0)


def _pos() -> Pos:
    return field(default=NOWHERE, compare=False, repr=False)


@dataclass(frozen=True)
class TypedName:
    """A declared object, constant, parameter or type: `name - type`."""
    name: str
    type: str = "object"
    pos: Pos = _pos()


@dataclass(frozen=True)
class Atom:
    predicate: str
    args: tuple[str, ...]
    pos: Pos = _pos()
    arg_pos: tuple[Pos, ...] = field(default=(), compare=False, repr=False)

    def __str__(self) -> str:
        return f"({' '.join((self.predicate, *self.args))})"


@dataclass(frozen=True)
class Equals:
    left: str
    right: str
    pos: Pos = _pos()
    arg_pos: tuple[Pos, ...] = field(default=(), compare=False, repr=False)


@dataclass(frozen=True)
class Not:
    formula: "Formula"
    pos: Pos = _pos()


@dataclass(frozen=True)
class And:
    parts: tuple["Formula", ...]
    pos: Pos = _pos()


Formula = Union[Atom, Equals, Not, And]


@dataclass(frozen=True)
class Predicate:
    name: str
    parameters: tuple[TypedName, ...]
    pos: Pos = _pos()


@dataclass(frozen=True)
class Action:
    name: str
    parameters: tuple[TypedName, ...]
    precondition: Formula
    effect: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class Requirement:
    name: str
    pos: Pos = _pos()


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: tuple[Requirement, ...]
    types: tuple[TypedName, ...]
    constants: tuple[TypedName, ...]
    predicates: tuple[Predicate, ...]
    actions: tuple[Action, ...]
    pos: Pos = _pos()
    source: str = field(default="<domain>", compare=False)


@dataclass(frozen=True)
class Problem:
    name: str
    domain_name: str
    requirements: tuple[Requirement, ...]
    objects: tuple[TypedName, ...]
    init: tuple[Atom, ...]
    goal: Formula
    pos: Pos = _pos()
    domain_pos: Pos = _pos()
    source: str = field(default="<problem>", compare=False)


@dataclass(frozen=True)
class PlanStep:
    action: str
    args: tuple[str, ...]
    pos: Pos = _pos()

    def __str__(self) -> str:
        return f"({' '.join((self.action, *self.args))})"


def conjuncts(formula: Formula) -> tuple[Formula, ...]:
    """The top-level parts of a conjunction (a lone formula is its own single part)."""
    return formula.parts if isinstance(formula, And) else (formula,)
