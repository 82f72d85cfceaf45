"""The `up` planner family: one bwplan planner per installed unified-planning OneshotPlanner.

Each member declares what it is, as bwplan's own planners do: `optimal` is the engine's own
claim (OptimalityGuarantee.SOLVED_OPTIMALLY); `complete` is claimed only for optimal engines,
since an optimal planner must find a plan whenever one exists and unified-planning declares
nothing about completeness otherwise; no member takes a bwplan heuristic. An engine that
cannot take a problem as read (equality, negative preconditions, ...) gets it grounded and
compiled first; when even that is not enough the problem is reported unsupported.

Results map back to bwplan's statuses: SOLVED_* -> solved, UNSOLVABLE_PROVEN -> unsolvable,
TIMEOUT -> timeout, MEMOUT and UNSOLVABLE_INCOMPLETELY (the engine stopped without a plan or a
proof) -> limit. Expanded and generated counts come from the engine's log when it prints
them in Fast Downward's format, or from its metrics `expanded` and `generated` (the
`bwplan` engine's); otherwise they are unknown (None). `seconds` is the wall
time of the engine's solve call (including starting its process), not of reading the PDDL.
"""

from __future__ import annotations

import time
from typing import Any

from blockworld.plugin import (
    BwplanError,
    ExitCode,
    HeuristicFn,
    Limits,
    PlannerFamily,
    SearchObserver,
    SearchResult,
    Status,
    Task,
    UsageError,
    up_problem,
)

from .convert import engine_counts, from_up_plan

# Tried in this order until the engine supports what is left of the problem.
_COMPILATIONS = ("GROUNDING", "NEGATIVE_CONDITIONS_REMOVING")


class EngineError(BwplanError):
    """The engine failed (crashed, or rejected a problem it said it supports)."""

    exit_code = ExitCode.INTERNAL


def _environment() -> Any:
    from unified_planning.shortcuts import get_environment

    environment = get_environment()
    environment.credits_stream = None  # engines' credits would otherwise go to stdout
    return environment


def _log_text(result: Any) -> str:
    return "\n".join(message.message for message in result.log_messages or ())


class UPPlanner:
    """One unified-planning engine as a bwplan planner (`up:ENGINE`)."""

    uses_heuristic = False
    problems = (
        "PDDL problems unified-planning reads and the engine supports (grounded "
        "first when the engine lacks equality or negative preconditions)"
    )

    def __init__(self, engine: str) -> None:
        from unified_planning.engines import OptimalityGuarantee

        self.engine = engine
        self.name = f"up:{engine}"
        self._engine_class = _environment().factory.engine(engine)
        self.optimal = bool(self._engine_class.satisfies(OptimalityGuarantee.SOLVED_OPTIMALLY))
        self.complete = self.optimal
        self.description = (
            f"unified-planning engine '{engine}' ({'optimal' if self.optimal else 'satisficing'})"
        )
        self._prepared: tuple[Task, object] | None = None

    def prepare(self, task: Task) -> Any:
        """(problem the engine takes, [compiler results to map the plan back]) or a reason."""
        if self._prepared is not None and self._prepared[0] is task:
            return self._prepared[1]
        self._prepared = (task, self._prepare(task))
        return self._prepared[1]

    def _prepare(self, task: Task) -> Any:
        from pyparsing.exceptions import ParseBaseException
        from unified_planning.engines import CompilationKind
        from unified_planning.exceptions import UPException
        from unified_planning.shortcuts import Compiler

        try:
            problem = up_problem(task)
        # UP's reader raises pyparsing's errors, and SyntaxError for what it cannot build.
        except (UPException, ParseBaseException, SyntaxError) as err:
            return f"unified-planning cannot read it: {err}"
        # An engine that can tell by structure (bwplan's own) says why it cannot take it.
        why_not = getattr(self._engine_class, "why_not", None)
        reason = why_not(problem) if why_not is not None else None
        if reason:
            return f"engine '{self.engine}' cannot take it: {reason}"
        compiled: list[Any] = []
        for kind_name in _COMPILATIONS:
            if self._engine_class.supports(problem.kind):
                return problem, compiled
            kind = getattr(CompilationKind, kind_name)
            try:
                with Compiler(problem_kind=problem.kind, compilation_kind=kind) as compiler:
                    result = compiler.compile(problem, kind)
            except UPException as err:
                return (
                    f"engine '{self.engine}' does not support it "
                    f"and {kind_name.lower()} failed: {err}"
                )
            compiled.append(result)
            problem = result.problem
        if self._engine_class.supports(problem.kind):
            return problem, compiled
        return (
            f"engine '{self.engine}' does not support its features even after grounding: "
            + ", ".join(sorted(problem.kind.features))
        )

    def supports(self, task: Task) -> str | None:
        prepared = self.prepare(task)
        return prepared if isinstance(prepared, str) else None

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None = None,
        limits: Limits = Limits(),
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        from unified_planning.engines import PlanGenerationResultStatus as UPStatus
        from unified_planning.shortcuts import OneshotPlanner

        if limits.max_expansions is not None or limits.max_memory_mb is not None:
            raise UsageError(
                f"planner '{self.name}' takes --timeout, not --max-expansions or --max-memory"
            )
        if options:
            raise UsageError(f"planner '{self.name}' takes no option {', '.join(options)}")
        prepared = self.prepare(task)
        if isinstance(prepared, str):
            raise UsageError(f"planner '{self.name}' cannot take this problem: {prepared}")
        problem, compiled = prepared
        start = time.perf_counter()
        with OneshotPlanner(name=self.engine) as engine:
            result = engine.solve(problem, timeout=limits.timeout)
        seconds = time.perf_counter() - start
        log = _log_text(result)
        counts = engine_counts(log)
        for name in counts:  # an engine that reports them as metrics (bwplan's does)
            if counts[name] is None and (result.metrics or {}).get(name, "").isdigit():
                counts[name] = int(result.metrics[name])
        status = result.status
        if status in (UPStatus.SOLVED_SATISFICING, UPStatus.SOLVED_OPTIMALLY):
            plan = result.plan
            for step in reversed(compiled):
                plan = plan.replace_action_instances(step.map_back_action_instance)
            return SearchResult(
                "solved", from_up_plan(plan), counts["expanded"], counts["generated"], seconds
            )
        if status == UPStatus.UNSOLVABLE_PROVEN:
            return SearchResult(
                "unsolvable", None, counts["expanded"], counts["generated"], seconds
            )
        stopped: dict[Any, tuple[Status, str]] = {
            UPStatus.TIMEOUT: ("timeout", f"reached --timeout {limits.timeout:g} s"),
            UPStatus.MEMOUT: ("limit", f"engine '{self.engine}' ran out of memory"),
            UPStatus.UNSOLVABLE_INCOMPLETELY: (
                "limit",
                f"engine '{self.engine}' stopped without a plan or a proof",
            ),
        }
        if status in stopped:
            return SearchResult(
                stopped[status][0],
                None,
                counts["expanded"],
                counts["generated"],
                seconds,
                reason=stopped[status][1],
            )
        tail = "\n".join(log.strip().splitlines()[-5:])
        raise EngineError(
            f"engine '{self.engine}' failed with {status.name}" + (f":\n{tail}" if tail else "")
        )


class UPFamily:
    """Answers `up:ENGINE` for every installed OneshotPlanner engine (meta-engines excluded)."""

    install_hint = (
        "no unified-planning engine is installed: pip install up-fast-downward "
        "(optimal and satisficing), or another up-* engine package"
    )

    def members(self) -> list[str]:
        from unified_planning.engines.meta_engine import MetaEngine

        factory = _environment().factory
        return [
            name
            for name in factory.engines
            if factory.engine(name).is_oneshot_planner()
            and not issubclass(factory.engine(name), MetaEngine)
        ]

    def __init__(self) -> None:
        self._planners: dict[str, UPPlanner] = {}

    def resolve(self, member: str) -> UPPlanner:
        """One planner per engine, so a problem prepared for `supports` is reused by `solve`."""
        if member not in self._planners:
            self._planners[member] = UPPlanner(member)
        return self._planners[member]


FAMILY: PlannerFamily = UPFamily()  # typed by its contract, so mypy checks the bridge keeps it
