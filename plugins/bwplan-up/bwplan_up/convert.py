"""Between bwplan and unified-planning: plans both ways, engine statistics out.

Problems go in through `blockworld.plugin.up_problem` (the PDDL text bwplan read, made
safe for unified-planning's reader), which the cross-check's validator shares.
"""

from __future__ import annotations

import re
from typing import Any

from blockworld.plugin import Plan, PlanStep


def from_up_plan(plan: Any) -> Plan:
    """A unified-planning SequentialPlan as bwplan's Plan (names as PDDL writes them)."""
    return Plan(
        tuple(
            PlanStep(step.action.name, tuple(str(p) for p in step.actual_parameters))
            for step in plan.actions
        )
    )


def to_up_plan(plan: Plan, problem: Any) -> Any:
    """bwplan's Plan as a unified-planning SequentialPlan over `problem`'s actions and objects."""
    from unified_planning.plans import ActionInstance, SequentialPlan

    return SequentialPlan(
        [
            ActionInstance(problem.action(step.action), [problem.object(arg) for arg in step.args])
            for step in plan.steps
        ]
    )


# Fast Downward's search log ends with "Expanded N state(s)." and "Generated N state(s).";
# other engines print other things, and then the counts stay unknown (None).
_COUNTS = {
    name: re.compile(rf"^\[[^]]*\] {name.capitalize()} (\d+) state\(s\)\.$", re.M)
    for name in ("expanded", "generated")
}


def engine_counts(log: str) -> dict[str, int | None]:
    """Expanded and generated states as the engine's log reports them, None when it does not."""
    counts = {}
    for name, pattern in _COUNTS.items():
        found = pattern.findall(log)
        counts[name] = int(found[-1]) if found else None
    return counts
