"""`bwplan bench`: a suite of problems through chosen planners, same machine, same run.

Every (problem, planner) pair runs in its own process (`blockworld.measure`), in parallel over
local processes or on a dask.distributed cluster. Each plan is checked in the vector form and
compared with two references where known: a lower bound (blocks out of position, admissible)
and the optimum (the IPC instances' OPTIMAL.md, halved). The summary gives medians per
planner and ratios to a reference planner over the problems both solved.
"""

from __future__ import annotations

import re
import sys
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO, cast

from ..errors import UsageError
from ..pddl.model import Problem
from ..pddl.syntax import parse_pddl, read_text
from ..planners.towers import out_of_position
from ..task.ground import Task, builtin_domain, ground
from ..task.world import Goal, State, World
from .generate import generate
from .measure import Measured, RunSpec, planner_and_heuristic, run


@dataclass(frozen=True)
class BenchProblem:
    name: str
    text: str
    optimum: int | None = None  # optimal number of moves, where known


@dataclass
class Record:
    problem: str
    planner: str
    status: str
    length: int | None
    valid: bool | None
    expanded: int | None
    generated: int | None
    seconds: float
    cpu: float
    memory_mb: float
    bound: int | None
    optimum: int | None
    reason: str = ""


# ------------------------------------------------------------------ suites
def random_suite(blocks: int, places: int, count: int, seed: int) -> list[BenchProblem]:
    return [
        BenchProblem(f"random-{blocks}-{places}-{s}", generate(blocks, places, s, colours=False))
        for s in range(seed, seed + count)
    ]


def _pddl_files(paths: Any) -> list[Path]:
    files = []
    for path in map(Path, paths):
        if path.is_dir():
            files.extend(sorted(path.glob("*.pddl"), key=_natural))
        elif path.is_file():
            files.append(path)
        else:
            raise UsageError(f"no such file or folder: {path}")
    return files


def _natural(path: Path) -> Any:
    """probBLOCKS-9-0 before probBLOCKS-10-0."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", path.name)]


def _problem_files(paths: Any) -> Any:
    """The problem files among `paths` (domain files in a folder are passed over)."""
    for path in _pddl_files(paths):
        text = read_text(path)
        if isinstance(parse_pddl(text, str(path)), Problem):
            yield path, text


def folder_suite(paths: Any) -> list[BenchProblem]:
    return [BenchProblem(path.stem, text) for path, text in _problem_files(paths)]


def ipc_suite(paths: Any, places: int | None = None) -> list[BenchProblem]:
    """IPC-2000 blocks files, converted; the optimum from an OPTIMAL.md beside them."""
    from .ipc import convert, instance_name, read_optimal

    suite = []
    for path, text in _problem_files(paths):
        conversion = convert(cast(Problem, parse_pddl(text, str(path))), places)
        table = path.with_name("OPTIMAL.md")
        optimal = read_optimal(table) if table.is_file() else {}
        name = instance_name(path)
        four_op = None if name is None else optimal.get(name)
        # Half the 4-operator optimum is the optimum only when the table never runs short.
        optimum = (
            four_op // 2 if four_op is not None and conversion.places >= conversion.blocks else None
        )
        suite.append(BenchProblem(path.stem, conversion.text, optimum))
    return suite


# ------------------------------------------------------------------ checking plans
def _task(problem: BenchProblem) -> Task:
    return ground(builtin_domain(), cast(Problem, parse_pddl(problem.text, problem.name)))


def plan_is_valid(world: World, initial: State, goal: Goal, plan: list[list[str]]) -> bool:
    """Apply [block, from, to] steps to the S(x) entries, checking MOVE's preconditions."""
    entries = world.decode(initial)
    try:
        for block, below, target in plan:
            x, y, z = world.index(block), world.index(below), world.index(target)
            if not world.is_block(x) or entries[x] or entries[y] != x + 1 or entries[z] or z == x:
                return False
            entries[y], entries[z] = 0, x + 1
    except (KeyError, ValueError):
        return False
    return goal.satisfied_by(world, entries.tobytes())


def _record(problem: BenchProblem, task: Task, bound: int, spec: RunSpec, got: Measured) -> Record:
    length = None if got.plan is None else len(got.plan)
    valid = None if got.plan is None else plan_is_valid(*task.vectors(), got.plan)
    return Record(
        problem.name,
        spec.planner,
        got.status,
        length,
        valid,
        got.expanded,
        got.generated,
        round(got.seconds, 4),
        round(got.cpu, 4),
        round(got.memory_mb, 1),
        bound,
        problem.optimum,
        got.reason,
    )


# ------------------------------------------------------------------ running
@dataclass
class Progress:
    """A one-line bar on stderr, only on a terminal."""

    total: int
    stream: TextIO = field(default_factory=lambda: sys.stderr)
    done: int = 0

    @property
    def enabled(self) -> bool:
        return bool(self.stream.isatty())

    def step(self, label: str) -> None:
        self.done += 1
        if self.enabled:
            filled = 30 * self.done // max(self.total, 1)
            self.stream.write(
                f"\rbench [{'#' * filled}{'.' * (30 - filled)}] "
                f"{self.done}/{self.total} {label[:40]:<40}"
            )
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\r" + " " * 90 + "\r")
            self.stream.flush()


def _local(specs: Any, jobs: int) -> Any:
    with ThreadPoolExecutor(max_workers=jobs) as pool:  # threads only wait on child processes
        futures = {pool.submit(run, spec): i for i, spec in enumerate(specs)}
        for future in as_completed(futures):
            yield futures[future], future.result()


def _dask(specs: Any, jobs: int, scheduler: str | None) -> Any:
    try:
        from dask.distributed import Client, LocalCluster
        from dask.distributed import as_completed as dask_completed
    except ImportError:
        raise UsageError(
            "--executor dask needs dask.distributed: pip install 'bwplan[bench]'"
        ) from None
    # Each run is its own process, so local workers can be threads of this one.
    cluster = (
        None
        if scheduler
        else LocalCluster(
            n_workers=jobs, threads_per_worker=1, processes=False, dashboard_address=None
        )
    )
    with Client(scheduler or cluster) as client:
        futures = client.map(run, specs, pure=False)
        index = {future.key: i for i, future in enumerate(futures)}
        for future in dask_completed(futures):
            yield index[future.key], future.result()
    if cluster is not None:
        cluster.close()


def planner_labels(planners: str, heuristic: str | None = None) -> list[str]:
    """`astar/st,towers` as labels, checked against the registry now rather than failing in
    every run; `heuristic` goes to the listed planners that take one and name none."""
    from ..registry.entries import HEURISTICS, PLANNERS

    labels = []
    for label in (p.strip() for p in planners.split(",") if p.strip()):
        planner, named = planner_and_heuristic(label)
        takes_one = getattr(PLANNERS.get(planner), "uses_heuristic", False)
        if named or (heuristic and takes_one):
            if not takes_one:
                raise UsageError(f"planner '{planner}' takes no heuristic: {label}")
            HEURISTICS.get(cast(str, named or heuristic))
            label = f"{planner}/{named or heuristic}"
        labels.append(label)
    return labels


def run_suite(
    suite: list[BenchProblem],
    planners: list[str],
    timeout: float,
    jobs: int = 2,
    executor: str = "local",
    scheduler: str | None = None,
    progress: Progress | None = None,
) -> list[Record]:
    tasks = [_task(p) for p in suite]
    bounds = [out_of_position(*t.vectors()) for t in tasks]
    pairs = [(i, planner) for i in range(len(suite)) for planner in planners]
    specs = [RunSpec(suite[i].name, suite[i].text, planner, timeout) for i, planner in pairs]
    results = _dask(specs, jobs, scheduler) if executor == "dask" else _local(specs, jobs)
    records: list[Record | None] = [None] * len(specs)
    progress = progress or Progress(len(specs))
    try:
        for k, got in results:
            i = pairs[k][0]
            records[k] = _record(suite[i], tasks[i], bounds[i], specs[k], got)
            progress.step(f"{specs[k].planner} {specs[k].problem}")
    finally:
        progress.close()
    return cast("list[Record]", records)  # every run reported
