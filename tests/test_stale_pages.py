"""The pages send what their requests name, and a stale one shows the current instruction:
the operator screen's Done and the twin's placement, made on plan 1 while the run has gone on
to plan 2 (a deviation the page has not heard of: its event stream is held silent, as a slow
link would be), are refused 409 and the page then shows plan 2's instruction and why."""

import pytest
from browser_helpers import needs_chromium

from aids.browser import UNTHROTTLED, WEBGL, chromium
from aids.cell import EXPERIMENT, Cell, events

pytest.importorskip("selenium.webdriver")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

pytestmark = [pytest.mark.slow, needs_chromium("the stale requests' page test")]

PAPER = ("--heuristic", "paper", "--policy", "human")  # step 1: b6 to p4, the operator's
ASTRAY = {"B": [4, 5, 6, 7, 0, 8, 9, 0, 0], "P": [1, 2, 3, 0, 0]}  # b8 put on b6: plan 2
# the page hears nothing after its first GET /api/state, whatever the run does meanwhile
SILENT = "window.EventSource = class { addEventListener() {} close() {} };"


def silent(driver):
    driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": SILENT})
    return driver


def deviate(cell, seen):
    """Tell the run b8 went onto b6, from the state the page shows: plan 2; its active
    operator step's text."""
    status, body = cell.request("POST", "/api/observed", {**ASTRAY, "seq": seen["seq"]})
    assert status == 200 and body["plan_version"] == 2, body
    state = cell.wait_state(lambda s: s["status"] == "running" and s["active"])
    step = next(s for s in state["steps"] if s["agent"] == "human" and s["status"] == "active")
    return step["text"]


def test_a_stale_done_on_the_screen_shows_the_current_instruction(tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, *PAPER, "--log", log, cwd=tmp_path)
    driver = silent(chromium("--disable-gpu"))
    try:
        seen = cell.wait_state(lambda s: s["active"] == [1])
        driver.get(cell.url)
        wait = WebDriverWait(driver, 30)
        wait.until(lambda d: d.find_element(By.ID, "done").is_enabled())
        shown = driver.find_element(By.ID, "instruction").text
        assert shown == "Operator, move the green block 6 to place 4"
        current = deviate(cell, seen)
        driver.find_element(By.ID, "done").click()  # pressed on plan 1's step 1
        wait.until(
            lambda d: (
                d.find_element(By.ID, "note").text == "stale: made for plan 1, plan 2 is current"
            )
        )
        assert driver.find_element(By.ID, "instruction").text == current != shown
        assert "plan 2" in driver.find_element(By.ID, "problem").text
    finally:
        driver.quit()
        cell.stop()
    assert not [e for e in events(log) if e["event"] == "done"]  # the press changed nothing


def test_a_stale_placement_in_the_twin_shows_the_current_instruction(tmp_path):
    from test_cell_twin import drag, js, open_twin

    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, *PAPER, "--operator", "twin", "--log", log, cwd=tmp_path)
    driver = silent(chromium(*WEBGL, *UNTHROTTLED, size=(960, 540), timeout=30))
    try:
        seen = cell.wait_state(lambda s: s["active"] == [1])
        open_twin(driver, cell)
        WebDriverWait(driver, 30).until(lambda d: js(d, "bwtwin.state().active.length > 0"))
        current = deviate(cell, seen)
        drag(driver, "b6", "p4")  # as plan 1's step 1 asks, on the state the page still shows
        WebDriverWait(driver, 30).until(lambda d: js(d, "bwtwin.state().plan_version") == 2)
        assert js(driver, "bwtwin.hint()") == "stale: made for plan 1, plan 2 is current"
        assert current in js(driver, "bwtwin.panel()")
    finally:
        driver.quit()
        cell.stop()
    kinds = [e["event"] for e in events(log)]
    assert "placed" not in kinds and "mistake" not in kinds  # the placement changed nothing
