"""Measure the cell: Done-press-to-next-instruction latency in a real headless Chromium,
the headless experiment's wall time at --speed 1000 (against `bwplan run` on the same
problem, in the same run), and the resident memory of a running cell.

    python scripts/measure_cell.py [RUNS]        (default 5)

Needs chromium and chromedriver (Debian's packages) and the test extras (selenium).
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from aids.cell import EXPERIMENT, Cell

ROOT = Path(__file__).resolve().parent.parent


def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,720"):
        options.add_argument(flag)
    return webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)


def latencies(runs: int) -> list[float]:
    """Policy `human`: the operator does all four moves, so every press has a next instruction."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    found = []
    driver = browser()
    try:
        for _ in range(runs):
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
    finally:
        driver.quit()
    return found


def wall(args: list[str], runs: int) -> list[float]:
    times = []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "blockworld", *args],
                cwd=tmp,
                check=True,
                stdout=subprocess.DEVNULL,
                timeout=120,
            )
            times.append(time.perf_counter() - start)
    return times


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS")


def memory() -> tuple[float, float]:
    """RSS of `bwplan execute` waiting for the operator, before and after a browser connects."""
    with tempfile.TemporaryDirectory() as tmp:
        cell = Cell(EXPERIMENT, "--log", Path(tmp) / "run.jsonl", cwd=tmp)
        try:
            cell.wait_state(lambda s: s["active"] == [1])
            idle = rss_mb(cell.proc.pid)
            driver = browser()
            try:
                driver.get(cell.url)
                time.sleep(2)
                connected = rss_mb(cell.proc.pid)
            finally:
                driver.quit()
        finally:
            cell.stop()
    return idle, connected


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    found = latencies(runs)
    print(
        f"Done press -> next instruction shown: median {statistics.median(found):.1f} ms, "
        f"max {max(found):.1f} ms over {len(found)} presses ({runs} runs, policy human)"
    )
    headless = wall(
        [
            "execute",
            str(EXPERIMENT),
            "--operator",
            "sim",
            "--speed",
            "1000",
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
            "--log",
            "run.jsonl",
        ],
        runs,
    )
    plain = wall(["run", str(EXPERIMENT)], runs)
    print(
        f"headless experiment at --speed 1000: median {statistics.median(headless):.2f} s wall "
        f"(bwplan run on it: {statistics.median(plain):.2f} s; ratio "
        f"{statistics.median(headless) / statistics.median(plain):.1f}x), {runs} runs"
    )
    idle, connected = memory()
    print(
        f"resident memory of a running cell: {idle:.0f} MB waiting, {connected:.0f} MB with the "
        f"screen connected (SSE)"
    )


if __name__ == "__main__":
    main()
