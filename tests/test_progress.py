"""The progress line: fed by the limit checks, shown only on a terminal after a second."""

import io

import pytest
from conftest import PROBLEMS, run_cli

from blockworld.api import solve
from blockworld.cli.progress import ProgressLine, progress_line
from blockworld.search import Limits, core
from blockworld.task.load import load_task


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_search_reports_progress_through_limits(monkeypatch):
    monkeypatch.setattr(core, "_PROGRESS_EVERY", 0.0)
    reports = []
    result = solve(
        load_task(PROBLEMS / "experiment.pddl"),
        limits=Limits(progress=lambda expanded, seconds: reports.append(expanded)),
    )
    assert result.status == "solved"
    assert reports == list(range(len(reports))) and len(reports) == result.expanded


def test_line_waits_a_second_then_is_cleared():
    stream = Terminal()
    line = ProgressLine(stream)
    line(10, 0.5)
    assert stream.getvalue() == ""
    line(2000, 1.5)
    assert "2,000 expanded, 1.5 s" in stream.getvalue()
    line.clear()
    assert stream.getvalue().endswith("\r\033[K")


def test_silent_when_not_a_terminal_or_disabled():
    with progress_line(True, io.StringIO()) as progress:
        assert progress is None
    with progress_line(False, Terminal()) as progress:
        assert progress is None
    with progress_line(True, Terminal()) as progress:
        assert progress is not None


@pytest.mark.slow
def test_cli_prints_no_progress_into_a_pipe():
    done = run_cli("run", PROBLEMS / "larger.pddl", "--heuristic", "paper")
    assert done.returncode == 0 and done.stderr == ""
