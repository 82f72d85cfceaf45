"""The digital twin: UR3e kinematics (Python, and the page's JS with the same numbers), and
two whole runs of the experiment in a real headless Chromium (WebGL through SwiftShader),
the operator's steps done in the 3D scene: one with real mouse events (drag, drop, press),
one in emulated VR (iwer's Quest 3) with the controller's ray and trigger, a wrong drop first."""

import math
import time

import pytest
from browser_helpers import needs_chromium

from aids.browser import UNTHROTTLED, WEBGL, chromium
from aids.cell import EXPERIMENT, ROOT, Cell, events, run_bwplan
from blockworld.cell.pages.scene import layout_for, scene, step_poses
from blockworld.cell.robots import kinematics
from blockworld.cell.robots.base import RobotMove
from blockworld.hrc.cellfile import default_cell_file, read_cell_file

CELLS = [None, ROOT / "cells" / "ur3e.toml"]


def experiment_world():
    import blockworld as bw

    return bw.load(str(EXPERIMENT)).world


def all_moves(world):
    """Every pick and every drop the experiment's robot could make from the initial state:
    each free block onto each place or free block."""
    import blockworld as bw
    from blockworld.cell.run.schedule import _level
    from blockworld.hrc.actions import base

    state, names = bw.load(str(EXPERIMENT)).initial, world.locations
    supports, entries = world.supports(state), world.decode(state)
    moves = []
    for b in (b for b in range(1, world.n + 1) if not entries[b - 1]):  # free blocks
        y = supports[b]
        for z in range(world.n + world.m):
            if z in (b - 1, y) or entries[z]:  # itself, where it stands, or not free
                continue
            moves.append(
                RobotMove(
                    len(moves) + 1,
                    world.blocks[b - 1],
                    names[y],
                    names[z],
                    names[base(world, state, y)],
                    _level(world, state, y),
                    names[base(world, state, z)],
                    _level(world, state, z),
                    3.0,
                )
            )
    return moves


@pytest.mark.parametrize("cell_path", CELLS, ids=["default", "ur3e"])
def test_tool_tip_reaches_every_pick_and_place_pose_within_1_mm(cell_path):
    world = experiment_world()
    cell = default_cell_file() if cell_path is None else read_cell_file(cell_path)
    layout = layout_for(world, cell)
    moves = all_moves(world)
    assert len(moves) > 10
    for move in moves:
        for name, xyz in step_poses(move, layout).items():
            q = kinematics.inverse(xyz, layout["tool_orientation"])
            assert q is not None, (move, name, xyz)
            tip = kinematics.forward(q)
            assert math.dist(tip[:3, 3], xyz) < 1e-3, (move, name)
            down = kinematics.rotation(layout["tool_orientation"]) @ [0, 0, 1]
            assert (tip[:3, :3] @ [0, 0, 1]) @ down > 0.9999  # the cup points as the layout says


def test_every_solution_is_one_and_the_chosen_one_is_nearest():
    import numpy as np

    tip = np.eye(4)
    tip[:3, :3] = kinematics.rotation([0.0, 3.1416, 0.0])
    tip[:3, 3] = [0.28, 0.05, 0.12]
    found = kinematics.solutions(tip)
    assert len(found) == 8
    for q in found:
        assert np.allclose(kinematics.forward(q), tip, atol=1e-9)
    assert kinematics.inverse([0.28, 0.05, 0.12], [0.0, 3.1416, 0.0]) in found
    assert kinematics.inverse([2.0, 0.0, 0.1], [0.0, 3.1416, 0.0]) is None  # out of reach


def test_default_layout_is_the_ur3e_cells_row():
    world = experiment_world()
    default = scene(world, default_cell_file())
    ur3e = scene(world, read_cell_file(ROOT / "cells" / "ur3e.toml"))
    assert [p["position"] for p in default["places"]] == [p["position"] for p in ur3e["places"]]
    assert default["block_width"] == ur3e["block_width"] == 0.06


def test_the_scene_names_every_robot_on_its_base():
    world = experiment_world()
    legacy = scene(world, default_cell_file())["agents"]
    assert [(a["name"], a["kind"], a["base"]) for a in legacy] == [
        ("human", "human", None),
        ("robot", "robot", [0.0, 0.0, 0.0, 0.0]),  # the legacy robot: the places' frame is its own
    ]
    team = scene(world, read_cell_file(ROOT / "cells" / "team.toml"))["agents"]
    assert [(a["name"], a["kind"], a["label"], a["base"]) for a in team] == [
        ("anna", "human", "Anna", None),
        ("ben", "human", "Ben", None),
        ("left", "robot", "Left", [0.0, -0.2, 0.0, 0.0]),
        ("right", "robot", "Right", [0.0, 0.2, 0.0, 0.0]),
    ]
    constrained = scene(world, read_cell_file(ROOT / "cells" / "constrained.toml"))["agents"]
    assert [(a["cannot_handle"], a["cannot_reach"]) for a in constrained] == [
        ([], ["p3"]),
        (["b8"], []),
    ]


# ------------------------------------------------------------------ in the browser
webdriver = pytest.importorskip("selenium.webdriver")
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

browser_test = needs_chromium("the twin's test")


@pytest.fixture
def browser():
    driver = chromium(*WEBGL, *UNTHROTTLED, size=(960, 540), console=True, timeout=30)
    try:
        yield driver
    finally:
        driver.quit()


def open_twin(driver, cell, query=""):
    driver.get(f"{cell.base}/twin?token={cell.token}{query}")
    WebDriverWait(driver, 30).until(
        lambda d: d.execute_script("return !!(window.bwtwin && bwtwin.ready())")
    )


def js(driver, expression):
    return driver.execute_script("return " + expression)


def until(driver, expression, timeout=30):
    WebDriverWait(driver, timeout, poll_frequency=0.05).until(lambda d: js(d, expression))
    return js(driver, expression)


def active_operator_step(driver):
    return until(
        driver,
        "(() => { const s = bwtwin.state(); if (s.status === 'completed') return {done: true};"
        " const a = s.steps.find(x => x.agent === 'human' && x.status === 'active');"
        " return a && s.status === 'running' ? a : null; })()",
        60,
    )


def drag(driver, source, target):
    """Real mouse events: press on `source`'s screen point, move in steps, release on `target`'s."""
    canvas = driver.find_element(By.TAG_NAME, "canvas")
    size = canvas.size
    a, b = (
        js(driver, f"bwtwin.screenPoint({source!r})"),
        js(driver, f"bwtwin.screenPoint({target!r})"),
    )
    chain = ActionChains(driver, duration=20)
    chain.move_to_element_with_offset(
        canvas, a["x"] - size["width"] / 2, a["y"] - size["height"] / 2
    )
    chain.click_and_hold()
    for _ in range(1, 6):
        chain.move_by_offset((b["x"] - a["x"]) / 5, (b["y"] - a["y"]) / 5)
    chain.release()
    chain.perform()


def press_button(driver):
    canvas = driver.find_element(By.TAG_NAME, "canvas")
    p, size = js(driver, "bwtwin.screenPoint('button')"), canvas.size
    ActionChains(driver).move_to_element_with_offset(
        canvas, p["x"] - size["width"] / 2, p["y"] - size["height"] / 2
    ).click().perform()


def chroma(rgb):
    top = max(max(rgb), 1)
    return [c / top for c in rgb]


def check_robot_poses(driver, seen):
    """While a robot step runs: the page's tool tip at the end of each down phase (the pick
    and the place pose) is within 1 mm of the pose, and its joints are Python's IK's."""
    at = js(
        driver,
        "(() => { const r = bwtwin.robot(); if (!r.poses) return null;"
        " const ph = bwtwin.robotAt(0).phases; return {r, ph}; })()",
    )
    if not at or at["r"]["step"] in seen:
        return
    seen.add(at["r"]["step"])
    downs = [p for p in at["ph"] if p["name"] == "down"]
    for phase, pose in zip(downs, ("pick", "drop"), strict=False):
        page = js(driver, f"bwtwin.robotAt({phase['end']})")
        target = at["r"]["poses"][pose]
        assert math.dist(page["tip"], target) < 1e-3, (pose, page)
        q = kinematics.inverse(target, [0.0, 3.1416, 0.0], tuple(page["joints"]))
        assert (
            max(
                abs(math.remainder(a - b, 2 * math.pi))
                for a, b in zip(q, page["joints"], strict=False)
            )
            < 1e-6
        )


def column(state, name):
    """The place at the foot of the tower `name` (a block or a place) stands in: a block
    dropped over that place's tower lands on its top (screenPoint(place) is that top)."""
    if name in state["places"]:
        return name
    number = next(b["number"] for b in state["blocks"] if b["name"] == name)
    for k, bottom in enumerate(state["P"]):
        block = bottom
        while block:
            if block == number:
                return state["places"][k]
            block = state["B"][block - 1]
    raise AssertionError(f"{name} stands nowhere")


def operate(driver, cell, act, seen, wrong_first=False, reload_at=None):
    """Do every operator step in the twin with `act(source, target)` and the button, until
    the run completes; the robot's poses are checked while its steps run."""
    wrong_done, reloaded = not wrong_first, reload_at is None
    deadline = time.monotonic() + 480
    while time.monotonic() < deadline:
        step = active_operator_step(driver)
        if step.get("done"):
            return
        check_robot_poses(driver, seen)
        target = step["to"]
        if not wrong_done:  # a place that is free and not the instruction's
            state = js(driver, "bwtwin.state()")
            target = next(
                p for k, p in enumerate(state["places"]) if not state["P"][k] and p != step["to"]
            )
        act(step["block"], column(js(driver, "bwtwin.state()"), target))
        if not wrong_done:
            wrong_done = True
            until(driver, "bwtwin.state().plan_version === 2 && bwtwin.state().mistakes === 1")
            assert any("Mistake" in line for line in js(driver, "bwtwin.panel()"))
            continue
        until(driver, f"bwtwin.state().steps[{step['index'] - 1}].placed")
        if not reloaded:  # placed, not yet Done: a reload shows the block where it was put
            reloaded = True
            before = js(driver, "bwtwin.blocks()")[step["block"]]["position"]
            driver.refresh()
            WebDriverWait(driver, 30).until(
                lambda d: d.execute_script("return !!(window.bwtwin && bwtwin.ready())")
            )
            after = js(driver, "bwtwin.blocks()")[step["block"]]["position"]
            assert math.dist(before, after) < 1e-6
            assert "placed: press the button" in js(driver, "bwtwin.panel()")
        act.button()
        until(driver, f"bwtwin.state().steps[{step['index'] - 1}].status === 'done'")
        # the robot's step that follows (trial1: the robot works while the operator waits)
        until(
            driver,
            "(() => { const s = bwtwin.state(); return s.status === 'completed' || "
            "s.steps.some(x => x.status === 'active'); })()",
        )
        check_robot_poses(driver, seen)
    raise AssertionError("the run did not complete in time")


def console_errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


@pytest.mark.slow
@browser_test
def test_whole_experiment_with_the_mouse(browser, tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(
        EXPERIMENT, "--heuristic", "paper", "--operator", "twin", "--log", log, cwd=tmp_path
    )
    seen: set[int] = set()
    try:
        assert cell.wait_for_line("digital twin: ").endswith(f"/twin?token={cell.token}")
        open_twin(browser, cell)
        # the page's IK and FK give Python's numbers for every pose of every possible robot move
        world = experiment_world()
        layout = layout_for(world, default_cell_file())
        targets = [xyz for move in all_moves(world) for xyz in step_poses(move, layout).values()]
        page = browser.execute_script(
            "return arguments[0].map(p => { const q = bwtwin.kinematics.inverse(p, "
            "arguments[1]); return [q, bwtwin.kinematics.tipPosition(q)]; })",
            targets,
            layout["tool_orientation"],
        )
        for xyz, (q, tip) in zip(targets, page, strict=False):
            assert (
                max(
                    abs(a - b)
                    for a, b in zip(
                        q, kinematics.inverse(xyz, layout["tool_orientation"]), strict=False
                    )
                )
                < 1e-9
            )
            assert math.dist(tip, kinematics.tip_position(q)) < 1e-9 and math.dist(tip, xyz) < 1e-3
        state = js(browser, "bwtwin.state()")
        points = {
            b["name"]: js(browser, f"bwtwin.screenPoint({b['name']!r})") for b in state["blocks"]
        }
        from PIL import ImageColor

        palette = {b["name"]: chroma(ImageColor.getrgb(b["colour"])) for b in state["blocks"]}
        drawn = browser.execute_script(
            "return bwtwin.pixels(arguments[0])", [points[b["name"]] for b in state["blocks"]]
        )
        for block, rgb in zip(state["blocks"], drawn, strict=False):
            seen_rgb = chroma(rgb)
            nearest = min(palette, key=lambda n: math.dist(palette[n], seen_rgb))
            assert palette[nearest] == palette[block["name"]], (block, seen_rgb)
        # b5 has b8 on top: refused in the scene, nothing sent
        drag(browser, "b5", "p5")
        assert until(browser, "bwtwin.refused().length") == 1
        assert "cannot be picked" in js(browser, "bwtwin.hint()")
        assert js(browser, "bwtwin.state().seq") == cell.state()["seq"]

        def act(source, target):
            drag(browser, source, target)

        act.button = lambda: press_button(browser)
        operate(browser, cell, act, seen, reload_at=1)
        assert until(browser, "bwtwin.panel()[1] === 'Task completed'")
        assert js(browser, "bwtwin.panel()[2]").startswith("measured ")
        assert seen == {2, 4}  # both robot steps' poses checked
        resources = js(browser, "performance.getEntriesByType('resource').map(e => e.name)")
        assert all(name.startswith(cell.base) for name in resources), resources
        assert console_errors(browser) == []
    finally:
        cell.stop()
    kinds = [e["event"] for e in events(log)]
    assert kinds[-1] == "completed" and "mistake" not in kinds and kinds.count("placed") == 2


@pytest.mark.slow
@browser_test
def test_emulated_vr_with_the_controller_and_a_wrong_drop(browser, tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--operator",
        "twin",
        "--speed",
        "4",
        "--log",
        log,
        cwd=tmp_path,
    )
    seen: set[int] = set()
    try:
        open_twin(browser, cell, "&xr=emulate")
        assert until(browser, "bwtwin.xr().supported")
        browser.find_element(By.ID, "VRButton").click()
        assert until(browser, "bwtwin.xr().presenting && bwtwin.xr().controllers === 2")

        def frames(n=2):  # the emulator reads the controller once a frame
            now = js(browser, "bwtwin.frames()")
            until(browser, f"bwtwin.frames() >= {now + n}", 60)

        def trigger(value):
            browser.execute_script(
                f"bwtwin.emulator.controllers.right.updateButtonValue('trigger', {value})"
            )
            frames()

        def aim(name):
            browser.execute_script(f"bwtwin.aim('right', {name!r})")
            frames()

        def act(source, target):
            aim(source)
            trigger(1)
            aim(target)
            trigger(0)

        def button():
            aim("button")
            trigger(1)
            trigger(0)

        act.button = button
        operate(browser, cell, act, seen, wrong_first=True)
        assert until(browser, "bwtwin.panel()[1] === 'Task completed'")
        assert console_errors(browser) == []
    finally:
        cell.stop()
    kinds = [e["event"] for e in events(log)]
    assert kinds[-1] == "completed" and kinds.count("mistake") == 1
    report = run_bwplan("report", log)
    assert report.returncode == 0
    assert "mistakes: 1" in report.stdout and "the instruction was b6 to p4" in report.stdout


@pytest.mark.slow
@browser_test
def test_a_drop_over_a_block_lands_on_its_towers_top(browser, tmp_path):
    """The pointer over a block (not over its place's top) at the release: the dragged block
    lands on that tower's top; over a block under the dragged one, it stays and the hint says
    why. With `--policy human` the operator's first step is b6 to p4 (b6 stands on b3)."""
    log = tmp_path / "run.jsonl"
    cell = Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--policy",
        "human",
        "--operator",
        "twin",
        "--log",
        log,
        cwd=tmp_path,
    )
    try:
        open_twin(browser, cell)
        assert active_operator_step(browser)["block"] == "b6"
        seq = cell.state()["seq"]
        drag(browser, "b6", "b3")  # b3 is under b6: no move
        assert until(browser, "bwtwin.hint()") == "Block 3 is under block 6: it stays where it was"
        assert js(browser, "bwtwin.dragging()") is None
        assert cell.state()["seq"] == seq and js(browser, "bwtwin.state().B[5]") == 0
        # over b1, the foot of p1's tower of four (b1 b4 b7 b9): b6 lands on b9, the top (not
        # the instruction's place 4: a mistake, and a new plan from the table as it is)
        drag(browser, "b6", "b1")
        state = cell.wait_state(lambda s: s["plan_version"] == 2)
        assert state["B"][8] == 6 and state["mistakes"] == 1  # b9 holds b6
        assert js(browser, "bwtwin.hint()") == ""
        assert console_errors(browser) == []
    finally:
        cell.stop()
    mistake = next(e for e in events(log) if e["event"] == "mistake")
    assert mistake["moved"] == [["b6", "b3", "b9"]], mistake


def click_at(driver, name):
    """A real mouse click on the canvas at `name`'s screen point (a block, the button, or a
    panel button: "panel:ID")."""
    canvas = driver.find_element(By.TAG_NAME, "canvas")
    p, size = js(driver, f"bwtwin.screenPoint({name!r})"), canvas.size
    ActionChains(driver).move_to_element_with_offset(
        canvas, p["x"] - size["width"] / 2, p["y"] - size["height"] / 2
    ).click().perform()


@pytest.mark.slow
@browser_test
def test_a_team_two_arms_on_their_bases_the_operator_chooser_and_the_panels_choices(
    browser, tmp_path
):
    """cells/team.toml (anna, ben; left and right on their bases), policy alternate: steps 1
    to 4 are anna's, ben's, left's and right's. The twin draws both arms on their bases, asks
    which operator the trainee is (?agent=NAME skips it), then gives that operator's step;
    Not me on the panel by the mouse, a take by the VR controller's ray and trigger."""
    log = tmp_path / "run.jsonl"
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
        log,
        cwd=tmp_path,
    )
    try:
        open_twin(browser, cell, "&agent=ben")  # named in the address: no question
        assert js(browser, "bwtwin.operator()") == "ben"
        until(browser, "bwtwin.panel().includes('Next for you · step 2')")

        open_twin(browser, cell, "&xr=emulate")
        robots = js(browser, "bwtwin.robots()")
        assert [r["name"] for r in robots] == ["left", "right"]
        for r in robots:  # drawn on its base, its cup at its home (0.2 m ahead, 0.28 m up)
            x, y, z, yaw = r["base"]
            assert math.dist(r["drawn"]["position"], (x, y, z)) < 1e-6
            assert abs(math.remainder(r["drawn"]["yaw"] - yaw, 2 * math.pi)) < 1e-4
            home = (x + 0.2 * math.cos(yaw), y + 0.2 * math.sin(yaw), z + 0.28)
            assert math.dist(r["tip"], home) < 1e-4 and math.dist(r["drawn"]["lip"], home) < 0.01
        assert robots[0]["base"] != robots[1]["base"]

        # two operators: the panel asks, the mouse answers
        assert js(browser, "bwtwin.operator()") is None
        assert "Which operator are you?" in js(browser, "bwtwin.panel()")
        assert [b["id"] for b in js(browser, "bwtwin.panelButtons()")] == [
            "agent:anna",
            "agent:ben",
        ]
        click_at(browser, "panel:agent:anna")
        assert until(browser, "bwtwin.operator()") == "anna"
        assert "agent=anna" in browser.current_url
        until(browser, "bwtwin.panel().includes('Anna, move the green block 6 to place 4')")

        # Not me, by the mouse: step 1 goes to another agent
        until(browser, "bwtwin.panelButtons().some(b => b.id === 'refuse:1' && b.enabled)")
        click_at(browser, "panel:refuse:1")
        state = cell.wait_state(lambda s: s["allocation_version"] == 2)
        assert state["steps"][0]["agent"] == "left"  # the quickest to end it
        until(browser, "bwtwin.state().allocation_version === 2")
        # that arm moves it, the other waits at its home
        until(browser, "bwtwin.robot('left').step === 1 && bwtwin.robot('left').phase !== 'home'")
        right = js(browser, "bwtwin.robot('right')")
        assert right["step"] is None and right["phase"] == "home"

        # I'll take it, by the VR controller: ray on the panel's take button, trigger. Once
        # left has done step 1, ben's step 2 is under way (he never presses Done): the panel
        # offers the robots' waiting steps 3 and 4, and stays so
        until(browser, "bwtwin.state().steps[0].status === 'done'")
        until(browser, "bwtwin.panelButtons().map(b => b.id).join() === 'take:3,take:4,switch'")
        browser.find_element(By.ID, "VRButton").click()
        assert until(browser, "bwtwin.xr().presenting && bwtwin.xr().controllers === 2")
        take, index = "take:3", 3

        def frames(n=2):  # the emulator reads the controller once a frame
            now = js(browser, "bwtwin.frames()")
            until(browser, f"bwtwin.frames() >= {now + n}", 60)

        browser.execute_script(f"bwtwin.aim('right', 'panel:{take}')")
        frames()
        browser.execute_script("bwtwin.emulator.controllers.right.updateButtonValue('trigger', 1)")
        frames()
        browser.execute_script("bwtwin.emulator.controllers.right.updateButtonValue('trigger', 0)")
        state = cell.wait_state(lambda s: s["allocation_version"] == 3)
        assert state["steps"][index - 1]["agent"] == "anna"
        assert console_errors(browser) == []
    finally:
        cell.stop()
    kinds = [(e["event"], e["agent"]) for e in events(log) if e["event"] in ("refused", "taken")]
    assert kinds == [("refused", "anna"), ("taken", "anna")]


@pytest.mark.slow
@browser_test
def test_a_drop_over_the_block_a_robot_is_moving_says_so_and_sends_nothing(browser, tmp_path):
    """trial1 in the paper's order, slowed down: once the operator has done step 1 (b6 to
    p4), the robot's step 2 moves b9 onto b6 for 15 s; b8 dropped over b9 while the robot
    reaches for it (b9 not yet lifted, so the pointer stays on it) stays, and so does b8
    dropped over that tower's foot."""
    cell = Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--policy",
        "trial1",
        "--operator",
        "twin",
        "--speed",
        "0.2",
        "--log",
        tmp_path / "run.jsonl",
        cwd=tmp_path,
    )
    try:
        open_twin(browser, cell)
        assert active_operator_step(browser)["block"] == "b6"
        drag(browser, "b6", "p4")
        until(browser, "bwtwin.state().steps[0].placed")
        press_button(browser)
        until(
            browser,
            "bwtwin.robot().step === 2 && ['above', 'down'].includes(bwtwin.robot().phase)",
            60,
        )
        seq = cell.state()["seq"]
        drag(browser, "b8", "b9")
        assert until(browser, "bwtwin.hint()") == "The robot is moving block 9: not there"
        assert js(browser, "bwtwin.dragging()") is None
        # over p1's tower, whose top (b9) the robot is moving: nothing sent (seq below) either
        drag(browser, "b8", "b4")
        assert js(browser, "bwtwin.dragging()") is None
        assert js(browser, "bwtwin.hint()") == "The robot is moving block 9: not there"
        assert cell.state()["seq"] == seq and cell.state()["mistakes"] == 0
        assert console_errors(browser) == []
    finally:
        cell.stop()
