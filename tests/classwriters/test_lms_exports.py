"""The Canvas, Moodle and Blackboard imports: exact headers, rows matched through the roster, who is left out and why.

Each file is also read the way its LMS reads it, by the rules cited in the writers' docstrings.
"""

from __future__ import annotations

import csv
import dataclasses
import html
import io
import re
from collections.abc import Callable

import pytest

from cvgrader.grading.class_results import ClassResults
from cvgrader.outputs.classwriters import ClassOutputError

Write = Callable[..., tuple[str, tuple[str, ...]]]


def rows_of(text: str) -> list[list[str]]:
    return list(csv.reader(io.StringIO(text, newline="")))


def score(klass: ClassResults, student: str) -> str:
    record = next(record for record in klass.records if record.student == student)
    return f"{record.score:.4f}".rstrip("0").rstrip(".")


def note(notes: tuple[str, ...], start: str) -> str:
    found = [text for text in notes if start in text]
    assert len(found) == 1, (start, notes)
    return found[0]


# Canvas -------------------------------------------------------------------------------------------

def canvas_reads(rows: list[list[str]]) -> dict[str, object]:
    """What Canvas's GradebookImporter takes from the rows: its header checks, the student columns, the
    assignment's title and id, the points possible, and each student row's ids and grade."""
    header = rows[0]
    assert len(header) > 3 and "Student" in header[0] and "ID" in header[1]  # row_has_student_headers?
    assert re.search(r"SIS\s+User\s+ID", header[2]) and re.search(r"SIS\s+Login\s+ID", header[3])
    student_columns = 5  # update_column_count: name, ID, SIS User ID, SIS Login ID, and the last one:
    assert "Section" in header[student_columns - 1]
    title, assignment_id = re.match(r"\A(.*)\s\((\d+)\)\Z", header[student_columns]).groups()  # type: ignore[union-attr]
    assert "Points Possible" in rows[1][0]
    first_three = [",".join(row) for row in rows[:3]]
    assert len({len(next(csv.reader([line]))) for line in first_three}) == 1  # identify_delimiter: commas
    return {"title": title, "id": assignment_id, "points": rows[1][student_columns],
            "students": [(row[1], row[2], row[3], row[student_columns]) for row in rows[2:]]}


def test_canvas_layout_is_what_its_importer_reads(klass: ClassResults, write: Write) -> None:
    text, _ = write("canvas", klass)
    rows = rows_of(text)
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "Assignment 1 (4321)"]
    assert rows[1] == ["    Points Possible", "", "", "", "", "60"]
    assert text.startswith("Student,ID,SIS User ID,SIS Login ID,Section,Assignment 1 (4321)\r\n"
                           "    Points Possible,,,,,60\r\n")
    read = canvas_reads(rows)
    assert (read["title"], read["id"], read["points"]) == ("Assignment 1", "4321", "60")
    assert all(len(row) == 6 for row in rows)


def test_canvas_rows_carry_the_rosters_ids_and_ex_for_the_excused(klass: ClassResults, write: Write) -> None:
    rows = rows_of(write("canvas", klass)[0])[2:]
    by_name = {row[0]: row for row in rows}
    assert by_name["Ann Archer"] == ["Ann Archer", "1001", "S1001", "ann.a", "Lab A", score(klass, "ann")]
    assert by_name["Zoë Cat"] == ["Zoë Cat", "", "S1003", "", "Lab B", score(klass, "cat")]
    assert by_name["Lee Lane"] == ["Lee Lane", "1010", "S1010", "lee.l", "Lab B", "EX"]
    assert by_name["Hostile"][1:] == ["1012", "S1012", "hostile", "Lab A", score(klass, "<img src=x onerror=alert(1)>")]
    # max handed nothing in: a blank grade, which Canvas reads as no score, as its own export writes it
    assert by_name["Max Moss"] == ["Max Moss", "1011", "S1011", "max.m", "Lab B", ""]
    # the roster's order: graded, excused, or with nothing handed in
    assert [row[1] for row in rows] == ["1001", "", "1004", "1005", "1006", "1007", "1010", "1011", "1012", "1013"]


def test_canvas_leaves_out_whom_it_cannot_match_or_grade(klass: ClassResults, write: Write) -> None:
    _, notes = write("canvas", klass)
    assert note(notes, "starting like a spreadsheet formula").endswith(": ben")
    assert note(notes, "could not be read").endswith(": hal")
    assert note(notes, "failed to grade").endswith(": ivy")
    # jon is not on the roster: the batch's summary and the class report say so once, not each export
    left_out = [text for text in notes if "left out" in text]
    assert len(left_out) == 3 and not any("jon" in text or "max" in text for text in notes)


def test_canvas_neutralises_a_name_that_is_a_formula(klass: ClassResults, write: Write) -> None:
    rows = rows_of(write("canvas", klass)[0])
    dan = next(row for row in rows if row[1] == "1004")
    assert dan[0] == "'=HYPERLINK(\"http://x\")"
    assert not any(cell.startswith(("=", "+", "-", "@")) for row in rows for cell in row)


def test_canvas_without_a_roster_uses_the_id_as_the_sis_login(klass: ClassResults, write: Write) -> None:
    text, notes = write("canvas", dataclasses.replace(klass, roster=None))
    rows = rows_of(text)[2:]
    assert ["ann", "", "", "ann", "", score(klass, "ann")] in rows
    assert note(notes, "there is no roster")
    assert note(notes, "cvgrader id usable as a login").endswith(": =1+2")  # a formula cannot be a login


def test_canvas_without_an_assignment_id_names_the_column_by_its_title_and_says_how_to_set_it(
        klass: ClassResults, write: Write) -> None:
    text, notes = write("canvas", dataclasses.replace(klass, settings={}))
    assert rows_of(text)[0][5] == "Assignment 1"
    told = note(notes, "no Canvas assignment id is set")
    assert "--canvas-assignment-id" in told and "canvas_assignment_id in the course config's [lms]" in told
    assert not any("assignment id" in text for text in write("canvas", klass)[1])


@pytest.mark.parametrize("settings, title, message", [
    ({"canvas_assignment_id": "12a"}, "Assignment 1", "the number in the assignment's Canvas address"),
    ({"canvas_assignment_id": True}, "Assignment 1", "must be text"),
    ({}, "Quiz (3)", "would read the end of the title"),
    ({"canvas_assignment_id": "9"}, "Final Grade check", "Canvas ignores a column whose name contains 'Final Grade'"),
    ({}, "   ", "has no title"),
])
def test_canvas_refuses_what_it_would_misread(klass: ClassResults, write: Write, settings: dict, title: str,
                                             message: str) -> None:
    with pytest.raises(ClassOutputError, match=message):
        write("canvas", dataclasses.replace(klass, settings=settings, title=title))


# Moodle -------------------------------------------------------------------------------------------

def test_moodle_headers_are_the_ones_its_mapping_form_picks(klass: ClassResults, write: Write) -> None:
    text, _ = write("moodle", klass)
    rows = rows_of(text)
    assert rows[0] == ["Username", "Assignment: Assignment 1 (Real)", "Assignment: Assignment 1 (Feedback)"]
    assert all(len(row) == 3 for row in rows)
    assert text.startswith("Username,Assignment: Assignment 1 (Real),Assignment: Assignment 1 (Feedback)\r\n")


def test_moodle_rows_and_who_is_left_out(klass: ClassResults, write: Write) -> None:
    text, notes = write("moodle", klass)
    rows = {row[0]: row for row in rows_of(text)[1:]}
    assert list(rows) == ["ann", "ben", "cat", "dan", "fay", "gus", "max", "hostile", "formula"]
    assert rows["ann"][1] == score(klass, "ann")
    assert rows["ann"][2] == ("You scored 59 of 60 points. 4d (0 of 1): Recorded for your teacher to grade; "
                              "compare it with the model answer.")
    # max handed nothing in: "" is no grade to Moodle's import, and the feedback tells him what to do
    assert rows["max"][1] == "" and "no answers of yours for Assignment 1" in rows["max"][2]
    assert "tell your teacher" in rows["max"][2]
    assert note(notes, "has no username").endswith(": eve")
    assert note(notes, "is excused").endswith(": lee")
    assert not any("max" in text for text in notes)


def test_moodle_feedback_is_html_escaped_for_format_moodle(klass: ClassResults, write: Write) -> None:
    rows = {row[0]: row for row in rows_of(write("moodle", klass)[0])[1:]}
    hostile = rows["hostile"][2]
    assert "<" not in hostile and "&lt;" in hostile
    assert "You wrote the character '<'" in html.unescape(hostile)
    fay = rows["fay"][2]
    assert "A late penalty of 10 % was taken off." in fay
    assert all(len(row[2]) <= 1600 for row in rows.values())
    long = rows["cat"][2]
    assert long.endswith("… Open your report for the rest.")


def test_moodle_by_email_or_id_number(klass: ClassResults, write: Write) -> None:
    by_email = rows_of(write("moodle", dataclasses.replace(klass, settings={"moodle_identifier": "email"}))[0])
    assert by_email[0][0] == "Email address" and by_email[1][0] == "ann@example.edu"
    by_number = rows_of(write("moodle", dataclasses.replace(klass, settings={"moodle_identifier": "idnumber"}))[0])
    assert by_number[0][0] == "ID number" and [row[0] for row in by_number[1:]][:2] == ["ID-1", "ID-2"]
    named = rows_of(write("moodle", dataclasses.replace(klass, settings={"moodle_item": "Homework 1"}))[0])
    assert named[0][1:] == ["Homework 1 (Real)", "Homework 1 (Feedback)"]


def test_moodle_refuses_an_unknown_identifier(klass: ClassResults, write: Write) -> None:
    with pytest.raises(ClassOutputError, match="moodle_identifier must be one of username, idnumber, email"):
        write("moodle", dataclasses.replace(klass, settings={"moodle_identifier": "login"}))
    with pytest.raises(ClassOutputError, match="needs a roster with a email column"):
        write("moodle", dataclasses.replace(klass, roster=None, settings={"moodle_identifier": "email"}))


def test_moodle_warns_of_grades_above_its_maximum(klass: ClassResults, write: Write) -> None:
    # Points scaled so the best scores pass Moodle's default grade maximum of 100.
    big = tuple(dataclasses.replace(exercise, points=exercise.points * 2) for exercise in klass.exercises)
    records = tuple(dataclasses.replace(record, graded=dataclasses.replace(record.graded, items=tuple(
        dataclasses.replace(item, score=item.score * 2, max_score=item.max_score * 2) for item in record.graded.items)))
        if record.graded is not None else record for record in klass.records)
    _, notes = write("moodle", dataclasses.replace(klass, exercises=big, records=records))
    assert note(notes, "above 100")


# Blackboard ---------------------------------------------------------------------------------------

def test_blackboard_is_tab_delimited_with_username_and_the_grade_center_column(klass: ClassResults,
                                                                               write: Write) -> None:
    text, notes = write("blackboard", klass)
    lines = text.split("\r\n")
    assert lines[-1] == "" and "\n" not in "".join(lines)
    table = [line.split("\t") for line in lines[:-1]]
    assert table[0] == ["Last Name", "First Name", "Username", "Assignment 1 [Total Pts: 60 Score] |664617"]
    assert all(len(row) == 4 for row in table)
    assert '"' not in text  # tab-delimited files need no quote character, so none is written
    rows = {row[2]: row for row in table[1:]}
    assert rows["ann"] == ["Archer", "Ann", "ann", score(klass, "ann")]
    assert rows["cat"][:2] == ["Cat", "Zoë"]
    assert "eve" not in rows and "lee" not in rows
    assert rows["max"] == ["Moss", "Max", "max", ""]  # nothing handed in: a blank grade
    assert note(notes, "has no username").endswith(": eve")
    assert not any("blackboard_column_id" in text for text in notes)


def test_blackboard_without_a_column_id_makes_a_new_column_and_says_so(klass: ClassResults, write: Write) -> None:
    text, notes = write("blackboard", dataclasses.replace(klass, settings={"blackboard_column": "HW 1"}))
    assert text.split("\r\n")[0].split("\t")[3] == "HW 1"
    assert note(notes, "no blackboard_column_id is set")
    with pytest.raises(ClassOutputError, match="the number after '|'"):
        write("blackboard", dataclasses.replace(klass, settings={"blackboard_column_id": "_123_1"}))


def test_blackboard_cells_cannot_split_a_row(klass: ClassResults, write: Write) -> None:
    from cvgrader.io.roster import parse_roster

    roster = parse_roster('student,first_name,last_name,username\nann,"A\tB","C\r\nD ""E""",ann\n')
    text, _ = write("blackboard", dataclasses.replace(klass, roster=roster))
    assert text.split("\r\n")[1].split("\t") == ["C D  E ", "A B", "ann", score(klass, "ann")]


# Every export -------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["canvas", "moodle", "blackboard", "grades"])
def test_utf8_without_a_byte_order_mark(klass: ClassResults, write: Write, name: str) -> None:
    text, _ = write(name, klass)  # the fixture decodes strictly and refuses a byte-order mark
    assert ("Zoë" in text) == (name in ("canvas", "blackboard", "grades"))  # the names the file holds


def test_writing_to_a_named_file_and_to_standard_output(klass: ClassResults, tmp_path, capsys) -> None:
    from cvgrader.outputs.classwriters import CLASS_WRITERS

    target = tmp_path / "elsewhere.csv"
    CLASS_WRITERS["canvas"].write_to(klass, target)
    assert target.read_text(encoding="utf-8").startswith("Student,ID,")
    CLASS_WRITERS["canvas"].write_to(klass, "-")
    assert capsys.readouterr().out.startswith("Student,ID,")
    assert sorted(CLASS_WRITERS) == ["blackboard", "canvas", "class-report", "grades", "moodle"]
    assert [CLASS_WRITERS[name].filename for name in CLASS_WRITERS] == [
        "blackboard.tsv", "canvas.csv", "class-report.html", "grades.csv", "moodle.csv"]


@pytest.mark.parametrize(("students", "said"), [
    (["s1"], "left out 1 student who has no canvas_id in the roster: s1"),
    (["s1", "s2"], "left out 2 students who have no canvas_id in the roster: s1, s2"),
])
def test_a_note_about_students_left_out_agrees_with_how_many(students, said):
    from cvgrader.outputs.classwriters.lms import LeftOut

    left_out = LeftOut("canvas.csv")
    for student in students:
        left_out.add("have no canvas_id in the roster", student)
    assert left_out.notes() == (f"canvas.csv: {said}",)


@pytest.mark.parametrize("name", ["canvas", "moodle", "blackboard"])
def test_each_export_names_who_still_waits_for_a_person(klass: ClassResults, write: Write, name: str) -> None:
    _, notes = write(name, klass)
    waiting = [student for student, record in ((r.student, r) for r in klass.records)
               if record.graded is not None and record.graded.pending_max_score > 0]
    assert "ann" in waiting  # her 4d is free text nobody has graded
    said = note(notes, "waiting for a person")
    assert "counted as 0 in this file until reviewed" in said and "ann" in said


def test_an_excused_id_that_is_not_on_the_roster_is_named(klass: ClassResults, write: Write) -> None:
    typo = dataclasses.replace(klass, settings={**klass.settings, "canvas_assignment_id": "4321",
                                                 "excused": ["lee", "nobdy"]})
    _, notes = write("canvas", typo)
    assert note(notes, "the setting excused names").startswith("canvas.csv: the setting excused names nobdy, not on")


# A roster of ids alone (issue 18, item 15) ---------------------------------------------------------

@pytest.mark.parametrize("roster_text", [
    "student\nann\nben\nmax\n",                    # the case: only a student column
    "Student,Name\nann,Ann Archer\nben,Ben\nmax,Max Moss\n",  # names, but no LMS id
    "student,section,excused\nann,A,\nben,A,no\nmax,B,\n",    # sections and excusals, no LMS id
])
def test_a_roster_without_lms_ids_fills_every_export_with_the_ids(klass: ClassResults, write: Write,
                                                                   roster_text: str) -> None:
    from cvgrader.io.roster import parse_roster

    only_ids = dataclasses.replace(klass, roster=parse_roster(roster_text, where="roster.csv"))
    canvas, canvas_notes = write("canvas", only_ids)
    logins = {row[3]: row[5] for row in rows_of(canvas)[2:]}  # SIS Login ID -> the grade
    assert logins == {"ann": score(klass, "ann"), "ben": score(klass, "ben"), "max": ""}
    moodle, _ = write("moodle", only_ids)
    assert {row[0] for row in rows_of(moodle)[1:]} == {"ann", "ben", "max"}
    blackboard, _ = write("blackboard", only_ids)
    assert {line.split("\t")[2] for line in blackboard.splitlines()[1:]} >= {"ann", "ben"}
    assert "the roster has no LMS id columns, so each student's id is used as their LMS login" in " ".join(canvas_notes)
    assert not any("have no canvas_id" in text for text in canvas_notes)
