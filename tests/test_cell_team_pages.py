"""A team's pages in a real headless Chromium: two operators' screens of a cells/team.toml run
open at once, one saying "Not me" and the other "I'll take it", both showing the new
allocation; a 409 shown with its reason; "Not me" disabled with why where no one else may do
the step; `/` listing the team. The run is the experiment with policy `alternate` (steps 1 to
4: anna, ben, left, right, each after the one before), operators at their screens."""

import pytest
from browser_helpers import needs_chromium

from aids.browser import UNTHROTTLED, chromium
from aids.cell import EXPERIMENT, ROOT, Cell, events

webdriver = pytest.importorskip("selenium.webdriver")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

pytestmark = [pytest.mark.slow, needs_chromium("the team's screens test")]
TEAM = ROOT / "cells" / "team.toml"
ROBOTS = ("left", "right")


@pytest.fixture
def browser():
    driver = chromium("--disable-gpu", *UNTHROTTLED, console=True)
    try:
        yield driver
    finally:
        driver.quit()


def team_run(tmp_path, cell_file=TEAM):
    return Cell(
        EXPERIMENT,
        "--heuristic",
        "paper",
        "--policy",
        "alternate",
        "--cell",
        cell_file,
        "--log",
        tmp_path / "run.jsonl",
        cwd=tmp_path,
    )


def text(driver, element_id):
    return driver.find_element(By.ID, element_id).text


def until(driver, check, timeout=30):
    WebDriverWait(driver, timeout, poll_frequency=0.05).until(check)


def shows_allocation(driver, version):
    until(driver, lambda d: text(d, "allocation") == f"allocation {version}")


def button_for(driver, list_id, step):
    """The button beside step `step` in the list `list_id` (its data-step)."""
    return driver.find_element(By.CSS_SELECTOR, f"#{list_id} button[data-step='{step}']")


def severe(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def test_two_screens_one_says_not_me_the_other_takes_a_robots_step(browser, tmp_path):
    cell = team_run(tmp_path)
    try:
        assert [s["agent"] for s in cell.state()["steps"]] == ["anna", "ben", "left", "right"]
        browser.get(f"{cell.base}/?agent=anna&token={cell.token}")
        anna = browser.current_window_handle
        browser.switch_to.new_window("window")
        browser.get(f"{cell.base}/?agent=ben&token={cell.token}")
        ben = browser.current_window_handle

        # Anna's screen: her active step 1, Not me beside it; "I'll take it" offers the
        # others' next steps (ben's 2, left's 3, right's 4: she may do each)
        browser.switch_to.window(anna)
        until(browser, lambda d: d.find_element(By.ID, "done").get_attribute("data-step") == "1")
        shows_allocation(browser, 1)
        assert text(browser, "who") == "Anna · step 1"
        not_me = browser.find_element(By.ID, "not-me")
        assert not_me.is_displayed() and not_me.is_enabled()
        offered = [
            b.get_attribute("data-step")
            for b in browser.find_elements(By.CSS_SELECTOR, "#offers-list button")
        ]
        assert offered == ["2", "3", "4"]

        not_me.click()
        state = cell.wait_state(lambda s: s["allocation_version"] == 2)
        assert state["steps"][0]["agent"] != "anna" and state["plan_version"] == 1
        shows_allocation(browser, 2)
        until(browser, lambda d: d.find_element(By.ID, "done").get_attribute("data-step") != "1")

        # Ben's screen, updated by the events: allocation 2; he takes a robot's waiting step.
        # Once step 1 is done, nothing changes until he acts (the rest waits for his step 2)
        browser.switch_to.window(ben)
        shows_allocation(browser, 2)
        steps = cell.wait_state(lambda s: s["steps"][0]["status"] == "done")["steps"]
        robot_step = next(
            s["index"] for s in steps if s["agent"] in ROBOTS and s["status"] == "waiting"
        )
        until(browser, lambda d: button_for(d, "offers-list", robot_step).is_displayed())
        button_for(browser, "offers-list", robot_step).click()
        state = cell.wait_state(lambda s: s["allocation_version"] == 3)
        assert state["steps"][robot_step - 1]["agent"] == "ben"
        shows_allocation(browser, 3)
        # now his, after his step 2 under way: among his next steps, Not me beside it
        until(browser, lambda d: button_for(d, "mine-next", robot_step).is_displayed())
        assert text(browser, "done") == "Done" and text(browser, "who") == "Ben · step 2"
        browser.switch_to.window(anna)
        shows_allocation(browser, 3)
        assert severe(browser) == []

        # he gives that next step up again: it goes to someone else
        browser.switch_to.window(ben)
        button_for(browser, "mine-next", robot_step).click()
        state = cell.wait_state(lambda s: s["allocation_version"] == 4)
        assert state["steps"][robot_step - 1]["agent"] != "ben"
        shows_allocation(browser, 4)
        until(browser, lambda d: not d.find_elements(By.CSS_SELECTOR, "#mine-next button"))
        assert severe(browser) == []
    finally:
        cell.stop()
    kinds = [e for e in events(tmp_path / "run.jsonl") if e["event"] in ("refused", "taken")]
    assert [(e["event"], e["index"], e["agent"]) for e in kinds] == [
        ("refused", 1, "anna"),
        ("taken", robot_step, "ben"),
        ("refused", robot_step, "ben"),
    ]


def test_a_refused_take_shows_why_and_the_state_now(browser, tmp_path):
    """Two takes pressed in one task of the page, before any answer: the one the executive
    takes first re-allocates, the other names an allocation no longer current (409): the
    screen says so and shows the allocation now."""
    cell = team_run(tmp_path)
    try:
        browser.get(f"{cell.base}/?agent=ben&token={cell.token}")
        # anna's step 1 is under way: only the robots' waiting steps 3 and 4 are offered
        until(browser, lambda d: len(d.find_elements(By.CSS_SELECTOR, "#offers-list button")) == 2)
        browser.execute_script(
            "document.querySelector(\"#offers-list button[data-step='3']\").click();"
            "document.querySelector(\"#offers-list button[data-step='4']\").click();"
        )
        state = cell.wait_state(lambda s: s["allocation_version"] == 2)
        shows_allocation(browser, 2)
        until(browser, lambda d: text(d, "note").startswith("stale: made for allocation 1"))
        assert text(browser, "note") == "stale: made for allocation 1, allocation 2 is current"
        taken = [s["index"] for s in state["steps"] if s["agent"] == "ben" and s["index"] > 2]
        assert len(taken) == 1  # one take went through, the other changed nothing
        assert cell.state()["allocation_version"] == 2
    finally:
        cell.stop()


# Only anna may move b6 (the first step): the others cannot handle it.
SOLO = (
    TEAM.read_text()
    .replace("stack = 18.0\n", 'stack = 18.0\ncannot_handle = ["b6"]\n')
    .replace("stack = 3.0\n", 'stack = 3.0\ncannot_handle = ["b6"]\n')
    .replace("stack = 3.8", 'stack = 3.8\ncannot_handle = ["b6"]')
)


def test_not_me_is_disabled_with_why_where_no_one_else_may_do_the_step(browser, tmp_path):
    cell_file = tmp_path / "solo.toml"
    cell_file.write_text(SOLO)
    cell = team_run(tmp_path, cell_file)
    try:
        assert cell.state()["steps"][0]["able"] == ["anna"]
        browser.get(f"{cell.base}/?agent=anna&token={cell.token}")
        until(browser, lambda d: d.find_element(By.ID, "not-me").is_displayed())
        assert not browser.find_element(By.ID, "not-me").is_enabled()
        assert text(browser, "why") == (
            "Only you can do step 1: Ben cannot handle block 6; Left cannot handle block 6; "
            "Right cannot handle block 6"
        )
    finally:
        cell.stop()


def test_the_root_lists_the_team_with_each_operators_screen(browser, tmp_path):
    cell = team_run(tmp_path)
    try:
        browser.get(cell.url)
        until(browser, lambda d: d.find_element(By.ID, "team").is_displayed())
        assert not browser.find_element(By.ID, "screen").is_displayed()
        links = browser.find_elements(By.CSS_SELECTOR, "#team-operators a")
        assert [(a.text, a.get_attribute("href")) for a in links] == [
            ("Anna's screen", f"{cell.base}/?agent=anna"),
            ("Ben's screen", f"{cell.base}/?agent=ben"),
        ]
        robots = [li.text for li in browser.find_elements(By.CSS_SELECTOR, "#team-robots li")]
        assert robots == ["Left (sim): idle · next 3", "Right (sim): idle · next 4"]
        assert browser.find_element(By.ID, "team-twin").get_attribute("href") == f"{cell.base}/twin"
        links[1].click()  # the token stays in the tab: Ben's screen works
        until(browser, lambda d: text(d, "who") == "Next for you · step 2")
        assert (
            text(browser, "instruction")
            == "Ben stacks the pink block 9 on top of the green block 6"
        )
        assert severe(browser) == []
    finally:
        cell.stop()


def test_an_operators_screen_with_its_choices_fits_a_phone(browser, tmp_path):
    cell = team_run(tmp_path)
    try:
        browser.set_window_size(390, 844)
        browser.get(f"{cell.base}/?agent=anna&token={cell.token}")
        until(browser, lambda d: len(d.find_elements(By.CSS_SELECTOR, "#offers-list button")) == 3)
        width = browser.execute_script("return document.documentElement.scrollWidth")
        assert width <= 390, "the page scrolls sideways on a phone"
        assert browser.find_element(By.ID, "not-me").size["height"] >= 60
    finally:
        cell.stop()
