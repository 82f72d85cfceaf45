"""Semantic checks: names, types, arities and requirements, each error at FILE:LINE:COL."""
from __future__ import annotations

from ..errors import SemanticError
from .model import And, Atom, Domain, Equals, Formula, Not, Pos, Problem, TypedName

KNOWN_REQUIREMENTS = {
    ":strips", ":typing", ":equality", ":negative-preconditions", ":disjunctive-preconditions",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":adl", ":derived-predicates", ":action-costs", ":fluents",
    ":numeric-fluents", ":object-fluents", ":durative-actions", ":constraints", ":preferences",
    ":timed-initial-literals", ":duration-inequalities", ":continuous-effects",
}
# What a declared requirement brings with it (PDDL 3.1).
_IMPLIES = {
    ":adl": {":strips", ":typing", ":equality", ":negative-preconditions",
             ":disjunctive-preconditions", ":quantified-preconditions", ":conditional-effects",
             ":existential-preconditions", ":universal-preconditions"},
    ":quantified-preconditions": {":existential-preconditions", ":universal-preconditions"},
}


def _fail(source: str, pos: Pos, message: str) -> SemanticError:
    return SemanticError(message, source, pos.line, pos.column)


def declared_requirements(*requirement_lists) -> set[str]:
    names = {r.name for reqs in requirement_lists for r in reqs}
    for name in list(names):
        names |= _IMPLIES.get(name, set())
    return names


class TypeTable:
    """The type hierarchy of a domain; `object` is the implicit root."""

    def __init__(self, domain: Domain):
        self.parent: dict[str, str] = {"object": "object"}
        source = domain.source
        for t in domain.types:
            if t.name in self.parent and t.name != "object":
                raise _fail(source, t.pos, f"type '{t.name}' is declared twice")
            self.parent[t.name] = t.type
        for t in domain.types:
            for parent in self.members(t.type):
                if parent not in self.parent:
                    raise _fail(source, t.pos, f"type '{t.name}' has undeclared parent type '{parent}'")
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
            return type_name[len("(either "):-1].split()
        return [type_name]

    def ancestors(self, type_name: str) -> set[str]:
        result, current = {type_name}, type_name
        while current != "object":
            current = self.parent[current]
            result.add(current)
        return result

    def is_subtype(self, actual: str, wanted: str) -> bool:
        wanted_members = set(self.members(wanted))
        return all(self.ancestors(a) & wanted_members for a in self.members(actual))

    def require_declared(self, source: str, typed: TypedName, what: str) -> None:
        for member in self.members(typed.type):
            if member not in self.parent:
                raise _fail(source, typed.pos, f"{what} '{typed.name}' has undeclared type '{member}'")


def _check_unique(source: str, names, what: str) -> None:
    seen: set[str] = set()
    for typed in names:
        if typed.name in seen:
            raise _fail(source, typed.pos, f"{what} '{typed.name}' is declared twice")
        seen.add(typed.name)


def _check_requirements(source: str, requirements) -> None:
    for req in requirements:
        if req.name not in KNOWN_REQUIREMENTS:
            raise _fail(source, req.pos, f"unknown requirement '{req.name}'")


class _FormulaChecker:
    """Checks atoms against declared predicates, terms against a scope of typed names."""

    def __init__(self, domain: Domain, types: TypeTable, source: str, requirements: set[str]):
        self.predicates = {p.name: p for p in domain.predicates}
        self.types = types
        self.source = source
        self.requirements = requirements

    def _need(self, requirement: str, pos: Pos, what: str) -> None:
        if requirement not in self.requirements:
            raise _fail(self.source, pos, f"{what} needs requirement {requirement}, which is not declared")

    def term_type(self, term: str, pos: Pos, scope: dict[str, str]) -> str:
        if term not in scope:
            kind = "variable" if term.startswith("?") else "object or constant"
            raise _fail(self.source, pos, f"undeclared {kind} '{term}'")
        return scope[term]

    def atom(self, atom: Atom, scope: dict[str, str]) -> None:
        predicate = self.predicates.get(atom.predicate)
        if predicate is None:
            raise _fail(self.source, atom.pos, f"undeclared predicate '{atom.predicate}'")
        if len(atom.args) != len(predicate.parameters):
            raise _fail(self.source, atom.pos,
                        f"predicate '{atom.predicate}' takes {len(predicate.parameters)} "
                        f"argument(s), {len(atom.args)} given")
        for arg, pos, param in zip(atom.args, atom.arg_pos or [atom.pos] * len(atom.args),
                                   predicate.parameters):
            actual = self.term_type(arg, pos, scope)
            if not self.types.is_subtype(actual, param.type):
                raise _fail(self.source, pos, f"'{arg}' is of type '{actual}', but predicate "
                            f"'{atom.predicate}' wants '{param.type}' there")

    def condition(self, formula: Formula, scope: dict[str, str], negated_ok: bool = True) -> None:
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
            for term, pos in zip((formula.left, formula.right), formula.arg_pos):
                self.term_type(term, pos, scope)

    def effect(self, formula: Formula, scope: dict[str, str]) -> None:
        for part in formula.parts if isinstance(formula, And) else (formula,):
            literal = part.formula if isinstance(part, Not) else part
            if not isinstance(literal, Atom):
                raise _fail(self.source, part.pos, "an effect must be a conjunction of literals")
            self.atom(literal, scope)


def check_domain(domain: Domain) -> TypeTable:
    source = domain.source
    _check_requirements(source, domain.requirements)
    requirements = declared_requirements(domain.requirements)
    types = TypeTable(domain)
    uses_types = any(t.type != "object" for t in domain.types) or any(
        p.type != "object" for pred in domain.predicates for p in pred.parameters)
    if uses_types and ":typing" not in requirements:
        first = domain.types[0] if domain.types else domain.predicates[0]
        raise _fail(source, first.pos, "types are used, but requirement :typing is not declared")
    _check_unique(source, domain.constants, "constant")
    for c in domain.constants:
        types.require_declared(source, c, "constant")
    _check_unique(source, domain.predicates, "predicate")
    for predicate in domain.predicates:
        _check_unique(source, predicate.parameters, "parameter")
        for p in predicate.parameters:
            types.require_declared(source, p, "parameter")
    _check_unique(source, domain.actions, "action")
    checker = _FormulaChecker(domain, types, source, requirements)
    constants = {c.name: c.type for c in domain.constants}
    for action in domain.actions:
        _check_unique(source, action.parameters, "parameter")
        for p in action.parameters:
            types.require_declared(source, p, "parameter")
        scope = constants | {p.name: p.type for p in action.parameters}
        checker.condition(action.precondition, scope)
        checker.effect(action.effect, scope)
    return types


def check_problem(problem: Problem, domain: Domain, types: TypeTable | None = None) -> None:
    types = types or check_domain(domain)
    source = problem.source
    if problem.domain_name != domain.name:
        raise _fail(source, problem.domain_pos, f"problem is for domain '{problem.domain_name}', "
                    f"but the domain is '{domain.name}'")
    _check_requirements(source, problem.requirements)
    requirements = declared_requirements(domain.requirements, problem.requirements)
    _check_unique(source, tuple(domain.constants) + tuple(problem.objects), "object")
    for obj in problem.objects:
        types.require_declared(source, obj, "object")
    scope = {c.name: c.type for c in domain.constants} | {o.name: o.type for o in problem.objects}
    checker = _FormulaChecker(domain, types, source, requirements)
    for atom in problem.init:
        checker.atom(atom, scope)
    checker.condition(problem.goal, scope)
