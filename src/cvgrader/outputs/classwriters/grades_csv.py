"""grades.csv: a row per student, a column per exercise, the total, the percentage and whether it was graded."""

from __future__ import annotations

import csv
from typing import TextIO

from cvgrader.grading.class_results import ClassResults, GradingStatus
from cvgrader.core.results import Status
from cvgrader.outputs.classwriters.base import ClassOutputOptions, Notes, class_writer, number_cell, text_cell

PENDING = (Status.MANUAL, Status.UNDECIDED, Status.ERROR)  # their points wait for a person


def header(results: ClassResults) -> list[str]:
    """The column names of grades.csv for this assignment."""
    return ["student", *(text_cell(exercise.id) for exercise in results.exercises), "total", "percent",
            "grading_status", "late_days", "late_penalty", "waiting_for_a_person", "reason"]


@class_writer("grades", "grades.csv")
def write_grades(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """Every student's points per exercise and in total (after any late penalty), comma-separated, UTF-8."""
    rows = csv.writer(out, lineterminator="\r\n")
    rows.writerow(header(results))
    maximum = results.max_score
    for record in results.records:
        late = [str(record.late_days), number_cell(record.penalty)]
        if record.graded is None or record.status is not GradingStatus.GRADED:
            rows.writerow([text_cell(record.student), *([""] * len(results.exercises)), "", "",
                           record.status.value, *late, "", text_cell(record.reason or "")])
            continue
        items = {item.exercise.id: item for item in record.graded.items}
        cells = [number_cell(items[exercise.id].score) if exercise.id in items else ""
                 for exercise in results.exercises]
        pending = "; ".join(f"{item.exercise.id} ({item.status.value})" for item in record.graded.items
                            if item.status in PENDING)
        percent = number_cell(100 * record.score / maximum, 2) if maximum else ""
        rows.writerow([text_cell(record.student), *cells, number_cell(record.score), percent, record.status.value,
                       *late, text_cell(pending), text_cell(record.reason or "")])
    return ()
