"""One headless Debian Chromium for the whole test run, and a way to look at a page in it as a student would."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"]
# Chromium makes a Unix socket in TMPDIR, and a socket's path has at most 107 bytes: under a deep
# pytest basetemp it would not start, so then it gets /tmp, which it cleans up when it closes.
SOCKET_PATH_ROOM = 107 - len("/org.chromium.Chromium.XXXXXX/SingletonSocket")


@pytest.fixture(scope="session")
def chromium() -> Iterator[Any]:
    """A Playwright Browser running Debian's Chromium, launched once; skips (or fails in CI) without one."""
    # CI installs both (.ci/run sets CVGRADER_REQUIRE_BROWSER), and there a missing browser is a
    # failure, not a skip; on a developer's machine without them the tests say what to install.
    required = bool(os.environ.get("CVGRADER_REQUIRE_BROWSER"))
    try:
        from playwright import sync_api
    except ImportError:
        if required:
            raise
        pytest.skip("the browser tests need `pip install playwright`")
    if not CHROMIUM.exists():
        message = "the browser tests need Debian's chromium: apt-get install -y chromium"
        if required:
            pytest.fail(message)
        pytest.skip(message)
    tmp = os.environ.get("TMPDIR", "/tmp")
    env = {**os.environ, "TMPDIR": tmp if len(tmp) <= SOCKET_PATH_ROOM else "/tmp"}
    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS, env=env)
        try:
            yield browser
        finally:
            browser.close()


def look_at(browser: Any, page_file: Path, screenshot: Path) -> dict[str, Any]:
    """Load a page as a student would (file://) in a fresh browser context, and return what the browser saw.

    The result holds the console and page errors, every URL requested, the size of each <math>
    box, the title and the body's text; a full-page screenshot is written to `screenshot`.
    """
    url = page_file.as_uri()
    seen: dict[str, Any] = {"errors": [], "requests": [], "url": url}
    context = browser.new_context(viewport={"width": 1000, "height": 800})
    try:
        page = context.new_page()
        page.on("console", lambda message: seen["errors"].append(message.text) if message.type == "error" else None)
        page.on("pageerror", lambda error: seen["errors"].append(str(error)))
        page.on("request", lambda request: seen["requests"].append(request.url))
        page.goto(url, wait_until="load")
        seen["boxes"] = page.eval_on_selector_all(
            "math", "all => all.map(m => { const r = m.getBoundingClientRect(); return [r.width, r.height]; })")
        seen["title"] = page.title()
        seen["text"] = page.inner_text("body")
        page.screenshot(path=str(screenshot), full_page=True)
    finally:
        context.close()
    return seen
