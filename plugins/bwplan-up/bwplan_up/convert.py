"""Between bwplan and unified-planning: problems in, plans both ways, engine statistics out.

The problem goes to unified-planning as the PDDL text bwplan read (the domain's file, or the
built-in blockworld text when bwplan supplied the domain), so any domain bwplan can check is
also one the engines can take, not only the blockworld shape. One completion is needed: when
a blockworld problem gives no `free` facts, bwplan derives them, and an engine reading the
file alone would believe them all false; they are added to the initial state here.
"""
from __future__ import annotations

from typing import Any

import re
from dataclasses import replace

from blockworld.task.ground import Task, builtin_domain, builtin_domain_text
from blockworld.pddl.model import Domain, PlanStep, Predicate
from blockworld.pddl.write import write_pddl
from blockworld.pddl.syntax import read_text
from blockworld.task.plan import Plan


def domain_text(task: Task) -> str:
    if task.domain is builtin_domain():
        return builtin_domain_text()
    renamed = _distinct_placeholders(task.domain)
    if renamed is not None:
        return write_pddl(renamed)
    return read_text(task.domain.source)


def _distinct_placeholders(domain: Domain) -> Domain | None:
    """The domain with every predicate's parameter names made distinct (`(in ?obj ?obj)`
    becomes `(in ?obj ?obj-2)`), or None when they already are. unified-planning's reader
    keeps one parameter per name, so it would read IPC-2000 Logistics' `in` as unary."""
    def distinct(predicate: Predicate) -> Predicate:
        names: list[str] = []
        for typed in predicate.parameters:
            name, number = typed.name, 1
            while name in names:
                number += 1
                name = f"{typed.name}-{number}"
            names.append(name)
        return replace(predicate, parameters=tuple(
            replace(typed, name=name) for typed, name in zip(predicate.parameters, names)))

    predicates = tuple(distinct(p) for p in domain.predicates)
    return None if predicates == domain.predicates else replace(domain, predicates=predicates)


def up_problem(task: Task) -> Any:
    """The task as a unified-planning Problem, with derived free facts made explicit."""
    from unified_planning.io import PDDLReader

    problem = PDDLReader().parse_problem_string(domain_text(task), read_text(task.problem.source))
    if task.world is not None and task.initial is not None:
        free = problem.fluent("free")
        for fact in task.world.facts(task.initial):
            if fact[0] == "free":
                problem.set_initial_value(free(problem.object(fact[1])), True)
    return problem


def from_up_plan(plan: Any) -> Plan:
    """A unified-planning SequentialPlan as bwplan's Plan (names as PDDL writes them)."""
    return Plan(tuple(PlanStep(step.action.name, tuple(str(p) for p in step.actual_parameters))
                      for step in plan.actions))


def to_up_plan(plan: Plan, problem: Any) -> Any:
    """bwplan's Plan as a unified-planning SequentialPlan over `problem`'s actions and objects."""
    from unified_planning.plans import ActionInstance, SequentialPlan

    return SequentialPlan([ActionInstance(problem.action(step.action),
                                          [problem.object(arg) for arg in step.args])
                           for step in plan.steps])


# Fast Downward's search log ends with "Expanded N state(s)." and "Generated N state(s).";
# other engines print other things, and then the counts stay unknown (None).
_COUNTS = {name: re.compile(rf"^\[[^]]*\] {name.capitalize()} (\d+) state\(s\)\.$", re.M)
           for name in ("expanded", "generated")}


def engine_counts(log: str) -> dict[str, int | None]:
    """Expanded and generated states as the engine's log reports them, None when it does not."""
    counts = {}
    for name, pattern in _COUNTS.items():
        found = pattern.findall(log)
        counts[name] = int(found[-1]) if found else None
    return counts
