"""The pytest plugin (entry point `pytest11`, name `bwplan`): cross-check planners in tests.

    pytest --bwplan-crosscheck DIR [--bwplan-planners astar,idastar] [--bwplan-timeout S]

collects every problem file under DIR (`*.pddl` that is not a domain) as one test item,
named by the file; each runs `blockworld.testing.crosscheck`. Given alone, the option checks
DIR only; with test paths as well, both run. The fixture `bwplan_crosscheck` does the same
from a hand-written test. A failure reads like a report: the problem, a line per planner,
and what is wrong.

pytest imports this module in every session where bwplan is installed, so it imports
nothing of bwplan at module level: the cross-check is imported when an item runs.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

if TYPE_CHECKING:
    from .crosscheck import CrossCheck

_DOMAIN_FILE = re.compile(r"^\s*\(\s*define\s*\(\s*domain\b", re.IGNORECASE | re.MULTILINE)
_COMMENT = re.compile(r";[^\n]*")


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("bwplan", "bwplan planner cross-check")
    group.addoption(
        "--bwplan-crosscheck",
        action="append",
        default=[],
        metavar="DIR",
        help="cross-check planners on every problem file under DIR (repeatable): "
        "one test item per file",
    )
    group.addoption(
        "--bwplan-planners",
        metavar="LIST",
        help="comma-separated planners, PLANNER or PLANNER/HEURISTIC (default: "
        "every installed planner that can take the problem)",
    )
    group.addoption(
        "--bwplan-timeout",
        type=float,
        default=60.0,
        metavar="S",
        help="seconds each planner may take on each problem (default: 60)",
    )


def pytest_configure(config: pytest.Config) -> None:
    folders = config.getoption("bwplan_crosscheck")
    timeout = config.getoption("bwplan_timeout")
    if timeout is not None and not timeout > 0:
        raise pytest.UsageError(f"--bwplan-timeout must be positive, got {timeout:g}")
    if not folders:
        return
    labels = _planners(config)
    if labels is not None:  # a misspelt planner is a usage error, not a failure per file
        from ..errors import BwplanError
        from .crosscheck import check_labels

        try:
            check_labels(labels)
        except BwplanError as err:
            raise pytest.UsageError(f"--bwplan-planners: {err}") from None
    if config.args_source == pytest.Config.ArgsSource.ARGS:
        config.args.extend(folders)  # the tests asked for, and the cross-check
    else:
        config.args[:] = folders  # `pytest --bwplan-crosscheck DIR` checks DIR alone


def _planners(config: pytest.Config) -> list[str] | None:
    given = config.getoption("bwplan_planners")
    return None if not given else [label.strip() for label in given.split(",") if label.strip()]


def _is_problem(path: Path) -> bool:
    """A .pddl file that does not define a domain (a file that does not read is a problem
    file with an error, and its item fails saying so)."""
    try:
        text = path.read_text(errors="replace")
    except OSError:
        return True
    return not _DOMAIN_FILE.search(_COMMENT.sub("", text))


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    given = parent.config.getoption("bwplan_crosscheck")
    if not given or file_path.suffix.lower() != ".pddl":
        return None
    folders = [Path(folder).resolve() for folder in given]
    path = file_path.resolve()
    if any(path == folder or folder in path.parents for folder in folders) and _is_problem(path):
        return ProblemFile.from_parent(parent, path=file_path)
    return None


class ProblemFile(pytest.File):
    def collect(self) -> list[pytest.Item]:
        return [CrossCheckItem.from_parent(self, name=self.path.name)]


class CrossCheckFailed(Exception):
    """The cross-check's report, raised to fail the item."""


def _check(
    config: pytest.Config,
    problem: str | os.PathLike[str],
    planners: Sequence[str] | None,
    timeout: float | None,
    domain: str | os.PathLike[str] | None,
) -> CrossCheck:
    from ..errors import BwplanError
    from .crosscheck import crosscheck

    try:
        result = crosscheck(
            problem,
            _planners(config) if planners is None else planners,
            config.getoption("bwplan_timeout") if timeout is None else timeout,
            domain,
        )
    except BwplanError as err:  # unreadable problem, unknown planner: one line, no traceback
        raise CrossCheckFailed(f"bwplan cross-check of {os.fspath(problem)}: {err}") from None
    if not result.ok:
        raise CrossCheckFailed(result.report())
    return result


class CrossCheckItem(pytest.Item):
    """One problem file, cross-checked by the planners of --bwplan-planners."""

    def runtest(self) -> None:
        shown = os.path.relpath(self.path)  # as the user named it, when below the working dir
        _check(self.config, self.path if shown.startswith("..") else shown, None, None, None)

    def repr_failure(
        self, excinfo: pytest.ExceptionInfo[BaseException], style: str | None = None
    ) -> str:
        if isinstance(excinfo.value, CrossCheckFailed):
            return str(excinfo.value)
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int | None, str]:
        return self.path, None, f"bwplan cross-check: {self.name}"


@pytest.fixture
def bwplan_crosscheck(request: pytest.FixtureRequest) -> Callable[..., CrossCheck]:
    """Cross-check planners on a problem file from a test; fails the test with the report.

        def test_mine(bwplan_crosscheck):
            bwplan_crosscheck("problems/mine.pddl", planners=["astar", "my-planner"])

    `planners` defaults to --bwplan-planners, else every installed planner that can take
    the problem; `timeout` to --bwplan-timeout; `domain` is found as `bwplan run` finds it.
    Returns the cross-check (its `runs`, and `optimum`) when it passes."""
    config = request.config

    def check(
        problem: str | os.PathLike[str],
        planners: Sequence[str] | None = None,
        *,
        timeout: float | None = None,
        domain: str | os.PathLike[str] | None = None,
    ) -> CrossCheck:
        try:
            return _check(config, problem, planners, timeout, domain)
        except CrossCheckFailed as failed:
            pytest.fail(str(failed), pytrace=False)

    return check
