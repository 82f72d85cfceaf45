"""`import blockworld` and `bwplan run` start-up: the working tree against a git revision.

Usage: python scripts/import_time.py N [REVISION]      (default revision: main)

Both packages are copied to a temporary folder and byte-compiled (PYTHONDONTWRITEBYTECODE
would otherwise make every run compile), then run alternately N times each from there, so
machine load falls on both alike. Prints medians: `python -X importtime -c "import
blockworld"` (cumulative microseconds) and the wall time of `bwplan run
problems/paper-example.pddl`.
"""

import compileall
import io
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROBLEM = ROOT / "problems" / "paper-example.pddl"


def _export(revision: str | None, target: Path) -> None:
    if revision is None:
        archive = subprocess.run(
            ["git", "ls-files", "-z", "blockworld"], cwd=ROOT, check=True, capture_output=True
        ).stdout.split(b"\0")
        for name in filter(None, archive):
            destination = target / name.decode()
            destination.parent.mkdir(parents=True, exist_ok=True)
            destination.write_bytes((ROOT / name.decode()).read_bytes())
    else:
        data = subprocess.run(
            ["git", "archive", revision, "blockworld"], cwd=ROOT, check=True, capture_output=True
        ).stdout
        tarfile.open(fileobj=io.BytesIO(data)).extractall(target, filter="data")
    compileall.compile_dir(target, quiet=1)


def _import_us(folder: Path) -> int:
    err = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", "import blockworld"],
        env={"PYTHONPATH": str(folder)},
        cwd=folder.parent,
        capture_output=True,
        text=True,
        check=True,
    ).stderr
    return int(
        next(line for line in err.splitlines() if line.endswith("| blockworld")).split("|")[1]
    )


def _run_seconds(folder: Path) -> float:
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "blockworld", "run", str(PROBLEM)],
        check=True,
        env={"PYTHONPATH": str(folder)},
        cwd=folder.parent,
        stdout=subprocess.DEVNULL,
    )
    return time.perf_counter() - start


def main() -> None:
    count = int(sys.argv[1])
    revision = sys.argv[2] if len(sys.argv) > 2 else "main"
    with tempfile.TemporaryDirectory() as scratch:
        folders = {revision: Path(scratch) / "before", "working tree": Path(scratch) / "after"}
        for (_, folder), source in zip(folders.items(), (revision, None), strict=False):
            _export(source, folder)
            _import_us(folder), _run_seconds(folder)  # warm up (lark's parser tables)
        results = {label: ([], []) for label in folders}
        for _ in range(count):
            for label, folder in folders.items():
                results[label][0].append(_import_us(folder))
                results[label][1].append(_run_seconds(folder))
    for label, (imports, runs) in results.items():
        print(
            f"{label}: import blockworld median {statistics.median(imports):.0f} us, "
            f"bwplan run median {statistics.median(runs):.3f} s ({count} runs)"
        )


if __name__ == "__main__":
    main()
