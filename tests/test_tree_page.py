"""The search tree as an HTML page: its data, the CLI, and the page itself in headless Chromium."""

import json
import re
import time

import pytest
from browser_helpers import needs_chromium
from conftest import PROBLEMS, run_cli

from aids.browser import chromium
from blockworld.api import solve
from blockworld.search import Limits
from blockworld.task.load import load_task
from blockworld.tree import TreeRecorder, export, table_rows
from blockworld.tree.page import DUPLICATE, ON_PATH, page_data, page_html

PAPER = PROBLEMS / "paper-example.pddl"
LARGER = PROBLEMS / "larger.pddl"
EXPERIMENT = PROBLEMS / "experiment.pddl"


def record(path, heuristic="paper", max_expansions=None):
    task = load_task(path)
    recorder = TreeRecorder(task.world)
    solve(task, "astar", heuristic, Limits(max_expansions=max_expansions), observer=recorder)
    return task, recorder


def node_names(tree):
    return sorted(tree, key=lambda name: 0 if name == "pn" else int(name[1:]))


# ------------------------------------------------------------------ data, no browser
def test_data_rebuilds_every_node_of_the_tree():
    task, recorder = record(PAPER)
    tree = recorder.graph()
    data = page_data(tree, task.world)
    names = node_names(tree)
    assert len(data["parent"]) == tree.number_of_nodes() == 19
    assert "number" not in data  # no depth cut: the names are pn, n1, ... in array order
    n = len(data["blocks"])
    entries = [list(data["root"])]
    for i in range(1, len(names)):  # the page's rule: a child is its parent after its move
        block, source, target = data["moves"][data["move"][i]]
        child = list(entries[data["parent"][i]])
        child[source], child[target] = 0, block + 1
        entries.append(child)
    for i, name in enumerate(names):
        node = tree.nodes[name]
        assert (tuple(entries[i][:n]), tuple(entries[i][n:])) == (node["B"], node["P"])
        assert data["parent"][i] == (names.index(node["parent"]) if node["parent"] else -1)
        assert (data["g"][i], data["h"][i], data["expanded"][i]) == (
            node["g"],
            node["h"],
            node["expanded"],
        )
        assert bool(data["flags"][i] & ON_PATH) == node["on_path"]
        assert bool(data["flags"][i] & DUPLICATE) == node["duplicate"]
    assert data["colours"] == ["green", "cyan", "red"] and data["plan_length"] == 2


def test_depth_cut_keeps_the_names_and_infinite_h_is_null():
    task, recorder = record(EXPERIMENT)
    tree = recorder.graph(max_depth=2)  # A* went deeper before it generated n45: a gap
    data = page_data(tree, task.world)
    assert data["number"] == [int(n[1:]) if n != "pn" else 0 for n in node_names(tree)]
    assert data["number"][28:30] == [28, 45]
    assert (data["depth_limit"], data["recorded"]) == (2, len(recorder.nodes))
    task, recorder = record(PAPER)
    tree = recorder.graph()
    tree.nodes["n3"]["h"] = tree.nodes["n3"]["f"] = float("inf")  # what a passed deadline gives
    data = page_data(tree, task.world)
    assert data["h"][3] is None and "f" not in data  # f = g + h still holds


def test_page_is_self_contained():
    task, recorder = record(PAPER)
    tree = recorder.graph()
    html = page_html(tree, task.world, "a <b>title</b> & more")
    assert "<title>a &lt;b&gt;title&lt;/b&gt; &amp; more — bwplan</title>" in html
    assert not re.search(r"<(script|link|img|iframe)[^>]*\s(src|href)=[\"']?(https?:)?//", html)
    assert "{{" not in html.split("<script>", 1)[0]  # every placeholder of the template filled
    raw = html.split('<script type="application/json" id="tree-data">', 1)[1].split("</script>", 1)[
        0
    ]
    assert json.loads(raw) == json.loads(json.dumps(page_data(tree, task.world)))
    assert html.count("</script>") == 3  # d3, the data, the page: nothing inside ends them early


@pytest.mark.slow
def test_export_and_cli_write_html(tmp_path):
    task, recorder = record(PAPER)
    export(recorder.graph(), tmp_path / "a.html", task.world, "paper")
    assert (tmp_path / "a.html").read_text().startswith("<!DOCTYPE html>")
    out = run_cli("run", PAPER, "--tree", tmp_path / "b.html")
    assert out.returncode == 0, out.stderr
    out = run_cli("tree", PAPER, tmp_path / "c.html", "--tree-depth", "1", "--heuristic", "paper")
    assert out.returncode == 0 and "wrote 7 nodes" in out.stdout, out.stderr
    assert "paper-example.pddl · astar, h = paper" in (tmp_path / "c.html").read_text()
    out = run_cli("tree", PAPER, tmp_path / "d.htm")
    assert out.returncode == 2 and ".html" in out.stderr and not (tmp_path / "d.htm").exists()


# ------------------------------------------------------------------ the page in Chromium
browser_test = needs_chromium("the search-tree page's test")


@pytest.fixture(scope="module")
def browser():
    driver = chromium("--disable-gpu", size=(1400, 900), console=True, timeout=60)
    driver.set_script_timeout(30)
    try:
        yield driver
    finally:
        driver.quit()


def open_page(driver, path):
    driver.get(path.as_uri())
    deadline = time.monotonic() + 30
    while not driver.execute_script("return !!(window.bwtree && window.bwtree.openMs)"):
        assert time.monotonic() < deadline, "the page never drew its first frame"
        time.sleep(0.05)
    return driver


def settle(driver):
    """Wait for the frame the last action asked for (the page draws on animation frames)."""
    driver.execute_async_script(
        "const done = arguments[0];"
        " requestAnimationFrame(() => requestAnimationFrame(() => done()));"
    )


def console_errors(driver):
    return [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]


def click_at(driver, element, x, y, double=False):
    """A real mouse click at (x, y) CSS pixels from the element's top left."""
    from selenium.webdriver.common.action_chains import ActionChains

    size = element.size
    actions = ActionChains(driver).move_to_element_with_offset(
        element, int(x - size["width"] / 2), int(y - size["height"] / 2)
    )
    (actions.double_click() if double else actions.click()).perform()


@pytest.fixture(scope="module")
def paper_page(tmp_path_factory):
    task, recorder = record(PAPER)
    tree = recorder.graph()
    path = tmp_path_factory.mktemp("page") / "paper.html"
    export(tree, path, task.world, "paper-example.pddl")
    return task, tree, path


@pytest.mark.slow
@browser_test
def test_paper_page_draws_every_node_without_errors(browser, paper_page):
    task, tree, path = paper_page
    open_page(browser, path)
    settle(browser)
    assert console_errors(browser) == []
    counts = browser.execute_script("return [bwtree.nodes, bwtree.laidOut(), bwtree.drawn()]")
    assert counts == [tree.number_of_nodes()] * 3  # the whole tree fits the window
    assert "19 of 19 nodes drawn" in browser.find_element("id", "status").text
    vectors = browser.execute_script(
        "return Object.fromEntries(arguments[0].map(n => [n, bwtree.vectors(n)]))", list(tree)
    )
    assert {n: (tuple(v["B"]), tuple(v["P"])) for n, v in vectors.items()} == {
        n: (d["B"], d["P"]) for n, d in tree.nodes(data=True)
    }


@pytest.mark.slow
@browser_test
def test_clicking_the_solutions_last_node_shows_the_goal(browser, paper_page):
    task, tree, path = paper_page
    open_page(browser, path)
    settle(browser)
    goal = max((n for n in tree if tree.nodes[n]["on_path"]), key=lambda n: tree.nodes[n]["g"])
    point = browser.execute_script("return bwtree.screenPoint(arguments[0])", goal)
    click_at(browser, browser.find_element("id", "tree"), point["x"], point["y"])
    details = browser.find_element("id", "details")
    assert browser.find_element("id", "node-name").text.startswith(goal)
    assert browser.find_element("id", "vector-b").text == "(0,0,1)"  # BG of eq. 10
    assert browser.find_element("id", "vector-p").text == "(0,3,2,0)"  # PG
    assert "the goal" in browser.find_element("id", "expansion").text
    assert "solution path" in details.text and "No children." in details.text
    assert console_errors(browser) == []


@pytest.mark.slow
@browser_test
def test_table_one_for_the_root_matches_bwplans_table(browser, paper_page):
    task, tree, path = paper_page
    open_page(browser, path)
    browser.find_element("id", "goto-root").click()
    rows = browser.execute_script(
        "return [...document.querySelectorAll('#table tr')].slice(1)"
        ".map(tr => [...tr.children].map(td => td.textContent))"
    )
    assert [tuple(row) for row in rows] == table_rows(tree, depth=1)
    assert "for pn" in browser.find_element("id", "table-for").text


@pytest.mark.slow
@browser_test
def test_collapse_and_expand_a_subtree(browser, paper_page):
    task, tree, path = paper_page
    open_page(browser, path)
    settle(browser)
    parent = next(n for n in tree.successors("pn") if tree.out_degree(n))
    hidden = len(list(tree.successors(parent)))  # the paper's tree is two levels deep
    point = browser.execute_script("return bwtree.screenPoint(arguments[0])", parent)
    click_at(browser, browser.find_element("id", "tree"), point["x"], point["y"], double=True)
    settle(browser)
    assert browser.execute_script("return [bwtree.laidOut(), bwtree.drawn()]") == [19 - hidden] * 2
    browser.find_element("id", "expand-all").click()
    settle(browser)
    assert browser.execute_script("return bwtree.drawn()") == 19


@pytest.mark.slow
@browser_test
def test_replay_shows_the_tree_as_the_search_grew(browser, paper_page):
    from selenium.webdriver.common.keys import Keys

    task, tree, path = paper_page
    open_page(browser, path)
    browser.find_element("id", "first").click()
    settle(browser)
    assert browser.execute_script("return bwtree.drawn()") == 1  # the initial node alone
    assert "the initial node" in browser.find_element("id", "step-label").text
    browser.find_element("id", "forward").click()
    settle(browser)
    assert browser.execute_script("return bwtree.drawn()") == 1 + tree.out_degree("pn")
    assert "for pn (expansion #1)" in browser.find_element("id", "table-for").text
    chart = browser.find_element("id", "chart")
    click_at(browser, chart, chart.size["width"] - 13, chart.size["height"] / 2)  # the chart's end
    settle(browser)
    assert browser.execute_script("return [bwtree.view.step, bwtree.drawn()]") == [3, 19]
    browser.find_element("tag name", "body").send_keys(Keys.ARROW_LEFT)
    assert browser.execute_script("return bwtree.view.step") == 2
    browser.find_element("id", "first").click()
    browser.find_element("id", "play").click()  # a replay of three expansions lasts 2 s
    deadline = time.monotonic() + 10
    while browser.execute_script("return bwtree.view.step") < 3:
        assert time.monotonic() < deadline, "the replay did not reach the end"
        time.sleep(0.1)
    assert browser.find_element("id", "play").text == "▶ play"
    assert console_errors(browser) == []


@pytest.mark.slow
@browser_test
def test_a_depth_cut_tree_keeps_its_names(browser, tmp_path):
    task, recorder = record(EXPERIMENT)
    export(recorder.graph(max_depth=2), tmp_path / "cut.html", task.world)
    open_page(browser, tmp_path / "cut.html")
    left_out = len(recorder.nodes) - 41
    assert (
        f"cut at depth 2: {left_out} deeper nodes left out"
        in browser.find_element("id", "summary").text
    )
    browser.find_element("id", "find").send_keys("n45\n")
    settle(browser)
    assert browser.find_element("id", "node-name").text.startswith("n45")
    assert browser.execute_script("return [bwtree.index('n45'), bwtree.index('n30')]") == [29, -1]
    assert console_errors(browser) == []


@pytest.mark.slow
@browser_test
def test_a_large_tree_draws_only_what_is_in_view(browser, tmp_path):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin

    task, recorder = record(LARGER, heuristic="blind", max_expansions=600)
    tree = recorder.graph()
    export(tree, tmp_path / "larger.html", task.world)
    open_page(browser, tmp_path / "larger.html")
    settle(browser)
    assert browser.execute_script("return bwtree.nodes") == tree.number_of_nodes() > 5000
    canvas = browser.find_element("id", "tree")
    start = browser.execute_script("return bwtree.view.t.k")
    for _ in range(20):  # zoom in on the middle of the window with the wheel, up to boxes
        ActionChains(browser).scroll_from_origin(
            ScrollOrigin.from_element(canvas), 0, -200
        ).perform()
        settle(browser)
        if browser.execute_script("return bwtree.view.mode") == "rect":
            break
    zoom, drawn, mode = browser.execute_script(
        "return [bwtree.view.t.k, bwtree.drawn(), bwtree.view.mode]"
    )
    assert zoom > start and 0 < drawn < tree.number_of_nodes() / 10 and mode == "rect"
    name = browser.execute_script("return bwtree.model.name(bwtree.view.nearCentre())")
    point = browser.execute_script("return bwtree.screenPoint(arguments[0])", name)
    size = canvas.size
    ActionChains(browser).move_to_element_with_offset(
        canvas, int(point["x"] - size["width"] / 2), int(point["y"] - size["height"] / 2)
    ).perform()
    assert browser.find_element("id", "tip").text.startswith(name + " ")  # boxes too small to read
    browser.find_element("id", "find").send_keys("n5000\n")
    settle(browser)
    assert browser.find_element("id", "node-name").text.startswith("n5000")
    assert browser.execute_script("return bwtree.view.selected") == browser.execute_script(
        "return bwtree.index('n5000')"
    )
    assert console_errors(browser) == []
