"""The server's checks in the batch gradebook: the class files, regrade and review work on it as on a batch run's."""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import pytest
from serverkit import csrf_of, key_text, signed_in

from cvgrader import api
from cvgrader.server.gradebook import GRADEBOOK_FILE, counted_answers, gradebook_folder


@pytest.mark.slow
def test_the_instructor_updates_the_gradebook_and_downloads_its_files(app, course: Path) -> None:
    student = signed_in(app, "s28")
    token = csrf_of(student.get("/a/assignment-1/1a").text)
    student.post("/a/assignment-1/1a", data={"csrf": token, "answer:": key_text("s28", course, "1a"), "action": "check"})
    student.post("/a/assignment-1/2a", data={"csrf": token, "answer:": "[1, 2]", "action": "check"})
    copier = signed_in(app, "s09")  # writes s28's right answer: the copy check puts it in the review queue
    copier.post("/a/assignment-1/1a", data={"csrf": csrf_of(copier.get("/a/assignment-1/1a").text),
                                             "answer:": key_text("s28", course, "1a"), "action": "check"})
    instructor = signed_in(app, "prof", role="instructor")
    page = instructor.get("/instructor/assignment-1").text
    updated = instructor.post("/instructor/assignment-1/gradebook", data={"csrf": csrf_of(page)})
    assert updated.status_code == 200 and "The gradebook is up to date" in updated.text, updated.text
    grades = instructor.get("/instructor/assignment-1/files/grades.csv")
    assert grades.status_code == 200
    rows = {row["student"]: row for row in csv.DictReader(io.StringIO(grades.text))}
    assert float(rows["s28"]["total"]) == 2.0 and float(rows["s28"]["1a"]) == 2.0  # as the server counted them
    assert float(rows["s28"]["2a"]) == 0.0
    assert instructor.get("/instructor/assignment-1/files/class-report.html").status_code == 200
    assert instructor.get("/instructor/assignment-1/files/review.csv").status_code == 200
    queue = instructor.get("/instructor/assignment-1/review")
    assert queue.status_code == 200 and "Review queue: Assignment 1" in queue.text
    row = re.search(r'<tr><th scope="row">s09</th>.*?</tr>', queue.text, re.S)
    assert row and "right for the numbers of s28" in row.group(0) and ">1a</a>" in row.group(0)
    assert instructor.get("/instructor/assignment-1/files/../server.sqlite").status_code == 404
    assert student.get("/instructor/assignment-1/files/grades.csv").status_code == 403

    db = gradebook_folder(app.state.server.settings, "assignment-1") / GRADEBOOK_FILE
    again = api.regrade(db=db)  # with the exercises and course config the gradebook remembers
    assert again.changes == () and again.attempts >= 1
    import sqlite3  # the gradebook's own rows: a second update with nothing new adds no attempt

    def attempts() -> int:
        with sqlite3.connect(db) as connection:
            return connection.execute("SELECT COUNT(*) FROM attempts").fetchone()[0]

    before = attempts()
    instructor.post("/instructor/assignment-1/gradebook", data={"csrf": csrf_of(page)})
    assert attempts() == before


@pytest.mark.slow
def test_each_students_file_holds_every_items_counted_answers(app, course: Path) -> None:
    student = signed_in(app, "s29")
    token = csrf_of(student.get("/a/assignment-1/1a").text)
    right = key_text("s29", course, "1a")
    student.post("/a/assignment-1/1a", data={"csrf": token, "answer:": right, "action": "check"})
    student.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[9, 9]", "action": "check"})  # best counts
    files = counted_answers(app.state.server.store, app.state.server.bank, "assignment-1")
    assert files["s29"]["answers"] == {"1a": [int(value) for value in right.strip("[]").split(",")]}
    assert files["s29"]["student"] == "s29" and files["s29"]["submitted"]


@pytest.mark.slow
def test_a_group_grade_reaches_every_member_and_stays_through_a_regrade(app) -> None:
    for student in ("g01", "g02", "g03"):
        browser = signed_in(app, student)
        token = csrf_of(browser.get("/a/assignment-1/2c").text)
        browser.post("/a/assignment-1/2c", data={"csrf": token, "answer:": "[5, 6]", "action": "check"})
    instructor = signed_in(app, "prof2", role="instructor")
    token = csrf_of(instructor.get("/instructor/assignment-1").text)
    instructor.post("/instructor/assignment-1/gradebook", data={"csrf": token})
    page = instructor.get("/instructor/assignment-1/groups/2c").text
    group = re.search(r'<section class="group" id="group-(\w+)"[^>]*>\s*<h2[^>]*><code>\[5, 6\]</code>.*?'
                      r'3 students</h2>', page, re.S)
    assert group, page
    graded = instructor.post("/instructor/assignment-1/groups/2c", data={
        "csrf": token, "group": group.group(1), "score": "1", "comment": "Right idea, wrong sign."})
    assert graded.status_code == 200 and "Graded: 3 answers" in graded.text
    assert "Graded by a person: 1 / " in graded.text

    folder = gradebook_folder(app.state.server.settings, "assignment-1")

    def scores() -> dict[str, float]:
        rows = csv.DictReader(io.StringIO((folder / "grades.csv").read_text(encoding="utf-8")))
        return {row["student"]: float(row["2c"]) for row in rows if row["student"] in ("g01", "g02", "g03")}

    assert scores() == {"g01": 1.0, "g02": 1.0, "g03": 1.0}
    report = (folder / "g01" / "report.html").read_text(encoding="utf-8")
    assert "Right idea, wrong sign." in report  # the member's own report says what the person wrote
    api.regrade(db=folder / GRADEBOOK_FILE, write=True)
    assert scores() == {"g01": 1.0, "g02": 1.0, "g03": 1.0}
    # g03 checks again with another answer: they leave the group; the others keep its grade.
    browser = signed_in(app, "g03")
    token3 = csrf_of(browser.get("/a/assignment-1/2c").text)
    browser.post("/a/assignment-1/2c", data={"csrf": token3, "answer:": "[7, 7]", "action": "check"})
    instructor.post("/instructor/assignment-1/gradebook", data={"csrf": token})
    assert scores()["g01"] == 1.0 and scores()["g02"] == 1.0
    assert scores()["g03"] == 1.0  # best counts: their first check, in the group, still counts
    assert instructor.get("/instructor/assignment-1/groups/2c").text.count("3 students") == 1
