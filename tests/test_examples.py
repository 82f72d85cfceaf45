"""Every example in the README and in every --help runs as written, in order, in a scratch copy
of the repository's problem, cell and domain folders and sample frames (exit code 0)."""
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from blockworld.cli import main
from examples import SERVES, help_examples, readme_examples

REPO = Path(__file__).resolve().parent.parent
# the benchmarks the examples name as ../shared: beside the clone (as CI lays it), else higher up
SHARED = next((folder / "shared" for folder in REPO.parents if (folder / "shared").is_dir()),
              REPO.parent / "shared")
EXAMPLES = ([("README", command) for command in readme_examples()]
            + [(f"bwplan {name} --help" if name != "bwplan" else "bwplan --help", command)
               for name, command in help_examples(main)])


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    root = tmp_path_factory.mktemp("examples")
    work = root / "repo"
    work.mkdir()
    for folder in ("problems", "cells", "domain", "docs/frames"):   # docs/frames: `bwplan observe`'s
        shutil.copytree(REPO / folder, work / folder)
    if SHARED.exists():
        (root / "shared").symlink_to(SHARED)
    return work


def test_there_are_examples():
    sources = {source for source, _ in EXAMPLES}
    assert "README" in sources and "bwplan run --help" in sources and len(EXAMPLES) > 30


@pytest.mark.parametrize("source, command", EXAMPLES, ids=[f"{s}: {c}" for s, c in EXAMPLES])
def test_example_runs(scratch, source, command):
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    if command.startswith(SERVES):
        _serves(scratch, env, source, command[len(SERVES):])
        return
    done = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=scratch, env=env,
                          capture_output=True, text=True, timeout=600, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, f"{source}: `{command}` exited {done.returncode}:\n{done.stderr[-2000:]}"


def _serves(scratch, env, source, command):
    """A server example: still running after 8 s (it came up and did not fail), then stopped."""
    server = subprocess.Popen(["bash", "-c", "exec " + command], cwd=scratch, env=env, text=True,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        server.wait(timeout=8)
    except subprocess.TimeoutExpired:
        return  # serving, as the example says
    finally:
        if server.poll() is None:
            os.killpg(server.pid, signal.SIGINT)
            try:
                server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(server.pid, signal.SIGKILL)
                server.wait(timeout=10)
    out, err = server.communicate(timeout=10)
    pytest.fail(f"{source}: `{command}` should keep serving but exited {server.returncode}:\n{err[-2000:]}")
