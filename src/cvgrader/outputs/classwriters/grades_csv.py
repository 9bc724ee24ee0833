"""grades.csv, the class list: a row per student (every roster student, and everyone who handed in), a column per exercise, the total, the percentage and whether it was graded."""

from __future__ import annotations

import csv
from typing import TextIO

from cvgrader.grading.class_results import ClassResults, GradingStatus
from cvgrader.core.results import Status
from cvgrader.outputs.classwriters.base import ClassOutputOptions, Notes, class_writer, number_cell, text_cell
from cvgrader.outputs.classwriters.lms import is_excused

PENDING = (Status.MANUAL, Status.UNDECIDED, Status.ERROR)  # their points wait for a person


def header(results: ClassResults) -> list[str]:
    """The column names of grades.csv for this assignment."""
    return ["student", "name", *(text_cell(exercise.id) for exercise in results.exercises), "total", "percent", "grading_status",
            "late_days", "late_penalty", "waiting_for_a_person", "excused", "reason"]


NO_SUBMISSION = "no submission"


@class_writer("grades", "grades.csv")
def write_grades(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """Every student's points per exercise and in total (after any late penalty), comma-separated, UTF-8: the
    roster's students who handed nothing in too, with blank scores, and the excused marked."""
    rows = csv.writer(out, lineterminator="\r\n")
    rows.writerow(header(results))
    maximum = results.max_score
    records = {record.student: record for record in results.records}
    everyone = sorted({*records, *(entry.student for entry in results.roster or ())})
    for student in everyone:
        record = records.get(student)
        entry = results.roster.get(student) if results.roster is not None else None
        name = text_cell(entry.display_name if entry is not None else "")
        excused = "excused" if is_excused(results, student) else ""
        if record is None:
            rows.writerow([text_cell(student), name, *([""] * len(results.exercises)), "", "", NO_SUBMISSION, "", "",
                           "", excused, ""])
            continue
        late = [str(record.late_days), number_cell(record.penalty)]
        if record.graded is None or record.status is not GradingStatus.GRADED:
            rows.writerow([text_cell(record.student), name, *([""] * len(results.exercises)), "", "",
                           record.status.value, *late, "", excused, text_cell(record.reason or "")])
            continue
        items = {item.exercise.id: item for item in record.graded.items}
        cells = [number_cell(items[exercise.id].score) if exercise.id in items else ""
                 for exercise in results.exercises]
        pending = "; ".join(f"{item.exercise.id} ({item.status.value})" for item in record.graded.items
                            if item.status in PENDING)
        percent = number_cell(100 * record.score / maximum, 2) if maximum else ""
        rows.writerow([text_cell(record.student), name, *cells, number_cell(record.score), percent,
                       record.status.value, *late, text_cell(pending), excused, text_cell(record.reason or "")])
    return ()
