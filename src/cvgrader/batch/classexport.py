"""A class's counted attempts as ClassResults, read back from the gradebook, and the class-level files written from them."""

from __future__ import annotations

import csv
import importlib
import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from ..classresults import ClassResults, GradingStatus, SubmissionRecord
from ..formatting import points
from ..model import Exercise
from ..results import GradedSubmission, ItemResult, PartResult, Shown, Status, Verdict
from ..writers import atomic_text
from .gradebook import Attempt, Gradebook


def class_results(book: Gradebook, bank: Sequence[Exercise], *, policy: str, assignment: str,
                  settings: dict[str, object] | None = None) -> ClassResults:
    """Each student's counted attempt under `policy`, sorted by student id. Graded submissions are
    rebuilt from the stored rows, not regraded: statuses, scores, feedback, diagnoses and raw answers
    are there, and each answer as read as text (part.answer.text; its latex is that text too);
    the expected answers are not (part.expected is None)."""
    specs = {exercise.id: exercise for exercise in bank}
    counted = book.counted(policy)
    numbers = _attempt_numbers(book)
    wanted = {attempt.id for attempt in counted.values()}
    items, parts = book.rows_by_attempt("items", wanted), book.rows_by_attempt("parts", wanted)
    records = []
    for student in sorted(counted):
        attempt = counted[student]
        graded = stored_submission(book, attempt, specs, assignment, items.get(attempt.id, []),
                                   parts.get(attempt.id, [])) if attempt.status == "graded" else None
        records.append(SubmissionRecord(
            student=student, status=GradingStatus(attempt.status), graded=graded, source=attempt.source,
            reason=attempt.reason, submitted=attempt.submitted, late_days=attempt.late_days, penalty=attempt.penalty,
            attempt=numbers[attempt.id], id_warning=attempt.id_warning))
    return ClassResults(assignment, title(assignment), tuple(bank), tuple(records), dict(settings or {}))


def title(assignment: str) -> str:
    """An assignment's folder name as people say it: assignment-1 → Assignment 1."""
    return assignment.replace("-", " ").replace("_", " ").strip().capitalize() or assignment


def _as_stored(text: str) -> tuple[str, str]:
    return text, text


def _attempt_numbers(book: Gradebook) -> dict[int, int]:
    numbers: dict[int, int] = {}
    seen: dict[str, int] = {}
    for attempt_id, student in book.db.execute("SELECT id, student FROM attempts ORDER BY student, submitted, id"):
        seen[student] = seen.get(student, 0) + 1
        numbers[attempt_id] = seen[student]
    return numbers


def stored_submission(book: Gradebook, attempt: Attempt, specs: dict[str, Exercise], assignment: str,
                      item_rows: Sequence[Any] | None = None, part_rows: Sequence[Any] | None = None) -> GradedSubmission:
    """An attempt's graded submission as the gradebook holds it (see class_results); its rows are
    read unless given."""
    parts_of: dict[str, list[PartResult]] = {}
    for row in part_rows if part_rows is not None else book.parts(attempt.id):
        exercise = specs.get(row["exercise"])
        if exercise is None:
            continue  # an exercise since removed from the assignment
        name = row["part"] or None
        settings = exercise.answer_settings().get(name)
        if settings is None:
            continue
        credit = row["score"] / row["max_score"] if row["max_score"] else 0.0
        shown = None if row["answer"] is None else Shown(row["answer"], _as_stored)
        parts_of.setdefault(row["exercise"], []).append(PartResult(
            name, settings, json.loads(row["raw"]), shown, None,
            Verdict(Status(row["status"]), credit, row["feedback"], row["diagnosis"]), row["score"], row["max_score"]))
    items = []
    for row in item_rows if item_rows is not None else book.items(attempt.id):
        exercise = specs.get(row["exercise"])
        if exercise is None:
            continue
        items.append(ItemResult(exercise, Status(row["status"]), row["score"], row["max_score"], row["feedback"],
                                row["diagnosis"], tuple(parts_of.get(row["exercise"], ())),
                                tuple(json.loads(row["matches"])), row["error"]))
    return GradedSubmission(attempt.drawn_for, assignment, tuple(items), attempt.warnings)


def class_files(out: Path) -> list[Path]:
    """The class-level files a run writes into `out` (see write_class_outputs)."""
    try:
        module = importlib.import_module("cvgrader.classwriters")
    except ImportError:
        return [out / GRADES_FILE]
    return [out / module.CLASS_WRITERS[name].filename for name in module.CLASS_WRITERS]


def write_class_outputs(results: ClassResults, out: Path, *, templates: Path | None = None) -> tuple[list[Path], list[str]]:
    """Every class-level file in `out`: each writer of cvgrader.classwriters' registry (grades.csv,
    the LMS exports, the class report) where that package is installed, else grades.csv alone,
    written here. Returns the files written and the writers' notes for the instructor (students
    left out of an export, and why). Raises OutputError for a destination behind a link."""
    try:
        module = importlib.import_module("cvgrader.classwriters")
    except ImportError:
        return [write_grades_csv(results, out)], []
    options = module.ClassOutputOptions(templates=templates)
    written, notes = [], []
    for name in module.CLASS_WRITERS:
        entry = module.CLASS_WRITERS[name]
        notes += list(entry.write_to(results, out, options) or ())
        written.append(out / entry.filename)
    return written, notes


GRADES_FILE = "grades.csv"


def write_grades_csv(results: ClassResults, out: Path) -> Path:
    """OUT/grades.csv: a row per student, a column per exercise, the total, percent and grading status."""
    buffer = io.StringIO()
    table = csv.writer(buffer, lineterminator="\n")
    ids = [exercise.id for exercise in results.exercises]
    table.writerow(["student", *ids, "total", "max", "percent", "late_days", "penalty", "grading_status", "reason"])
    for record in results.records:
        scores = {item.exercise.id: item.score for item in record.graded.items} if record.graded else {}
        percent = 100 * record.score / results.max_score if results.max_score else 0.0
        table.writerow([record.student, *(points(scores[i]) if i in scores else "" for i in ids), points(record.score),
                        points(results.max_score), f"{percent:.1f}", record.late_days, f"{record.penalty:g}",
                        record.status.value, record.reason or ""])
    return write_if_changed(out / GRADES_FILE, buffer.getvalue())


def write_if_changed(path: Path, text: str) -> Path:
    """Write `text` to `path` atomically, unless it holds exactly that already: a second run on
    unchanged inputs changes nothing, not even a file's time."""
    try:
        if path.read_text(encoding="utf-8") == text and not path.is_symlink():
            return path
    except (OSError, UnicodeDecodeError):
        pass
    with atomic_text(path) as stream:
        stream.write(text)
    return path
