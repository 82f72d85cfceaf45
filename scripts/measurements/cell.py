"""The cell in a real `bwplan execute` and a real headless Chromium: the operator screen's
latency, a headless run's wall time, a cell's memory (docs/performance.md#the-cell), and the
digital twin's frames (docs/twin.md#figures)."""

from __future__ import annotations

import base64
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import Figure, Result, Results, markdown, median, number, quantile, say, wall


def cell(runs: int = 5) -> Result:
    """Done press to the next instruction on the screen (policy `human`: the operator does
    all four moves, so every press has a next one; `runs` runs); `bwplan execute --operator
    sim --speed 1000 --exit-when-done` as a whole process against `bwplan run` on the same
    problem (the reference); the resident memory of a cell waiting for the operator, before
    and after a screen connects."""
    from aids.cell import EXPERIMENT

    presses = _presses(runs)
    options = "--operator sim --speed 1000 --exit-when-done --http 127.0.0.1:0 --log run.jsonl"
    execute = ["execute", str(EXPERIMENT), *options.split()]
    headless = [_in_scratch(execute) for _ in range(runs)]
    plain = [_in_scratch(["run", str(EXPERIMENT)]) for _ in range(runs)]
    idle, connected = _memory()
    return Result(
        {
            "Done press to next instruction": median(presses, "ms"),
            "bwplan run": median(plain),
            "headless experiment": median(headless, reference="bwplan run"),
            "memory waiting": Figure(idle, 1, "MB", "total"),
            "memory with the screen": Figure(connected, 1, "MB", "total"),
        }
    )


def _in_scratch(args: list[str]) -> float:
    with tempfile.TemporaryDirectory() as folder:
        return wall([sys.executable, "-m", "blockworld", *args], cwd=folder, timeout=120)


def _presses(runs: int) -> list[float]:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    from aids.browser import chromium
    from aids.cell import EXPERIMENT, Cell

    found: list[float] = []
    driver = chromium("--disable-gpu")
    try:
        for k in range(runs):
            with tempfile.TemporaryDirectory() as tmp:
                cell = Cell(
                    EXPERIMENT, "--policy", "human", "--log", Path(tmp) / "run.jsonl", cwd=tmp
                )
                try:
                    driver.get(cell.url)
                    for step in range(1, 5):
                        WebDriverWait(driver, 20).until(
                            lambda d, step=step: (
                                d.find_element(By.ID, "done").get_attribute("data-step")
                                == str(step)
                            )
                        )
                        driver.find_element(By.ID, "done").click()
                    WebDriverWait(driver, 20).until(
                        lambda d: d.find_element(By.ID, "instruction").text == "Task completed"
                    )
                    found += driver.execute_script("return window.bwplanLatencies")
                finally:
                    cell.stop()
            say(f"cell: run {k + 1}/{runs}")
    finally:
        driver.quit()
    return found


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS")


def _memory() -> tuple[float, float]:
    from aids.browser import chromium
    from aids.cell import EXPERIMENT, Cell

    with tempfile.TemporaryDirectory() as tmp:
        cell = Cell(EXPERIMENT, "--log", Path(tmp) / "run.jsonl", cwd=tmp)
        try:
            cell.wait_state(lambda s: s["active"] == [1])
            idle = _rss_mb(cell.proc.pid)
            driver = chromium("--disable-gpu")
            try:
                driver.get(cell.url)
                time.sleep(2)
                connected = _rss_mb(cell.proc.pid)
            finally:
                driver.quit()
        finally:
            cell.stop()
    return idle, connected


# ------------------------------------------------------------------ the twin
TWIN_FLAGS = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars")
FORTY = "40 blocks, 8 places"


def twin_frames(seconds: float = 25.0) -> Result:
    """The twin page (headless Chromium 1280x720, WebGL in SwiftShader on the CPU) on the
    experiment and on 40 blocks in 8 towers, sim operator: the interval between animation
    frames (what a viewer sees), the page's own time in a frame (update and render calls),
    the latency from an event to the first frame that shows it, and the page's size, over
    `seconds` of frames each."""
    from aids.cell import EXPERIMENT

    figures: dict[str, Figure] = {}
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        for name, problem in (
            ("experiment", EXPERIMENT),
            (FORTY, _forty_blocks(work / "forty.pddl")),
        ):
            seen = _twin(problem, work, seconds)
            figures[f"{name} frame interval"] = median(seen["intervals"], "ms")
            figures[f"{name} frame interval p99"] = quantile(seen["intervals"], 0.99, "ms")
            figures[f"{name} page work"] = median(seen["work"], "ms")
            figures[f"{name} page work p99"] = quantile(seen["work"], 0.99, "ms")
            if seen["latencies"]:
                figures[f"{name} event to frame"] = median(seen["latencies"], "ms")
            figures["page size"] = Figure(seen["size"] / 1e6, 1, "MB", "total")
            say(f"twin-frames: {name} done")
    return Result(figures)


def twin_screenshot(out: Path) -> None:
    """The experiment in the twin, its first step active, as a PNG (docs/twin.png)."""
    from aids.cell import EXPERIMENT

    with tempfile.TemporaryDirectory() as folder:
        _twin(EXPERIMENT, Path(folder), 3.0, shot=out)


def team_twin_screenshot(out: Path) -> None:
    """The experiment run by cells/team.toml (anna and ben; the robots left and right on
    their bases), policy alternate, in the twin as anna sees it: her first step on the panel
    with Not me, two takes and Switch; both arms at home on their bases. A PNG
    (docs/twin-team.png)."""
    from aids.browser import chromium
    from aids.cell import EXPERIMENT, ROOT, Cell

    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        cell = Cell(
            EXPERIMENT,
            "--heuristic",
            "paper",
            "--policy",
            "alternate",
            "--cell",
            ROOT / "cells" / "team.toml",
            "--operator",
            "twin",
            "--log",
            work / "team.jsonl",
            cwd=work,
            timeout=300,
        )
        driver = chromium(*TWIN_FLAGS, timeout=60)
        try:
            driver.get(f"{cell.base}/twin?agent=anna&token={cell.token}")
            _wait(driver, "window.bwtwin && bwtwin.ready() && bwtwin.frames() > 5")
            _wait(driver, "bwtwin.panelButtons().some(b => b.id === 'refuse:1')")
            data = driver.execute_script(
                "bwtwin.pixels([]); return document.querySelector('canvas').toDataURL('image/png')"
            )
            out.write_bytes(base64.b64decode(data.split(",", 1)[1]))
        finally:
            driver.quit()
            cell.stop()


def _twin(problem: Path, work: Path, seconds: float, shot: Path | None = None) -> dict[str, Any]:
    from aids.browser import chromium
    from aids.cell import Cell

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
    driver = chromium(*TWIN_FLAGS, timeout=60)
    try:
        driver.get(f"{cell.base}/twin?token={cell.token}")
        _wait(driver, "window.bwtwin && bwtwin.ready() && bwtwin.frames() > 5")
        start = driver.execute_script("return bwtwin.frames()")
        time.sleep(seconds)
        frames = driver.execute_script("return bwtwin.frameTimes()")
        n = driver.execute_script("return bwtwin.frames()") - start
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
            _wait(driver, "bwtwin.state().steps[0].status === 'active'")
            # the canvas as drawn by a frame drawn now (a page screenshot waits on the
            # compositor, which a loaded machine's software rendering may keep longer)
            data = driver.execute_script(
                "bwtwin.pixels([]); return document.querySelector('canvas').toDataURL('image/png')"
            )
            shot.write_bytes(base64.b64decode(data.split(",", 1)[1]))
        return {
            "intervals": frames["intervals"][-n:],
            "work": frames["work"][-n:],
            "latencies": latencies,
            "size": size,
        }
    finally:
        driver.quit()
        cell.stop()


def _wait(driver: Any, expression: str, timeout: float = 120.0) -> Any:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = driver.execute_script("return " + expression)
        if value:
            return value
        time.sleep(0.1)
    raise RuntimeError(f"timed out waiting for {expression}")


def _forty_blocks(path: Path) -> Path:
    """40 blocks in 8 towers of 5, a goal that reverses each tower (12 of its facts)."""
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
    path.write_text(
        "(define (problem forty) (:domain blockworld)\n"
        f" (:objects {' '.join(f'b{b}' for b in range(1, 41))} - block\n"
        f"  {' '.join(f'p{p}' for p in range(1, 9))} - place {' '.join(colours)} - colour)\n"
        f" (:init {' '.join(init)})\n (:goal (and {' '.join(goal[:12])})))\n"
    )
    return path


# ------------------------------------------------------------------ tables
def cell_table(results: Results) -> str:
    f, runs = results.of("cell"), results.params("cell")["runs"]
    press = f("Done press to next instruction")
    rows = [
        [
            "Done press to the next instruction on screen, headless Chromium, policy `human` "
            "(4 presses a run)",
            f"median **{f.show('Done press to next instruction')}**, max "
            f"{f.high('Done press to next instruction')} over {press['runs']} presses",
        ],
        [
            "`bwplan execute problems/experiment.pddl --operator sim --speed 1000 "
            "--exit-when-done`, whole process",
            f"median **{f.show('headless experiment', 2)}** wall over {runs} runs (`bwplan run` "
            f"on the same problem in the same run: {f.show('bwplan run', 2)}, so "
            f"{f.ratio('headless experiment')})",
        ],
        [
            "resident memory of a running cell (`VmRSS`)",
            f"**{f.show('memory waiting')}** waiting for the operator, "
            f"{f.show('memory with the screen')} with the screen connected",
        ],
    ]
    return markdown(["what", "result"], rows)


TWIN_COLUMNS = (
    ("frame interval", 0),
    ("frame interval p99", 0),
    ("page work", 1),
    ("page work p99", 1),
)


def twin_table(results: Results) -> str:
    f = results.of("twin-frames")
    rows = []
    for name, what in (
        ("experiment", "`problems/experiment.pddl` (9 blocks, 5 places), sim operator"),
        (FORTY, "40 blocks in 8 towers (generated by the measurement), sim operator"),
    ):
        try:
            event = f(f"{name} event to frame")
            s = "s" * (event["runs"] != 1)
            latency = f"{event['value']:.0f} ms ({event['runs']} event{s})"
        except KeyError:
            latency = "–"
        of = results.of("twin-frames", f"{name} ")
        ms = [number(of(figure)["value"], "", digits) for figure, digits in TWIN_COLUMNS]
        rows.append(
            [
                what,
                f"{ms[0]} / {ms[1]} ms",
                f"{ms[2]} / {ms[3]} ms",
                latency,
            ]
        )
    header = [
        "problem",
        "frame interval, median / 99th pct",
        "the page's own time per frame, median / 99th pct",
        "event → first frame showing it, median",
    ]
    return markdown(header, rows) + f"\n\nPage size: {f.show('page size', 2)}."
