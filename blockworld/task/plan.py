"""Plans: the sas_plan file format, and a validator independent of the vector code.

The validator reads the domain's action schemas and applies them to sets of ground facts,
as the PDDL semantics says (`pddl.evaluate`: ADL conditions, conditional and universal
effects, derived predicates, total-cost): it shares nothing with the S(x) search it checks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..errors import SemanticError
from ..pddl.evaluate import Change, Fact, Semantics, Undefined, ground, show
from ..pddl.model import Action, Domain, PlanStep, Problem
from ..pddl.syntax import parse_plan, read_text
from .world import Move, World

if TYPE_CHECKING:
    from .ground import Task


@dataclass(frozen=True)
class Plan:
    """A sequential plan: ground actions, applied one after another.

    `str(step)` is the step as a plan file writes it, `(move b3 b2 p2)`; `step.action` is the
    action's name and `step.args` its objects.
    """

    steps: tuple[PlanStep, ...]

    @property
    def cost(self) -> int:
        """The number of steps (every action costs 1)."""
        return len(self.steps)

    @classmethod
    def from_moves(cls, world: World, moves: tuple[Move, ...]) -> Plan:
        return cls(tuple(PlanStep("move", world.move_names(m)) for m in moves))

    def paper_notation(self) -> list[str]:
        """`MOVE(b3,b2,p2)` for each step, as the paper writes them."""
        return [f"{s.action.upper()}({','.join(s.args)})" for s in self.steps]

    def to_sas(self) -> str:
        """The plan file text, as Fast Downward writes `sas_plan`."""
        lines = [str(step) for step in self.steps]
        lines.append(f"; cost = {self.cost} (unit cost)")
        return "\n".join(lines) + "\n"


def read_plan(path: str) -> Plan:
    return Plan(parse_plan(read_text(path), str(path)))


@dataclass(frozen=True)
class Validation:
    """A validator's verdict on a plan."""

    valid: bool
    message: str
    """`plan valid: ...`, or the first step that fails and why (or the goal not reached)."""
    failed_step: int | None = None
    """The first failing step, from 1; None when the plan is valid or only misses the goal."""


def validate_task(task: Task, plan: Plan) -> Validation:
    """`validate` on a loaded Task, with the free facts bwplan derived when the file has none."""
    initial = {ground(a, {}) for a in task.problem.init}
    if task.world is not None and task.initial is not None:
        initial |= task.world.facts(task.initial)
    return validate(task.domain, task.problem, plan, initial)


def _step_error(step: PlanStep, actions: dict[str, Action], semantics: Semantics) -> str | None:
    """Why a step is not an action of the domain applied to objects of the right types."""
    action = actions.get(step.action)
    if action is None:
        return f"the domain has no action '{step.action}'"
    if len(step.args) != len(action.parameters):
        return f"'{step.action}' takes {len(action.parameters)} arguments, {len(step.args)} given"
    for arg, param in zip(step.args, action.parameters, strict=False):
        if arg not in semantics.object_type:
            return f"unknown object '{arg}'"
        if not semantics.types.is_subtype(semantics.object_type[arg], param.type):
            return f"'{arg}' is a {semantics.object_type[arg]}, {param.name} must be a {param.type}"
    return None


def check_steps(domain: Domain, problem: Problem, plan: Plan, source: str) -> None:
    """A plan file whose step names no domain action, or wrong objects, is an input error."""
    semantics = Semantics(domain, problem)
    actions = {a.name: a for a in domain.actions}
    for number, step in enumerate(plan.steps, 1):
        message = _step_error(step, actions, semantics)
        if message:
            raise SemanticError(
                f"step {number} {step}: {message}", source, step.pos.line, step.pos.column
            )


def validate(
    domain: Domain, problem: Problem, plan: Plan, initial: set[Fact] | None = None
) -> Validation:
    """Apply the plan step by step from `initial` (default: the problem's init facts);
    say the first step that fails and why."""
    semantics = Semantics(domain, problem)
    actions = {a.name: a for a in domain.actions}
    facts = initial if initial is not None else {ground(a, {}) for a in problem.init}
    cost = 0.0
    for number, step in enumerate(plan.steps, 1):
        where = f"step {number} {step}"
        message = _step_error(step, actions, semantics)
        if message:
            return Validation(False, f"{where}: {message}", number)
        action = actions[step.action]
        bind = {p.name: a for p, a in zip(action.parameters, step.args, strict=False)}
        state = semantics.closure(facts)
        failed = semantics.holds(action.precondition, state, bind)
        if failed is not None:
            return Validation(False, f"{where}: precondition {show(failed, bind)} is false", number)
        try:
            change = semantics.change(action.effect, state, bind, Change())
        except Undefined as err:
            return Validation(False, f"{where}: {err}", number)
        facts = (facts - change.deletes) | change.adds
        cost += change.cost
    failed = semantics.holds(problem.goal, semantics.closure(facts), {})
    if failed is not None:
        return Validation(
            False, f"after {plan.cost} steps the goal {show(failed, {})} is not reached"
        )
    costs = f", total-cost {cost:g}" if domain.functions else ""
    return Validation(True, f"plan valid: {plan.cost} steps reach the goal{costs}")
