"""Reading a problem: parse, check against its domain, ground into a `Task`.

`bw.load` is the public door for files, `load_text` (in `blockworld.plugin`) for PDDL text a
plugin makes; the rest are the helpers they and `bwplan check` share. The domain is the one
given, else a `domain.pddl` beside the problem, else the built-in blockworld domain when the
problem names it.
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


def _model(text: str, source: str, kind: type[M], what: str = "file") -> M:
    model = parse_pddl(text, source)
    if not isinstance(model, kind):
        found = "a domain" if isinstance(model, Domain) else "a problem"
        raise InputError(
            f"expected a {kind.__name__.lower()} {what}, found {found}",
            source,
            model.pos.line,
            model.pos.column,
        )
    return model


def _read_model(path: str | Path, kind: type[M]) -> M:
    return _model(read_text(path), str(path), kind)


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


def load_text(
    problem: str, source: str = "<string>", domain: str | None = None, strict: bool = False
) -> Task:
    """A problem's PDDL text read, checked and grounded, as `load_task` reads a file.

    `source` names the text in error messages (`SOURCE:LINE:COL: ...`); `domain` is the
    domain's PDDL text (named `SOURCE (domain)`), or None for the built-in blockworld domain,
    which the problem must then name. Raises what `bw.load` raises: `InputError` (a
    `ParseError`, `SemanticError` or `StateError`) at the fault.
    """
    model = _model(problem, source, Problem, "text")
    if domain is not None:
        checked = _model(domain, f"{source} (domain)", Domain, "text")
    elif model.domain_name == builtin_domain().name:
        checked = builtin_domain()
    else:
        raise InputError(
            f"problem is for domain '{model.domain_name}': give its text as `domain`",
            source,
            model.domain_pos.line,
            model.domain_pos.column,
        )
    warnings: list[InputWarning] = []
    return ground(checked, model, check_domain(checked, strict, warnings), strict, warnings)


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
