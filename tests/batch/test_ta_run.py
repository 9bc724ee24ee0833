"""Issue 18's "Done when": a TA's run of a 40-student class with a roster, a deadline and no --times ends with a
summary that says, in words, everything that changed a grade (and what did not change one, and why)."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from cvgrader.cli import main

from batchkit import make_class

pytestmark = pytest.mark.slow


def _edit(path: Path, change) -> None:  # noqa: ANN001 - a function of the file's data
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    change(data)
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False), encoding="utf-8")


def _rename(exercise: str, old: str, new: str):  # noqa: ANN202
    def change(data: dict) -> None:
        answer = data["answers"].get(exercise)
        data["answers"][exercise] = {(new if key == old else key): value for key, value in answer.items()} \
            if isinstance(answer, dict) and old in answer else {new: "3x4" if exercise == "1h" else 0.17697}
    return change


@pytest.fixture(scope="module")
def ta_run(tmp_path_factory) -> tuple[Path, str]:
    root = tmp_path_factory.mktemp("ta")
    submissions = root / "submissions"
    make_class.make_class(submissions, 40, seed=11)
    _edit(submissions / "s00003.yaml", _rename("1b", "difference", "diference"))
    _edit(submissions / "s00004.yaml", _rename("4g", "Y", "y"))
    _edit(submissions / "s00005.yaml", _rename("1h", "M", "m"))
    _edit(submissions / "s00006.yaml", lambda data: data.update(submitted="2026-03-09T10:00:00+01:00"))  # not believed
    _edit(submissions / "s00007.yaml", lambda data: data["answers"].update({"5z": 42}))  # no such exercise
    _edit(submissions / "s00008.yaml", lambda data: data.update(student="s00009"))  # names a classmate
    (submissions / "zed.yaml").write_text((submissions / "s00001.yaml").read_text().replace("s00001", "zed"))
    (submissions / "s00010.yaml").write_text("answers: [unclosed\n")  # a broken file
    roster = root / "roster.csv"
    with roster.open("w", newline="", encoding="utf-8") as stream:
        rows = csv.writer(stream)
        rows.writerow(["student", "name", "excused"])  # no LMS ids: the ids stand for the logins
        for number in range(1, 41):
            rows.writerow([f"s{number:05d}", f"Student {number}", ""])
        rows.writerow(["amy", "Amy Absent", ""])
        rows.writerow(["bo", "Bo Excused", "yes"])
    config = root / "cvgrade.toml"
    config.write_text("[deadline]\ndue = 2026-03-01T23:59:00+01:00\npenalty_per_day = 0.1\n")
    out = root / "out"
    result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(out), "--roster", str(roster),
                                       "--config", str(config), "--quiet"])
    assert result.exit_code == 0, result.output
    print(result.output)  # the summary, as the TA reads it (pytest -s shows it)
    (root / "summary.txt").write_text(result.output, encoding="utf-8")
    return out, result.output


def test_the_summary_says_why_no_late_penalty_was_applied(ta_run):
    _, said = ta_run
    assert "Late work: no late penalty was applied. The course config sets a deadline (2026-03-01 23:59 +0100), but " \
           "no source of submission times was named" in said
    assert "a student's own submitted: line is not believed unless you say so" in said


def test_the_summary_names_every_answer_lost_to_a_part_name_or_an_exercise_id(ta_run):
    _, said = ta_run
    assert "Part names: 3 answers were written under a part name the question does not have, and scored 0" in said
    for entry in ("s00003 1b 'diference' (did you mean 'difference'?)", "s00004 4g 'y' (did you mean 'Y'?)",
                  "s00005 1h 'm' (did you mean 'M'?)"):
        assert entry in said
    assert "Exercise ids: 1 student answered exercises this assignment does not have (not graded; see their " \
           "reports): s00007." in said


def test_the_summary_names_who_was_not_graded_graded_as_someone_else_or_left_out(ta_run):
    out, said = ta_run
    assert "not graded: s00010" in said
    assert "the file says student: 's00009' but its file is named 's00008'; graded as s00008" in said
    assert "1 submission of students not on the roster, so in no LMS export: zed" in said
    assert "2 students on the roster handed nothing in" in said and "amy, bo" in said
    assert "Mean score after late penalties (what the LMS exports hold):" in said
    rows = {row["student"]: row for row in csv.DictReader((out / "grades.csv").open(encoding="utf-8"))}
    assert len(rows) == 43  # the roster's 42 and zed
    assert (rows["amy"]["grading_status"], rows["bo"]["excused"], rows["amy"]["name"]) == \
        ("no submission", "excused", "Amy Absent")
    assert all(row["late_days"] in ("0", "") for row in rows.values())
    canvas = list(csv.reader((out / "canvas.csv").open(encoding="utf-8")))
    assert len(canvas) == 2 + 41  # the roster's students but s00010 (an unreadable file), by their ids as logins
    assert "the roster has no LMS id columns, so each student's id is used as their LMS login" in said
