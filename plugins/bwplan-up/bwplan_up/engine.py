"""bwplan as a unified-planning engine: `OneshotPlanner(name="bwplan")`, optimal.

It takes the two blocks worlds `shape` recognises (this project's MOVE world and the
IPC-2000 four-operator world, whatever their names), solves them with bwplan's A* and its
default admissible heuristic, and answers in the problem's own actions (`translate` says
how, with the proof that the four-operator plans are optimal too).

`supports` answers for a `ProblemKind` as unified-planning asks (the factory passes kinds);
a kind cannot tell a blocks world from Gripper, so given the `Problem` itself it also checks
the structure. Asked to solve a problem of another shape, the engine raises
`UPUnsupportedProblemTypeError` saying why. The factory lists the engine after those it
already had, so where it picks an engine by kind alone its choice stays what it was.

Statuses: SOLVED_OPTIMALLY when every search ran to the end (A* with an admissible
heuristic proves optimality); SOLVED_SATISFICING when time ran out after a plan was found
but before the searches that could shorten it by one step (a goal that may end with a block
in the hand); UNSOLVABLE_PROVEN when no candidate has a plan; TIMEOUT when `timeout`
seconds passed first; MEMOUT when the search stopped at a memory limit.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from typing import IO, Any

from unified_planning.engines import Engine, OptimalityGuarantee, PlanGenerationResult
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.mixins import OneshotPlannerMixin
from unified_planning.exceptions import UPUnsupportedProblemTypeError
from unified_planning.model import AbstractProblem, Problem, ProblemKind
from unified_planning.plans import SequentialPlan

from .shape import NotBlocksWorld, recognise
from .translate import Candidate, Translation, translate

PLANNER = "astar"  # bwplan's optimal search; its default heuristic is admissible


@functools.cache
def _proves_optimal(heuristic: str | None) -> bool:
    """bwplan's own declaration: A* is optimal with an admissible heuristic."""
    import blockworld as bw

    admissible = {h.name: h.admissible for h in bw.list_heuristics()}
    return heuristic is None or admissible.get(heuristic, False)


class BwplanEngine(Engine, OneshotPlannerMixin):  # type: ignore[misc]
    """Optimal blocks-world planning (bwplan) for unified-planning problems."""

    def __init__(self, **options: Any) -> None:
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)
        if options:
            raise UPUnsupportedProblemTypeError(f"bwplan takes no options: {', '.join(options)}")

    @property
    def name(self) -> str:
        return "bwplan"

    @staticmethod
    def supported_kind() -> ProblemKind:
        kind = ProblemKind()
        kind.set_problem_class("ACTION_BASED")
        kind.set_typing("FLAT_TYPING")
        kind.set_typing("HIERARCHICAL_TYPING")
        kind.set_conditions_kind("NEGATIVE_CONDITIONS")  # MOVE's x != z
        kind.set_conditions_kind("EQUALITIES")
        kind.set_quality_metrics("PLAN_LENGTH")
        return kind

    @staticmethod
    def supports(problem_kind: ProblemKind | AbstractProblem) -> bool:
        """For a kind, whether it is within `supported_kind`; for a problem, also whether
        its structure is one of the two blocks worlds."""
        if isinstance(problem_kind, ProblemKind):
            return bool(problem_kind <= BwplanEngine.supported_kind())
        return bool(BwplanEngine.why_not(problem_kind) is None)

    @staticmethod
    def why_not(problem: AbstractProblem) -> str | None:
        """Why bwplan cannot take the problem (its features, its shape or its initial
        state), or None when it can."""
        try:
            _translation(problem)
        except NotBlocksWorld as err:
            return str(err)
        return None

    @staticmethod
    def satisfies(optimality_guarantee: OptimalityGuarantee) -> bool:
        return True  # optimal, hence also satisficing

    def _solve(
        self,
        problem: AbstractProblem,
        heuristic: Callable[[Any], float | None] | None = None,
        timeout: float | None = None,
        output_stream: IO[str] | None = None,
    ) -> PlanGenerationResult:
        try:
            translation = _translation(problem)
        except NotBlocksWorld as err:
            raise UPUnsupportedProblemTypeError(
                f"bwplan cannot take problem '{problem.name}': {err}"
            ) from None
        if heuristic is not None:
            self._log(output_stream, "the heuristic given is ignored: bwplan uses its own")
        return _Search(self, translation, timeout, output_stream).run()

    @staticmethod
    def _log(stream: IO[str] | None, line: str) -> None:
        if stream is not None:
            stream.write(f"bwplan: {line}\n")


def _translation(problem: AbstractProblem) -> Translation:
    """The problem as move problems, or NotBlocksWorld saying why it cannot be."""
    if not isinstance(problem, Problem):
        raise NotBlocksWorld(f"it is a {type(problem).__name__}, not a Problem")
    if not BwplanEngine.supports(problem.kind):
        extra = set(problem.kind.features) - set(BwplanEngine.supported_kind().features)
        raise NotBlocksWorld("it uses features no blocks world has: " + ", ".join(sorted(extra)))
    return translate(problem, recognise(problem))


class _Search:
    """The candidates' searches under one deadline; the best plan wins."""

    def __init__(
        self,
        engine: BwplanEngine,
        translation: Translation,
        timeout: float | None,
        stream: IO[str] | None,
    ) -> None:
        self.engine, self.translation, self.stream = engine, translation, stream
        self.start = time.perf_counter()
        self.deadline = None if timeout is None else self.start + timeout
        self.expanded = self.generated = 0
        self.best: tuple[int, Candidate, Any] | None = None  # (length, candidate, move plan)

    def result(self, status: Status, reason: str = "") -> PlanGenerationResult:
        plan = None
        if self.best is not None and status in (Status.SOLVED_OPTIMALLY, Status.SOLVED_SATISFICING):
            _, candidate, moves = self.best
            plan = SequentialPlan(self.translation.actions(candidate, moves))
        metrics = {
            "engine_internal_time": f"{time.perf_counter() - self.start:.6f}",
            "expanded": str(self.expanded),
            "generated": str(self.generated),
        }
        if reason:
            BwplanEngine._log(self.stream, reason)
        return PlanGenerationResult(status, plan, self.engine.name, metrics)

    def run(self) -> PlanGenerationResult:
        import blockworld as bw

        translation = self.translation
        if translation.unsolvable:
            return self.result(Status.UNSOLVABLE_PROVEN, translation.unsolvable)
        proven, floor = True, 0  # floor: no candidate left can be shorter
        for candidate in translation.candidates:
            if self.best is not None and self.best[0] <= floor:
                break
            remaining = None if self.deadline is None else self.deadline - time.perf_counter()
            if remaining is not None and remaining <= 0:
                return self._stopped(Status.TIMEOUT, "reached the timeout")
            try:
                task = translation.task(candidate)
            except bw.StateError:  # the goal contradicts itself: no plan reaches it
                found = None
            else:
                found = bw.solve(task, PLANNER, timeout=remaining)
                self.expanded += found.expanded or 0
                self.generated += found.generated or 0
                proven = proven and _proves_optimal(found.heuristic)
                if found.status == "timeout":
                    return self._stopped(Status.TIMEOUT, found.reason)
                if found.status == "limit":
                    return self._stopped(Status.MEMOUT, found.reason)
            solved = found is not None and found.status == "solved" and found.plan is not None
            if solved:
                assert found is not None and found.plan is not None
                length = translation.length(candidate, found.plan)
                if self.best is None or length < self.best[0]:
                    self.best = (length, candidate, found.plan)
            if candidate.lift is None:
                # The hand-empty plan comes first: a final lift saves at most one step on
                # it, and without it no lift has a plan either (translate's proof).
                if not solved:
                    break
                floor = self.best[0] - 1 if self.best else 0
        if self.best is None:
            return self.result(Status.UNSOLVABLE_PROVEN, "no plan reaches the goal")
        return self.result(Status.SOLVED_OPTIMALLY if proven else Status.SOLVED_SATISFICING)

    def _stopped(self, status: Status, reason: str) -> PlanGenerationResult:
        """Out of time or memory: a plan already found is returned, not proven optimal."""
        if self.best is not None:
            return self.result(Status.SOLVED_SATISFICING, reason)
        return self.result(status, reason)
