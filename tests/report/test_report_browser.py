"""The report in a real browser: Debian's Chromium, driven by Playwright, lays out every <math> with no errors.

The screenshots stay in each test's tmp_path; run with `--basetemp=DIR` to keep them where you can look.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.core.results import GradedSubmission, Status

from browser import look_at

pytestmark = [pytest.mark.browser, pytest.mark.slow]  # a second or more each, with the launch


def test_report_renders_in_chromium(chromium, tmp_path: Path, rendered: str, submission: GradedSubmission) -> None:
    assert {item.status for item in submission.items} == set(Status)
    page_file = tmp_path / "report.html"
    page_file.write_text(rendered, encoding="utf-8")
    screenshot = tmp_path / "report.png"
    seen = look_at(chromium, page_file, screenshot)

    assert seen["errors"] == []
    assert seen["requests"] == [seen["url"]], "the page must load nothing but itself"
    assert len(seen["boxes"]) >= 10
    assert all(width > 0 and height > 0 for width, height in seen["boxes"]), seen["boxes"]
    assert "Assignment 1" in seen["title"]
    assert submission.student in seen["text"]  # shown as text, not run as script
    image = screenshot.read_bytes()
    assert image.startswith(b"\x89PNG\r\n\x1a\n") and len(image) > 20_000


def test_a_real_graded_report_renders_in_chromium(chromium, tmp_path: Path) -> None:
    """The report `cvgrade submit` writes for a submission with many kinds of mistake."""
    from cvgrader import api

    fixtures = Path(__file__).resolve().parent.parent / "fixtures"
    report = tmp_path / "report.html"
    graded = api.submit(answers=fixtures / "wrong-answers.yaml", outputs={"html": report})
    seen = look_at(chromium, report, tmp_path / "graded.png")
    assert seen["errors"] == []
    assert seen["requests"] == [seen["url"]]
    assert len(seen["boxes"]) >= 40 and all(w > 0 and h > 0 for w, h in seen["boxes"])
    text = seen["text"]
    assert "wrong-on-purpose" in text and f"{graded.score:g}" in text
    # the teaching feedback of a diagnosed mistake reaches the page
    assert "image plane behind the centre of projection" in text
    assert (tmp_path / "graded.png").stat().st_size > 20_000
