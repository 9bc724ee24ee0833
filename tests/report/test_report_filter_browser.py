"""The report's "only what needs work" checkbox, clicked in Debian's Chromium: fully right exercises hide, the rest stay."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.slow]  # a second or more, with the launch

RULE = "#only-work:checked ~ main section.status-correct { display: none; }"
# Every exercise of the page: its id, its classes, and whether it takes up any room on the page.
SECTIONS = ("Array.from(document.querySelectorAll('main section.exercise'))"
            ".map(s => [s.id, s.className, s.getClientRects().length > 0])")
ANSWERS = """\
student: filter-check
answers:
  1a: [30, 20]
  1e: [1/2, 1/2]
  1i: [18, 46, 10]
  2a: [-1, -2]
  2b: [2, 2]
  2e: T Q
  2k: [1.17, 2.93]
"""


@pytest.fixture
def page(chromium: Any) -> Iterator[Any]:
    """A fresh page of the run's one Chromium (a Playwright Page), in a context of its own."""
    context = chromium.new_context(viewport={"width": 1000, "height": 800})
    try:
        yield context.new_page()
    finally:
        context.close()


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The report `cvgrade submit` writes for answers some right, some wrong, one unreadable, most missing."""
    from cvgrader import api

    folder = tmp_path_factory.mktemp("filter")
    answers = folder / "answers.yaml"
    answers.write_text(ANSWERS, encoding="utf-8")
    api.submit(answers=answers, outputs={"html": folder / "report.html"})
    return folder / "report.html"


def shown(page: Any) -> dict[str, tuple[bool, bool]]:
    """Each exercise's id: (whether it is fully right, whether it is on the page)."""
    return {section_id: ("status-correct" in classes.split(), visible)
            for section_id, classes, visible in page.evaluate(SECTIONS)}


def hidden_by_the_checkbox(page: Any, page_file: Path) -> tuple[set[str], set[str], set[str]]:
    """Open the page, tick the checkbox by clicking its label, then untick it by clicking the box.

    Returns the fully right exercises, those hidden once ticked, and those hidden once unticked.
    """
    page.goto(page_file.as_uri(), wait_until="load")
    before = shown(page)
    assert all(visible for _, visible in before.values()), "every exercise is shown until the box is ticked"
    assert page.evaluate("document.getElementById('only-work').checked") is False
    page.click("label[for='only-work']")
    assert page.evaluate("document.getElementById('only-work').checked") is True
    ticked = {section for section, (_, visible) in shown(page).items() if not visible}
    page.click("#only-work")
    assert page.evaluate("document.getElementById('only-work').checked") is False
    unticked = {section for section, (_, visible) in shown(page).items() if not visible}
    return {section for section, (right, _) in before.items() if right}, ticked, unticked


def test_ticking_only_what_needs_work_hides_exactly_the_right_exercises(page: Any, report: Path) -> None:
    right, ticked, unticked = hidden_by_the_checkbox(page, report)
    assert {"exercise-1a", "exercise-1e", "exercise-2b", "exercise-2k"} <= right
    assert len(shown(page)) > len(right) >= 4  # wrong, partial, unreadable and missing ones too
    assert ticked == right
    assert unticked == set()


def test_without_its_css_rule_the_checkbox_hides_nothing(page: Any, report: Path, tmp_path: Path) -> None:
    """What the test above observes is the rule's doing: with the rule removed it would fail."""
    html = report.read_text(encoding="utf-8")
    assert html.count(RULE) == 1
    stripped = tmp_path / "report-without-the-rule.html"
    stripped.write_text(html.replace(RULE, ""), encoding="utf-8")
    right, ticked, _ = hidden_by_the_checkbox(page, stripped)
    assert right and ticked == set()
