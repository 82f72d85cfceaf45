"""Cross-check planners on one problem, as a test suite wants it.

Every planner solves the problem (or proves it unsolvable); every plan is checked by two
validators that share no code: bwplan's, which applies the domain's action schemas to sets
of facts, and unified-planning's SequentialPlanValidator, which reads the PDDL text itself
(given as `task.unified` makes it safe for its reader, as the engine bridge does);
the planners that are optimal with their heuristic agree on the length, and no plan, from
any planner, is shorter than that; a planner that times out (or overruns the timeout) fails
the check with its name. The verdict is a report: the problem, a line per planner, and what
is wrong.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from .. import api
from ..errors import BwplanError, UsageError
from ..registry.entries import HEURISTICS, PLANNERS, planners_for
from ..task.ground import Task
from ..task.plan import Plan, validate_task
from ..task.unified import up_problem

DEFAULT_TIMEOUT = 60.0


@dataclass(frozen=True)
class Run:
    """One planner on the problem, and what the validators said of its plan."""

    label: str  # PLANNER or PLANNER/HEURISTIC
    status: str  # solved | unsolvable | timeout | limit | unsupported | error
    length: int | None
    expanded: int | None
    seconds: float | None  # wall time of the call
    optimal: bool  # optimal with its heuristic: its length must be the optimum
    complete: bool
    reason: str = ""
    bwplan_verdict: str = ""  # "valid", or the first failing step and why ("" without a plan)
    up_verdict: str = ""  # the same from unified-planning's validator ("-": not read)

    @property
    def valid(self) -> bool:
        """Neither validator objects ("-": unified-planning could not read the problem, which
        fails the cross-check on its own)."""
        return self.bwplan_verdict == "valid" and self.up_verdict in ("valid", "-")


@dataclass(frozen=True)
class CrossCheck:
    """The verdict on one problem: every run, and what is wrong (`ok` when nothing is)."""

    problem: str
    runs: tuple[Run, ...]
    failures: tuple[str, ...]
    timeout: float

    @property
    def ok(self) -> bool:
        return not self.failures

    @property
    def optimum(self) -> int | None:
        """The length the optimal planners agree on (None: unsolvable, or no agreement)."""
        lengths = {run.length for run in self.runs if run.optimal and run.status == "solved"}
        return lengths.pop() if len(lengths) == 1 and self.ok else None

    def report(self) -> str:
        """The problem, a line per planner, then what is wrong (each on a line of its own)."""
        count = len(self.failures)
        verdict = "passed" if self.ok else f"FAILED, {count} problem{'s' * (count > 1)}"
        rows = [("planner", "status", "length", "expanded", "seconds", "optimal", "plan")]
        for run in self.runs:
            plan = "-" if not run.bwplan_verdict else "valid" if run.valid else "INVALID"
            rows.append(
                (
                    run.label,
                    run.status,
                    _cell(run.length),
                    _cell(run.expanded),
                    _cell(None if run.seconds is None else f"{run.seconds:.3f}"),
                    "yes" if run.optimal else "no",
                    plan,
                )
            )
        widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
        lines = [f"bwplan cross-check of {self.problem}: {verdict}"]
        lines += [
            "  "
            + "  ".join(
                text.ljust(width) for text, width in zip(row, widths, strict=False)
            ).rstrip()
            for row in rows
        ]
        lines += [f"  - {failure}" for failure in self.failures]
        return "\n".join(lines)


def _cell(value: object) -> str:
    return "-" if value is None else str(value)


def _configure(label: str) -> tuple[str, Any, str | None]:
    """(planner name, planner, heuristic or None); unknown names fail before anything runs."""
    name, _, heuristic = label.partition("/")
    planner = PLANNERS.get(name)
    if heuristic:
        if not planner.uses_heuristic:
            raise UsageError(f"planner '{name}' takes no heuristic (in '{label}')")
        HEURISTICS.get(heuristic)
    return name, planner, heuristic or None


def check_labels(labels: Sequence[str]) -> None:
    """Raise UsageError for a planner or heuristic that is not installed."""
    for label in labels:
        _configure(label)


class _UPValidator:
    """unified-planning's SequentialPlanValidator on the task; each distinct plan once."""

    def __init__(self, problem: Any) -> None:
        self.problem = problem
        self.verdicts: dict[tuple[object, ...], str] = {}

    def verdict(self, plan: Plan) -> str:
        if plan.steps not in self.verdicts:
            self.verdicts[plan.steps] = self._judge(plan)
        return self.verdicts[plan.steps]

    def _judge(self, plan: Plan) -> str:
        from unified_planning.engines import ValidationResultStatus
        from unified_planning.exceptions import UPException
        from unified_planning.plans import ActionInstance, SequentialPlan
        from unified_planning.shortcuts import PlanValidator

        problem = self.problem
        try:
            steps = [
                ActionInstance(
                    problem.action(step.action), [problem.object(arg) for arg in step.args]
                )
                for step in plan.steps
            ]
        except UPException as err:
            return f"cannot read the plan: {err}"
        with PlanValidator(name="sequential_plan_validator") as validator:
            result = validator.validate(problem, SequentialPlan(steps))
        if result.status == ValidationResultStatus.VALID:
            return "valid"
        if result.inapplicable_action is not None:
            number = next(
                (
                    i
                    for i, step in enumerate(steps, 1)
                    if step is result.inapplicable_action
                    or str(step) == str(result.inapplicable_action)
                ),
                None,
            )
            where = f"step {number} " if number else ""
            return f"{where}{result.inapplicable_action} is not applicable"
        if result.reason is not None and result.reason.name == "UNSATISFIED_GOALS":
            return "the goal is not reached"
        return result.reason.name.lower().replace("_", " ") if result.reason else "invalid"


def crosscheck(
    problem: str | os.PathLike[str],
    planners: str | Sequence[str] | None = None,
    timeout: float = DEFAULT_TIMEOUT,
    domain: str | os.PathLike[str] | None = None,
) -> CrossCheck:
    """Cross-check `planners` (labels PLANNER or PLANNER/HEURISTIC; None: every installed
    planner that can take the problem, with its default heuristic; a string is split at
    commas) on a problem file.

    Unknown planner or heuristic names, and a problem file that does not read, raise the
    usual BwplanError; everything the planners do wrong is in the returned report."""
    source = os.fspath(problem)
    task = api.load(source, domain)
    explicit = planners is not None
    if isinstance(planners, str):
        planners = [label.strip() for label in planners.split(",") if label.strip()]
    labels = list(planners) if planners is not None else planners_for(task)
    configured = [(label, *_configure(label)) for label in labels]
    failures: list[str] = []
    if not configured:
        failures.append("no installed planner can take this problem")
    up = _read_for_up(task, failures)
    runs = [
        _run(task, label, name, planner, heuristic, timeout, explicit, up, failures)
        for label, name, planner, heuristic in configured
    ]
    failures += _disagreements(runs)
    return CrossCheck(source, tuple(runs), tuple(failures), timeout)


def _read_for_up(task: Task, failures: list[str]) -> _UPValidator | None:
    try:
        import unified_planning  # noqa: F401
    except ImportError:
        raise UsageError(
            "the cross-check validates every plan with unified-planning too: "
            "pip install unified-planning"
        ) from None
    from pyparsing.exceptions import ParseBaseException
    from unified_planning.exceptions import UPException

    try:
        return _UPValidator(up_problem(task))
    except (UPException, ParseBaseException, SyntaxError) as err:
        failures.append(f"unified-planning cannot read the problem, so cannot validate: {err}")
        return None


def _run(
    task: Task,
    label: str,
    name: str,
    planner: Any,
    heuristic: str | None,
    timeout: float,
    explicit: bool,
    up: _UPValidator | None,
    failures: list[str],
) -> Run:
    optimal, complete = bool(planner.optimal), bool(planner.complete)
    reason = planner.supports(task)
    if reason:
        if explicit:
            failures.append(f"{label} cannot take this problem: {reason}")
        return Run(label, "unsupported", None, None, None, optimal, complete, reason)
    start = time.perf_counter()
    try:
        result = api.solve(task, name, heuristic, timeout=timeout)
    except BwplanError as err:
        failures.append(f"{label} failed: {err}")
        return Run(
            label, "error", None, None, time.perf_counter() - start, optimal, complete, str(err)
        )
    seconds = time.perf_counter() - start
    if result.heuristic is not None:
        optimal = optimal and bool(HEURISTICS.get(result.heuristic).admissible)
    status = result.status
    if status == "timeout":
        failures.append(f"{label} timed out: no answer within --bwplan-timeout {timeout:g} s")
    elif seconds > timeout:  # it ignored the limit: caught by the clock, not by the planner
        failures.append(
            f"{label} timed out: it returned after {seconds:.1f} s, beyond "
            f"--bwplan-timeout {timeout:g} s"
        )
    ours = theirs = ""
    if result.plan is not None:
        verdict = validate_task(task, result.plan)
        ours = "valid" if verdict.valid else verdict.message
        theirs = "-" if up is None else up.verdict(result.plan)
        for validator, said in (
            ("bwplan's validator", ours),
            ("unified-planning's validator", theirs),
        ):
            if said not in ("valid", "-"):
                failures.append(f"{label}: invalid plan ({validator}): {said}")
    return Run(
        label,
        status,
        result.length,
        result.expanded,
        seconds,
        optimal,
        complete,
        result.reason,
        ours,
        theirs,
    )


def _disagreements(runs: list[Run]) -> list[str]:
    """Answers that cannot all be right. A valid plan shows the problem solvable and bounds
    the optimum: an optimal planner with a longer plan, or any "unsolvable", is wrong. A
    planner that gave up (`limit`) fails, except an incomplete one on a problem that a
    complete planner proved unsolvable."""
    found: list[str] = []
    valid = [run for run in runs if run.status == "solved" and run.valid]
    shortest = min(valid, key=lambda run: run.length or 0) if valid else None
    proven = not valid and any(run.status == "unsolvable" and run.complete for run in runs)
    for run in runs:
        if (
            shortest is not None
            and run.status == "solved"
            and run.optimal
            and (run.length or 0) > (shortest.length or 0)
        ):
            found.append(
                f"{run.label} claims to be optimal but its plan has {run.length} moves, "
                f"and {shortest.label} found a valid plan of {shortest.length}"
            )
        if shortest is not None and run.status == "unsolvable":
            found.append(
                f"{run.label} says the problem is unsolvable, but {shortest.label} "
                f"found a valid plan of {shortest.length} moves"
            )
        if run.status == "limit" and not (proven and not run.complete):
            found.append(f"{run.label} stopped without an answer: {run.reason}")
    return found
