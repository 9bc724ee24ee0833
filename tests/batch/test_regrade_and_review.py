"""Regrading stored answers after a fix, and the round trip of items a person reviews."""

from __future__ import annotations

import csv
import json
import shutil
import sqlite3
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch.review import ReviewError
from cvgrader.cli import main
from cvgrader.outputs.writers import OutputError

from batchkit import ROOT, content

KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.fixture
def bank(tmp_path) -> Path:
    """A copy of Assignment 1 whose 1b asks for an explanation in words (graded by a person)."""
    folder = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    shutil.copy(ROOT / "tests" / "fixtures" / "free-text" / "1b.yaml", folder / "1b.yaml")
    return folder


@pytest.fixture
def graded(bank, tmp_path) -> Path:
    folder = tmp_path / "in"
    folder.mkdir()
    for student, physical in (("ann", "behind"), ("ben", "front")):
        text = KEY.read_text().replace("student: answer-key", f"student: {student}")
        text = text.replace("1b: {difference: inverted, physical: behind, justification: equivalent}",
                            f"1b: {{explanation: 'The image is upside down behind the hole.', physical: {physical}}}")
        (folder / f"{student}.yaml").write_text(text)
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, exercises=bank)
    return out


def test_regrade_reports_whose_score_changes_and_writes_only_when_asked(graded, bank):
    db = graded / "gradebook.sqlite"
    assert api.regrade(db=db).changes == ()
    spec = (bank / "1a.yaml").read_text()
    (bank / "1a.yaml").write_text(spec.replace("points: 2", "points: 4"))  # the teacher doubles 1a's points
    before = content(db)
    dry = api.regrade(db=db)
    assert {(change.student, change.old, change.new) for change in dry.changes} == {("ann", 59, 61), ("ben", 58, 60)}
    assert content(db) == before and not dry.written
    result = CliRunner().invoke(main, ["regrade", "--db", str(db)])
    assert result.exit_code == 0 and "ann (attempt 1, counted): 59 → 61 (+2)" in result.output
    assert "Nothing was written" in result.output and content(db) == before
    done = api.regrade(db=db, write=True)
    assert done.written and json.loads((graded / "ann" / "results.json").read_text())["score"] == 61
    assert {row["student"]: row["total"] for row in csv.DictReader((graded / "grades.csv").open())} == \
        {"ann": "61", "ben": "60"}
    spec_hashes = sqlite3.connect(db).execute("SELECT DISTINCT spec_hash FROM attempts").fetchall()
    assert len(spec_hashes) == 1 and api.regrade(db=db).changes == ()


def test_review_export_lists_what_needs_a_person_and_import_brings_scores_back(graded, tmp_path):
    db = graded / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    csv_path, page, count = api.review_export(db=db, out=review)
    rows = list(csv.DictReader(review.open()))
    assert count == 2 and {(row["student"], row["exercise"], row["part"]) for row in rows} == \
        {("ann", "1b", "explanation"), ("ben", "1b", "explanation")}
    assert rows[0]["reason"] == "to be graded by a person" and rows[0]["answer"].startswith("The image is upside down")
    assert "<table>" in page.read_text() and "upside down" in page.read_text()
    before = json.loads((graded / "ann" / "results.json").read_text())["score"]
    for row in rows:
        row["score"], row["comment"] = ("1", "Right: it is inverted.") if row["student"] == "ann" else ("0.5", "")
    with review.open("w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    result = api.review_import(review=review, db=db)
    assert result.changed == 2 and result.students == ("ann", "ben")
    ann = json.loads((graded / "ann" / "results.json").read_text())
    assert ann["score"] == before + 1
    item = next(item for item in ann["items"] if item["id"] == "1b")
    assert item["parts"][0]["feedback"] == "Right: it is inverted." and item["parts"][0]["status"] == "correct"
    assert "Right: it is inverted." in (graded / "ann" / "report.html").read_text()
    totals = {row["student"]: float(row["total"]) for row in csv.DictReader((graded / "grades.csv").open())}
    assert totals == {"ann": before + 1, "ben": 58.5}
    again = api.review_import(review=review, db=db)
    assert again.changed == 0  # the same file twice changes nothing
    # The reviewed scores survive a regrade.
    assert api.regrade(db=db).changes == ()


def test_a_review_file_with_mistakes_changes_nothing_and_says_where(graded, tmp_path):
    db = graded / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    api.review_export(db=db, out=review)
    rows = list(csv.DictReader(review.open()))
    rows[0]["score"], rows[1]["score"] = "7", "lots"
    with review.open("w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    before = content(db)
    with pytest.raises(ReviewError) as error:
        api.review_import(review=review, db=db)
    assert error.value.problems == (f"{review}:2: score 7 is outside 0 to 1", f"{review}:3: score 'lots' is not a "
                                    "number; write a number from 0 to 1, e.g. 0.5 or 2/3")
    assert content(db) == before
    result = CliRunner().invoke(main, ["review", "import", str(review), "--db", str(db)])
    assert result.exit_code == 2 and "score 7 is outside 0 to 1" in result.output


def test_review_export_writes_over_an_earlier_review_only(graded, tmp_path):
    out = graded
    db = out / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    api.review_export(db=db, out=review)
    api.review_export(db=db, out=review)  # its own earlier files: written again
    notes = tmp_path / "notes.csv"
    notes.write_text("my marks,by hand\n")
    with pytest.raises(OutputError, match="not a review CSV cvgrader wrote"):
        api.review_export(db=db, out=notes)
    assert notes.read_text() == "my marks,by hand\n"
    page = tmp_path / "mine.html"
    page.write_text("<p>my own page</p>")
    with pytest.raises(OutputError, match="not a review page cvgrader wrote"):
        api.review_export(db=db, out=tmp_path / "mine.csv")
    assert page.read_text() == "<p>my own page</p>"
    api.review_export(db=db, out=notes, force=True)
    assert notes.read_text().startswith("student,attempt,exercise")


def test_a_person_can_score_a_waiting_answer_zero_and_a_blank_row_says_nothing(graded, tmp_path):
    db = graded / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    api.review_export(db=db, out=review)
    rows = list(csv.DictReader(review.open()))
    assert {row["score"] for row in rows} == {""}  # nobody has scored them: blank, not a 0 to send back
    assert api.review_import(review=review, db=db).changed == 0  # the file as exported changes nothing
    for row in rows:
        row["score"] = "0" if row["student"] == "ann" else ""
    with review.open("w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    result = api.review_import(review=review, db=db)
    assert result.changed == 1 and result.students == ("ann",)
    ann = json.loads((graded / "ann" / "results.json").read_text())
    assert next(item for item in ann["items"] if item["id"] == "1b")["parts"][0]["status"] == "incorrect"
    assert ann["pending_max_score"] == 0  # a person's 0 is a grade: nothing waits any more
    ben = json.loads((graded / "ben" / "results.json").read_text())
    assert ben["pending_max_score"] > 0
    again = list(csv.DictReader(api.review_export(db=db, out=tmp_path / "again.csv")[0].open()))
    assert {row["student"]: row["score"] for row in again} == {"ann": "0", "ben": ""}
