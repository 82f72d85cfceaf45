"""The public entry points: load a problem, solve it with any registered planner."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .errors import BwplanError, InputError, UsageError
from .task.ground import Task, builtin_domain, ground
from .pddl.check import InputWarning, check_domain, check_problem
from .pddl.model import Domain, Problem
from .pddl.syntax import parse_pddl, read_text
from .task.plan import Plan
from .registry.entries import DEFAULT_HEURISTIC, DEFAULT_PLANNER, HEURISTICS, PLANNERS
from .search import Limits, SearchObserver


def _read_model(path: str | Path, kind: type = object):
    model = parse_pddl(read_text(path), str(path))
    if not isinstance(model, kind):
        found = "a domain" if isinstance(model, Domain) else "a problem"
        raise InputError(f"expected a {kind.__name__.lower()} file, found {found}", str(path),
                         model.pos.line, model.pos.column)
    return model


def find_domain(problem_path: str | Path, problem: Problem, domain_path: str | Path | None) -> Domain:
    """--domain if given; else domain.pddl beside the problem; else the built-in blockworld."""
    if domain_path is not None:
        return _read_model(domain_path, Domain)
    beside = Path(problem_path).with_name("domain.pddl")
    if beside.is_file() and beside.resolve() != Path(problem_path).resolve():
        return _read_model(beside, Domain)
    if problem.domain_name == builtin_domain().name:
        return builtin_domain()
    raise InputError(f"problem is for domain '{problem.domain_name}': give its file with --domain "
                     f"(or put it beside the problem as domain.pddl)", problem.source,
                     problem.domain_pos.line, problem.domain_pos.column)


def load_task(problem_path: str | Path, domain_path: str | Path | None = None,
              strict: bool = False) -> Task:
    """Read, check and ground; `strict` makes an undeclared requirement an error."""
    problem = _read_model(problem_path, Problem)
    domain = find_domain(problem_path, problem, domain_path)
    warnings = []
    return ground(domain, problem, check_domain(domain, strict, warnings), strict, warnings)


def read_checked(path: str | Path, domain_path: str | Path | None = None, strict: bool = False
                 ) -> tuple[Domain | Problem, list[InputWarning]]:
    """A domain or problem file, checked (a problem against its domain, found as `run` does)."""
    model = _read_model(path)
    warnings: list[InputWarning] = []
    if isinstance(model, Domain):
        check_domain(model, strict, warnings)
    else:
        domain = find_domain(path, model, domain_path)
        check_problem(model, domain, check_domain(domain, strict, warnings), strict, warnings)
    return model, warnings


def planners_for(task: Task) -> list[str]:
    """The installed planners that can take the task (plugins that fail to load are left out)."""
    able = []
    for name in PLANNERS.names():
        try:
            if PLANNERS.get(name).supports(task) is None:
                able.append(name)
        except BwplanError:
            continue
    return able


@dataclass
class Result:
    status: str
    planner: str
    heuristic: str | None
    plan: Plan | None
    expanded: int | None   # None when the planner does not report it (some plugins)
    generated: int | None
    seconds: float
    reason: str = ""
    extra: dict = field(default_factory=dict)

    @property
    def length(self) -> int | None:
        return None if self.plan is None else self.plan.cost


def solve(task: Task, planner: str = DEFAULT_PLANNER, heuristic: str | None = None,
          limits: Limits = Limits(), observer: SearchObserver | None = None, **options) -> Result:
    """Check that the planner supports the task, then run it (heuristic None: the default)."""
    engine = PLANNERS.get(planner)
    reason = engine.supports(task)
    if reason:
        able = planners_for(task)
        if able:
            hint = f"planners that can: {', '.join(able)}"
        elif any(name.startswith("up:") for name in PLANNERS.names()):
            hint = "no installed planner can"
        else:
            hint = ("no installed planner can; the up: planners (unified-planning) take most "
                    "STRIPS and ADL domains: pip install -e plugins/bwplan-up")
        raise UsageError(f"planner '{planner}' cannot take this problem: {reason}; {hint}")
    heuristic_fn, heuristic_name = None, None
    if engine.uses_heuristic:
        info = HEURISTICS.get(heuristic or DEFAULT_HEURISTIC)
        heuristic_fn, heuristic_name = info.make(task.world, task.goal), info.name
    found = engine.solve(task, heuristic_fn, limits, observer, **options)
    plan = found.plan
    if plan is not None and not isinstance(plan, Plan):
        plan = Plan.from_moves(task.world, plan)
    return Result(found.status, planner, heuristic_name, plan, found.expanded, found.generated,
                  found.seconds, found.reason, found.extra)
