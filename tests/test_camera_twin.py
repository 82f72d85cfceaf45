"""The twin as a camera: the digital twin's page (headless Chromium, WebGL through
SwiftShader), seen from camera poses that keep the cell file's [camera] contract (the markers
standing in the vertical plane through the places, a white backdrop just behind the towers,
the camera in front and raised), gives frames that `bwplan observe` reads as the
executive's state, through a whole run.

The twin draws blocks as lit boxes with their numbers on every face, so these frames are
rendered a second, independent way: a raster renderer's lighting and antialiasing, not the
frame generator's."""

from __future__ import annotations

import base64
import json
import math
import time

import pytest
from browser_helpers import needs_chromium
from camera_helpers import CELL, moved

import blockworld as bw
from aids.browser import UNTHROTTLED, WEBGL, chromium
from aids.cell import EXPERIMENT, Cell, run_bwplan
from blockworld.hrc.cellfile import camera_plane, read_cell_file

cv2 = pytest.importorskip(
    "cv2", reason="the camera extra (opencv-python-headless) is in the test extra"
)
pytest.importorskip("selenium.webdriver")
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

browser_test = needs_chromium("the twin as a camera")

# the twin paints a block in the CSS colour its has-colour names: the camera's shades of them
TWIN_COLOURS = {
    "yellow": [255, 255, 0],
    "blue": [0, 0, 255],
    "purple": [128, 0, 128],
    "orange": [255, 165, 0],
    "green": [0, 128, 0],
    "grey": [128, 128, 128],
    "cyan": [0, 255, 255],
    "pink": [255, 192, 203],
}
POSES = [(20.0, 0.0, 1.2), (30.0, -18.0, 1.1)]  # degrees up, degrees round, metres away


def camera_cell(tmp_path):
    """cells/camera.toml with the twin's colours as its [camera.colours]."""
    text = CELL.read_text()
    text = text[: text.index("[camera.colours]")] + "[camera.colours]\n"
    text += "".join(f"{name} = {rgb}\n" for name, rgb in TWIN_COLOURS.items())
    path = tmp_path / "twin-camera.toml"
    path.write_text(text)
    return path


def _data_url(image) -> str:
    return "data:image/png;base64," + base64.b64encode(cv2.imencode(".png", image)[1]).decode()


def scene(cell):
    """What the cell file's contract stands in the cell, in the robot's frame: each marker
    (its dictionary's image, the black square `marker_size` wide, a white margin of a
    quarter of that around it) upright in the plane through the places, and a white backdrop
    5 mm behind the blocks' back faces; (planes, the plane's horizontal axis, its normal
    towards the camera, a point of it)."""
    import numpy as np

    camera, layout = cell.camera, cell.layout
    places = list(layout["places"].values())
    (ox, oy), (ax, ay) = camera_plane(places + list(camera["markers"].values()))
    normal = np.array([ay, -ax, 0.0])
    if normal[0] < 0:  # the camera stands on the side away from the robot (robot x > 0)
        normal = -normal
    axis = np.cross([0.0, 0.0, 1.0], normal)  # so that axis x up faces the camera
    size = camera["marker_size"]
    dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, camera["dictionary"]))
    planes = []
    for marker, xyz in camera["markers"].items():
        square = cv2.aruco.generateImageMarker(dictionary, marker, 200)
        paper = np.full((300, 300), 255, np.uint8)
        paper[50:250, 50:250] = square
        planes.append(
            {
                "centre": xyz,
                "right": list(axis * 0.75 * size),
                "up": [0.0, 0.0, 0.75 * size],
                "image": _data_url(paper),
            }
        )
    behind = layout["block_width"] / 2 + 0.005
    middle = np.array([ox, oy, 0.0]) - behind * normal
    planes.append(
        {
            "centre": list(middle + [0.0, 0.0, 0.34]),
            "right": list(axis * 0.48),
            "up": [0.0, 0.0, 0.36],
            "colour": "#ffffff",
        }
    )
    return planes, axis, normal, np.array([ox, oy, 0.0])


def photo(driver, spec) -> bytes:
    url = driver.execute_async_script(
        "bwtwin.photo(arguments[0]).then(arguments[arguments.length - 1])", spec
    )
    return base64.b64decode(url.split(",", 1)[1])


def pose(axis, normal, origin, up_degrees, round_degrees, distance):
    """A camera in front of the plane: `up_degrees` above the horizontal, turned
    `round_degrees` along it, looking at the middle of the region of the towers."""

    target = origin + [0.0, 0.0, 0.28]
    up, turn = math.radians(up_degrees), math.radians(round_degrees)
    direction = math.cos(up) * (math.cos(turn) * normal + math.sin(turn) * axis)
    eye = target + distance * (direction + [0.0, 0.0, math.sin(up)])
    return {"eye": list(map(float, eye)), "target": list(map(float, target)), "fov": 40}


@pytest.mark.slow
@browser_test
def test_the_twin_seen_by_a_camera_reads_as_the_executives_state(tmp_path):
    path = camera_cell(tmp_path)
    cell_file = read_cell_file(path)
    world = bw.load(EXPERIMENT).world
    planes, axis, normal, origin = scene(cell_file)
    cell = Cell(EXPERIMENT, "--cell", path, "--operator", "twin", "--policy", "human", cwd=tmp_path)
    driver = chromium(*WEBGL, *UNTHROTTLED, size=(1280, 720), console=True, timeout=60)
    shots, truths = [], []
    try:
        driver.get(f"{cell.base}/twin?token={cell.token}")
        WebDriverWait(driver, 30).until(
            lambda d: d.execute_script("return !!(window.bwtwin && bwtwin.ready())")
        )

        def shoot(first=False):
            state = cell.state()
            WebDriverWait(driver, 30).until(
                lambda d: d.execute_script("return bwtwin.state().seq") >= state["seq"]
            )
            for k, (up, turn, distance) in enumerate(POSES):
                spec = pose(axis, normal, origin, up, turn, distance)
                spec["planes"] = planes if first and k == 0 else []  # stood in the cell once
                name = tmp_path / f"state-{len(truths) // len(POSES)}-pose-{k}.png"
                name.write_bytes(photo(driver, spec))
                shots.append(name)
                truths.append({"B": state["B"], "P": state["P"]})

        shoot(first=True)
        deadline = time.monotonic() + 120
        while cell.state()["status"] != "completed" and time.monotonic() < deadline:
            state = cell.state()
            step = next((s for s in state["steps"] if s["status"] == "active"), None)
            if step is None:
                time.sleep(0.05)
                continue
            now = world.encode(state["B"] + state["P"])
            after = list(world.decode(moved(world, now, step["block"], step["to"])))
            named = {"plan_version": state["plan_version"], "seq": state["seq"]}
            status, body = cell.request(
                "POST", "/api/placed", {"B": after[: world.n], "P": after[world.n :], **named}
            )
            assert status == 200, body
            status, body = cell.request(
                "POST", f"/api/steps/{step['index']}/done", {"plan_version": body["plan_version"]}
            )
            assert status == 200, body
            cell.wait_state(lambda s, i=step["index"]: s["steps"][i - 1]["status"] == "done")
            shoot()
        assert cell.state()["status"] == "completed"
        assert [e for e in driver.get_log("browser") if e["level"] == "SEVERE"] == []
    finally:
        driver.quit()
        cell.stop()
    assert len(shots) == 2 * 5  # the initial state and after each of the plan's 4 steps
    done = run_bwplan("observe", *shots, "--problem", EXPERIMENT, "--cell", path, "--json")
    assert done.returncode == 0, done.stdout + done.stderr
    seen = json.loads(done.stdout)["images"]
    assert [{"B": r["B"], "P": r["P"]} for r in seen] == truths
