"""The class report: its numbers against numpy on the same graded class, what it lists, and student text kept as text."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from cvgrader.grading.class_results import ClassResults, GradingStatus
from cvgrader.outputs.classwriters.analysis import analyse
from cvgrader.outputs.classwriters.class_report import render_class_report
from cvgrader.core.results import Status

Write = Callable[..., tuple[str, tuple[str, ...]]]
PENDING = {Status.MANUAL, Status.UNDECIDED, Status.ERROR}


class Tables(HTMLParser):
    """The text of each cell of each table row that has an id, and of each table cell that has one."""

    def __init__(self, page: str) -> None:
        super().__init__(convert_charrefs=True)
        self.rows: dict[str, list[str]] = {}
        self.by_id: dict[str, str] = {}
        self._row: str | None = None
        self._cell: list[str] | None = None
        self._cell_id: str | None = None
        self.feed(page)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag == "tr":
            self._row = dict(attrs).get("id")
            if self._row:
                self.rows[self._row] = []
        elif tag == "td":
            self._cell, self._cell_id = [], dict(attrs).get("id")

    def handle_endtag(self, tag: str) -> None:
        if tag == "td" and self._cell is not None:
            text = " ".join("".join(self._cell).split())
            if self._row:
                self.rows[self._row].append(text)
            if self._cell_id:
                self.by_id[self._cell_id] = text
            self._cell = None
        elif tag == "tr":
            self._row = None

    def handle_data(self, data: str) -> None:
        if self._cell is not None:
            self._cell.append(data)


@pytest.fixture(scope="module")
def expected(klass: ClassResults) -> dict[str, Any]:
    """The report's statistics computed again with numpy, from the graded items themselves."""
    graded = [record.graded for record in klass.records if record.status is GradingStatus.GRADED]
    tables = [{item.exercise.id: item for item in submission.items} for submission in graded]  # type: ignore[union-attr]
    ids = [exercise.id for exercise in klass.exercises]
    final = {i: [t[i].status not in PENDING for t in tables] for i in ids}
    counted = [i for i in ids if sum(final[i]) > len(tables) / 2]
    complete = [t for t in tables if all(t[i].status not in PENDING for i in counted)]
    matrix = np.array([[t[i].score for i in counted] for t in complete])
    totals = matrix.sum(axis=1)
    k = len(counted)
    alpha = k / (k - 1) * (1 - matrix.var(axis=0, ddof=1).sum() / totals.var(ddof=1))
    raw = np.array([submission.score for submission in graded])  # type: ignore[union-attr]
    items = {}
    for j, i in enumerate(counted):
        item, rest = matrix[:, j], totals - matrix[:, j]
        spread = item.std() * rest.std()
        items[i] = {"r": np.corrcoef(item, rest)[0, 1] if spread else None}
    for i in ids:
        scores = [t[i].score for t in tables if t[i].status not in PENDING]
        items.setdefault(i, {"r": None})
        items[i]["mean"] = np.mean(scores) if scores else None
        items[i]["right"] = (np.mean([t[i].status is Status.CORRECT for t in tables if t[i].status not in PENDING])
                             if scores else None)
    return {"alpha": alpha, "sem": totals.std(ddof=1) * np.sqrt(1 - alpha), "n": len(complete), "k": k,
            "mean": raw.mean(), "sd": raw.std(ddof=1), "median": np.median(raw), "items": items,
            "graded": len(graded), "raw": raw}


@pytest.fixture(scope="module")
def page(klass: ClassResults) -> str:
    return render_class_report(klass)


def test_the_test_statistics_are_numpys(klass: ClassResults, page: str, expected: dict[str, Any]) -> None:
    found = Tables(page)
    assert expected["k"] == 36 and expected["n"] == 9  # 4d waits for a person, and so does gus's 2a
    assert found.by_id["alpha"] == f"{expected['alpha']:.2f}"
    assert found.by_id["sem"] == f"{expected['sem']:.2f} points"
    analysis = analyse(klass)
    assert analysis.test.alpha == pytest.approx(expected["alpha"], rel=1e-12)
    assert analysis.test.sem == pytest.approx(expected["sem"], rel=1e-12)
    assert (analysis.test.alpha_students, analysis.test.alpha_items) == (expected["n"], expected["k"])
    assert analysis.test.mean == pytest.approx(expected["mean"])
    assert analysis.test.sd == pytest.approx(expected["sd"])
    assert analysis.test.median == pytest.approx(expected["median"])


def test_each_exercise_row_holds_its_statistics(klass: ClassResults, page: str, expected: dict[str, Any]) -> None:
    rows = Tables(page).rows
    analysis = {item.exercise.id: item for item in analyse(klass).items}
    for exercise in klass.exercises:
        want = expected["items"][exercise.id]
        cells = rows[f"item-{exercise.id}"]
        assert cells[0] == f"{exercise.id} {exercise.title}"
        assert cells[3] == ("–" if want["mean"] is None else f"{want['mean']:.2f}")
        assert cells[4] == ("–" if want["mean"] is None else f"{100 * want['mean'] / exercise.points:.0f} %")
        assert cells[5] == ("–" if want["right"] is None else f"{100 * want['right']:.0f} %")
        assert cells[6] == ("–" if want["r"] is None else f"{want['r']:.2f}")
        item = analysis[exercise.id]
        if want["r"] is not None:
            assert item.discrimination == pytest.approx(want["r"], rel=1e-9)
        assert cells[8] == ("⚑ dubious" if item.dubious else "waits for a person" if not item.in_test_statistics
                            else "")
    assert rows["item-4d"][8] == "waits for a person" and rows["item-4d"][2] == "1"  # only jon's blank is final


def test_histogram_counts_every_graded_score(klass: ClassResults, page: str, expected: dict[str, Any]) -> None:
    bins = analyse(klass).test.histogram
    edges = [b.low for b in bins] + [bins[-1].high]
    counts, _ = np.histogram(expected["raw"], bins=edges)
    assert [b.count for b in bins] == counts.tolist()
    assert page.count('<rect class="bar"') == len(bins) == 12
    assert "55–60 points: " in page


def test_common_wrong_answers_with_their_diagnoses(klass: ClassResults) -> None:
    items = {item.exercise.id: item for item in analyse(klass).items}
    top_1a = items["1a"].wrong_answers[0]
    assert (top_1a.answer, top_1a.diagnosis, top_1a.count, top_1a.status) == ("[-30, -20]", "image_plane_behind", 4,
                                                                              Status.PARTIAL)
    assert [(w.answer, w.count) for w in items["1i"].wrong_answers] == [("[18, 46, 10]", 2), ("[7, 7]", 2)]
    assert items["2c"].wrong_answers[-1].status is Status.INVALID
    assert "cos(45" in [w.written for w in items["2c"].wrong_answers]
    # an unanswered question is not a wrong answer
    assert all(w.answer != "null" for item in items.values() for w in item.wrong_answers)


def test_what_waits_for_a_person_and_what_could_not_be_graded(klass: ClassResults, page: str) -> None:
    analysis = analyse(klass)
    items = {item.exercise.id: item for item in analysis.items}
    assert sorted(p.student for p in items["4d"].pending) == sorted(
        r.student for r in klass.records if r.status is GradingStatus.GRADED and r.student != "jon")
    [error] = items["2a"].pending
    assert (error.student, error.status, error.detail) == ("gus", Status.ERROR, "RuntimeError: solver <b>crashed</b>")
    assert [r.student for r in analysis.ungraded] == ["hal", "ivy"]
    assert [r.student for r in analysis.id_warnings] == ["jon"]
    assert "RuntimeError: solver &lt;b&gt;crashed&lt;/b&gt;" in page
    assert "line 3: &lt;b&gt;expected a mapping&lt;/b&gt;" in page


def test_the_submissions_off_the_roster_and_the_roster_students_who_handed_nothing_in(klass: ClassResults,
                                                                                     page: str) -> None:
    analysis = analyse(klass)
    assert [record.student for record in analysis.off_roster] == ["jon"]  # in no LMS export
    assert analysis.absent == ("lee", "max")  # in the roster's order; lee is excused too
    off = page[page.index('<table class="off-roster">'):]
    assert "<code>jon</code>" in off[:off.index("</table>")]
    assert "2 students, blank in the LMS exports" in page
    assert analyse(dataclasses.replace(klass, roster=None)).off_roster == ()


def test_possible_collusion(klass: ClassResults) -> None:
    analysis = analyse(klass)
    shared = {(s.exercise, s.written): s.students for s in analysis.shared_answers}
    assert shared[("1i", "[7, 7]")] == ("dan", "eve")
    assert shared[("2k", "[1.5, 2.5]")] == ("dan", "eve")
    assert shared[("2j", "[3, 1]")] == ("<img src=x onerror=alert(1)>", "=1+2")
    # known mistakes coincide by chance: image_plane_behind is shared by four, and not listed
    assert ("1a", "[-30, -20]") not in shared and ("1i", "[18, 46, 10]") not in shared
    assert not any(exercise == "1h" for exercise, _ in shared)  # shapes such as 5x5 coincide by design
    top = analysis.shared_pairs[0]  # the most similar pair, over all answers: dan and eve, by their rare ones
    assert top.students == ("dan", "eve") and {"1i", "2k"} <= set(top.exercises)
    assert top.similarity > analysis.shared_pairs[1].similarity
    [match] = analysis.variant_matches
    assert (match.student, match.exercise, match.others) == ("jon", "2a", ("kim",))
    assert analysis.rare_limit == 2


def test_rare_means_a_small_share_of_the_class(klass: ClassResults) -> None:
    import dataclasses

    graded = [record for record in klass.records if record.student in ("dan", "eve")]
    crowd = tuple(dataclasses.replace(record, student=f"{record.student}{n}") for n in range(15) for record in graded)
    analysis = analyse(dataclasses.replace(klass, records=crowd))
    assert analysis.rare_limit == 3  # 10 % of 30
    assert not any(s.exercise == "1i" for s in analysis.shared_answers)  # 30 students wrote [7, 7]: common


def test_student_text_is_escaped_everywhere(page: str, payloads: dict[str, str]) -> None:
    assert payloads["id"] not in page and payloads["answer"] not in page
    assert "&lt;img src=x onerror=alert(1)&gt;" in page
    tags = [tag for tag, _ in _elements(page)]
    assert "script" not in tags and "img" not in tags
    assert not any(name.startswith("on") for _, attrs in _elements(page) for name in attrs)
    text = "".join(_text(page))
    assert payloads["id"] in text  # shown to the reader as written
    assert "<b>expected a mapping</b>" in text


def _elements(page: str) -> list[tuple[str, dict[str, str | None]]]:
    found: list[tuple[str, dict[str, str | None]]] = []

    class Collect(HTMLParser):
        def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
            found.append((tag, dict(attrs)))

    Collect(convert_charrefs=True).feed(page)
    return found


def _text(page: str) -> list[str]:
    found: list[str] = []

    class Collect(HTMLParser):
        def handle_data(self, data: str) -> None:
            found.append(data)

    Collect(convert_charrefs=True).feed(page)
    return found


def test_a_single_student_and_an_empty_class_render(klass: ClassResults) -> None:
    import dataclasses

    one = dataclasses.replace(klass, records=klass.records[2:3])
    found = Tables(render_class_report(one))
    assert found.by_id["alpha"] == "–" and found.by_id["sem"] == "–"
    empty = render_class_report(dataclasses.replace(klass, records=()))
    assert "Every submission was graded." in empty and "No wrong answers." in empty


def test_a_courses_template_overrides_the_bundled_one(klass: ClassResults, tmp_path: Path) -> None:
    (tmp_path / "class-report.html.j2").write_text("{{ results.title }}: {{ test.graded }} graded", encoding="utf-8")
    assert render_class_report(klass, templates=tmp_path) == "Assignment 1: 10 graded"


def test_the_writer_writes_the_page(klass: ClassResults, write: Write) -> None:
    text, notes = write("class-report", klass)
    assert notes == () and text.startswith("<!DOCTYPE html>") and "Class report: Assignment 1" in text


def test_the_report_in_chromium(klass: ClassResults, write: Write, tmp_path: Path, chromium: Any,
                                payloads: dict[str, str]) -> None:
    write("class-report", klass)
    page_file = tmp_path / "class-report.html"
    page = chromium.new_page(viewport={"width": 1100, "height": 900})
    seen: dict[str, list[str]] = {"errors": [], "requests": [], "dialogs": []}
    page.on("console", lambda message: seen["errors"].append(message.text) if message.type == "error" else None)
    page.on("pageerror", lambda error: seen["errors"].append(str(error)))
    page.on("request", lambda request: seen["requests"].append(request.url))
    page.on("dialog", lambda dialog: (seen["dialogs"].append(dialog.message), dialog.dismiss()))
    try:
        page.goto(page_file.as_uri(), wait_until="load")
        bars = page.eval_on_selector_all("svg rect.bar", "all => all.map(r => { const b = r.getBBox(); "
                                                         "return [b.width, b.height]; })")
        svg = page.eval_on_selector("svg", "s => { const r = s.getBoundingClientRect(); return [r.width, r.height]; }")
        text = page.inner_text("body")
        title = page.title()
        screenshot = tmp_path / "class-report.png"
        page.screenshot(path=str(screenshot), full_page=True)
    finally:
        page.close()
    assert seen["errors"] == [] and seen["dialogs"] == []
    assert seen["requests"] == [page_file.as_uri()], "the page must load nothing but itself"
    counts = [b.count for b in analyse(klass).test.histogram]
    assert len(bars) == len(counts) and all(width > 0 for width, _ in bars)
    assert [height > 0 for _, height in bars] == [count > 0 for count in counts]
    assert svg[0] > 300 and svg[1] > 100
    assert title == "Class report: Assignment 1"
    assert payloads["id"] in text and "Cronbach's α" in text and "Possible collusion" in text
    assert screenshot.stat().st_size > 20_000
    # The most similar pairs, as a TA reads them: the pair, its similarity, how many answers alike, where.
    analysis = analyse(klass)
    top = analysis.shared_pairs[0]
    assert f"dan and eve\t{top.similarity:.2f}\t{top.shared} of {top.answered}\t" in text
    assert f"The typical pair of this class: {analysis.typical_similarity:.2f}" in text
    # Every mean says whether it is before or after late penalties.
    assert "mean score after late penalties" in text and "mean score before late penalties" in text
