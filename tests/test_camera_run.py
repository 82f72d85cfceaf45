"""`bwplan execute --observe camera:FOLDER`: the camera's readings go through the executive.

Each test writes a folder of frames of known truth (the frame generator, 640 x 360), which the
folder source plays at the cell's 10 frames per second, and runs `bwplan execute` on it."""

from __future__ import annotations

import time

import pytest
from camera_helpers import CELL, PROBLEM, experiment, moved, write_frames
from test_cell_screen import browser, text  # noqa: F401  (the fixture)

from aids.browser import CHROMEDRIVER, CHROMIUM
from aids.cell import Cell, events, run_bwplan

if CHROMIUM and CHROMEDRIVER:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

pytest.importorskip("cv2", reason="the camera extra (opencv-python-headless) is in the test extra")

pytestmark = pytest.mark.slow  # every test runs `bwplan execute` as a process


def _wait_event(log, check, timeout=90.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = [e for e in events(log) if check(e)]
        if found:
            return found[0]
        time.sleep(0.05)
    raise AssertionError(f"no such event within {timeout} s: {[e['event'] for e in events(log)]}")


def test_a_misplaced_block_is_flagged_and_replanned(tmp_path, request):
    """The operator's step 1 is `move b6 to p4`; the frames show b6 put on p5 from frame 20 on
    (2 s in). The deviation names the block, the operator screen shows it (in headless
    Chromium, where it is installed), the plan is new."""
    task, _, painter = experiment()
    world = task.world
    wrong = moved(world, task.initial, "b6", "p5")
    write_frames(tmp_path / "frames", painter, [(task.initial, 20), (wrong, 60)])
    log = tmp_path / "run.jsonl"
    cell = Cell(
        PROBLEM,
        "--cell",
        CELL,
        "--policy",
        "human",
        "--observe",
        f"camera:{tmp_path / 'frames'}",
        "--log",
        log,
    )
    try:
        replanned = _wait_event(log, lambda e: e["event"] == "replanned")
        deviation = next(e for e in events(log) if e["event"] == "deviation")
        assert deviation["note"] == "the cell differs from the plan: block b6 is on p5, not on p4"
        assert world.encode(deviation["B"] + deviation["P"]) == wrong
        state = cell.state()
        assert state["plan_version"] == 2 and state["note"] == deviation["note"]
        if CHROMIUM and CHROMEDRIVER:
            browser = request.getfixturevalue("browser")
            browser.get(cell.url)
            WebDriverWait(browser, 30).until(
                lambda d: "block b6 is on p5, not on p4" in text(d, "note")
            )
            assert "alert" in browser.find_element(By.ID, "note").get_attribute("class")
        observed = [e for e in events(log) if e["event"] == "observed"]
        # the first steady reading, the state itself, is counted, not logged
        assert [e["by"] for e in observed] == ["camera"] and not observed[0]["matches"]
        assert state["equal_observations"] >= 1
        latency = replanned["t"] - observed[-1]["seen_at"]
        print(
            f"misplaced block: first frame showing it -> replanned: {latency * 1000:.0f} ms "
            f"(seen {(observed[-1]['t'] - observed[-1]['seen_at']) * 1000:.0f} ms after it)"
        )
        assert 0 <= latency < 30  # bounded generously: the figure is reported, not asserted
    finally:
        cell.stop()


def test_a_done_press_counts_when_the_camera_sees_it(tmp_path):
    task, _, painter = experiment()
    world = task.world
    after = moved(world, task.initial, "b6", "p4")  # step 1 of the plan, done
    write_frames(tmp_path / "frames", painter, [(task.initial, 60), (after, 200)])
    log = tmp_path / "run.jsonl"
    cell = Cell(
        PROBLEM,
        "--cell",
        CELL,
        "--policy",
        "human",
        "--observe",
        f"camera:{tmp_path / 'frames'}",
        "--confirm",
        "camera",
        "--log",
        log,
    )
    try:
        state = cell.wait_state(lambda s: s["equal_observations"] >= 1, 90)  # the state, seen
        camera = state["camera"]
        if [camera["B"], camera["P"]] == list(_vectors(world, task.initial)):
            status, body = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
            assert status == 409, body
            assert (
                body["error"] == "the camera does not see step 1 done: block b6 is on b3, not on p4"
            )
        _wait_event(log, lambda e: e["event"] == "observed" and e.get("under_way"))
        assert cell.state()["status"] == "running"  # under way is no deviation
        status, body = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
        assert status == 200, body
        assert body["steps"][0]["status"] == "done" and body["plan_version"] == 1
        assert not [e for e in events(log) if e["event"] == "deviation"]
    finally:
        cell.stop()


def _vectors(world, state):
    entries = list(world.decode(state))
    return entries[: world.n], entries[world.n :]


def test_the_run_starts_from_what_the_camera_sees(tmp_path):
    task, _, painter = experiment()
    world = task.world
    start = moved(world, moved(world, task.initial, "b6", "p4"), "b8", "p5")  # two moves done
    write_frames(tmp_path / "frames", painter, [(start, 40)])
    log = tmp_path / "run.jsonl"
    cell = Cell(
        PROBLEM,
        "--cell",
        CELL,
        "--observe",
        f"camera:{tmp_path / 'frames'}",
        "--start-from",
        "camera",
        "--policy",
        "human",
        "--log",
        log,
        timeout=90,
    )
    try:
        assert (
            "start from the camera: p1: b1 b4 b7 b9   p2: b2 b5   p3: b3   p4: b6   p5: b8"
            in cell.output
        )
        assert any("(2 moves, planner astar)" in line for line in cell.output)
        started = events(log)[0]
        assert world.encode(started["B"] + started["P"]) == start
        # the camera goes on seeing the same: it agrees with the run (counted, not logged)
        state = cell.wait_state(lambda s: s["equal_observations"] >= 1, 90)
        assert state["plan_version"] == 1 and state["camera"]["P"] == started["P"]
        assert not [e for e in events(log) if e["event"] in ("observed", "deviation")]
    finally:
        cell.stop()


def test_confirm_and_start_from_need_an_observer():
    done = run_bwplan("execute", PROBLEM, "--confirm", "camera", "--http", "127.0.0.1:0")
    assert done.returncode == 2 and "--confirm camera needs --observe camera:SOURCE" in done.stderr
    done = run_bwplan(
        "execute", PROBLEM, "--observe", "camera:/no/such/folder", "--http", "127.0.0.1:0"
    )
    assert done.returncode == 3 and "has no [camera] table" in done.stderr
