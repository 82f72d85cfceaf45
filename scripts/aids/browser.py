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
