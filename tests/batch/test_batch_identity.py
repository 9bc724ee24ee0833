"""Who a batch submission is: the name the platform gave it (a repository, a file named by student),
never a student: line alone, so a line naming a classmate takes neither their numbers nor their grade."""

from __future__ import annotations

import shutil
import sqlite3
from pathlib import Path

import pytest
import yaml

from cvgrader import api


def _attempts(out: Path) -> dict[str, tuple[str, str | None]]:
    rows = sqlite3.connect(out / "gradebook.sqlite").execute("SELECT student, drawn_for, id_warning FROM attempts")
    return {student: (drawn_for, warning) for student, drawn_for, warning in rows}


def _claiming(submissions: Path, impostor: str, classmate: str) -> None:
    path = submissions / f"{impostor}.yaml"
    data = yaml.safe_load(path.read_text())
    data["student"] = classmate
    path.write_text(yaml.safe_dump(data))


@pytest.mark.slow
def test_a_student_line_naming_a_classmate_is_graded_as_the_file_with_its_own_numbers(variant_course, tmp_path):
    config, generated = variant_course
    submissions = Path(shutil.copytree(generated, tmp_path / "submissions"))
    _claiming(submissions, "s00002", "s00001")
    api.grade(submissions=[submissions], out=tmp_path / "out", config=config)
    attempts = _attempts(tmp_path / "out")
    drawn_for, warning = attempts["s00002"]
    assert drawn_for == "s00002"  # the numbers of the student the file is, not of the one it names
    assert "student: 's00001'" in warning and "graded as s00002, with s00002's numbers" in warning
    assert attempts["s00001"][0] == "s00001" and attempts["s00001"][1] is None  # the classmate's own attempt stands
    assert sum(1 for student in attempts if student == "s00001") == 1


@pytest.mark.slow
def test_with_ids_from_the_files_the_student_line_decides_and_is_reported(variant_course, tmp_path):
    config, generated = variant_course
    submissions = Path(shutil.copytree(generated, tmp_path / "submissions"))
    (submissions / "s00003.yaml").rename(submissions / "upload-17.yaml")  # a name that says nothing
    api.grade(submissions=[submissions], out=tmp_path / "out", config=config, ids="file")
    attempts = _attempts(tmp_path / "out")
    drawn_for, warning = attempts["s00003"]
    assert drawn_for == "s00003" and "upload-17" in warning and "graded as s00003" in warning
    assert "upload-17" not in attempts


@pytest.mark.slow
def test_by_name_a_file_without_a_student_line_still_gets_its_own_numbers(variant_course, tmp_path):
    config, generated = variant_course
    submissions = Path(shutil.copytree(generated, tmp_path / "submissions"))
    path = submissions / "s00004.yaml"
    data = yaml.safe_load(path.read_text())
    del data["student"]
    path.write_text(yaml.safe_dump(data))
    by_name = api.grade(submissions=[submissions], out=tmp_path / "by-name", config=config)
    assert _attempts(tmp_path / "by-name")["s00004"] == ("s00004", None)
    by_file = api.grade(submissions=[submissions], out=tmp_path / "by-file", config=config, ids="file")
    assert by_file.graded == by_name.graded - 1  # without a name to go by, the file cannot say whose numbers
    assert any(student == "s00004" for student, _, _ in by_file.failed)


def test_an_unknown_way_of_naming_is_refused(tmp_path):
    with pytest.raises(ValueError, match="ids must be"):
        api.grade(submissions=[tmp_path], out=tmp_path / "out", ids="email")
