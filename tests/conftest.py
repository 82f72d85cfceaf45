import os
import subprocess
import sys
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
