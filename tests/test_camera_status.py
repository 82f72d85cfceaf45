"""The camera's status in the state the doors show (whether the last frame gave a reading,
for how long there has been none and why), told to the doors when it goes quiet and comes
back, shown on the operator screen and the twin; an observer that raises is said once and
shown, and the run goes on; frames out of bounds do not end a run."""

import asyncio

import pytest
from browser_helpers import needs_chromium
from test_cell_stale import INITIAL, STEP_1, ScriptedFeed, listening, started, stop, watched
from test_frame_sizes import png

from aids.browser import WEBGL, chromium
from aids.doors import StillRobot, make_executive
from blockworld.cell.run.camera import STALE_SECONDS, CameraStatus


def test_the_camera_status_goes_stale_after_two_seconds_and_says_why():
    status = CameraStatus(100.0, 100.0)
    status.frame(b"s", None, 101.0)
    assert not status.stale(101.0 + STALE_SECONDS) and status.news(101.0)  # first: told
    status.frame(None, "markers not found", 101.5)
    assert not status.news(102.0)  # a reading 1 s ago: nothing to tell
    status.frame(None, "markers not found", 103.2)
    assert status.stale(103.2) and status.news(103.2)  # no reading for 2.2 s: told
    assert not status.news(103.3)
    status.frame(None, "something hides the towers near place p2", 103.4)
    assert not status.news(103.5)  # a new reason, told at most twice a second
    assert status.news(103.8)
    status.frame(b"s", None, 104.0)
    assert status.news(104.0) and not status.stale(104.0)  # readings are back: told
    assert status.stale(106.5) and status.news(106.5)  # frames stopped coming
    assert status._now(106.5) == (False, "no frame from the camera for 2 s")
    status.end("the camera's source ended", 107.0)
    assert status._now(200.0) == (False, "the camera's source ended")


def test_the_state_shows_the_camera_only_with_one_and_tells_the_doors_when_it_goes_quiet(tmp_path):
    async def main():
        executive = make_executive(tmp_path / "run.jsonl", robot=StillRobot())
        runner = await started(executive)
        assert "camera" not in executive.snapshot()
        heard, listener = await listening(executive)
        executive.camera_frame(None, "markers not found")
        view = executive.snapshot()["camera"]
        assert view["reading"] is False and view["reason"] == "markers not found"
        assert view["B"] is None and view["seconds_since"] < STALE_SECONDS + 1
        executive.camera.since -= STALE_SECONDS + 1  # as if 3 s had passed without a reading
        executive.camera_frame(None, "markers not found")
        await asyncio.sleep(0.05)
        told = [
            i
            for i in heard
            if i["event"] is None and i["state"].get("camera", {}).get("seconds_since", 0) > 2
        ]
        assert told and told[-1]["state"]["camera"]["reason"] == "markers not found"
        executive.camera_frame(executive.world.encode(STEP_1[0] + STEP_1[1]), None)
        await asyncio.sleep(0.05)
        back = heard[-1]["state"]["camera"]
        assert back["reading"] and back["P"] == STEP_1[1] and back["seconds_since"] < 1
        listener.cancel()
        await stop(executive, runner)

    asyncio.run(asyncio.wait_for(main(), 60))


def test_an_observer_that_raises_is_said_and_shown_and_the_run_goes_on(tmp_path):
    log = tmp_path / "run.jsonl"

    async def main():
        executive = make_executive(log, robot=StillRobot())
        runner = await started(executive)
        feed = ScriptedFeed(
            executive.world,
            [RuntimeError("cv2.error: resize: (-215:Assertion failed) !dsize.empty()")] * 2
            + [(INITIAL, None, None)] * 3,
        )
        said = []
        seen = []

        def until():
            if executive.camera is not None and not executive.camera.reading:
                seen.append(executive.snapshot()["camera"]["reason"])
            return not feed.frames and executive.equal_observations

        await watched(executive, feed, until, said)
        status = executive.status
        await stop(executive, runner)
        return said, seen, status

    said, seen, status = asyncio.run(asyncio.wait_for(main(), 60))
    assert status == "running"  # the run went on, and took the camera's readings after
    assert said[0].startswith("camera: the camera failed: RuntimeError: cv2.error: resize")
    assert said.count(said[0]) == 1  # said once, not once a frame
    assert any(reason and reason.startswith("the camera failed") for reason in seen)


@pytest.mark.slow
def test_a_run_watching_frames_out_of_bounds_goes_on(tmp_path):
    """The frames of a folder source: a 200000 x 1 PNG, a 30000 x 30000 header, then the
    cell as it is: the run is not ended by them (it used to exit 1 on the first)."""
    pytest.importorskip("cv2")
    from camera_helpers import CELL, PROBLEM, experiment, write_frames

    from aids.cell import Cell

    task, _, painter = experiment()
    frames = tmp_path / "frames"
    write_frames(frames, painter, [(task.initial, 40)])
    (frames / "000-thin.png").write_bytes(png(200_000, 1, b"\x00" * 600_001))
    (frames / "001-huge.png").write_bytes(png(30_000, 30_000))
    cell = Cell(
        PROBLEM,
        "--cell",
        CELL,
        "--policy",
        "human",
        "--observe",
        f"camera:{frames}",
        "--log",
        tmp_path / "run.jsonl",
    )
    try:
        state = cell.wait_state(lambda s: s["equal_observations"] >= 1, 90)
        assert state["status"] == "running" and state["camera"]["B"] is not None
        assert cell.proc.poll() is None
    finally:
        cell.stop()


@pytest.mark.slow
@needs_chromium("the camera status's page test")
def test_the_screen_and_the_twin_say_the_camera_gives_no_reading_and_why(tmp_path):
    """Frames in which no marker can be found, for many seconds: the operator screen and the
    twin's panel say so, with the reader's reason, once 2 s have passed."""
    cv2 = pytest.importorskip("cv2")
    import numpy as np
    from camera_helpers import CELL, PROBLEM
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
    from test_cell_twin import open_twin

    from aids.cell import Cell

    frames = tmp_path / "frames"
    frames.mkdir()
    blank = cv2.imencode(".jpg", np.full((360, 640, 3), 90, np.uint8))[1].tobytes()
    for k in range(600):  # a minute at the cell's 10 frames a second
        (frames / f"{k:05d}.jpg").write_bytes(blank)
    cell = Cell(
        PROBLEM,
        "--cell",
        CELL,
        "--policy",
        "human",
        "--observe",
        f"camera:{frames}",
        "--log",
        tmp_path / "run.jsonl",
    )
    driver = chromium(*WEBGL, size=(960, 540))
    try:
        state = cell.wait_state(lambda s: s["camera"]["seconds_since"] > 2, 60)
        assert state["camera"]["reason"].startswith("markers not found")
        driver.get(cell.url)
        WebDriverWait(driver, 30).until(
            lambda d: (
                d.find_element(By.ID, "camera").is_displayed()
                and "markers not found" in d.find_element(By.ID, "camera").text
            )
        )
        assert driver.find_element(By.ID, "camera").text.startswith("Camera: no reading for ")
        open_twin(driver, cell)
        WebDriverWait(driver, 30).until(
            lambda d: any(
                line.startswith("Camera: no reading for") and "markers not found" in line
                for line in d.execute_script("return bwtwin.panel()")
            )
        )
    finally:
        driver.quit()
        cell.stop()
