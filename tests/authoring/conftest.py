"""A headless Chromium for the authoring tests' pages, until the suite's own session fixture lands in tests/conftest.py.

Module-scoped, not session-scoped: Playwright's sync API runs one instance at a time, and the report
tests start their own. Once tests/conftest.py offers a session `chromium`, delete this fixture.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"]


@pytest.fixture(scope="module")
def chromium() -> Iterator[Any]:
    """A Playwright Browser running Debian's Chromium; skips without one (fails where CI requires it)."""
    required = bool(os.environ.get("CVGRADER_REQUIRE_BROWSER"))
    try:
        from playwright import sync_api
    except ImportError:
        if required:
            raise
        pytest.skip("the browser tests need `pip install playwright`")
    if not CHROMIUM.exists():
        if required:
            pytest.fail("the browser tests need Debian's chromium: apt-get install -y chromium")
        pytest.skip("the browser tests need Debian's chromium: apt-get install -y chromium")
    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        try:
            yield browser
        finally:
            browser.close()


def look_at(browser: Any, page_file: Path) -> dict[str, Any]:
    """Load a page as its reader would (file://) and return what the browser saw: errors, every URL
    requested, the size of each <math> box, and the body's text."""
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
        seen["text"] = page.inner_text("body")
        seen["articles"] = page.eval_on_selector_all("article.spec", "all => all.length")
    finally:
        context.close()
    return seen


@pytest.fixture()
def look(chromium: Any) -> Any:
    """look(page_file): what the session's Chromium sees of a page (see look_at)."""
    return lambda page_file: look_at(chromium, page_file)
