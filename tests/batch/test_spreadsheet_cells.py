"""One neutralising function for every spreadsheet cell: review.csv, the fallback grades.csv and every
class export, whatever a student id, a name or an answer starts with; review import reads them back."""

from __future__ import annotations

import csv
import re
import shutil
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch import classexport
from cvgrader.core.safetext import cell_value, starts_like_a_formula, text_cell

from batchkit import ROOT

KEY = paths.bundled("solutions") / "assignment-1.yaml"
NUMBER = re.compile(r"-?\d+(?:\.\d+)?")

FORMULAS = ["-2-3", "=1+1", "+1", "@SUM(A1)", "\t=1", "\r=1", "\n=1", " =1", "\u00a0=1", "\uff1d1+1", "\uff0b1",
            "\uff0d1", "\uff201", "=HYPERLINK(\"http://e.x\")", "-"]
PLAIN = ["jdoe", "1-2", "a=b", "", "zoë", "'quoted"]


@pytest.mark.parametrize("text", FORMULAS)
def test_a_cell_that_could_start_a_formula_is_neutralised_and_reads_back(text):
    cell = text_cell(text)
    assert cell == "'" + text and starts_like_a_formula(text)
    assert cell_value(cell) == text


@pytest.mark.parametrize("text", ["'=1", "''-2", "'@x"])
def test_apostrophes_before_a_formula_read_back_exactly(text):
    assert text_cell(text) == "'" + text and cell_value(text_cell(text)) == text


@pytest.mark.parametrize("text", PLAIN)
def test_a_plain_cell_is_written_and_read_as_it_is(text):
    assert text_cell(text) == text and cell_value(text) == text


def _class(tmp_path: Path, students: list[str], bank: Path | None = None) -> Path:
    folder = tmp_path / "in"
    folder.mkdir()
    for student in students:
        text = KEY.read_text().replace("student: answer-key", f"student: {student!r}" if student else "")
        if bank is not None:
            text = text.replace("1b: {difference: inverted, physical: behind, justification: equivalent}",
                                "1b: {explanation: '=cmd|/c calc', physical: behind}")
        (folder / f"{student}.yaml").write_text(text, encoding="utf-8")
    return folder


def _cells(path: Path) -> list[str]:
    delimiter = "\t" if path.suffix == ".tsv" else ","
    with path.open(encoding="utf-8", newline="") as stream:
        return [cell for row in csv.reader(stream, delimiter=delimiter) for cell in row]


def _assert_no_formula(paths_: list[Path]) -> None:
    for path in paths_:
        risky = [cell for cell in _cells(path) if starts_like_a_formula(cell) and not NUMBER.fullmatch(cell)]
        assert not risky, (path.name, risky)


@pytest.fixture
def bank(tmp_path) -> Path:
    folder = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    shutil.copy(ROOT / "tests" / "fixtures" / "free-text" / "1b.yaml", folder / "1b.yaml")
    return folder


@pytest.mark.slow
def test_review_csv_neutralises_the_student_id_and_import_reads_it_back(tmp_path, bank):
    folder = _class(tmp_path, ["-2-3", "-x", "kim"], bank)
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, exercises=bank)
    review = tmp_path / "review.csv"
    api.review_export(db=out / "gradebook.sqlite", out=review)
    _assert_no_formula([review])
    rows = list(csv.DictReader(review.open(encoding="utf-8")))
    assert {row["student"] for row in rows} >= {"'-2-3", "'-x"}
    for row in rows:
        row["score"] = "1"
    with review.open("w", encoding="utf-8", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    result = api.review_import(review=review, db=out / "gradebook.sqlite")
    assert set(result.students) >= {"-2-3", "-x"}


@pytest.mark.slow
def test_every_class_file_neutralises_ids_names_and_sections(tmp_path):
    folder = _class(tmp_path, ["-2-3", "-x", "kim"])
    roster = tmp_path / "roster.csv"
    with roster.open("w", encoding="utf-8", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["student", "name", "first_name", "last_name", "section", "username", "email"])
        writer.writerow(["-2-3", "=HYPERLINK(\"x\")", "+a", "@b", "-s", "u1", "a@x"])
        writer.writerow(["-x", " =1", "\uff1d2", "\t=3", "=4", "u2", "b@x"])
        writer.writerow(["kim", "Kim", "Kim", "K", "A", "kim", "k@x"])
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, roster=roster)
    written = sorted(path for path in out.iterdir() if path.suffix in (".csv", ".tsv"))
    assert {path.name for path in written} >= {"grades.csv", "canvas.csv", "moodle.csv", "blackboard.tsv"}
    _assert_no_formula(written)
    assert "'-2-3" in _cells(out / "grades.csv")


@pytest.mark.slow
def test_the_fallback_grades_csv_neutralises_too(tmp_path, monkeypatch):
    folder = _class(tmp_path, ["-2-3", "kim"])

    def no_class_writers(name: str, *args, **kwargs):
        raise ImportError(name)

    monkeypatch.setattr(classexport.importlib, "import_module", no_class_writers)
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out)
    assert [path.name for path in out.iterdir() if path.suffix == ".csv"] == ["grades.csv"]
    _assert_no_formula([out / "grades.csv"])
    assert "'-2-3" in _cells(out / "grades.csv")
