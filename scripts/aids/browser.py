"""Headless Chromium for the page tests and the page measurements: Debian's chromium and
chromium-driver, driven by selenium."""

import shutil

CHROMEDRIVER, CHROMIUM = shutil.which("chromedriver"), shutil.which("chromium")
WEBGL = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader")  # WebGL 2 on the CPU
# a window nobody looks at still gets its timers and frames at full rate
UNTHROTTLED = (
    "--disable-background-timer-throttling",
    "--disable-backgrounding-occluded-windows",
    "--disable-renderer-backgrounding",
)


def chromium(*flags, size=(1280, 720), console=False, network=False, timeout=20):
    """A headless Chromium with `flags`; `console` keeps the page's console for `get_log`,
    `network` the DevTools network events (`get_log("performance")`, see `responses`).
    Every page load and script is bounded by `timeout` seconds. The caller quits it."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", f"--window-size={size[0]},{size[1]}", *flags):
        options.add_argument(flag)
    logs = {"browser": "ALL"} if console else {}
    if network:
        logs["performance"] = "ALL"
    if logs:
        options.set_capability("goog:loggingPrefs", logs)
    options.binary_location = CHROMIUM
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(timeout)
    driver.set_script_timeout(timeout)
    return driver


def responses(driver, prefix):
    """(method, url, status) of every response the browser got, since the last call, to a
    request for an address starting `prefix`, and (method, url, "failed: REASON") for each
    that failed (a preflight refused, a blocked frame), from the DevTools network events."""
    import json

    sent, seen = {}, []
    for entry in driver.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        params = message.get("params", {})
        if message["method"] == "Network.requestWillBeSent":
            request = params["request"]
            sent[params["requestId"]] = (request["method"], request["url"])
        elif message["method"] == "Network.responseReceived":
            method, url = sent.get(params["requestId"], ("?", params["response"]["url"]))
            seen.append((method, url, params["response"]["status"]))
        elif message["method"] == "Network.loadingFailed":
            method, url = sent.get(params["requestId"], ("?", "?"))
            why = params.get("blockedReason") or params.get("corsErrorStatus")
            seen.append((method, url, f"failed: {why or params.get('errorText')}"))
    return [r for r in seen if r[1].startswith(prefix)]
