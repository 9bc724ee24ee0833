"""What changes a grade reaches the instructor (issue 18, items 11 and 12): answers under misspelled part names are
counted in the summary and listed for review with the part meant; `review import` reads scores as people type them."""

from __future__ import annotations

import csv
import json
import sqlite3
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch.review import ReviewError, read_score
from cvgrader.cli import main

from batchkit import content

KEY = paths.bundled("solutions") / "assignment-1.yaml"
# The three misspellings: a typo, and two that differ only in case.
MISSPELT = {
    "ann": ("1b: {difference: inverted, physical: behind, justification: equivalent}",
            "1b: {diference: inverted, physical: behind, justification: equivalent}"),
    "ben": ('1h: {M: 3x4, K: 3x3, I: 3x3, "0": 3x1}', '1h: {m: 3x4, K: 3x3, I: 3x3, "0": 3x1}'),
    "cy": ("4g: {use: luminance, Y: 0.17697}", "4g: {use: luminance, y: 0.17697}"),
}


@pytest.fixture
def graded(tmp_path) -> tuple[Path, object]:
    folder = tmp_path / "in"
    folder.mkdir()
    for student in ("ann", "ben", "cy", "dee"):
        text = KEY.read_text().replace("student: answer-key", f"student: {student}")
        if student in MISSPELT:
            right, wrong = MISSPELT[student]
            assert right in text
            text = text.replace(right, wrong)
        (folder / f"{student}.yaml").write_text(text)
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["grade", str(folder), "--out", str(out), "--quiet"])
    assert result.exit_code == 0, result.output
    return out, result


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(path.open(encoding="utf-8")))


def _write(path: Path, rows: list[dict[str, str]]) -> None:
    with path.open("w", newline="", encoding="utf-8") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def test_misspelled_part_names_are_counted_in_the_summary_with_the_part_meant(graded):
    out, result = graded
    assert "Part names: 3 answers were written under a part name the question does not have, and scored 0" in \
        result.output
    for said in ("ann 1b 'diference' (did you mean 'difference'?)", "ben 1h 'm' (did you mean 'M'?)",
                 "cy 4g 'y' (did you mean 'Y'?)"):
        assert said in result.output
    # The students are told the same (case-only typos now get a did-you-mean too).
    ben = json.loads((out / "ben" / "results.json").read_text())
    assert "'m' (did you mean 'M'?)" in json.dumps(ben)


def test_review_export_lists_them_with_the_part_meant_what_was_written_and_a_blank_score(graded, tmp_path):
    out, _ = graded
    result = CliRunner().invoke(main, ["review", "export", "--db", str(out / "gradebook.sqlite"),
                                       "--out", str(tmp_path / "review.csv")])
    assert result.exit_code == 0 and result.output.startswith("3 answers to review")  # before: "0 answers to review"
    rows = {(row["student"], row["exercise"], row["part"]): row for row in _rows(tmp_path / "review.csv")}
    assert set(rows) == {("ann", "1b", "difference"), ("ben", "1h", "M"), ("cy", "4g", "Y")}
    ann = rows["ann", "1b", "difference"]
    assert "'diference'" in ann["reason"] and "did you mean 'difference'?" in ann["reason"]
    assert (ann["answer"], ann["score"], ann["reviewed"], ann["status"]) == ("inverted", "", "", "missing")
    assert rows["ben", "1h", "M"]["answer"] == "3x4"


def test_review_import_takes_fractions_and_the_rounded_maximum(graded, tmp_path):
    out, _ = graded
    db = out / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    api.review_export(db=db, out=review)
    rows = _rows(review)
    typed = {"ann": "0.6667", "ben": "1/2", "cy": "0,5"}  # 1b's part is worth 2/3, 1h's 1/2, 4g's 1
    for row in rows:
        row["score"] = typed[row["student"]]
    _write(review, rows)
    result = api.review_import(review=review, db=db)
    assert result.changed == 3
    totals = {row["student"]: row["total"] for row in csv.DictReader((out / "grades.csv").open())}
    assert (totals["ann"], totals["ben"], totals["cy"], totals["dee"]) == ("60", "60", "59.5", "60")
    # Exported again: marked as reviewed, with the person's score.
    api.review_export(db=db, out=review)
    again = {row["student"]: row for row in _rows(review)}
    assert again["ann"]["reviewed"] == "yes" and float(again["ann"]["score"]) == pytest.approx(2 / 3)


@pytest.mark.parametrize("typed, maximum, expected", [
    ("0.6667", 2 / 3, 2 / 3),      # the case: within rounding of the maximum
    ("2/3", 2 / 3, 2 / 3),         # the case: a fraction
    ("0.66667", 2 / 3, 2 / 3),
    ("1/3", 2 / 3, 1 / 3),
    ("0,5", 1, 0.5),               # a decimal comma
    (".25", 1, 0.25),
    ("1.00004", 1, 1),
    ("-0", 1, 0),
])
def test_scores_as_people_type_them(typed, maximum, expected):
    score, problem = read_score(typed, maximum)
    assert problem is None and score == pytest.approx(expected)


@pytest.mark.parametrize("typed, maximum, says", [
    ("1_0", 1, "is not a number"),          # issue 19's case: Python's float() takes it
    ("１", 1, "is not a number"),            # full-width digits, likewise
    ("٠٫٥", 1, "is not a number"),           # Arabic-Indic digits
    ("1e0", 1, "is not a number"),
    ("inf", 1, "is not a number"),
    ("nan", 1, "is not a number"),
    ("0.667", 2 / 3, "is outside 0 to 0.666667 (for full marks write 2/3 or 0.6667)"),
    ("1/0", 1, "divides by zero"),
    ("3/2", 1, "is outside 0 to 1"),
])
def test_scores_that_are_not_plain_numbers_or_beyond_rounding_are_refused(typed, maximum, says):
    score, problem = read_score(typed, maximum)
    assert score is None and says in problem


def test_duplicate_rows_that_disagree_are_refused_and_nothing_changes(graded, tmp_path):
    out, _ = graded
    db = out / "gradebook.sqlite"
    review = tmp_path / "review.csv"
    api.review_export(db=db, out=review)
    rows = _rows(review)
    ann = next(row for row in rows if row["student"] == "ann")
    ben = next(row for row in rows if row["student"] == "ben")
    cy = next(row for row in rows if row["student"] == "cy")
    _write(review, [{**ann, "score": "2/3"}, {**ann, "score": "0"},              # disagree: refused
                    {**ben, "score": "0.5"}, {**ben, "score": "1/2"},            # agree: one row
                    {**cy, "score": "1"}, {**cy, "score": "1", "comment": "ok"}])  # disagree in the comment
    before = content(db)
    with pytest.raises(ReviewError) as error:
        api.review_import(review=review, db=db)
    assert error.value.problems == (
        f"{review}:3: attempt {ann['attempt']}, 1b difference is also on line 2 with another score or comment; "
        "keep one of the two rows",
        f"{review}:7: attempt {cy['attempt']}, 4g Y is also on line 6 with another score or comment; "
        "keep one of the two rows")
    assert content(db) == before


def test_a_flagged_item_lists_only_its_wrong_parts_with_a_blank_score(graded, tmp_path):
    out, _ = graded
    db = out / "gradebook.sqlite"
    connection = sqlite3.connect(db)
    with connection:  # every 1b flagged as right for kim's numbers; dee's physical made wrong (as a copy would be)
        connection.execute("UPDATE items SET matches = '[\"kim\"]' WHERE exercise = '1b'")
        connection.execute("UPDATE parts SET status = 'incorrect', score = 0 WHERE exercise = '1b' AND part = 'physical' "
                           "AND attempt = (SELECT id FROM attempts WHERE student = 'dee')")
    connection.close()
    api.review_export(db=db, out=tmp_path / "review.csv")
    listed = {(row["student"], row["part"], row["reason"].split(" (")[0], row["score"])
              for row in _rows(tmp_path / "review.csv") if row["exercise"] == "1b"}
    # Before: every part of a flagged item, right ones too, with the grader's score filled in.
    assert listed == {
        ("ann", "difference", "answered under the part name 'diference', which this question does not have", ""),
        ("dee", "physical", "right for the numbers of kim", "")}


@pytest.mark.parametrize("written, meant", [
    ("diference", "difference"), ("m", "M"), ("y", "Y"), ("PHYSICAL", "physical"), ("Justificaton", "justification"),
    ("colour", None),
])
def test_the_part_meant_by_a_misspelled_name(written, meant):
    from cvgrader.grading.submission import meant_part

    assert meant_part(written, ["difference", "physical", "justification", "M", "Y"]) == meant
