"""Only the cell's own pages write, in a real headless Chromium: a page on another port of
this machine (a second server the test starts: the same site, cookies shared) cannot press
Done nor post an observation, by a form, a no-cors fetch, a fetch with credentials or a
beacon; it cannot frame the screen; and the pages themselves load every script and style
with no Content-Security-Policy violation, the token moved out of the address bar."""

import http.server
import threading

import pytest
from browser_helpers import needs_chromium

from aids.browser import UNTHROTTLED, WEBGL, chromium, responses
from aids.cell import EXPERIMENT, Cell, events

webdriver = pytest.importorskip("selenium.webdriver")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

pytestmark = [pytest.mark.slow, needs_chromium("the cross-origin tests")]

# the goal's state: an observation of it would end the run at once
GOAL = '{"B": [4, 5, 0, 0, 7, 9, 0, 0, 0], "P": [1, 2, 3, 6, 8]}'

ATTACK = """<!doctype html>
<meta charset="utf-8">
<title>another server on this machine</title>
<iframe name="sink" hidden></iframe>
<form id="observe" method="POST" action="BASE/api/observed" enctype="text/plain" target="sink">
  <input name='{"B": [4, 5, 0, 0, 7, 9, 0, 0, 0], "P": [1, 2, 3, 6, 8], "x": "' value='"}'>
</form>
<form id="done" method="POST" action="BASE/api/steps/1/done" enctype="text/plain" target="sink">
  <input name='{"x": "' value='"}'>
</form>
<form id="urlencoded" method="POST" action="BASE/api/steps/1/done" target="sink">
  <input name="x" value="1">
</form>
<script>
const results = {};
window.attackResults = results;
function note(name, promise) {
  results[name] = "pending";
  promise.then((r) => { results[name] = "answered " + r.type + " " + r.status; },
               (e) => { results[name] = "failed " + e.name; });
}
document.getElementById("observe").submit();
setTimeout(() => document.getElementById("done").submit(), 300);
setTimeout(() => document.getElementById("urlencoded").submit(), 600);
note("no-cors done", fetch("BASE/api/steps/1/done", {method: "POST", mode: "no-cors",
  credentials: "include", headers: {"Content-Type": "text/plain"}, body: "{}"}));
note("no-cors observed", fetch("BASE/api/observed", {method: "POST", mode: "no-cors",
  credentials: "include", headers: {"Content-Type": "text/plain"}, body: GOAL}));
note("credentials json", fetch("BASE/api/observed", {method: "POST", credentials: "include",
  headers: {"Content-Type": "application/json"}, body: GOAL}));
note("credentials bearer", fetch("BASE/api/steps/1/done", {method: "POST",
  credentials: "include", headers: {"Authorization": "Bearer guess",
  "Content-Type": "application/json"}, body: "{}"}));
note("read state", fetch("BASE/api/state", {credentials: "include"}));
results.beacon = String(navigator.sendBeacon("BASE/api/observed",
  new Blob([GOAL], {type: "text/plain"})));
</script>
"""

FRAME = """<!doctype html>
<meta charset="utf-8">
<title>a frame around the screen</title>
<iframe id="screen" src="BASE/" width="800" height="600"></iframe>
"""


class Other:
    """Another web server on this machine (127.0.0.1, another port): serves `pages` and
    records the Cookie header of every request it gets."""

    def __init__(self, pages):
        cookies = self.cookies = []

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                cookies.append(self.headers.get("Cookie", ""))
                page = pages.get(self.path.split("?")[0])
                body = (page or "no such page").encode()
                self.send_response(200 if page else 404)
                self.send_header("Content-Type", "text/html; charset=utf-8")
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)

            def log_message(self, *args):
                pass

        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}"
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)
        self.thread.start()

    def close(self):
        self.server.shutdown()
        self.server.server_close()
        self.thread.join(10)


@pytest.fixture
def browser():
    driver = chromium("--disable-gpu", console=True, network=True)
    try:
        yield driver
    finally:
        driver.quit()


@pytest.fixture
def cell(tmp_path):
    # every step the operator's: the state changes only when someone presses Done
    cell = Cell(
        EXPERIMENT,
        "--policy",
        "human",
        "--speed",
        "1000",
        "--log",
        tmp_path / "run.jsonl",
        cwd=tmp_path,
    )
    cell.wait_state(lambda s: s["active"] == [1])
    yield cell
    cell.stop()


def stable(state):
    return {k: v for k, v in state.items() if k != "elapsed"}


def test_a_page_on_another_port_can_neither_press_done_nor_post_an_observation(
    browser, cell, tmp_path
):
    log = tmp_path / "run.jsonl"
    browser.get(cell.url)  # the operator's screen: its session cookie set for 127.0.0.1
    WebDriverWait(browser, 20).until(lambda d: d.find_element(By.ID, "done").is_enabled())
    before, log_before = stable(cell.state()), log.read_bytes()
    responses(browser, cell.base)  # forget the screen's own requests
    other = Other({"/": ATTACK.replace("BASE", cell.base).replace("GOAL", GOAL)})
    seen = []

    def answered_posts(driver):
        seen.extend(responses(driver, cell.base))
        return [status for method, _, status in seen if method == "POST" and status != "?"]

    try:
        browser.get(other.url + "/")
        WebDriverWait(browser, 20).until(
            lambda d: d.execute_script(
                "const r = window.attackResults;"
                "return r && Object.keys(r).length == 6 && "
                "Object.values(r).every(v => v !== 'pending')"
            )
        )
        # three forms, two no-cors fetches and a beacon are sent (no preflight): each answered
        WebDriverWait(browser, 20).until(
            lambda d: len([s for s in answered_posts(d) if isinstance(s, int)]) >= 6
        )
        results = browser.execute_script("return window.attackResults")
    finally:
        other.close()
    assert stable(cell.state()) == before and log.read_bytes() == log_before
    assert [e["event"] for e in events(log)].count("done") == 0
    # every write the page sent reached the cell as a refusal (403: another origin), or was
    # never sent (the preflight a JSON body or an Authorization header needs: refused, 403)
    answers = [status for status in answered_posts(browser) if isinstance(status, int)]
    assert len(answers) >= 6 and set(answers) == {403}, seen
    preflights = [status for method, _, status in seen if method == "OPTIONS"]
    assert preflights == [403, 403], seen
    assert results["credentials json"] == "failed TypeError"  # no CORS allowance: it fails
    assert results["credentials bearer"] == "failed TypeError"
    assert results["read state"] == "failed TypeError"  # nor can it read the state
    assert results["no-cors done"] == "answered opaque 0"  # sent, refused, unreadable
    # the other server received the cell's cookie (cookies ignore ports) ...
    session = next(
        part.strip() for part in other.cookies[0].split(";") if "bwplan-session-" in part
    )
    # ... which is no credential for a write, from a browser or not
    status, body = cell.request("POST", "/api/steps/1/done", {}, token=None, cookie=session)
    assert status == 401 and "Authorization" in body["error"]
    assert stable(cell.state()) == before


def test_a_page_on_another_port_cannot_frame_the_screen(browser, cell):
    browser.get(cell.url)
    WebDriverWait(browser, 20).until(lambda d: d.find_element(By.ID, "done").is_enabled())
    other = Other({"/": FRAME.replace("BASE", cell.base)})
    try:
        browser.get(other.url + "/")
        frame = browser.find_element(By.ID, "screen")
        WebDriverWait(browser, 20).until(
            lambda d: (
                any(r[1] == cell.base + "/" for r in responses(d, cell.base))
                or d.execute_script("return document.readyState") == "complete"
            )
        )
        browser.switch_to.frame(frame)
        assert browser.find_elements(By.ID, "done") == []  # no screen, no Done button in it
        browser.switch_to.default_content()
    finally:
        other.close()
    # and in the screen's own origin, where the request passes, the answer's headers refuse
    # to be framed (frame-ancestors 'none', X-Frame-Options DENY)
    browser.get(cell.url)
    WebDriverWait(browser, 20).until(lambda d: d.find_element(By.ID, "done").is_enabled())
    browser.get_log("browser")
    browser.execute_script(
        "const f = document.createElement('iframe'); f.id = 'inner'; f.src = '/';"
        "document.body.appendChild(f);"
    )
    WebDriverWait(browser, 20).until(
        lambda d: any("frame-ancestors" in e["message"] for e in d.get_log("browser"))
    )
    browser.switch_to.frame(browser.find_element(By.ID, "inner"))
    assert browser.find_elements(By.ID, "done") == []


VIOLATIONS = """
window.bwplanViolations = [];
document.addEventListener("securitypolicyviolation",
  (e) => window.bwplanViolations.push(e.violatedDirective + " " + e.blockedURI));
"""


def test_the_pages_load_with_no_csp_violation_and_the_token_leaves_the_address(cell):
    """The screen, the twin and the twin with iwer's emulated headset: every script, style,
    image, fetch and stream allowed by the policy as served; the token in sessionStorage,
    not in the address; a reload still shows the run."""
    driver = chromium(*WEBGL, *UNTHROTTLED, size=(960, 540), console=True, timeout=30)
    try:
        driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": VIOLATIONS})
        for path, query, ready in (
            ("/", "", "document.getElementById('done').disabled === false"),
            ("/twin", "", "!!(window.bwtwin && bwtwin.ready())"),
            ("/twin", "&xr=emulate", "!!(window.bwtwin && bwtwin.ready())"),
        ):

            def shown(driver, ready=ready):
                return driver.execute_script("return " + ready)

            driver.get(f"{cell.base}{path}?token={cell.token}{query}")
            WebDriverWait(driver, 30).until(shown)
            address = driver.execute_script("return location.href")
            assert "token" not in address and address.endswith(path + query.replace("&", "?"))
            stored = driver.execute_script("return sessionStorage.getItem('bwplan-token')")
            assert stored == cell.token
            driver.refresh()  # the token now from sessionStorage, the files by the cookie
            WebDriverWait(driver, 30).until(shown)
            assert driver.execute_script("return window.bwplanViolations") == [], path
            errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
            assert errors == [], (path, errors)
        # the policy holds, and the listener hears it: an inline script and a data: image
        driver.execute_script(
            "const s = document.createElement('script'); s.textContent = 'window.ran = 1';"
            "document.body.appendChild(s); const i = new Image(); i.src = 'data:,x';"
            "document.body.appendChild(i);"
        )
        WebDriverWait(driver, 10).until(
            lambda d: len(d.execute_script("return window.bwplanViolations")) == 2
        )
        assert driver.execute_script("return window.ran") is None
    finally:
        driver.quit()
