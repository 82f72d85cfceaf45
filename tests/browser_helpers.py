"""Headless Chromium for the page tests: Debian's chromium and chromium-driver, driven by
selenium. On a developer's machine without the two packages the page tests are skipped; in
CI (.ci/run installs them) their absence is an error, never a skip."""

import os
import shutil

import pytest

CHROMEDRIVER, CHROMIUM = shutil.which("chromedriver"), shutil.which("chromium")
WEBGL = ("--use-angle=swiftshader", "--enable-unsafe-swiftshader")  # WebGL 2 on the CPU
# a window nobody looks at still gets its timers and frames at full rate
UNTHROTTLED = (
    "--disable-background-timer-throttling",
    "--disable-backgrounding-occluded-windows",
    "--disable-renderer-backgrounding",
)


def needs_chromium(what):
    """The mark of a page test (`what` names the page, for CI's error)."""
    if not (CHROMEDRIVER and CHROMIUM) and os.environ.get("CI"):
        raise RuntimeError(f"CI needs Debian's chromium and chromium-driver for {what}")
    return pytest.mark.skipif(
        not (CHROMEDRIVER and CHROMIUM),
        reason="needs Debian's chromium and chromium-driver (.ci/run installs them)",
    )


def chromium(*flags, size=(1280, 720), console=False, timeout=20):
    """A headless Chromium with `flags`; `console` keeps the page's console for `get_log`.
    Every page load and script is bounded by `timeout` seconds. The caller quits it."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", f"--window-size={size[0]},{size[1]}", *flags):
        options.add_argument(flag)
    if console:
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    options.binary_location = CHROMIUM
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(timeout)
    driver.set_script_timeout(timeout)
    return driver
