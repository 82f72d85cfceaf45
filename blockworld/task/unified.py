"""The task as unified-planning reads it: the PDDL text bwplan read, made safe for its reader.

The problem goes to unified-planning as text (the domain's file, or the built-in blockworld
text when bwplan supplied the domain), so any domain bwplan can check is also one
unified-planning can take, not only the blockworld shape. Two completions are needed:

- unified-planning's reader keeps one parameter per name, so it would read IPC-2000
  Logistics' `(in ?obj ?obj)` as unary; repeated parameter names are made distinct;
- when a blockworld problem gives no `free` facts, bwplan derives them, and a reader of the
  file alone would believe them all false; they are added to the initial state.

The cross-check's second validator and the unified-planning engine bridge both read the
task through here. unified-planning is imported on first use only.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from ..pddl.model import Domain, Predicate
from ..pddl.syntax import read_text
from ..pddl.write import write_pddl
from .ground import Task, builtin_domain, builtin_domain_text


def domain_text(task: Task) -> str:
    """The domain as PDDL text that unified-planning reads as bwplan does."""
    if task.domain is builtin_domain():
        return builtin_domain_text()
    renamed = _distinct_placeholders(task.domain)
    if renamed is not None:
        return write_pddl(renamed)
    return read_text(task.domain.source)


def _distinct_placeholders(domain: Domain) -> Domain | None:
    """The domain with every predicate's parameter names made distinct (`(in ?obj ?obj)`
    becomes `(in ?obj ?obj-2)`), or None when they already are."""

    def distinct(predicate: Predicate) -> Predicate:
        names: list[str] = []
        for typed in predicate.parameters:
            name, number = typed.name, 1
            while name in names:
                number += 1
                name = f"{typed.name}-{number}"
            names.append(name)
        return replace(
            predicate,
            parameters=tuple(
                replace(typed, name=name)
                for typed, name in zip(predicate.parameters, names, strict=False)
            ),
        )

    predicates = tuple(distinct(p) for p in domain.predicates)
    return None if predicates == domain.predicates else replace(domain, predicates=predicates)


def up_problem(task: Task) -> Any:
    """The task as a unified-planning Problem, with derived free facts made explicit.

    Raises what unified-planning's reader raises on text it cannot take (UPException,
    pyparsing's ParseBaseException, or SyntaxError for a declaration it reads otherwise)."""
    from unified_planning.io import PDDLReader

    problem = PDDLReader().parse_problem_string(domain_text(task), read_text(task.problem.source))
    if task.world is not None and task.initial is not None:
        free = problem.fluent("free")
        for fact in task.world.facts(task.initial):
            if fact[0] == "free":
                problem.set_initial_value(free(problem.object(fact[1])), True)
    return problem
