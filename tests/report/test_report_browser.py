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

# CI installs both (.ci/run sets CVGRADER_REQUIRE_BROWSER), and there a missing browser is a failure,
# not a skip; on a developer's machine without them the tests say what to install.
if os.environ.get("CVGRADER_REQUIRE_BROWSER"):
    from playwright import sync_api

    assert CHROMIUM.exists(), "the browser tests need Debian's chromium: apt-get install -y chromium"
else:
    sync_api = pytest.importorskip("playwright.sync_api", reason="the browser test needs `pip install playwright`")
    pytestmark = pytest.mark.skipif(not CHROMIUM.exists(),
                                    reason="the browser test needs Debian's chromium: apt-get install -y chromium")


def open_in_chromium(page_file: Path, screenshot: Path) -> dict:
    """Load a page as a student would (file://), and report what the browser saw."""
    url = page_file.as_uri()
    seen: dict = {"errors": [], "requests": [], "url": url}
    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 800})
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
            browser.close()
    return seen


def test_report_renders_in_chromium(tmp_path: Path, rendered: str, submission: GradedSubmission) -> None:
    assert {item.status for item in submission.items} == set(Status)
    page_file = tmp_path / "report.html"
    page_file.write_text(rendered, encoding="utf-8")
    screenshot = tmp_path / "report.png"
    seen = open_in_chromium(page_file, screenshot)

    assert seen["errors"] == []
    assert seen["requests"] == [seen["url"]], "the page must load nothing but itself"
    assert len(seen["boxes"]) >= 10
    assert all(width > 0 and height > 0 for width, height in seen["boxes"]), seen["boxes"]
    assert "Assignment 1" in seen["title"]
    assert submission.student in seen["text"]  # shown as text, not run as script
    image = screenshot.read_bytes()
    assert image.startswith(b"\x89PNG\r\n\x1a\n") and len(image) > 20_000
    shutil.copyfile(screenshot, SCREENSHOT_COPY)


def test_a_real_graded_report_renders_in_chromium(tmp_path: Path) -> None:
    """The report `cvgrade submit` writes for a submission with many kinds of mistake."""
    from cvgrader import api

    fixtures = Path(__file__).resolve().parent.parent / "fixtures"
    report = tmp_path / "report.html"
    graded = api.submit(answers=fixtures / "wrong-answers.yaml", outputs={"html": report})
    seen = open_in_chromium(report, tmp_path / "graded.png")
    assert seen["errors"] == []
    assert seen["requests"] == [seen["url"]]
    assert len(seen["boxes"]) >= 40 and all(w > 0 and h > 0 for w, h in seen["boxes"])
    text = seen["text"]
    assert "wrong-on-purpose" in text and f"{graded.score:g}" in text
    # the teaching feedback of a diagnosed mistake reaches the page
    assert "image plane behind the centre of projection" in text
    assert (tmp_path / "graded.png").stat().st_size > 20_000
