"""The course server in Debian's Chromium: a student signs in by link, types, watches the preview, checks,
runs out of checks; another student sees none of it; the instructor sees the class; it works without JavaScript."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from serverkit import key_text

from cvgrader.server.store import Store

pytestmark = [pytest.mark.browser, pytest.mark.slow]


def _link(live_server: tuple[str, Path], student: str, role: str = "student") -> str:
    address, db = live_server
    token = f"browser-token-{student}-{role}-0123456789"
    store = Store.open(str(db))
    try:
        if store.token_owner(token) is None:
            store.add_token(token, student=student, role=role)
    finally:
        store.close()
    return f"{address}/signin?token={token}"


def _page(chromium: Any, **options: Any) -> tuple[Any, Any, list[str]]:
    context = chromium.new_context(viewport={"width": 1000, "height": 900}, **options)
    page = context.new_page()
    errors: list[str] = []
    page.on("console", lambda message: errors.append(message.text) if message.type == "error" else None)
    page.on("pageerror", lambda error: errors.append(str(error)))
    return context, page, errors


def test_a_student_signs_in_answers_watches_the_preview_and_reads_the_feedback(chromium, live_server, course) -> None:
    context, page, errors = _page(chromium)
    try:
        page.goto(_link(live_server, "b01"))
        assert "Signed in as b01" in page.inner_text("header")
        page.get_by_role("link", name="1a Projecting a point with a pinhole camera").click()
        answer = page.get_by_label("Your answer")
        answer.fill("[3, 4")
        page.locator("#preview-1 .unreadable").wait_for()
        assert "never closed it" in page.inner_text("#preview-1")
        answer.fill("[3/2, 4]")
        page.locator("#preview-1 math").wait_for()  # the answer as read, in MathML
        assert page.locator("#preview-1 math mfrac").count() == 1
        page.locator(".saved", has_text="Saved.").wait_for()
        page.get_by_role("button", name="Check").click()
        feedback = page.locator("#feedback")
        feedback.wait_for()
        assert "Incorrect" in feedback.inner_text() and "1 check left." in page.inner_text("form.answers")
        assert "Expected" not in feedback.inner_text()  # a check is left: the key stays on the server
        answer = page.get_by_label("Your answer")
        assert answer.input_value() == "[3/2, 4]"  # saved as typed
        answer.fill(key_text("b01", course, "1a"))
        page.get_by_role("button", name="Check").click()
        page.locator("#feedback .status-correct").first.wait_for()
        assert page.get_by_role("button", name="Check").is_disabled()  # out of checks
        assert "You have used every check of this exercise." in page.inner_text("form.answers")
        page.get_by_role("link", name="Assignment 1").first.click()
        row = page.locator("tr", has=page.get_by_role("link", name="1a Projecting a point with a pinhole camera"))
        assert "Correct" in row.inner_text() and "2 / 2" in row.inner_text()
        assert errors == []
    finally:
        context.close()


def test_the_pages_are_usable_by_keyboard(chromium, live_server) -> None:
    context, page, _ = _page(chromium)
    try:
        page.goto(_link(live_server, "b02"))
        page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/2a")
        page.keyboard.press("Tab")
        assert page.evaluate("document.activeElement.textContent") == "Skip to the content"
        page.get_by_label("Your answer").focus()
        page.keyboard.type("[1, 2]")
        page.keyboard.press("Tab")
        assert page.evaluate("document.activeElement.textContent") == "Save"
        page.keyboard.press("Enter")  # Save, from the keyboard
        page.wait_for_url("**saved=1")
        assert page.get_by_label("Your answer").input_value() == "[1, 2]"
    finally:
        context.close()


def test_a_second_student_cannot_see_the_first_students_work(chromium, live_server) -> None:
    first, page, _ = _page(chromium)
    try:
        page.goto(_link(live_server, "b03"))
        page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/2a")
        page.get_by_label("Your answer").first.fill("[777, 888]")
        page.get_by_role("button", name="Check").click()
        page.locator("#feedback").wait_for()
    finally:
        first.close()
    second, page, _ = _page(chromium)
    try:
        page.goto(_link(live_server, "b04"))
        page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/2a")
        assert page.locator("#feedback").count() == 0
        assert "777" not in page.content()
        assert page.get_by_label("Your answer").first.input_value() == ""
    finally:
        second.close()


def test_without_javascript_save_shows_how_the_answer_is_read(chromium, live_server) -> None:
    context, page, _ = _page(chromium, java_script_enabled=False)
    try:
        page.goto(_link(live_server, "b05"))
        page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/1a")
        page.get_by_label("Your answer").fill("[1/2, 3]")
        page.get_by_role("button", name="Save").click()
        page.locator("#preview-1 math mfrac").wait_for()
        page.get_by_role("button", name="Check").click()
        assert "Incorrect" in page.inner_text("#feedback")
    finally:
        context.close()


def test_the_instructor_sees_each_students_score_as_they_work(chromium, live_server, course) -> None:
    context, page, _ = _page(chromium)
    try:
        page.goto(_link(live_server, "b06"))
        page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/1a")
        page.get_by_label("Your answer").fill(key_text("b06", course, "1a"))
        page.get_by_role("button", name="Check").click()
        page.locator("#feedback").wait_for()
    finally:
        context.close()
    context, page, _ = _page(chromium)
    try:
        page.goto(_link(live_server, "prof", role="instructor"))
        page.get_by_role("link", name="Class: Assignment 1").click()
        row = page.locator("tr", has=page.get_by_role("rowheader", name="b06"))
        assert "2" in row.inner_text()
    finally:
        context.close()


def test_an_instructor_grades_an_answer_group(chromium, live_server) -> None:
    for student in ("b07", "b08"):
        context, page, _ = _page(chromium)
        try:
            page.goto(_link(live_server, student))
            page.goto(page.url.rsplit("/", 1)[0] + "/assignment-1/2d")
            page.get_by_label("Your answer").fill("[11, 13]")
            page.get_by_role("button", name="Check").click()
            page.locator("#feedback").wait_for()
        finally:
            context.close()
    context, page, errors = _page(chromium)
    try:
        page.goto(_link(live_server, "prof", role="instructor"))
        page.get_by_role("link", name="Class: Assignment 1").click()
        page.get_by_role("button", name="Update the gradebook and class files").click()
        page.get_by_role("status").filter(has_text="The gradebook is up to date").wait_for()
        page.get_by_role("link", name="2d", exact=True).click()
        group = page.locator("section.group", has=page.locator("code", has_text="[11, 13]"))
        assert "2 students" in group.locator("h2").inner_text()
        group.get_by_label("Score for each member").fill("0.5")
        group.get_by_label("Comment to each member").fill("Half marks: the order of the entries is swapped.")
        group.get_by_role("button", name="Grade this group").click()
        page.get_by_role("status").filter(has_text="Graded: 2 answers").wait_for()
        graded = page.locator("section.group", has=page.locator("code", has_text="[11, 13]"))
        assert "Graded by a person: 0.5" in graded.inner_text()
        grades = page.request.get(page.url.split("/groups/")[0] + "/files/grades.csv").text()
        rows = [line.split(",") for line in grades.splitlines()]
        column = rows[0].index("2d")
        assert {row[0]: row[column] for row in rows[1:] if row[0] in ("b07", "b08")} == {"b07": "0.5", "b08": "0.5"}
        assert errors == []
    finally:
        context.close()
