"""grades.csv: its exact header, a row per submission, totals after late penalties, and no formula from student text."""

from __future__ import annotations

import csv
import dataclasses
import io
from collections.abc import Callable

from cvgrader.grading.class_results import ClassResults, GradingStatus
from cvgrader.outputs.classwriters.base import text_cell

Write = Callable[..., tuple[str, tuple[str, ...]]]


def rows_of(text: str) -> list[list[str]]:
    return list(csv.reader(io.StringIO(text, newline="")))


def test_header_and_one_row_per_submission(klass: ClassResults, write: Write) -> None:
    text, notes = write("grades", klass)
    assert notes == ()
    rows = rows_of(text)
    ids = [exercise.id for exercise in klass.exercises]
    assert rows[0] == ["student", "name", *ids, "total", "percent", "grading_status", "late_days", "late_penalty",
                       "waiting_for_a_person", "excused", "reason"]
    assert ids[:3] == ["1a", "1b", "1c"] and len(ids) == 37
    # Every submission, and the roster's students who handed nothing in (lee, max).
    assert len(rows) == 1 + len({record.student for record in klass.records} | {e.student for e in klass.roster})
    assert len(rows) == 1 + len(klass.records) + 2
    assert all(len(row) == len(rows[0]) for row in rows)
    assert text.endswith("\r\n") and text.count("\n") == text.count("\r\n") == len(rows)


def test_each_graded_row_holds_the_item_scores_and_the_total(klass: ClassResults, write: Write) -> None:
    table = rows_of(write("grades", klass)[0])
    header, rows = table[0], {row[0]: row for row in table[1:]}
    column = {name: index for index, name in enumerate(header)}
    for record in klass.records:
        if record.status is not GradingStatus.GRADED:
            continue
        row = rows[text_cell(record.student)]
        assert record.graded is not None
        for item in record.graded.items:
            assert float(row[column[item.exercise.id]]) == round(item.score, 4)
        assert float(row[column["total"]]) == round(record.score, 4)
        assert float(row[column["percent"]]) == round(100 * record.score / 60, 2)
        assert row[column["grading_status"]] == "graded"
    ann = rows["ann"]
    assert ann[column["total"]] == "59" and ann[column["percent"]] == "98.33"
    assert ann[column["waiting_for_a_person"]] == "4d (manual)"
    assert rows["gus"][column["waiting_for_a_person"]] == "2a (error); 4d (manual)"
    fay = rows["fay"]
    sum_of_items = sum(float(fay[column[exercise.id]]) for exercise in klass.exercises)
    assert float(fay[column["total"]]) == round(sum_of_items * 0.9, 4)  # the late penalty
    assert (fay[column["late_days"]], fay[column["late_penalty"]]) == ("2", "0.1")


def test_ungraded_rows_say_why_and_hold_no_scores(klass: ClassResults, write: Write) -> None:
    rows = {row[0]: row for row in rows_of(write("grades", klass)[0])[1:]}
    hal, ivy = rows["hal"], rows["ivy"]
    assert hal[1] == "Hal Hill"  # the roster's name
    assert hal[2:41] == [""] * 39  # 37 exercises, total and percent
    assert hal[41] == "unreadable file" and hal[-1] == "line 3: <b>expected a mapping</b>"
    assert ivy[41] == "error" and ivy[-1] == "ValueError: <script>bad</script>"


def test_student_text_never_starts_a_formula(klass: ClassResults, write: Write, payloads: dict[str, str]) -> None:
    rows = rows_of(write("grades", klass)[0])
    students = [row[0] for row in rows[1:]]
    assert "'" + payloads["formula"] in students and payloads["formula"] not in students
    assert payloads["id"] in students  # markup is harmless in a CSV: kept as written
    for row in rows:
        assert not any(cell.startswith(("=", "+", "-", "@")) for cell in row), row


def test_an_empty_class_has_only_the_header(klass: ClassResults, write: Write) -> None:
    text, _ = write("grades", dataclasses.replace(klass, records=(), roster=None))
    assert rows_of(text) == [rows_of(write("grades", klass)[0])[0]]


def test_every_roster_student_has_a_row_blank_for_non_submitters_excused_marked_named_by_the_roster(
        klass: ClassResults, write: Write) -> None:
    table = rows_of(write("grades", klass)[0])
    column = {name: index for index, name in enumerate(table[0])}
    rows = {row[0]: row for row in table[1:]}
    lee, max_, ann, jon = rows["lee"], rows["max"], rows["ann"], rows["jon"]
    # lee (excused on the roster) and max handed nothing in: a row each, no score, the roster's name.
    assert (lee[column["name"]], lee[column["grading_status"]], lee[column["excused"]]) == \
        ("Lee Lane", "no submission", "excused")
    assert (max_[column["name"]], max_[column["grading_status"]], max_[column["excused"]]) == \
        ("Max Moss", "no submission", "")
    assert all(max_[column[e.id]] == "" for e in klass.exercises) and max_[column["total"]] == ""
    assert (ann[column["name"]], ann[column["total"]]) == ("Ann Archer", "59")
    assert jon[column["name"]] == ""  # not on the roster: no name to take, still a row
    # Excused by the setting, with a submission: the scores stay, the mark is there.
    excused = dataclasses.replace(klass, settings={**klass.settings, "excused": ("ann",)})
    again = {row[0]: row for row in rows_of(write("grades", excused)[0])[1:]}
    assert again["ann"][column["excused"]] == "excused" and again["ann"][column["total"]] == "59"
