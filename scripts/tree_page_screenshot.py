"""docs/tree.md's picture of the search-tree page: the paper example, its goal node clicked.

Usage: python scripts/tree_page_screenshot.py [OUT.png]   (default docs/tree-page.png)
"""

import io
import sys
import tempfile
import time
from pathlib import Path

from PIL import Image

from aids.browser import chromium
from blockworld.api import solve
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.tree import TreeRecorder, export

ROOT = Path(__file__).resolve().parent.parent
out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "tree-page.png"

task = load_task(ROOT / "problems" / "paper-example.pddl")
recorder = TreeRecorder(task.world)
solve(task, "astar", "paper", Limits(), observer=recorder)
with tempfile.TemporaryDirectory() as folder:
    page = Path(folder) / "tree.html"
    export(recorder.graph(), page, task.world, "paper-example.pddl · astar, h = paper")
    driver = chromium("--hide-scrollbars", size=(1500, 860))
    try:
        driver.get(page.as_uri())
        time.sleep(1)
        # Fig. 3's two levels at a readable zoom, the goal selected (as a click would).
        driver.execute_script("""
            const v = bwtree.view, k = 0.78, goal = bwtree.model.path.at(-1);
            v.setTransform(k, v.width / 2 - v.lay.x[0] * k + 40, 10);
            v.select(goal);""")
        time.sleep(0.5)
        png = driver.get_screenshot_as_png()
    finally:
        driver.quit()
out.parent.mkdir(parents=True, exist_ok=True)
Image.open(io.BytesIO(png)).convert("RGB").quantize(colors=64).save(out, optimize=True)
print(f"wrote {out} ({out.stat().st_size / 1000:.0f} kB)")
