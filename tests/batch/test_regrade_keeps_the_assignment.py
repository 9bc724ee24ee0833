"""`regrade` (and every later command) keeps the gradebook's assignment, its title and LMS columns, whichever folder the
fixed exercises are in, and its diff names the exercise, part and mistake that changed (issue 18, item 13)."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.cli import main

KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.fixture
def graded(tmp_path) -> dict[str, Path]:
    bank = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    folder = tmp_path / "in"
    folder.mkdir()
    answers = {"ann": "1a: [-30, -20]", "ben": "1a: [3, 2]", "cy": "1a: [30, 20]"}  # behind, no f, right
    for student, line in answers.items():
        text = KEY.read_text().replace("student: answer-key", f"student: {student}")
        (folder / f"{student}.yaml").write_text(text.replace("1a: [30, 20]", line))
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, exercises=bank, lms=api.LmsSettings(canvas_assignment_id="4321"))
    fixed = Path(shutil.copytree(bank, tmp_path / "ex-fixed"))
    spec = (fixed / "1a.yaml").read_text()
    spec = spec.replace("credit: 0.5", "credit: 0.25").replace("credit: 0\n", "credit: 0.5\n")
    (fixed / "1a.yaml").write_text(spec)
    return {"in": folder, "out": out, "fixed": fixed}


def _titles(out: Path) -> set[str]:
    return {json.loads((out / student / "results.json").read_text()).get("title") for student in ("ann", "ben", "cy")}


def _headers(out: Path) -> tuple[str, str, str]:
    canvas = next(csv.reader((out / "canvas.csv").open()))[-1]
    moodle = next(csv.reader((out / "moodle.csv").open()))[-1]
    blackboard = (out / "blackboard.tsv").read_text().splitlines()[0].split("\t")[-1]
    return canvas, moodle, blackboard


def test_regrade_with_a_fixed_folder_keeps_the_title_and_lms_columns(graded):
    out = graded["out"]
    before = _headers(out)
    assert before[0] == "Assignment 1 (4321)" and "Ann" not in before[1]
    result = CliRunner().invoke(main, ["regrade", "--db", str(out / "gradebook.sqlite"), "--exercises",
                                       str(graded["fixed"]), "--yes"])
    assert result.exit_code == 0, result.output
    # Before: every report titled "Ex Fixed", and the LMS columns with it.
    assert _titles(out) == {"Assignment 1"}
    assert "<h1>Assignment 1: feedback</h1>" in (out / "ann" / "report.html").read_text()
    assert _headers(out) == before
    for page in (out / "ann" / "report.html", out / "class-report.html", out / "grades.csv"):
        assert "ex fixed" not in page.read_text().casefold()


def test_the_regrade_diff_names_the_exercise_part_and_mistake_that_changed(graded):
    result = CliRunner().invoke(main, ["regrade", "--db", str(graded["out"] / "gradebook.sqlite"), "--exercises",
                                       str(graded["fixed"])])
    lines = result.output.splitlines()
    ann = next(n for n, line in enumerate(lines) if line.startswith("ann (attempt"))
    assert lines[ann].endswith("counted): 59 → 58.5 (-0.5)")
    assert lines[ann + 1] == "    1a: 1 → 0.5"  # the same mistake, less credit
    ben = next(n for n, line in enumerate(lines) if line.startswith("ben (attempt"))
    assert lines[ben].endswith("counted): 58 → 59 (+1)")
    assert lines[ben + 1] == "    1a: 0 → 1, incorrect (mistake focal_length_forgotten) → partial (mistake focal_length_forgotten)"
    assert not any(line.startswith("cy") for line in lines)


def test_a_later_grade_and_review_import_with_another_folder_keep_the_assignment(graded, tmp_path):
    out, folder = graded["out"], graded["in"]
    (folder / "dee.yaml").write_text(KEY.read_text().replace("student: answer-key", "student: dee"))
    api.grade(submissions=[folder], out=out, exercises=graded["fixed"])
    assert json.loads((out / "dee" / "results.json").read_text())["title"] == "Assignment 1"
    assert _headers(out)[0] == "Assignment 1 (4321)"
    review = tmp_path / "review.csv"
    with review.open("w", newline="") as stream:  # a person's score for ben's 1a
        writer = csv.DictWriter(stream, fieldnames=["student", "attempt", "exercise", "part", "score", "comment"])
        writer.writeheader()
        writer.writerow({"student": "ben", "attempt": _attempt_of(out, "ben"), "exercise": "1a", "part": "",
                         "score": "2", "comment": "Right idea."})
    assert api.review_import(review=review, db=out / "gradebook.sqlite", exercises=graded["fixed"]).changed == 1
    assert _titles(out) == {"Assignment 1"}
    assert _headers(out)[0] == "Assignment 1 (4321)"


def _attempt_of(out: Path, student: str) -> int:
    import sqlite3

    connection = sqlite3.connect(out / "gradebook.sqlite")
    try:
        return connection.execute("SELECT id FROM attempts WHERE student = ?", (student,)).fetchone()[0]
    finally:
        connection.close()
