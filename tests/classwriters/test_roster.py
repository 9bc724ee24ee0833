"""The roster CSV: columns by name in any case, excusals, and each kind of unusable file refused with its line."""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.io.roster import RosterError, parse_roster, read_roster


def test_the_class_roster_reads_every_column(roster_text: str) -> None:
    roster = parse_roster(roster_text)
    assert len(roster) == 13
    ben = roster.get("ben")
    assert ben is not None
    assert (ben.name, ben.canvas_id, ben.sis_user_id, ben.sis_login_id, ben.section) == ("Ben, Jr.", "1002", "",
                                                                                         "@ben", "Lab A")
    assert (ben.username, ben.idnumber, ben.email, ben.excused) == ("ben", "ID-2", "ben@example.edu", ())
    assert roster.get("cat").display_name == "Zoë Cat"  # type: ignore[union-attr]
    assert [entry.student for entry in roster][:3] == ["ann", "ben", "cat"]  # the file's order


def test_excused_from_every_assignment_or_from_those_named() -> None:
    roster = parse_roster("student,excused\na,yes\nb,assignment-1; Quiz 2\nc,no\nd,\n")
    assert roster.get("a").is_excused("assignment-3", "Assignment 3")  # type: ignore[union-attr]
    assert roster.get("b").is_excused("assignment-1", "Assignment 1")  # type: ignore[union-attr]
    assert roster.get("b").is_excused("quiz-2", "quiz 2")  # type: ignore[union-attr]
    assert not roster.get("b").is_excused("assignment-2", "Assignment 2")  # type: ignore[union-attr]
    assert not roster.get("c").is_excused("assignment-1", "Assignment 1")  # type: ignore[union-attr]
    assert not roster.get("d").excused  # type: ignore[union-attr]


def test_display_name_falls_back_to_first_and_last_then_the_id() -> None:
    roster = parse_roster("student,first_name,last_name\na,Ann,Archer\nb,,\n")
    assert roster.get("a").display_name == "Ann Archer"  # type: ignore[union-attr]
    assert roster.get("b").display_name == "b"  # type: ignore[union-attr]


@pytest.mark.parametrize("text, message", [
    ("", "the roster is empty"),
    ("student,nmae\na,b\n", "roster:1: unknown column 'nmae'"),
    ("name\nAnn\n", "needs a 'student' column"),
    ("student,name,Name\na,b,c\n", "the column 'name' appears twice"),
    ("student,name\na,Ann\na,Ann again\n", "roster:3: the student 'a' is listed twice"),
    ("student,name\n,Ann\n", "roster:2: the student column is empty"),
    ("student,canvas_id\na,12x\n", "roster:2: canvas_id: expected Canvas's numeric user ID"),
    ("student\na,extra\n", "roster:2: 2 cells, but the header names 1 columns"),
    ("student\n" + "x" * 501 + "\n", "roster:2: student: longer than 500 characters"),
])
def test_unusable_rosters_are_refused_with_their_line(text: str, message: str) -> None:
    with pytest.raises(RosterError, match=message.replace("(", r"\(")):
        parse_roster(text)


def test_blank_rows_are_skipped() -> None:
    assert [entry.student for entry in parse_roster("student\na\n\n,\nb\n")] == ["a", "b"]


def test_read_roster_names_the_file_and_takes_excels_byte_order_mark(tmp_path: Path) -> None:
    path = tmp_path / "roster.csv"
    path.write_bytes("\ufeffstudent,name\nzoe,Zoë\n".encode())
    assert read_roster(path).get("zoe").name == "Zoë"  # type: ignore[union-attr]
    path.write_bytes("student,name\nzoe,Zo\xeb\n".encode("latin-1"))
    with pytest.raises(RosterError, match="roster.csv: the roster is not UTF-8 text"):
        read_roster(path)
    with pytest.raises(RosterError, match="cannot read the roster"):
        read_roster(tmp_path / "missing.csv")


def test_columns_may_be_named_as_canvas_writes_them() -> None:
    roster = parse_roster("Student,Canvas ID,SIS User ID,SIS Login ID,Section\nann,1001,S1,ann.a,Lab A\n")
    ann = roster.get("ann")
    assert ann is not None and (ann.canvas_id, ann.sis_user_id, ann.sis_login_id) == ("1001", "S1", "ann.a")


def test_a_roster_of_bare_ids_names_each_student_by_their_login() -> None:
    from cvgrader.io.roster import roster_of_ids

    roster = roster_of_ids(["ann", "ben", "ann"])
    assert [entry.student for entry in roster] == ["ann", "ben"]
    assert (roster.get("ben").username, roster.get("ben").sis_login_id, roster.get("ben").canvas_id) == \
        ("ben", "ben", "")  # type: ignore[union-attr]


def test_the_course_config_takes_lms_settings_and_a_roster_csv(tmp_path: Path) -> None:
    from cvgrader.io.course import LmsSettings, load_course

    (tmp_path / "roster.csv").write_text("student,canvas_id\nann,1001\nben,1002\n")
    config = tmp_path / "cvgrade.toml"
    config.write_text('[class]\nroster_file = "roster.csv"\n[lms]\ncanvas_assignment_id = 4321\n'
                      'title = "Homework 1"\nmoodle_identifier = "email"\nexcused = ["ben"]\n')
    course = load_course(config)
    assert course.roster == ("ann", "ben") and course.roster_csv == tmp_path / "roster.csv"
    assert course.lms == LmsSettings(title="Homework 1", canvas_assignment_id="4321", moodle_identifier="email",
                                     excused=("ben",))
    # A command line's settings win where given; an empty one drops the value beneath it.
    mine = LmsSettings(canvas_assignment_id="999", title="", excused=())
    assert mine.over(course.lms) == LmsSettings(canvas_assignment_id="999", moodle_identifier="email")
    assert mine.given() == {"canvas_assignment_id": "999", "title": "", "excused": []}


@pytest.mark.parametrize("section, message", [
    ('[lms]\nmoodle_identifier = "login"\n', "lms.moodle_identifier: expected one of username, idnumber, email"),
    ("[lms]\ncanvas_assignment_id = true\n", "lms.canvas_assignment_id: expected text"),
    ('[lms]\nexcused = "ben"\n', "lms.excused: expected a list of student ids"),
    ('[lms]\ncanvas_id = "1"\n', "lms.canvas_id: unknown key"),
    ('[class]\nroster_file = "roster.csv"\n', "class.roster_file: .*roster.csv:1: unknown column 'who'"),
])
def test_unusable_lms_settings_are_refused_at_load(tmp_path: Path, section: str, message: str) -> None:
    from cvgrader.io.course import CourseConfigError, load_course

    (tmp_path / "roster.csv").write_text("who\nann\n")
    config = tmp_path / "cvgrade.toml"
    config.write_text(section)
    with pytest.raises(CourseConfigError, match=message):
        load_course(config)


def test_an_excusal_names_an_assignment_in_any_case_and_spacing() -> None:
    roster = parse_roster("student,excused\nlee,assignment-1; Quiz_2\n")
    lee = roster.get("lee")
    assert lee is not None
    assert lee.is_excused("ex1", "Assignment 1")  # the folder renamed, the title as the roster wrote it
    assert lee.is_excused("quiz2", "Quiz 2")
    assert not lee.is_excused("assignment-11", "Assignment 11")
