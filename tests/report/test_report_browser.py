"""The report in a real browser: Debian's Chromium, driven by Playwright, lays out every <math> with no errors."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from cvgrader.results import GradedSubmission, Status

CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"]
# Where a person can look at the page; the test's own copy stays in tmp_path.
SCREENSHOT_COPY = Path(os.environ.get("CVGRADER_REPORT_SCREENSHOT", "/tmp/report-screenshot.png"))

sync_api = pytest.importorskip("playwright.sync_api", reason="the browser test needs `pip install playwright`")
pytestmark = pytest.mark.skipif(not CHROMIUM.exists(),
                                reason="the browser test needs Debian's chromium: apt-get install -y chromium")


def test_report_renders_in_chromium(tmp_path: Path, rendered: str, submission: GradedSubmission) -> None:
    assert {item.status for item in submission.items} == set(Status)
    page_file = tmp_path / "report.html"
    page_file.write_text(rendered, encoding="utf-8")
    url = page_file.as_uri()
    errors: list[str] = []
    requests: list[str] = []
    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 800})
            page.on("console", lambda message: errors.append(message.text) if message.type == "error" else None)
            page.on("pageerror", lambda error: errors.append(str(error)))
            page.on("request", lambda request: requests.append(request.url))
            page.goto(url, wait_until="load")
            boxes = page.eval_on_selector_all(
                "math", "all => all.map(m => { const r = m.getBoundingClientRect(); return [r.width, r.height]; })")
            title = page.title()
            student_text = page.inner_text(".student")
            screenshot = tmp_path / "report.png"
            page.screenshot(path=str(screenshot), full_page=True)
        finally:
            browser.close()

    assert errors == []
    assert requests == [url], "the page must load nothing but itself"
    assert len(boxes) >= 10
    assert all(width > 0 and height > 0 for width, height in boxes), boxes
    assert "Assignment 1" in title
    assert submission.student in student_text  # shown as text, not run as script
    image = screenshot.read_bytes()
    assert image.startswith(b"\x89PNG\r\n\x1a\n") and len(image) > 20_000
    shutil.copyfile(screenshot, SCREENSHOT_COPY)
