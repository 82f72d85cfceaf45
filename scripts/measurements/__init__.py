"""The measurements behind the docs' figures, and the docs' tables they fill: one table each.

A measurement is a function `NAME(**params) -> core.Result` in a module of this package; its
keyword defaults are the parameters the docs' figures were taken with (`measure.py run NAME
-p KEY=VALUE` changes one). It is registered by one line in MEASUREMENTS; a docs table that
shows its figures, by one line in TABLES naming the function that prints the table from a
results file. Modules import what they measure inside their functions, so listing stays quick
and a measurement's heavy imports (selenium, OpenCV, asyncua) happen only when it runs.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .core import ROOT

QUICK_SECONDS = 60  # `measure.py run` with no names runs the measurements at most this long


def _module(name: str) -> Callable[[], bool]:
    return lambda: importlib.util.find_spec(name) is not None


# What a measurement may need, how to tell it is there, and how a user gets it.
NEEDS: dict[str, tuple[Callable[[], bool], str]] = {
    "chromium": (
        lambda: bool(shutil.which("chromium") and shutil.which("chromedriver")),
        "Debian's chromium and chromium-driver",
    ),
    "selenium": (_module("selenium"), "pip install -e '.[test]'"),
    "cell": (_module("asyncua"), "pip install -e '.[cell]'"),
    "camera": (_module("cv2"), "pip install -e '.[camera]'"),
    "fast-downward": (_module("up_fast_downward"), "pip install -e '.[test]' (up-fast-downward)"),
    "bwplan-up": (_module("bwplan_up"), "pip install -e plugins/bwplan-up"),
    "git": (lambda: bool(shutil.which("git")) and (ROOT / ".git").exists(), "a git checkout"),
}


@dataclass(frozen=True)
class Measurement:
    name: str
    target: str  # "module:function" in this package
    doc: str  # the docs page and section its figures are in
    seconds: float  # roughly, with the defaults, on the 2-core development machine
    about: str  # one line: what is measured
    needs: tuple[str, ...] = ()  # keys of NEEDS

    @property
    def quick(self) -> bool:
        return self.seconds <= QUICK_SECONDS

    def function(self) -> Callable[..., Any]:
        module, _, name = self.target.partition(":")
        return getattr(importlib.import_module(f"{__name__}.{module}"), name)

    def defaults(self) -> dict[str, Any]:
        """The parameters and their defaults, from the function's keyword arguments."""
        return {
            name: parameter.default
            for name, parameter in inspect.signature(self.function()).parameters.items()
        }

    def missing(self) -> list[str]:
        """What it needs and this machine lacks, each with how to get it."""
        return [f"{need} ({NEEDS[need][1]})" for need in self.needs if not NEEDS[need][0]()]


@dataclass(frozen=True)
class Table:
    name: str
    doc: str  # the docs page and section that shows it
    measurements: tuple[str, ...]
    target: str  # "module:function", (core.Results) -> Markdown

    def render(self) -> Callable[..., str]:
        module, _, name = self.target.partition(":")
        return getattr(importlib.import_module(f"{__name__}.{module}"), name)


BROWSER = ("chromium", "selenium")
PERF = "docs/performance.md"
LARGE = f"{PERF}#large-problems-optimal-a-with-deadlocks"
IN_PROCESS = f"{PERF}#heuristics-and-search-in-process"

# fmt: off
MEASUREMENTS = (
    Measurement("startup", "startup:startup", f"{PERF}#start-up", 15,
                "`bwplan run` on the paper example, whole process, against `python -c pass`"),
    Measurement("import-time", "startup:import_time", f"{PERF}#start-up", 45,
                "`import blockworld` and `bwplan run`: the working tree against a git revision",
                ("git",)),
    Measurement("vs-fd", "whole:vs_fd", f"{PERF}#whole-process-figures", 90,
                "`bwplan run` against `--planner up:fast-downward-opt`, 10 random 9/5 problems",
                ("fast-downward",)),
    Measurement("bench-fd", "whole:bench_fd", f"{PERF}#whole-process-figures", 90,
                "`bwplan bench`: astar against up:fast-downward-opt on the same 10 problems",
                ("fast-downward",)),
    Measurement("bench-ipc", "whole:bench_ipc", f"{PERF}#whole-process-figures", 30,
                "`bwplan bench`: astar/deadlocks and towers on the 35 IPC-2000 instances"),
    Measurement("bench-finite", "whole:bench_finite", f"{PERF}#whole-process-figures", 10,
                "`bwplan bench`: astar/deadlocks on 10 random 12-block / 6-place problems"),
    Measurement("bench-towers", "whole:bench_towers", f"{PERF}#whole-process-figures", 20,
                "`bwplan bench`: towers on 1,000 blocks with 1,000, 100 and 10 places"),
    Measurement("bench-large", "whole:bench_large", LARGE, 240,
                "`bwplan bench`: astar/deadlocks on 50 to 200 blocks, and on 16/6 and 20/8"),
    Measurement("admissible", "checks:admissible", IN_PROCESS, 15,
                "h <= h* on every reachable state of 120 small random problems"),
    Measurement("constructive", "checks:constructive", IN_PROCESS, 60,
                "every constructive move (named places) on an optimal plan?"),
    Measurement("heuristics", "search:heuristics", IN_PROCESS, 10,
                "A* in process with each heuristic on 10 random 9-block / 5-place problems"),
    Measurement("search-large", "search:search_large", IN_PROCESS, 15,
                "A* with deadlocks in process on 50, 100 and 200 blocks, a place per block"),
    Measurement("ipc-search", "search:ipc_search", IN_PROCESS, 5,
                "A* in process on the 35 IPC-2000 instances, one place per block"),
    Measurement("memory", "search:memory", f"{PERF}#memory", 180,
                "bytes per stored state, blind A* at about a million states"),
    Measurement("overshoot", "search:overshoot", f"{PERF}#limits", 40,
                "how far past --timeout every planner with every heuristic stops"),
    Measurement("tree-overhead", "tree:tree_overhead", f"{PERF}#the-search-tree", 45,
                "the tree recorder's cost: blind A*, 10^4 expansions, with and without"),
    Measurement("tree-page", "tree:tree_page", f"{PERF}#the-search-tree", 60,
                "a 100,330-node tree page opened in headless Chromium, against the paper's",
                BROWSER),
    Measurement("cell", "cell:cell", f"{PERF}#the-cell", 90,
                "Done press to next instruction, the headless experiment, a cell's memory",
                (*BROWSER, "cell")),
    Measurement("twin-frames", "cell:twin_frames", "docs/twin.md#figures", 90,
                "the twin's frame times and event latency in headless Chromium (SwiftShader)",
                (*BROWSER, "cell")),
    Measurement("http-latency", "doors:http_latency", "docs/security.md#latency", 100,
                "keep-alive GET /api/state on loopback, TCP_NODELAY against Nagle", ("cell",)),
    Measurement("http-clients", "clients:http_clients",
                "docs/security.md#slow-and-many-clients", 150,
                "the operator's requests with 1,000 idle connections and 1,024 descriptors",
                ("cell",)),
    Measurement("opcua-latency", "doors:opcua_latency", "docs/opcua.md#latency", 40,
                "a Done call to the next Step/* change, against a Read round trip",
                ("cell",)),
    Measurement("camera", "camera:camera", "docs/camera.md#figures", 150,
                "reading 1,300 generated 1280 x 720 frames: time and accuracy", ("camera",)),
    Measurement("few-places", "few_places:few_places", "docs/few-places.md#figures", 1800,
                "`bwplan run` on 18 to 60 blocks with few places, optimal and anytime"),
    Measurement("up-bench", "up:up_bench", "docs/unified-planning.md#performance", 600,
                "the IPC-2000 instances through unified-planning: bwplan and fast-downward-opt",
                ("bwplan-up", "fast-downward")),
    Measurement("makespan-objective", "objective:makespan_objective",
                "docs/assignment.md#figures", 1100,
                "--objective makespan: proofs, gaps and savings, 4 to 20 random blocks"),
    Measurement("reallocation-solve", "reallocation_solve:reallocation_solve",
                "docs/assignment.md#re-allocation", 30,
                "hrc.reallocate giving a refused step away: the experiment, 40 blocks, 2 + 2"),
    Measurement("team-makespan", "team:team_makespan", "docs/assignment.md#the-team", 70,
                "the makespan policy for 1+1, 2+1, 1+2 and 2+2 agents on 3 problems"),
    Measurement("reallocation", "reallocation:reallocation", "docs/assignment.md#re-allocation",
                90, "a refuse POST to every screen's event stream with the new allocation",
                ("cell",)),
)

TABLES = (
    Table("whole-process", f"{PERF}#whole-process-figures",
          ("vs-fd", "bench-fd", "bench-ipc", "bench-finite", "bench-towers"),
          "whole:whole_process_table"),
    Table("large", f"{PERF}#large-problems-optimal-a-with-deadlocks", ("bench-large",),
          "whole:large_table"),
    Table("memory", f"{PERF}#memory", ("memory",), "search:memory_table"),
    Table("in-process", IN_PROCESS,
          ("admissible", "heuristics", "ipc-search", "search-large", "constructive"),
          "search:in_process_table"),
    Table("cell", f"{PERF}#the-cell", ("cell",), "cell:cell_table"),
    Table("twin", "docs/twin.md#figures", ("twin-frames",), "cell:twin_table"),
    Table("http-clients", "docs/security.md#slow-and-many-clients", ("http-clients",),
          "clients:http_clients_table"),
    Table("camera", "docs/camera.md#figures", ("camera",), "camera:camera_table"),
    Table("few-places", "docs/few-places.md#figures", ("few-places",),
          "few_places:few_places_table"),
    Table("up-ipc", "docs/unified-planning.md#performance", ("up-bench",), "up:up_table"),
    Table("objective-proofs", "docs/assignment.md#figures", ("makespan-objective",),
          "objective:proofs_table"),
    Table("objective-large", "docs/assignment.md#figures", ("makespan-objective",),
          "objective:large_table"),
    Table("objective-savings", "docs/assignment.md#figures", ("makespan-objective",),
          "objective:savings_table"),
    Table("reallocation-solve", "docs/assignment.md#re-allocation", ("reallocation-solve",),
          "reallocation_solve:solve_table"),
    Table("team-makespan", "docs/assignment.md#the-team", ("team-makespan",),
          "team:team_table"),
    Table("reallocation", "docs/assignment.md#re-allocation", ("reallocation",),
          "reallocation:reallocation_table"),
)
# fmt: on

BY_NAME = {m.name: m for m in MEASUREMENTS}
TABLES_BY_NAME = {t.name: t for t in TABLES}


def tables_of(measurement: str) -> list[Table]:
    return [table for table in TABLES if measurement in table.measurements]
