import os
import signal
import subprocess
import sys
import threading
import traceback
from pathlib import Path

import pytest

pytest_plugins = ["pytester"]  # the cross-check plugin's tests run pytest inside pytest

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = ROOT / "problems"
DOMAIN = ROOT / "domain" / "blockworld.pddl"


def run_cli(*args, cwd=None, timeout=None):
    """Run `bwplan` as a user would, in a fresh process (a `timeout` makes a hang fail)."""
    return subprocess.run(
        [sys.executable, "-m", "blockworld", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
    )


def run_here(*args, cwd=None, timeout=None):
    """Run `bwplan` through its command line in this process (click's test runner): the
    same parsing, output and exit code as `run_cli`, without starting Python again. A
    `timeout` interrupts a run that hangs (it then fails with an internal error)."""
    from click.testing import CliRunner

    from blockworld.cli import main

    def hang(signum, frame):
        raise TimeoutError(f"bwplan {' '.join(map(str, args))}: still running after {timeout} s")

    home, bounded = os.getcwd(), timeout and threading.current_thread() is threading.main_thread()
    before = signal.signal(signal.SIGALRM, hang) if bounded else None
    os.chdir(cwd or home)
    try:
        if bounded:
            signal.setitimer(signal.ITIMER_REAL, timeout)
        done = CliRunner().invoke(main, list(map(str, args)))
    finally:
        if bounded:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, before)
        os.chdir(home)
    stderr = done.stderr
    if done.exc_info and not isinstance(done.exception, SystemExit):  # show what escaped
        stderr += "".join(traceback.format_exception(*done.exc_info))
    return subprocess.CompletedProcess(args, done.exit_code, done.stdout, stderr)


@pytest.fixture(
    params=[
        pytest.param(run_here, id="in-process"),
        pytest.param(run_cli, id="process", marks=pytest.mark.slow),
    ]
)
def bwplan(request):
    """`bwplan`, run both ways by a test that takes this fixture: in this process for the
    quick loop, and in a fresh process, as a user runs it, with --slow."""
    return request.param


@pytest.fixture(autouse=True)
def _a_working_folder_of_its_own(tmp_path_factory):
    """Every test runs in an empty folder of its own: what a tool writes into the current
    folder (Fast Downward's output.sas) never meets another test's file, in the same run or
    in another xdist worker, and nothing lands in the clone."""
    home = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("cwd"))
    yield
    os.chdir(home)


@pytest.fixture
def write(tmp_path):
    """Write text to a file under tmp_path and return its path."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.write_text(text)
        return path

    return _write


IPC_DIR = PROBLEMS / "ipc2000-blocks"  # the IPC-2000 blocks instances, shipped in the repository


SLOW_MARKERS = ("slow", "crosscheck")  # crosscheck tests run Fast Downward: slow as well


def pytest_addoption(parser):
    parser.addoption(
        "--slow", action="store_true", help="run the slow tests too (CI runs them all)"
    )


def pytest_collection_modifyitems(config, items):
    """A plain `pytest` leaves the slow tests out (deselected, and counted as such);
    `--slow`, or any `-m` expression, runs what it names."""
    if config.getoption("--slow") or config.getoption("-m"):
        return
    kept, slow = [], []
    for item in items:
        (slow if any(item.get_closest_marker(m) for m in SLOW_MARKERS) else kept).append(item)
    if slow:
        config.hook.pytest_deselected(items=slow)
        items[:] = kept
