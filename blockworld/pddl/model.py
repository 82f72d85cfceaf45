"""Immutable PDDL model: what the parser builds and the checker and grounder read.

Every node keeps the source position of the token that names it (`pos`), excluded from
equality, so that a model parsed from two differently formatted files compares equal.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple


class Pos(NamedTuple):
    """LINE:COL of a token (a tuple: the parser makes one per token, and tuples are cheap)."""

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
    formula: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class And:
    parts: tuple[Formula, ...]
    pos: Pos = _pos()


@dataclass(frozen=True)
class Or:
    parts: tuple[Formula, ...]
    pos: Pos = _pos()


@dataclass(frozen=True)
class Imply:
    condition: Formula
    consequence: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class Exists:
    variables: tuple[TypedName, ...]
    formula: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class Forall:
    """A universal condition, or (in an effect) an effect for every binding."""

    variables: tuple[TypedName, ...]
    formula: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class When:
    condition: Formula
    effect: Formula
    pos: Pos = _pos()


@dataclass(frozen=True)
class FunctionTerm:
    """`(f a b)`: a numeric function applied to terms (`total-cost` takes none)."""

    name: str
    args: tuple[str, ...] = ()
    pos: Pos = _pos()
    arg_pos: tuple[Pos, ...] = field(default=(), compare=False, repr=False)

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"


Number = int | float
Expression = Number | FunctionTerm


@dataclass(frozen=True)
class Increase:
    """`(increase (total-cost) N)` or `(increase (total-cost) (fluent args))`."""

    function: FunctionTerm
    value: Expression
    pos: Pos = _pos()


Formula = Atom | Equals | Not | And | Or | Imply | Exists | Forall | When | Increase


@dataclass(frozen=True)
class NumericFact:
    """`(= (f args) N)` in a problem's :init."""

    function: FunctionTerm
    value: Number
    pos: Pos = _pos()


@dataclass(frozen=True)
class Metric:
    direction: str  # "minimize" or "maximize"
    expression: Expression
    pos: Pos = _pos()


@dataclass(frozen=True)
class Predicate:
    name: str
    parameters: tuple[TypedName, ...]
    pos: Pos = _pos()


@dataclass(frozen=True)
class Function:
    name: str
    parameters: tuple[TypedName, ...]
    type: str = "number"
    pos: Pos = _pos()


@dataclass(frozen=True)
class Derived:
    """`(:derived (p ?x) formula)`: p holds exactly where the formula does."""

    predicate: Predicate
    formula: Formula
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
    comments: tuple[tuple[int, str], ...] = field(default=(), compare=False, repr=False)
    functions: tuple[Function, ...] = ()
    derived: tuple[Derived, ...] = ()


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
    comments: tuple[tuple[int, str], ...] = field(default=(), compare=False, repr=False)
    numeric_init: tuple[NumericFact, ...] = ()
    metric: Metric | None = None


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
