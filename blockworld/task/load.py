"""Reading a problem: parse, check against its domain, ground into a `Task`.

`bw.load` is the public door; these are the helpers it and `bwplan check` share. The domain
is the one given, else a `domain.pddl` beside the problem, else the built-in blockworld
domain when the problem names it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TypeVar

from ..errors import InputError
from ..pddl.check import InputWarning, check_domain, check_problem
from ..pddl.model import Domain, Problem
from ..pddl.syntax import parse_pddl, read_text
from .ground import Task, builtin_domain, ground

M = TypeVar("M", Domain, Problem)


def _read_model(path: str | Path, kind: type[M]) -> M:
    model = parse_pddl(read_text(path), str(path))
    if not isinstance(model, kind):
        found = "a domain" if isinstance(model, Domain) else "a problem"
        raise InputError(
            f"expected a {kind.__name__.lower()} file, found {found}",
            str(path),
            model.pos.line,
            model.pos.column,
        )
    return model


def find_domain(
    problem_path: str | Path, problem: Problem, domain_path: str | Path | None
) -> Domain:
    """--domain if given; else domain.pddl beside the problem; else the built-in blockworld."""
    if domain_path is not None:
        return _read_model(domain_path, Domain)
    beside = Path(problem_path).with_name("domain.pddl")
    if beside.is_file() and beside.resolve() != Path(problem_path).resolve():
        return _read_model(beside, Domain)
    if problem.domain_name == builtin_domain().name:
        return builtin_domain()
    raise InputError(
        f"problem is for domain '{problem.domain_name}': give its file with --domain "
        f"(or put it beside the problem as domain.pddl)",
        problem.source,
        problem.domain_pos.line,
        problem.domain_pos.column,
    )


def load_task(
    problem_path: str | Path, domain_path: str | Path | None = None, strict: bool = False
) -> Task:
    """Read, check and ground; `strict` makes an undeclared requirement an error."""
    problem = _read_model(problem_path, Problem)
    domain = find_domain(problem_path, problem, domain_path)
    warnings: list[InputWarning] = []
    return ground(domain, problem, check_domain(domain, strict, warnings), strict, warnings)


def _read_any(path: str | Path) -> Domain | Problem:
    return parse_pddl(read_text(path), str(path))


def read_checked(
    path: str | Path, domain_path: str | Path | None = None, strict: bool = False
) -> tuple[Domain | Problem, list[InputWarning]]:
    """A domain or problem file, checked (a problem against its domain, found as `run` does)."""
    model = _read_any(path)
    warnings: list[InputWarning] = []
    if isinstance(model, Domain):
        check_domain(model, strict, warnings)
    else:
        domain = find_domain(path, model, domain_path)
        check_problem(model, domain, check_domain(domain, strict, warnings), strict, warnings)
    return model, warnings
