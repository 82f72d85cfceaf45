"""The core installs without the heavy packages, plans, and names the extra a command needs.

A fresh venv (no system site-packages) gets `pip install .` of a copy of the repository, as a
user who only plans would install bwplan; pip's cache makes it quick after the first time.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

pytestmark = pytest.mark.slow  # a fresh venv and bwplan processes
HEAVY = ("ortools", "matplotlib", "starlette", "uvicorn", "asyncua")
PIP_TIMEOUT = 1800  # seconds: a cold pip cache on a loaded machine; a warm one takes far less


def _copy_of_the_repository(target: Path) -> Path:
    """The repository as a clone has it, without the venvs and build output (`pip install .`
    writes build/ and *.egg-info beside the sources, which must not touch the worktree)."""
    shutil.copytree(
        ROOT,
        target,
        ignore=shutil.ignore_patterns(
            ".git", ".venv", "build", "*.egg-info", "__pycache__", ".pytest_cache", ".hypothesis"
        ),
    )
    return target


@pytest.fixture(scope="module")
def core(tmp_path_factory) -> Path:
    """The bin/ folder of a venv holding `pip install .` and nothing else."""
    base = tmp_path_factory.mktemp("core")
    source = _copy_of_the_repository(base / "bwplan")
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    installed = subprocess.run(
        [
            str(venv / "bin" / "python"),
            "-m",
            "pip",
            "install",
            "-q",
            "--disable-pip-version-check",
            str(source),
        ],
        capture_output=True,
        text=True,
        timeout=PIP_TIMEOUT,
    )
    assert installed.returncode == 0, installed.stderr[-3000:]
    return venv / "bin"


def _run(bin_dir: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(bin_dir / "bwplan"), *args], capture_output=True, text=True, cwd=ROOT, timeout=300
    )


def test_the_core_installs_none_of_the_heavy_packages(core):
    found = subprocess.run(
        [
            str(core / "python"),
            "-c",
            "import importlib.util, sys; print(' '.join(m for m in sys.argv[1:]"
            " if importlib.util.find_spec(m)))",
            *HEAVY,
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert found.returncode == 0, found.stderr
    assert found.stdout.split() == []
    # and it is the core it should be: the design's five are there
    five = subprocess.run(
        [str(core / "python"), "-c", "import unified_planning, lark, networkx, numpy, click"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert five.returncode == 0, five.stderr


def test_the_core_plans_the_papers_example(core):
    done = _run(core, "run", "problems/paper-example.pddl")
    assert done.returncode == 0, done.stderr
    assert "MOVE(b3,b2,p2)" in done.stdout and "MOVE(b1,p1,b3)" in done.stdout
    assert done.stderr == ""
    tree = _run(
        core,
        "run",
        "problems/paper-example.pddl",
        "--json",
        "--tree",
        str(Path(core).parent / "tree.graphml"),
    )
    assert tree.returncode == 0, tree.stderr


@pytest.mark.parametrize(
    "args, extra",
    [
        (["execute", str(Path("problems") / "experiment.pddl")], "cell"),
        (["run", "problems/experiment.pddl", "--assign", "makespan"], "hrc"),
        (["run", "problems/paper-example.pddl", "--tree", "fig3.png"], "plot"),
    ],
    ids=["execute", "makespan", "picture"],
)
def test_a_command_whose_extra_is_missing_exits_2_naming_it(core, args, extra):
    done = _run(core, *args)
    command = args[0]
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.splitlines() == [
        f"bwplan: error: bwplan {command} needs the {extra} extra: pip install 'bwplan[{extra}]'"
    ]
    assert not (ROOT / "fig3.png").exists()


def test_the_camera_without_opencv_exits_2_naming_its_extra(core):
    done = _run(
        core,
        "observe",
        "docs/frames/initial.jpg",
        "--problem",
        "problems/experiment.pddl",
        "--cell",
        "cells/camera.toml",
    )
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.splitlines() == [
        "bwplan: error: reading camera frames needs the camera extra: pip install 'bwplan[camera]'"
    ]


def test_the_policy_comparison_reports_the_missing_extra_on_its_row(core):
    done = _run(core, "assign", "problems/experiment.pddl")
    assert done.returncode == 0, done.stderr
    makespan = next(line for line in done.stdout.splitlines() if line.split()[:1] == ["makespan"])
    assert "needs the hrc extra: pip install 'bwplan[hrc]'" in makespan
    assert any(line.split()[:2] == ["trial1", "27.0"] for line in done.stdout.splitlines())


def test_bwplan_run_imports_no_heavy_package():
    """Start-up: with every extra installed (this venv), `bwplan run` still imports none of
    them, nor unified-planning (the bridge loads it only for an `up:` planner)."""
    code = (
        "import sys\nfrom blockworld.cli import main\n"
        "try:\n    main(['run', 'problems/paper-example.pddl', '--json'])\n"
        "except SystemExit as stop:\n    assert stop.code == 0, stop.code\n"
        "heavy = ('ortools', 'matplotlib', 'starlette', 'uvicorn', 'asyncua', 'cv2', "
        "'unified_planning', 'networkx', 'dask')\n"
        "print(' '.join(sorted({m.split('.')[0] for m in sys.modules} & set(heavy))))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == ""  # the line after the JSON: no heavy module
