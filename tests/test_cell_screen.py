"""The operator screen in a real headless Chromium (Debian's chromium + chromium-driver,
driven by selenium): a whole trial1 run of the experiment, Done pressed on each operator
step (twice on the first, by keyboard on the last), a reload in the middle, "Task completed"
at the end, and nothing loaded from anywhere but bwplan. Planned with `--heuristic paper`, so
the steps come in the paper's order (Table II: the operator has steps 1 and 3)."""

import statistics

import pytest
from browser_helpers import needs_chromium

from aids.browser import chromium
from aids.cell import EXPERIMENT, Cell, events

webdriver = pytest.importorskip("selenium.webdriver")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

pytestmark = [pytest.mark.slow, needs_chromium("the operator screen's test")]


@pytest.fixture
def browser():
    driver = chromium("--disable-gpu")
    try:
        yield driver
    finally:
        driver.quit()


def text(driver, element_id):
    return driver.find_element(By.ID, element_id).text


def wait_for_operator_step(driver, cell, timeout=30, step=None):
    """Until Done is enabled for an active operator step (`step`, when given); its index."""

    def ready(d):
        done = d.find_element(By.ID, "done")
        return done.is_enabled() and (step is None or done.get_attribute("data-step") == str(step))

    WebDriverWait(driver, timeout).until(ready)
    return int(driver.find_element(By.ID, "done").get_attribute("data-step"))


def test_whole_trial1_run_through_the_browser(browser, tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--policy",
        "trial1",
        "--speed",
        "20",
        "--log",
        log,
        cwd=tmp_path,
    )
    latencies = []
    try:
        browser.get(cell.url)
        steps = cell.state()["steps"]
        operator_steps = [s["index"] for s in steps if s["agent"] == "human"]
        assert operator_steps == [1, 3]

        first = wait_for_operator_step(browser, cell)
        assert first == 1
        assert text(browser, "instruction") == "Operator, move the green block 6 to place 4"
        assert text(browser, "progress") == "step 1 of 4"
        assert (
            browser.find_element(By.CSS_SELECTOR, "rect.block.moving").get_attribute("data-block")
            == "b6"
        )
        assert (
            browser.find_element(By.CSS_SELECTOR, "rect.target").get_attribute("data-target")
            == "p4"
        )
        # Two presses in one task of the page, before any answer can arrive: the second press
        # of the same button changes nothing. (Two WebDriver clicks in a row race the robot's
        # short step 2: the second can land on step 3's button, a legitimate press.)
        browser.execute_script(
            "const done = document.getElementById('done'); done.click(); done.click();"
        )
        cell.wait_state(lambda s: s["steps"][0]["status"] == "done")
        second = browser.execute_async_script(
            "const done = arguments[0]; fetch('/api/steps/1/done', {method: 'POST', headers: "
            "{Authorization: 'Bearer ' + sessionStorage.getItem('bwplan-token'), "
            "'Content-Type': 'application/json'}, body: JSON.stringify({plan_version: 1})})"
            ".then(r => done(r.status));"
        )
        assert second == 409
        WebDriverWait(browser, 20).until(
            lambda d: d.execute_script("return window.bwplanLatencies.length") >= 1
        )
        latencies += browser.execute_script("return window.bwplanLatencies")

        browser.refresh()  # a reload in the middle shows the same
        third = wait_for_operator_step(browser, cell)
        assert third == 3
        state = cell.state()
        assert state["active"] == [3]
        assert text(browser, "instruction") == state["steps"][2]["text"]
        assert text(browser, "progress") == "step 3 of 4"
        browser.find_element(By.TAG_NAME, "body").send_keys(Keys.SPACE)  # Space presses Done too
        WebDriverWait(browser, 30).until(
            lambda d: d.find_element(By.ID, "instruction").text == "Task completed"
        )
        latencies += browser.execute_script("return window.bwplanLatencies")
        assert "against planned 27.0 s" in text(browser, "note")
        assert text(browser, "status").lower() == "completed"
        resources = browser.execute_script(
            "return performance.getEntriesByType('resource').map(e => e.name)"
        )
        assert all(name.startswith(cell.base) for name in resources), resources
    finally:
        cell.stop()
    done_events = [(e["plan_version"], e["index"]) for e in events(log) if e["event"] == "done"]
    assert sorted(done_events) == [(1, 1), (1, 2), (1, 3), (1, 4)]
    assert events(log)[-1]["event"] == "completed"
    assert len(latencies) == 2
    print(
        f"\nDone press to next instruction on screen: median {statistics.median(latencies):.1f} ms "
        f"over {len(latencies)} presses"
    )


def test_the_page_fits_a_phone(browser, tmp_path):
    cell = Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--speed",
        "1000",
        "--log",
        tmp_path / "run.jsonl",
        cwd=tmp_path,
    )
    try:
        browser.set_window_size(390, 844)
        browser.get(cell.url)
        wait_for_operator_step(browser, cell)
        width = browser.execute_script("return document.documentElement.scrollWidth")
        assert width <= 390, "the page scrolls sideways on a phone"
        button = browser.find_element(By.ID, "done")
        assert button.size["height"] >= 60 and button.is_displayed()
    finally:
        cell.stop()


def test_problem_button_hands_the_step_to_the_robot(browser, tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, "--heuristic", "paper", "--speed", "1000", "--log", log, cwd=tmp_path)
    try:
        browser.get(cell.url)
        assert wait_for_operator_step(browser, cell) == 1
        browser.find_element(By.ID, "problem-button").click()
        reason = browser.find_element(By.ID, "reason")
        assert reason.is_displayed()
        reason.send_keys("cannot reach place 4")
        reason.send_keys(Keys.ENTER)  # submits the form; Enter in the field is no Done press
        assert wait_for_operator_step(browser, cell, step=3) == 3  # the robot did 1 and 2
        state = cell.state()
        assert state["steps"][0]["agent"] == "robot" and state["steps"][0]["status"] == "done"
    finally:
        cell.stop()
    problems = [e for e in events(log) if e["event"] == "problem"]
    assert (
        len(problems) == 1
        and problems[0]["reason"] == "cannot reach place 4"
        and problems[0]["to"] == "robot"
    )
