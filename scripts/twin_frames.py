"""The digital twin's figures in headless Chromium (WebGL through SwiftShader, no GPU):
frame time (median, 99th percentile) for the experiment and for a 40-block problem, the
latency from an event to the first frame that shows it, and the page's size; with --shot,
a screenshot (docs/twin.png).

    python scripts/twin_frames.py                  # prints the figures
    python scripts/twin_frames.py --shot docs/twin.png

Frame time is the interval between animation frames (what a viewer sees); "work" is the
page's own time in a frame (update and render calls). The 40-block problem is generated
here: 40 blocks in 8 towers, a goal that reverses each tower. Timings are of this machine
under its current load; the script prints the load average with them.
"""

from __future__ import annotations

import argparse
import base64
import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from aids.cell import EXPERIMENT, Cell

ROOT = Path(__file__).resolve().parent.parent


def forty_blocks(path: Path) -> Path:
    towers = [list(range(k * 5 + 1, k * 5 + 6)) for k in range(8)]
    colours = ["yellow", "blue", "purple", "orange", "green", "grey", "cyan", "pink"]
    init, goal = [], []
    for p, tower in enumerate(towers, 1):
        for below, block in zip([f"p{p}"] + [f"b{b}" for b in tower], tower, strict=False):
            init.append(f"(above {below} b{block})")
        init.append(f"(free b{tower[-1]})")
        rev = tower[::-1]
        for below, block in zip([f"p{p}"] + [f"b{b}" for b in rev], rev, strict=False):
            goal.append(f"(above {below} b{block})")
    init += [f"(has-colour b{b} {colours[(b - 1) % 8]})" for b in range(1, 41)]
    text = (
        "(define (problem forty) (:domain blockworld)\n"
        f" (:objects {' '.join(f'b{b}' for b in range(1, 41))} - block\n"
        f"  {' '.join(f'p{p}' for p in range(1, 9))} - place {' '.join(colours)} - colour)\n"
        f" (:init {' '.join(init)})\n (:goal (and {' '.join(goal[:12])})))\n"
    )
    path.write_text(text)
    return path


def browser(width: int, height: int):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        f"--window-size={width},{height}",
        "--hide-scrollbars",
    ):
        options.add_argument(flag)
    options.binary_location = shutil.which("chromium")
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    driver.set_script_timeout(60)
    driver.set_page_load_timeout(60)
    return driver


def wait(driver, expression: str, timeout: float = 120.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = driver.execute_script("return " + expression)
        if value:
            return value
        time.sleep(0.1)
    raise SystemExit(f"timed out waiting for {expression}")


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def measure(problem: Path, args, work: Path, seconds: float, shot: str | None = None) -> dict:
    cell = Cell(
        problem,
        "--operator",
        "twin" if shot else "sim",
        "--speed",
        "1" if shot else "0.5",
        "--log",
        work / f"{problem.stem}-{time.time_ns()}.jsonl",
        cwd=work,
        timeout=300,
    )
    driver = browser(1280, 720)
    try:
        driver.get(f"{cell.base}/twin?token={cell.token}")
        wait(driver, "window.bwtwin && bwtwin.ready() && bwtwin.frames() > 5")
        start = driver.execute_script("return bwtwin.frames()")
        time.sleep(seconds)
        frames = driver.execute_script("return bwtwin.frameTimes()")
        n = driver.execute_script("return bwtwin.frames()") - start
        intervals, work_ms = frames["intervals"][-n:], frames["work"][-n:]
        latencies = [
            entry["ms"]
            for entry in driver.execute_script("return bwtwin.latencies()")
            if entry["kind"] == "event"
        ][1:]
        size = driver.execute_script(
            "return performance.getEntriesByType('resource')"
            ".concat(performance.getEntriesByType('navigation'))"
            ".filter(e => !e.name.includes('/api/'))"
            ".reduce((s, e) => s + (e.encodedBodySize || 0), 0)"
        )
        if shot:
            wait(driver, "bwtwin.state().steps[0].status === 'active'")
            # the canvas as drawn by a frame drawn now (a page screenshot waits on the
            # compositor, which a loaded machine's software rendering may keep longer)
            data = driver.execute_script(
                "bwtwin.pixels([]); return document.querySelector('canvas').toDataURL('image/png')"
            )
            Path(shot).write_bytes(base64.b64decode(data.split(",", 1)[1]))
        return {
            "frames": len(intervals),
            "median": statistics.median(intervals),
            "p99": percentile(intervals, 0.99),
            "work_median": statistics.median(work_ms),
            "work_p99": percentile(work_ms, 0.99),
            "latency_median": statistics.median(latencies) if latencies else None,
            "latencies": len(latencies),
            "size": size,
        }
    finally:
        driver.quit()
        cell.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--seconds", type=float, default=20.0, help="how long to sample frames per problem"
    )
    parser.add_argument("--shot", help="also save a screenshot of the experiment here (PNG)")
    parser.add_argument("--shot-only", action="store_true", help="only the screenshot")
    args = parser.parse_args()
    if not (shutil.which("chromium") and shutil.which("chromedriver")):
        raise SystemExit("needs Debian's chromium and chromium-driver")
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        print(
            f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
            "headless Chromium 1280x720, SwiftShader"
        )
        if args.shot:
            measure(EXPERIMENT, args, work, 3.0, shot=args.shot)
            print(f"screenshot: {args.shot}")
        problems = (
            ()
            if args.shot_only
            else (
                ("experiment (9 blocks)", EXPERIMENT),
                ("40 blocks, 8 places", forty_blocks(work / "forty.pddl")),
            )
        )
        for name, problem in problems:
            r = measure(problem, args, work, args.seconds)
            latency = (
                "-"
                if r["latency_median"] is None
                else f"{r['latency_median']:.0f} ms ({r['latencies']} events)"
            )
            print(
                f"{name}: {r['frames']} frames, "
                f"frame interval median {r['median']:.0f} ms, p99 {r['p99']:.0f} ms; "
                f"page work median {r['work_median']:.1f} ms, p99 {r['work_p99']:.1f} ms; "
                f"event -> frame latency median {latency}; page size {r['size'] / 1e6:.2f} MB"
            )


if __name__ == "__main__":
    main()
