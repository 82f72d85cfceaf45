"""Semantic checks: names, types, arities and requirements, each error at FILE:LINE:COL.

A feature used without its requirement declared is accepted with a warning, as the files in
the wild need (many omit :typing or :negative-preconditions); with `strict` it is an error.
So are two things readers differ on: a type listed twice, a predicate declaring one parameter
name twice.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, cast

from ..errors import SemanticError
from .model import (
    Action,
    And,
    Atom,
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
    Or,
    Pos,
    Predicate,
    Problem,
    Requirement,
    TypedName,
    When,
)

KNOWN_REQUIREMENTS = {
    ":strips",
    ":typing",
    ":equality",
    ":negative-preconditions",
    ":disjunctive-preconditions",
    ":existential-preconditions",
    ":universal-preconditions",
    ":quantified-preconditions",
    ":conditional-effects",
    ":adl",
    ":derived-predicates",
    ":action-costs",
    ":fluents",
    ":numeric-fluents",
    ":object-fluents",
    ":durative-actions",
    ":constraints",
    ":preferences",
    ":timed-initial-literals",
    ":duration-inequalities",
    ":continuous-effects",
    # PDDL 1.2 (IPC 1998) names that old files still declare.
    ":domain-axioms",
    ":subgoals-through-axioms",
    ":safety-constraints",
    ":expression-evaluation",
    ":open-world",
    ":true-negation",
    ":ucpop",
}
# What a declared requirement brings with it (PDDL 3.1).
_IMPLIES = {
    ":adl": {
        ":strips",
        ":typing",
        ":equality",
        ":negative-preconditions",
        ":disjunctive-preconditions",
        ":quantified-preconditions",
        ":conditional-effects",
        ":existential-preconditions",
        ":universal-preconditions",
    },
    ":quantified-preconditions": {":existential-preconditions", ":universal-preconditions"},
    ":fluents": {":numeric-fluents", ":object-fluents"},
    # Not so in the standard, but numeric fluents can say everything action costs say.
    ":numeric-fluents": {":action-costs"},
}


def _fail(source: str, pos: Pos, message: str) -> SemanticError:
    return SemanticError(message, source, pos.line, pos.column)


def declared_requirements(*requirement_lists: Iterable[Requirement]) -> set[str]:
    names = {r.name for reqs in requirement_lists for r in reqs}
    pending = list(names)
    while pending:
        for implied in _IMPLIES.get(pending.pop(), set()) - names:
            names.add(implied)
            pending.append(implied)
    return names


@dataclass(frozen=True)
class InputWarning:
    """Something accepted in an input file that a stricter reader would reject."""

    message: str
    source: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.column}: {self.message}"


class Requirements:
    """The requirements in force, and what to do when a used one is missing (or the file
    does something else that readers differ on): warn, once per requirement and file at its
    first use, or with `strict` fail at that position."""

    def __init__(
        self, declared: set[str], strict: bool = False, warnings: list[InputWarning] | None = None
    ) -> None:
        self.declared = declared
        self.strict = strict
        self.warnings = warnings if warnings is not None else []
        self._warned: set[tuple[str, str]] = set()

    def need(self, requirement: str, source: str, pos: Pos, what: str) -> None:
        if requirement not in self.declared:
            self.tolerate(
                source,
                pos,
                f"{what} needs requirement {requirement}, which is not declared",
                requirement,
            )

    def tolerate(self, source: str, pos: Pos, message: str, kind: str = "") -> None:
        """Warn about something files in the wild do (once per kind and file), or fail."""
        if self.strict:
            raise _fail(source, pos, message)
        if (source, kind or message) not in self._warned:
            self._warned.add((source, kind or message))
            self.warnings.append(InputWarning(message, source, pos.line, pos.column))


class TypeTable:
    """The type hierarchy of a domain; `object` is the implicit root."""

    def __init__(self, domain: Domain, leniency: Requirements | None = None) -> None:
        self.parent: dict[str, str] = {"object": "object"}
        source = domain.source
        leniency = leniency or Requirements(set())
        for t in domain.types:
            previous = self.parent.get(t.name)
            if previous is not None and t.name != "object":
                # IPC-2006 Storage lists `area - object` and later `area - surface`: a type
                # given a parent after its first, parentless mention is read as a subtype.
                if previous not in ("object", t.type):
                    raise _fail(
                        source,
                        t.pos,
                        f"type '{t.name}' is declared twice, under '{previous}' and '{t.type}'",
                    )
                leniency.tolerate(source, t.pos, f"type '{t.name}' is declared twice")
                if t.type == "object":
                    continue
            self.parent[t.name] = t.type
        for t in domain.types:
            for parent in self.members(t.type):
                if parent not in self.parent:
                    raise _fail(
                        source, t.pos, f"type '{t.name}' has undeclared parent type '{parent}'"
                    )
        for t in domain.types:  # a chain that never reaches `object` is a cycle
            seen, current = set(), t.name
            while current != "object":
                if current in seen:
                    raise _fail(source, t.pos, f"type '{t.name}' is its own ancestor")
                seen.add(current)
                current = self.parent[current] if not current.startswith("(") else "object"

    @staticmethod
    def members(type_name: str) -> list[str]:
        """The alternatives of an `(either a b)` type, or the type itself."""
        if type_name.startswith("(either "):
            return type_name[len("(either ") : -1].split()
        return [type_name]

    def ancestors(self, type_name: str) -> set[str]:
        result, current = {type_name}, type_name
        while current != "object":
            current = self.parent[current]
            result.add(current)
        return result

    def is_subtype(self, actual: str, wanted: str) -> bool:
        # Asked once per argument of every fact: remembered, for problems of 1,000 blocks.
        known: dict[tuple[str, str], bool] = self.__dict__.setdefault("_subtype", {})
        if (actual, wanted) not in known:
            wanted_members = set(self.members(wanted))
            known[actual, wanted] = all(
                bool(self.ancestors(a) & wanted_members) for a in self.members(actual)
            )
        return known[actual, wanted]

    def require_declared(self, source: str, typed: TypedName, what: str) -> None:
        for member in self.members(typed.type):
            if member not in self.parent:
                raise _fail(
                    source, typed.pos, f"{what} '{typed.name}' has undeclared type '{member}'"
                )


def _check_unique(
    source: str, names: Iterable[TypedName | Function | Predicate | Action], what: str
) -> None:
    seen: set[str] = set()
    for typed in names:
        if typed.name in seen:
            raise _fail(source, typed.pos, f"{what} '{typed.name}' is declared twice")
        seen.add(typed.name)


def _check_placeholders(source: str, predicate: Predicate, leniency: Requirements) -> None:
    """A predicate declaration's parameter names bind nothing, so IPC-2000 Logistics'
    `(in ?obj ?obj)` means what it says; Fast Downward and unified-planning read it. An
    action's or a quantifier's repeated names stay errors: there they bind."""
    seen: set[str] = set()
    for typed in predicate.parameters:
        if typed.name in seen:
            leniency.tolerate(
                source,
                typed.pos,
                f"parameter '{typed.name}' of predicate '{predicate.name}' is declared twice",
            )
        seen.add(typed.name)


def _check_requirements(source: str, requirements: Iterable[Requirement]) -> None:
    for req in requirements:
        if req.name not in KNOWN_REQUIREMENTS:
            raise _fail(source, req.pos, f"unknown requirement '{req.name}'")


_NUMERIC = ":action-costs"


class _FormulaChecker:
    """Checks formulas against declared predicates and functions, terms against a scope of
    typed names; quantifiers extend the scope for their body."""

    def __init__(
        self, domain: Domain, types: TypeTable, source: str, requirements: Requirements
    ) -> None:
        self.predicates = {p.name: p for p in domain.predicates}
        self.functions = {f.name: f for f in domain.functions}
        self.derived = {d.predicate.name for d in domain.derived}
        self.types = types
        self.source = source
        self.requirements = requirements

    def _need(self, requirement: str, pos: Pos, what: str) -> None:
        self.requirements.need(requirement, self.source, pos, what)

    def term_type(self, term: str, pos: Pos, scope: dict[str, str]) -> str:
        if term not in scope:
            kind = "variable" if term.startswith("?") else "object or constant"
            raise _fail(self.source, pos, f"undeclared {kind} '{term}'")
        return scope[term]

    def _applied(
        self,
        what: str,
        declarations: dict[str, Any],
        name: str,
        args: tuple[str, ...],
        arg_pos: tuple[Pos, ...],
        pos: Pos,
        scope: dict[str, str],
    ) -> None:
        """A predicate or function applied to terms: declared, arity, argument types."""
        declared = declarations.get(name)
        if declared is None:
            raise _fail(self.source, pos, f"undeclared {what} '{name}'")
        parameters = declared.parameters
        if len(args) != len(parameters):
            raise _fail(
                self.source,
                pos,
                f"{what} '{name}' takes {len(parameters)} argument(s), {len(args)} given",
            )
        for arg, where, param in zip(args, arg_pos or [pos] * len(args), parameters, strict=False):
            actual = self.term_type(arg, where, scope)
            if not self.types.is_subtype(actual, param.type):
                raise _fail(
                    self.source,
                    where,
                    f"'{arg}' is of type '{actual}', but {what} "
                    f"'{name}' wants '{param.type}' there",
                )

    def atom(self, atom: Atom, scope: dict[str, str]) -> None:
        self._applied(
            "predicate", self.predicates, atom.predicate, atom.args, atom.arg_pos, atom.pos, scope
        )

    def function_term(self, term: FunctionTerm, scope: dict[str, str]) -> None:
        self._applied(
            "function", self.functions, term.name, term.args, term.arg_pos, term.pos, scope
        )

    def expression(self, value: Expression, scope: dict[str, str]) -> None:
        if isinstance(value, FunctionTerm):
            self.function_term(value, scope)

    def quantified(self, variables: tuple[TypedName, ...], scope: dict[str, str]) -> dict[str, str]:
        _check_unique(self.source, variables, "variable")
        for v in variables:
            self.types.require_declared(self.source, v, "variable")
        return scope | {v.name: v.type for v in variables}

    def condition(self, formula: Formula, scope: dict[str, str]) -> None:
        if isinstance(formula, Atom):
            self.atom(formula, scope)
        elif isinstance(formula, And):
            for part in formula.parts:
                self.condition(part, scope)
        elif isinstance(formula, Not):
            self._need(":negative-preconditions", formula.pos, "a negative condition")
            self.condition(formula.formula, scope)
        elif isinstance(formula, Equals):
            self._need(":equality", formula.pos, "'='")
            for term, pos in zip((formula.left, formula.right), formula.arg_pos, strict=False):
                self.term_type(term, pos, scope)
        elif isinstance(formula, (Or, Imply)):
            self._need(
                ":disjunctive-preconditions",
                formula.pos,
                "'or'" if isinstance(formula, Or) else "'imply'",
            )
            parts = (
                formula.parts
                if isinstance(formula, Or)
                else (formula.condition, formula.consequence)
            )
            for part in parts:
                self.condition(part, scope)
        elif isinstance(formula, (Exists, Forall)):
            existential = isinstance(formula, Exists)
            self._need(
                ":existential-preconditions" if existential else ":universal-preconditions",
                formula.pos,
                "'exists'" if existential else "'forall' in a condition",
            )
            self.condition(formula.formula, self.quantified(formula.variables, scope))
        else:
            keyword = "when" if isinstance(formula, When) else "increase"
            raise _fail(
                self.source, formula.pos, f"'{keyword}' belongs in an effect, not a condition"
            )

    def effect(self, formula: Formula, scope: dict[str, str]) -> None:
        if isinstance(formula, And):
            for part in formula.parts:
                self.effect(part, scope)
        elif isinstance(formula, Atom) or (
            isinstance(formula, Not) and isinstance(formula.formula, Atom)
        ):
            atom = cast(Atom, formula if isinstance(formula, Atom) else formula.formula)
            self.atom(atom, scope)
            if atom.predicate in self.derived:
                raise _fail(
                    self.source,
                    atom.pos,
                    f"derived predicate '{atom.predicate}' cannot be changed by an effect",
                )
        elif isinstance(formula, When):
            self._need(":conditional-effects", formula.pos, "'when'")
            self.condition(formula.condition, scope)
            self.effect(formula.effect, scope)
        elif isinstance(formula, Forall):
            self._need(":conditional-effects", formula.pos, "'forall' in an effect")
            self.effect(formula.formula, self.quantified(formula.variables, scope))
        elif isinstance(formula, Increase):
            self._need(_NUMERIC, formula.pos, "'increase'")
            self.function_term(formula.function, scope)
            self.expression(formula.value, scope)
        else:
            raise _fail(
                self.source,
                formula.pos,
                "an effect must be a conjunction of literals, "
                "'when', 'forall' and 'increase' effects",
            )


def _check_functions(
    source: str, domain: Domain, types: TypeTable, requirements: Requirements
) -> None:
    _check_unique(source, domain.functions, "function")
    for function in domain.functions:
        if function.type != "number":
            raise _fail(
                source,
                function.pos,
                f"function '{function.name}' is of type "
                f"'{function.type}': only numeric functions are supported",
            )
        _check_unique(source, function.parameters, "parameter")
        for p in function.parameters:
            types.require_declared(source, p, "parameter")
    if domain.functions:
        requirements.need(_NUMERIC, source, domain.functions[0].pos, "':functions'")


def _check_derived(
    source: str,
    domain: Domain,
    checker: _FormulaChecker,
    constants: dict[str, str],
    requirements: Requirements,
) -> None:
    for rule in domain.derived:
        requirements.need(":derived-predicates", source, rule.pos, "':derived'")
        head = rule.predicate
        declared = checker.predicates.get(head.name)
        if declared is None:
            raise _fail(
                source, head.pos, f"derived predicate '{head.name}' is not declared in :predicates"
            )
        if len(declared.parameters) != len(head.parameters):
            raise _fail(
                source,
                head.pos,
                f"predicate '{head.name}' takes "
                f"{len(declared.parameters)} argument(s), {len(head.parameters)} given",
            )
        scope = checker.quantified(head.parameters, constants)
        checker.condition(rule.formula, scope)


def _uses_types(domain: Domain) -> TypedName | None:
    """The first type or typed declaration of the domain, or None when it uses no types."""
    if domain.types:
        return domain.types[0]
    declarations = [
        *domain.constants,
        *(p for pred in domain.predicates for p in pred.parameters),
        *(p for f in domain.functions for p in f.parameters),
        *(p for a in domain.actions for p in a.parameters),
    ]
    return next((d for d in declarations if d.type != "object"), None)


def check_domain(
    domain: Domain, strict: bool = False, warnings: list[InputWarning] | None = None
) -> TypeTable:
    """Check the domain; warnings about undeclared requirements go to `warnings`."""
    source = domain.source
    _check_requirements(source, domain.requirements)
    requirements = Requirements(declared_requirements(domain.requirements), strict, warnings)
    types = TypeTable(domain, requirements)
    typed = _uses_types(domain)
    if typed is not None:
        requirements.need(":typing", source, typed.pos, "a type")
    _check_unique(source, domain.constants, "constant")
    for c in domain.constants:
        types.require_declared(source, c, "constant")
    _check_unique(source, domain.predicates, "predicate")
    for predicate in domain.predicates:
        _check_placeholders(source, predicate, requirements)
        for p in predicate.parameters:
            types.require_declared(source, p, "parameter")
    _check_functions(source, domain, types, requirements)
    _check_unique(source, domain.actions, "action")
    checker = _FormulaChecker(domain, types, source, requirements)
    constants = {c.name: c.type for c in domain.constants}
    _check_derived(source, domain, checker, constants, requirements)
    for action in domain.actions:
        _check_unique(source, action.parameters, "parameter")
        for p in action.parameters:
            types.require_declared(source, p, "parameter")
        scope = constants | {p.name: p.type for p in action.parameters}
        checker.condition(action.precondition, scope)
        checker.effect(action.effect, scope)
    return types


def check_problem(
    problem: Problem,
    domain: Domain,
    types: TypeTable | None = None,
    strict: bool = False,
    warnings: list[InputWarning] | None = None,
) -> None:
    types = types or check_domain(domain, strict, warnings)
    source = problem.source
    if problem.domain_name != domain.name:
        raise _fail(
            source,
            problem.domain_pos,
            f"problem is for domain '{problem.domain_name}', but the domain is '{domain.name}'",
        )
    _check_requirements(source, problem.requirements)
    requirements = Requirements(
        declared_requirements(domain.requirements, problem.requirements), strict, warnings
    )
    _check_unique(source, tuple(domain.constants) + tuple(problem.objects), "object")
    for obj in problem.objects:
        types.require_declared(source, obj, "object")
    typed = next((o for o in problem.objects if o.type != "object"), None)
    if typed is not None:
        requirements.need(":typing", source, typed.pos, "a typed object")
    scope = {c.name: c.type for c in domain.constants} | {o.name: o.type for o in problem.objects}
    checker = _FormulaChecker(domain, types, source, requirements)
    for atom in problem.init:
        checker.atom(atom, scope)
    assigned: set[FunctionTerm] = set()
    for fact in problem.numeric_init:
        checker.function_term(fact.function, scope)
        if fact.function in assigned:
            raise _fail(source, fact.pos, f"{fact.function} is assigned twice in :init")
        assigned.add(fact.function)
    checker.condition(problem.goal, scope)
    if problem.metric is not None:
        checker.expression(problem.metric.expression, scope)
