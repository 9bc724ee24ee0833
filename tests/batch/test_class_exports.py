"""The roster and the LMS settings through `cvgrade grade` and the commands after it, each export read as its LMS reads it.

Canvas (instructure/canvas-lms, app/models/gradebook_importer.rb): row[0] contains "Student" and
row[1] "ID"; a row whose first cell contains "Points Possible"; the assignment column is matched
by the id in `<title> (<id>)`. Moodle (grade/import/csv): one identifying column named as the user
field, a grade and a feedback column named `<item> (Real)` and `<item> (Feedback)`. Blackboard
(Grade Center, Work Offline > Upload): tab-delimited, students by `Username`, a column by the
Column ID after "|".
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.io import paths
from cvgrader.cli import main

KEY = paths.bundled("solutions") / "assignment-1.yaml"
ROSTER = """\
Student,Name,Canvas ID,SIS User ID,SIS Login ID,Section,Username,Email
ann,Ann Archer,1001,S1001,ann.a,Lab A,ann,ann@example.edu
ben,Ben Baker,1002,S1002,ben.b,Lab A,ben,ben@example.edu
max,Max Moss,1003,S1003,max.m,Lab B,max,max@example.edu
lee,Lee Lane,1004,S1004,lee.l,Lab B,lee,lee@example.edu
"""


@pytest.fixture
def course(tmp_path: Path) -> dict[str, Path]:
    """ann (every point), ben (58 of 60) and jon (not on the roster) hand in; max and lee do not."""
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    for student in ("ann", "ben", "jon"):
        text = KEY.read_text().replace("student: answer-key", f"student: {student}")
        if student == "ben":
            text = text.replace("1a: [30, 20]", "1a: [3, 2]")
        (submissions / f"{student}.yaml").write_text(text)
    (tmp_path / "roster.csv").write_text(ROSTER)
    return {"submissions": submissions, "roster": tmp_path / "roster.csv", "out": tmp_path / "out", "home": tmp_path}


def run(*arguments: object) -> tuple[int, str]:
    result = CliRunner().invoke(main, [str(argument) for argument in arguments])
    return result.exit_code, result.output


OPTIONS = ("--canvas-assignment-id", "4321", "--title", "Homework 1", "--moodle-identifier", "email",
           "--blackboard-column", "HW 1", "--blackboard-column-id", "664617", "--excused", "lee")


def canvas(out: Path) -> dict[str, object]:
    """What Canvas's importer takes from canvas.csv: the assignment's title and id, its points, and each
    student's (Canvas ID, SIS User ID, SIS Login ID) with their grade."""
    rows = list(csv.reader(io.StringIO((out / "canvas.csv").read_text(encoding="utf-8"), newline="")))
    header = rows[0]
    assert "Student" in header[0] and "ID" in header[1] and "Section" in header[4]
    title, number = re.match(r"\A(.*)\s\((\d+)\)\Z", header[5]).groups()  # type: ignore[union-attr]
    assert "Points Possible" in rows[1][0]
    return {"title": title, "id": number, "points": rows[1][5],
            "grades": {tuple(row[1:4]): row[5] for row in rows[2:]}}


def moodle(out: Path) -> tuple[list[str], dict[str, tuple[str, str]]]:
    rows = list(csv.reader(io.StringIO((out / "moodle.csv").read_text(encoding="utf-8"), newline="")))
    return rows[0], {row[0]: (row[1], row[2]) for row in rows[1:]}


def blackboard(out: Path) -> tuple[list[str], dict[str, dict[str, str]]]:
    lines = (out / "blackboard.tsv").read_bytes().decode("utf-8").split("\r\n")
    header = lines[0].split("\t")
    rows = [dict(zip(header, line.split("\t"))) for line in lines[1:] if line]
    return header, {row["Username"]: row for row in rows}


def test_each_export_from_the_command_line_as_its_lms_reads_it(course) -> None:
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", "--roster",
                       course["roster"], *OPTIONS)
    assert code == 0, output
    read = canvas(course["out"])
    assert (read["title"], read["id"], read["points"]) == ("Homework 1", "4321", "60")
    assert read["grades"] == {("1001", "S1001", "ann.a"): "60", ("1002", "S1002", "ben.b"): "58",
                              ("1003", "S1003", "max.m"): "", ("1004", "S1004", "lee.l"): "EX"}
    header, rows = moodle(course["out"])
    assert header == ["Email address", "Assignment: Homework 1 (Real)", "Assignment: Homework 1 (Feedback)"]
    assert rows["ann@example.edu"][0] == "60" and rows["ben@example.edu"][0] == "58"
    assert rows["max@example.edu"][0] == "" and "tell your teacher" in rows["max@example.edu"][1]
    assert set(rows) == {"ann@example.edu", "ben@example.edu", "max@example.edu"}  # lee: excused, set by hand
    header, rows = blackboard(course["out"])
    assert header[2:] == ["Username", "HW 1 [Total Pts: 60 Score] |664617"]
    assert {name: row[header[3]] for name, row in rows.items()} == {"ann": "60", "ben": "58", "max": ""}
    # jon handed in but is on no roster: said once, in the summary and in the class report
    assert output.count("jon") == 1 and "1 submission of students not on the roster" in output
    assert "handed nothing in" in output and "max, lee" in output
    report = (course["out"] / "class-report.html").read_text()
    off = report[report.index('<table class="off-roster">'):]
    assert "<code>jon</code>" in off[:off.index("</table>")]
    assert "canvas_assignment_id" not in output and "blackboard_column_id" not in output


def test_the_course_config_gives_the_roster_and_settings_and_an_option_wins(course) -> None:
    config = course["home"] / "cvgrade.toml"
    config.write_text('[class]\nroster_file = "roster.csv"\n[lms]\ncanvas_assignment_id = 77\n'
                      'title = "Homework 1"\nexcused = ["lee"]\n')
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", "--config", config)
    assert code == 0, output
    read = canvas(course["out"])
    assert (read["title"], read["id"]) == ("Homework 1", "77")
    assert read["grades"][("1004", "S1004", "lee.l")] == "EX" and read["grades"][("1003", "S1003", "max.m")] == ""
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", "--canvas-assignment-id", 88)
    assert code == 0, output
    assert canvas(course["out"])["id"] == "88"


def test_without_a_canvas_id_the_run_says_once_how_to_set_it_and_writes_every_file(course) -> None:
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", "--roster",
                       course["roster"])
    assert code == 0 and "Traceback" not in output
    assert output.count("no Canvas assignment id is set") == 1 and "--canvas-assignment-id" in output
    rows = list(csv.reader(io.StringIO((course["out"] / "canvas.csv").read_text(), newline="")))
    assert rows[0][5] == "Assignment 1"  # matched by its title
    assert all((course["out"] / name).is_file() for name in ("grades.csv", "moodle.csv", "blackboard.tsv",
                                                              "class-report.html"))


@pytest.mark.parametrize("option, value, message", [
    ("--canvas-assignment-id", "12a", "canvas.csv: canvas_assignment_id must be the number"),
    ("--blackboard-column-id", "_12_1", "blackboard.tsv: blackboard_column_id must be the number after '|'"),
    ("--title", "Quiz (3)", "would read the end of the title 'Quiz (3)' as an assignment id"),
])
def test_a_setting_an_export_cannot_use_is_refused_before_grading(course, option, value, message) -> None:
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", option, value)
    assert code == 2 and message in output
    assert not course["out"].exists()  # nothing graded, nothing written


def test_a_roster_that_cannot_be_read_is_refused_with_its_line(course) -> None:
    course["roster"].write_text("student,canvas_id\nann,one\n")
    code, output = run("grade", course["submissions"], "--out", course["out"], "--quiet", "--roster", course["roster"])
    assert code == 2 and "roster.csv:2: canvas_id: expected Canvas's numeric user ID, got 'one'" in output


def test_the_commands_after_grade_keep_the_roster_and_settings_and_an_empty_one_drops_it(course) -> None:
    out, db = course["out"], course["out"] / "gradebook.sqlite"
    assert run("grade", course["submissions"], "--out", out, "--quiet", "--roster", course["roster"], *OPTIONS)[0] == 0
    before = {name: (out / name).read_text() for name in ("canvas.csv", "moodle.csv", "blackboard.tsv")}
    code, output = run("regrade", "--db", db, "--yes")
    assert code == 0, output
    assert "using what this gradebook remembers of earlier runs" in output and "--canvas-assignment-id 4321" in output
    assert {name: (out / name).read_text() for name in before} == before
    review = course["home"] / "review.csv"
    review.write_text("student,attempt,exercise,part,score,comment\nben,2,1a,,1,Half: you scaled by f.\n")
    code, output = run("review", "import", review, "--db", db)
    assert code == 0, output
    assert canvas(out)["grades"][("1002", "S1002", "ben.b")] == "59"
    assert canvas(out)["id"] == "4321" and moodle(out)[0][0] == "Email address"
    # An empty value drops what the gradebook remembers: Moodle goes back to usernames.
    code, output = run("grade", course["submissions"], "--out", out, "--quiet", "--moodle-identifier", "")
    assert code == 0, output
    assert moodle(out)[0][0] == "Username" and canvas(out)["id"] == "4321"


def test_merged_shards_export_with_the_roster_they_were_graded_with(course) -> None:
    shards = [course["home"] / f"shard-{index}" for index in (1, 2)]
    for index, shard in enumerate(shards, start=1):
        code, output = run("grade", course["submissions"], "--out", shard, "--quiet", "--shard", f"{index}/2",
                           "--roster", course["roster"], "--canvas-assignment-id", "4321")
        assert code == 0, output
    code, output = run("merge", *shards, "--out", course["out"])
    assert code == 0, output
    read = canvas(course["out"])
    assert read["id"] == "4321" and read["grades"][("1003", "S1003", "max.m")] == ""
    assert read["grades"][("1001", "S1001", "ann.a")] == "60" and read["grades"][("1002", "S1002", "ben.b")] == "58"
