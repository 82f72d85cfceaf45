"""The search tree: what recording it costs, and how fast its page opens
(docs/performance.md#the-search-tree)."""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import PROBLEMS, Figure, Result, median, say


def tree_overhead(runs: int = 7, expansions: int = 10_000) -> Result:
    """Blind A* on problems/larger.pddl to `expansions`, plain (the reference) and with the
    tree recorder attached, alternating so machine load hits both alike; and building the
    networkx graph afterwards (done only for an export)."""
    from blockworld.api import solve
    from blockworld.search import Limits
    from blockworld.task.load import load_task
    from blockworld.tree import TreeRecorder

    task = load_task(PROBLEMS / "larger.pddl")
    limits = Limits(max_expansions=expansions)
    plain, recorded, built = [], [], []
    for k in range(runs):
        start = time.perf_counter()
        result = solve(task, "astar", "blind", limits)
        plain.append(time.perf_counter() - start)
        recorder = TreeRecorder(task.world)
        start = time.perf_counter()
        watched = solve(task, "astar", "blind", limits, observer=recorder)
        recorded.append(time.perf_counter() - start)
        if (watched.expanded, watched.generated) != (result.expanded, result.generated):
            raise RuntimeError("the recorded search expanded other nodes than the plain one")
        start = time.perf_counter()
        tree = recorder.graph()
        built.append(time.perf_counter() - start)
        nodes = tree.number_of_nodes()
        say(f"tree-overhead: run {k + 1}/{runs}")
    both = [r + b for r, b in zip(recorded, built, strict=True)]
    return Result(
        {
            "plain search": median(plain),
            "recorded search": median(recorded, reference="plain search"),
            "recorded search + graph()": median(both, reference="plain search"),
            "graph() per node": median((b / nodes * 1e6 for b in built), "us"),
            "nodes": Figure(nodes, 1, "", "total"),
        }
    )


# Inside the page: reading the data, d3's layout, and one frame at each level of detail.
PARTS = """
const text = document.getElementById("tree-data").textContent, v = bwtree.view;
let t = performance.now();
const model = loadModel(JSON.parse(text)), read = performance.now() - t;
t = performance.now();
layoutTree(model, geometry(model), new Uint8Array(model.N));
const layout = performance.now() - t, frames = [];
for (const k of [0, 0.02, 0.3, 1]) {  // 0: the fitted view
  if (k) v.centre(model.path.length ? model.path.at(-1) : model.N - 1, k); else v.fit();
  t = performance.now();
  v.draw();
  frames.push([v.mode, v.drawn, performance.now() - t]);
}
return {read, layout, frames};
"""


def tree_page(opens: int = 5, expansions: int = 10_320) -> Result:
    """The page of blind A*'s tree on problems/larger.pddl stopped at `expansions` (10,320
    gives 100,330 nodes), opened `opens` times in a fresh tab of headless Chromium
    (1400x900): from navigation to the page's first drawn frame (performance.now() in the
    page), against the 19-node paper example's page in the same run (the reference)."""
    from aids.browser import chromium

    with tempfile.TemporaryDirectory() as folder:
        big = _write_page(PROBLEMS / "larger.pddl", "blind", Path(folder), expansions)
        small = _write_page(PROBLEMS / "paper-example.pddl", "paper", Path(folder), None)
        driver = chromium("--disable-gpu", size=(1400, 900), console=True, timeout=60)
        try:
            seen = {
                name: _open(driver, page, opens)
                for name, page in (("large", big), ("paper example", small))
            }
        finally:
            driver.quit()
    large, paper = seen["large"], seen["paper example"]
    return Result(
        {
            "paper example open": median(paper["open"]),
            "large open": median(large["open"], reference="paper example open"),
            "large open, wall": median(large["wall"]),
            "large nodes": Figure(big[1], 1, "", "total"),
            "large page size": Figure(big[2] / 1e6, 1, "MB", "total"),
            "large page written": Figure(big[3], 1, "s", "total"),
            "large nodes drawn in the first frame": Figure(large["drawn"], 1, "", "total"),
            "large read data": Figure(large["parts"]["read"], 1, "ms", "total"),
            "large layout": Figure(large["parts"]["layout"], 1, "ms", "total"),
            "large one frame": Figure(
                max(f[2] for f in large["parts"]["frames"]),
                4,
                "ms",
                "max",
                min(f[2] for f in large["parts"]["frames"]),
                max(f[2] for f in large["parts"]["frames"]),
            ),
            "console errors": Figure(large["errors"] + paper["errors"], 2, "", "total"),
        },
        notes={"frames": large["parts"]["frames"]},
    )


def _write_page(
    problem: Path, heuristic: str, folder: Path, limit: int | None
) -> tuple[Path, int, int, float]:
    """(page, nodes, bytes, seconds to write it)."""
    from blockworld.api import solve
    from blockworld.search import Limits
    from blockworld.task.load import load_task
    from blockworld.tree import TreeRecorder, export

    task = load_task(problem)
    recorder = TreeRecorder(task.world)
    solve(task, "astar", heuristic, Limits(max_expansions=limit), observer=recorder)
    tree = recorder.graph()
    path = folder / f"{problem.stem}.html"
    start = time.perf_counter()
    export(tree, path, task.world, problem.name)
    return path, tree.number_of_nodes(), path.stat().st_size, time.perf_counter() - start


def _open(driver: Any, page: tuple[Path, int, int, float], opens: int) -> dict[str, Any]:
    path = page[0]
    found: dict[str, Any] = {"open": [], "wall": []}
    for _ in range(opens):
        driver.get("about:blank")
        start = time.perf_counter()
        driver.get(path.as_uri())
        while not driver.execute_script("return !!(window.bwtree && window.bwtree.openMs)"):
            if time.perf_counter() - start > 60:
                raise RuntimeError(f"{path.name}: no first frame after 60 s")
            time.sleep(0.01)
        found["wall"].append(time.perf_counter() - start)
        found["open"].append(driver.execute_script("return bwtree.openMs") / 1000)
    found["drawn"] = driver.execute_script("return bwtree.drawn()")
    found["parts"] = driver.execute_script(PARTS)
    found["errors"] = sum(e["level"] == "SEVERE" for e in driver.get_log("browser"))
    say(f"tree-page: {path.name} open median {statistics.median(found['open']):.3f} s")
    return found
