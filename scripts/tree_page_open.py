"""How long the search-tree page takes to open in headless Chromium, for a ~100,000-node tree.

Writes the tree of blind A* on problems/larger.pddl, stopped at --max-expansions (10,320 gives
100,330 nodes), as an HTML page, then opens it N times in a fresh tab each: "open" is from the
start of navigation to the end of the page's first drawn frame (performance.now() in the page),
and "wall" what the driver waits for, navigation to that frame. The paper example's page is
opened the same way in the same run as the reference.

Usage: python scripts/tree_page_open.py [N] [MAX_EXPANSIONS]
"""

import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

from blockworld.api import solve
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.tree import TreeRecorder, export

ROOT = Path(__file__).resolve().parent.parent
count = int(sys.argv[1]) if len(sys.argv) > 1 else 5
expansions = int(sys.argv[2]) if len(sys.argv) > 2 else 10_320


def write_page(problem: Path, heuristic: str, folder: Path, limit=None):
    task = load_task(problem)
    recorder = TreeRecorder(task.world)
    solve(task, "astar", heuristic, Limits(max_expansions=limit), observer=recorder)
    tree = recorder.graph()
    path = folder / f"{problem.stem}.html"
    start = time.perf_counter()
    export(tree, path, task.world, problem.name)
    return path, tree.number_of_nodes(), time.perf_counter() - start


def open_times(driver, path: Path):
    opens, walls = [], []
    for _ in range(count):
        driver.get("about:blank")
        start = time.perf_counter()
        driver.get(path.as_uri())
        while not driver.execute_script("return !!(window.bwtree && window.bwtree.openMs)"):
            if time.perf_counter() - start > 60:
                raise SystemExit(f"{path.name}: no first frame after 60 s")
            time.sleep(0.01)
        walls.append(time.perf_counter() - start)
        opens.append(driver.execute_script("return bwtree.openMs") / 1000)
    drawn, shown = driver.execute_script("return [bwtree.drawn(), bwtree.laidOut()]")
    parts = driver.execute_script(PARTS)
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    return statistics.median(opens), statistics.median(walls), drawn, shown, parts, errors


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
  frames.push(`${v.mode} ${v.drawn} nodes ${(performance.now() - t).toFixed(1)} ms`);
}
return `read ${read.toFixed(0)} ms, layout ${layout.toFixed(0)} ms; frames: ${frames.join(", ")}`;
"""


options = webdriver.ChromeOptions()
for argument in ("--headless=new", "--no-sandbox", "--window-size=1400,900", "--disable-gpu"):
    options.add_argument(argument)
options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
with tempfile.TemporaryDirectory() as folder:
    big = write_page(ROOT / "problems" / "larger.pddl", "blind", Path(folder), expansions)
    small = write_page(ROOT / "problems" / "paper-example.pddl", "paper", Path(folder))
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    try:
        results = {
            path.name: (nodes, written, path.stat().st_size, open_times(driver, path))
            for path, nodes, written in (big, small)
        }
    finally:
        driver.quit()
reference = results[small[0].name][3][0]
for name, (nodes, written, size, (opened, wall, drawn, shown, parts, errors)) in results.items():
    print(
        f"{name}: {nodes:,} nodes, {size / 1e6:.2f} MB written in {written:.2f} s; open (median "
        f"of {count}) {opened:.3f} s, wall {wall:.3f} s, {opened / reference:.1f}x the paper "
        f"example; {drawn:,} of {shown:,} nodes drawn in the first frame; "
        f"{len(errors)} console errors\n  in the page: {parts}"
    )
