"""An out-of-tree plugin distribution installed as a user installs one: `pip install` of a copy
(pip builds beside the sources, which must not touch the worktree) into a folder of its own,
put on PYTHONPATH for the bwplan processes that use it. bwplan itself is the running one
(`--no-deps`: the distribution's `bwplan` requirement is met by it)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import ROOT

EXAMPLE = ROOT / "docs" / "examples" / "bwplan-example"  # the distribution docs/plugins.md shows
PIP_TIMEOUT = 1800  # seconds: a cold pip cache on a loaded machine; a warm one takes far less


def install(distribution: Path, base: Path) -> Path:
    """`pip install` a copy of `distribution` into `base/site`; returns that folder."""
    source = base / "source"
    shutil.copytree(
        distribution,
        source,
        ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"),
    )
    site = base / "site"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "-q",
            "--disable-pip-version-check",
            "--no-deps",
            "--target",
            str(site),
            str(source),
        ],
        capture_output=True,
        text=True,
        timeout=PIP_TIMEOUT,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return site


def environment(site: Path, env: dict[str, str] | None = None) -> dict[str, str]:
    """`env` (default: this process's) for a bwplan process that sees the distribution
    installed in `site`."""
    env = dict(os.environ if env is None else env)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), env.get("PYTHONPATH")]))
    return env


def runner(env: dict[str, str]):
    """`run(*args)`: `bwplan ARGS` in a fresh process with `env`, as a user runs it."""

    def run(*args: object) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "blockworld", *map(str, args)],
            capture_output=True,
            text=True,
            env=env,
            timeout=300,
        )

    return run
