"""The mark of a page test. On a developer's machine without Debian's chromium and
chromium-driver the page tests are skipped; in CI (.ci/run installs them) their absence is an
error, never a skip. The browser itself is started by `aids.browser.chromium`."""

import os

import pytest

from aids.browser import CHROMEDRIVER, CHROMIUM


def needs_chromium(what):
    """The mark of a page test (`what` names the page, for CI's error)."""
    if not (CHROMEDRIVER and CHROMIUM) and os.environ.get("CI"):
        raise RuntimeError(f"CI needs Debian's chromium and chromium-driver for {what}")
    return pytest.mark.skipif(
        not (CHROMEDRIVER and CHROMIUM),
        reason="needs Debian's chromium and chromium-driver (.ci/run installs them)",
    )
