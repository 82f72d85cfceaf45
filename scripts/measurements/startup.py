"""Start-up: what `bwplan run` costs as a whole process (docs/performance.md#start-up)."""

from __future__ import annotations

import compileall
import io
import shlex
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

from .core import ROOT, Result, bwplan, median, say, wall


def startup(runs: int = 15, command: str = "bwplan run problems/paper-example.pddl") -> Result:
    """The command's whole-process wall time, median of `runs`, against a bare `python -c
    pass` in the same run (the reference). `bwplan` is this environment's script; run from
    the repository's folder; one run first warms the caches (lark's tables)."""
    argv = shlex.split(command)
    if argv[0] == "bwplan":
        argv = bwplan() + argv[1:]
    wall(argv, cwd=ROOT)
    ours = [wall(argv, cwd=ROOT) for _ in range(runs)]
    bare = [wall([sys.executable, "-c", "pass"]) for _ in range(runs)]
    return Result(
        {"python -c pass": median(bare), command: median(ours, reference="python -c pass")}
    )


def import_time(runs: int = 21, revision: str = "main") -> Result:
    """`python -X importtime -c "import blockworld"` (cumulative) and the wall time of
    `bwplan run problems/paper-example.pddl`: the working tree's package against
    `revision`'s (the reference). Both are copied to a scratch folder and byte-compiled
    (PYTHONDONTWRITEBYTECODE would otherwise make every run compile), then run alternately,
    so machine load falls on both alike."""
    with tempfile.TemporaryDirectory() as scratch:
        folders = {revision: Path(scratch) / "revision", "working tree": Path(scratch) / "tree"}
        _export(revision, folders[revision])
        _export(None, folders["working tree"])
        for folder in folders.values():
            _import_ms(folder), _run_seconds(folder)  # warm up (lark's parser tables)
        imports: dict[str, list[float]] = {label: [] for label in folders}
        runs_s: dict[str, list[float]] = {label: [] for label in folders}
        for k in range(runs):
            for label, folder in folders.items():
                imports[label].append(_import_ms(folder))
                runs_s[label].append(_run_seconds(folder))
            say(f"import-time: {k + 1}/{runs}")
    return Result(
        {
            f"import blockworld ({revision})": median(imports[revision], "ms"),
            "import blockworld": median(
                imports["working tree"], "ms", reference=f"import blockworld ({revision})"
            ),
            f"bwplan run ({revision})": median(runs_s[revision]),
            "bwplan run": median(runs_s["working tree"], reference=f"bwplan run ({revision})"),
        }
    )


def _export(revision: str | None, target: Path) -> None:
    """blockworld/ of `revision` (None: the working tree's tracked files) into target."""
    if revision is None:
        names = subprocess.run(
            ["git", "ls-files", "-z", "blockworld"], cwd=ROOT, check=True, capture_output=True
        ).stdout.split(b"\0")
        for name in filter(None, names):
            destination = target / name.decode()
            destination.parent.mkdir(parents=True, exist_ok=True)
            destination.write_bytes((ROOT / name.decode()).read_bytes())
    else:
        data = subprocess.run(
            ["git", "archive", revision, "blockworld"], cwd=ROOT, check=True, capture_output=True
        ).stdout
        tarfile.open(fileobj=io.BytesIO(data)).extractall(target, filter="data")
    compileall.compile_dir(target, quiet=1)


def _import_ms(folder: Path) -> float:
    err = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", "import blockworld"],
        env={"PYTHONPATH": str(folder)},
        cwd=folder.parent,
        capture_output=True,
        text=True,
        check=True,
    ).stderr
    line = next(line for line in err.splitlines() if line.endswith("| blockworld"))
    return int(line.split("|")[1]) / 1000


def _run_seconds(folder: Path) -> float:
    argv = [
        sys.executable,
        "-m",
        "blockworld",
        "run",
        str(ROOT / "problems" / "paper-example.pddl"),
    ]
    return wall(argv, cwd=folder.parent, env={"PYTHONPATH": str(folder)})
