"""A student's pages: their own numbers, an input per part with its preview, Check within the attempt policy."""

from __future__ import annotations

import re
from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest
from serverkit import csrf_of, forms_of, key_text, signed_in

from cvgrader import api
from cvgrader.io.course import load_course
from cvgrader.grading.submission import grade_isolated
from cvgrader.server.visibility import Attempts, visible_result


def _prompt(page: str) -> str:
    return re.search(r'<div class="prompt">(.*?)</div>\n<form', page, re.S).group(1)


@pytest.mark.slow
def test_each_student_sees_their_own_numbers_as_on_their_sheet(app, course: Path) -> None:
    mine = _prompt(signed_in(app, "s10").get("/a/assignment-1/1a").text)
    theirs = _prompt(signed_in(app, "s11").get("/a/assignment-1/1a").text)
    assert mine != theirs
    sheet = api.sheet(student="s10", config=course, format="html").text
    drawn = next(entry for entry in api.key(student="s10", config=course) if entry.exercise.id == "1a").drawn
    assert str(drawn["f"]) in re.sub(r"<[^>]+>", " ", mine)
    assert mine.strip()[:200] in sheet  # the page's prompt is the sheet's


def test_every_input_is_labelled_and_described(app) -> None:
    page = signed_in(app, "s12").get("/a/assignment-1/1b").text
    found = forms_of(page)
    answers = [control for control in found.controls if control.get("name", "").startswith("answer:")]
    assert len(answers) == 3  # 1b has three parts
    for control in answers:
        assert control["id"] in found.labels
        hint, preview = control["aria-describedby"].split()
        assert f'id="{hint}"' in page and f'id="{preview}" aria-live="polite"' in page


def test_a_right_answer_checks_as_correct_and_counts(app, course: Path) -> None:
    browser = signed_in(app, "s13")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    page = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": key_text("s13", course, "1a"),
                                                    "action": "check"})
    assert page.status_code == 200 and 'id="feedback"' in page.text
    assert "status-correct" in page.text and "2 / 2 points" in page.text
    assert "1 check left." in page.text
    overview = browser.get("/a/assignment-1").text
    row = re.search(r'<tr>\s*<th scope="row"><a href="/a/assignment-1/1a">.*?</tr>', overview, re.S).group(0)
    assert "Correct" in row and "2 / 2" in row and '<td class="num">1</td>' in row
    assert "Your score so far: <strong>2 / " in overview


def test_the_feedback_is_the_reports_and_hides_the_key_while_checks_are_left(app, course: Path) -> None:
    browser = signed_in(app, "s14")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    wrong = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[1, 2]", "action": "check"}).text
    assert "Incorrect" in wrong and "entry-wrong" in wrong  # the report's badge and entry marks
    assert "Expected:" not in wrong
    last = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[1, 3]", "action": "check"}).text
    assert "Expected:" in last  # no check left: nothing to win by reading it
    assert "You have used every check of this exercise." in last
    assert re.search(r'<button type="submit" name="action" value="check" disabled', last)


def test_past_the_last_check_a_check_is_refused_and_the_answer_still_saved(app) -> None:
    browser = signed_in(app, "s15")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    for answer in ("[1, 2]", "[1, 3]"):
        browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": answer, "action": "check"})
    refused = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[5, 5]", "action": "check"})
    assert refused.status_code == 409 and "You have used every check" in refused.text
    assert len(app.state.server.store.checks("s15", "assignment-1", "1a")) == 2
    assert 'value="[5, 5]"' in refused.text


def test_the_best_check_counts(app, course: Path) -> None:
    browser = signed_in(app, "s16")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": key_text("s16", course, "1a"), "action": "check"})
    page = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[0, 0]", "action": "check"}).text
    assert "The check that counts is check 1: 2 / 2 points." in page
    overview = browser.get("/a/assignment-1").text
    assert re.search(r'href="/a/assignment-1/1a">.*?2 / 2', overview, re.S)


def test_the_preview_reads_as_submit_does_and_saves_as_typed(app, course: Path) -> None:
    browser = signed_in(app, "s17")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    unreadable = browser.post("/a/assignment-1/1a/preview", json={"part": "", "text": "[3, 4"},
                              headers={"x-csrf-token": token}).json()
    assignment = api.Assignment.load(course=load_course(course))
    mine = assignment.variant(assignment.exercise("1a"), "s17")
    graded = grade_isolated(mine.exercise, "[3, 4", mine.solution).parts[0].verdict.failure
    assert not unreadable["readable"] and graded.message in unreadable["message"]
    assert "<pre class=\"caret\">[3, 4\n^</pre>" in unreadable["html"]
    readable = browser.post("/a/assignment-1/1a/preview", json={"part": "", "text": "[3/2, 4]"},
                            headers={"x-csrf-token": token}).json()
    assert readable["readable"] and readable["html"].startswith("<math") and "<mfrac>" in readable["html"]
    page = browser.get("/a/assignment-1/1a").text
    assert 'value="[3/2, 4]"' in page and "Read as:" in page  # saved, and previewed without a script


def test_save_without_a_script_keeps_every_part(app) -> None:
    browser = signed_in(app, "s18")
    token = csrf_of(browser.get("/a/assignment-1/1b").text)
    saved = browser.post("/a/assignment-1/1b", data={"csrf": token, "answer:difference": "inverted",
                                                     "answer:physical": "front", "action": "save"},
                         follow_redirects=False)
    assert saved.status_code == 303
    page = browser.get(saved.headers["location"]).text
    assert 'value="inverted"' in page and 'value="front"' in page
    assert app.state.server.store.checks("s18", "assignment-1", "1b") == []  # saving is not checking


def test_an_unknown_exercise_or_part_is_not_found(app) -> None:
    browser = signed_in(app, "s19")
    assert browser.get("/a/assignment-1/9z").status_code == 404
    assert browser.get("/a/no-such-assignment").status_code == 404
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    assert browser.post("/a/assignment-1/1a/preview", json={"part": "nope", "text": "1"},
                        headers={"x-csrf-token": token}).status_code == 400


@pytest.mark.slow
def test_visible_result_shows_the_key_after_the_deadline_or_the_last_check(course: Path) -> None:
    assignment = api.Assignment.load(course=load_course(course))
    exercise = assignment.exercise("1a")
    mine = assignment.variant(exercise, "s20")
    item = grade_isolated(mine.exercise, "[1, 2]", mine.solution)
    assert item.parts[0].expected is not None  # the grader has it; the student must not see it yet
    now = datetime(2026, 3, 1, tzinfo=timezone.utc)
    plain = load_course(course)
    hidden = visible_result(item, course=plain, student="s20", attempts=Attempts(1, 2), now=now)
    assert hidden.parts[0].expected is None
    assert visible_result(item, course=plain, student="s20", attempts=Attempts(2, 2), now=now).parts[0].expected
    assert visible_result(item, course=plain, student="s20", attempts=Attempts(5, None), now=now).parts[0].expected is None
    due = course.parent / "due.toml"
    due.write_text(course.read_text() + f"[deadline]\ndue = {(now - timedelta(hours=1)).isoformat()}\n")
    late = load_course(due)
    assert visible_result(item, course=late, student="s20", attempts=Attempts(0, 2), now=now).parts[0].expected
    assert visible_result(item, course=late, student="s20", attempts=Attempts(0, 2),
                          now=now - timedelta(hours=2)).parts[0].expected is None
