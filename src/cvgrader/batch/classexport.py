"""A class's counted attempts as ClassResults, read back from the gradebook, and the class-level files written from them."""

from __future__ import annotations

import csv
import dataclasses
import importlib
import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any
from cvgrader.io.paths import assignment_title
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord
from cvgrader.core.formatting import points
from cvgrader.core.model import Exercise
from cvgrader.core.results import GradedSubmission, ItemResult, PartResult, Shown, Status, Verdict
from cvgrader.io.roster import Roster
from cvgrader.core.safetext import text_cell
from cvgrader.outputs.writers import atomic_text
from cvgrader.batch.gradebook import Attempt, Gradebook


def class_results(book: Gradebook, bank: Sequence[Exercise], *, policy: str, assignment: str,
                  settings: dict[str, object] | None = None, roster: Roster | None = None,
                  title: str | None = None) -> ClassResults:
    """Each student's counted attempt under `policy`, sorted by student id. Graded submissions are
    rebuilt from the stored rows (students who wrote the same share the same objects), not regraded: statuses, scores, feedback, diagnoses and raw answers
    are there, and each answer as read as text (part.answer.text; its latex is that text too);
    the expected answers are not (part.expected is None). `settings` and `roster` are the exports'
    (ClassResults.settings and .roster); `title` names the assignment (default: from `assignment`)."""
    counted = book.counted(policy)
    numbers = _attempt_numbers(book)
    graded = _Rebuilt(book, bank, assignment).submissions({attempt.id: attempt for attempt in counted.values()
                                                            if attempt.status == "graded"})
    records = []
    for student in sorted(counted):
        attempt = counted[student]
        records.append(SubmissionRecord(
            student=student, status=GradingStatus(attempt.status), graded=graded.get(attempt.id), source=attempt.source,
            reason=attempt.reason, submitted=attempt.submitted, late_days=attempt.late_days, penalty=attempt.penalty,
            attempt=numbers[attempt.id], id_warning=attempt.id_warning))
    return ClassResults(assignment, title or default_title(assignment), tuple(bank), tuple(records),
                        dict(settings or {}), roster)


def default_title(assignment: str) -> str:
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


class _Rebuilt:
    """Graded submissions rebuilt from the gradebook's rows, read a table at a time (not a query per
    student), each distinct part and item made once: most of a class shares its answers, so a class
    of ten thousand fits in memory."""

    def __init__(self, book: Gradebook, bank: Sequence[Exercise], assignment: str):
        self.book, self.assignment = book, assignment
        self.specs = {exercise.id: exercise for exercise in bank}
        self._parts: dict[tuple[Any, ...], PartResult] = {}
        self._items: dict[tuple[Any, ...], ItemResult] = {}

    def submissions(self, attempts: dict[int, Attempt]) -> dict[int, GradedSubmission]:
        parts: dict[int, dict[str, list[PartResult]]] = {}
        for row in self.book.db.execute("SELECT attempt, exercise, part, raw, answer, status, score, max_score, "
                                        "feedback, diagnosis FROM parts ORDER BY attempt, rowid"):
            if row[0] in attempts:
                part = self._part(row[1:])
                if part is not None:
                    parts.setdefault(row[0], {}).setdefault(row[1], []).append(part)
        items: dict[int, list[ItemResult]] = {}
        for row in self.book.db.execute("SELECT attempt, exercise, status, score, max_score, feedback, diagnosis, "
                                        "matches, error FROM items ORDER BY attempt, position"):
            if row[0] in attempts and row[1] in self.specs:
                mine = tuple(parts.get(row[0], {}).get(row[1], ()))
                items.setdefault(row[0], []).append(self._item(row[1:], mine))
        return {attempt_id: GradedSubmission(attempt.drawn_for, self.assignment, tuple(items.get(attempt_id, ())),
                                             attempt.warnings, title=assignment_title(self.assignment))
                for attempt_id, attempt in attempts.items()}

    def _part(self, row: tuple[Any, ...]) -> PartResult | None:
        found = self._parts.get(row)
        if found is None:
            exercise_id, name, raw, answer, status, score, max_score, feedback, diagnosis = row
            exercise = self.specs.get(exercise_id)
            settings = exercise.answer_settings().get(name or None) if exercise is not None else None
            if settings is None:
                return None  # an exercise (or part) since removed from the assignment
            credit = score / max_score if max_score else 0.0
            shown = None if answer is None else Shown(answer, _as_stored)
            found = self._parts[row] = PartResult(name or None, settings, json.loads(raw), shown, None,
                                                  Verdict(Status(status), credit, feedback, diagnosis), score, max_score)
        return found

    def _item(self, row: tuple[Any, ...], parts: tuple[PartResult, ...]) -> ItemResult:
        key = (*row, tuple(id(part) for part in parts))  # parts are made once each: their ids name them
        found = self._items.get(key)
        if found is None:
            exercise_id, status, score, max_score, feedback, diagnosis, matches, error = row
            found = self._items[key] = ItemResult(self.specs[exercise_id], Status(status), score, max_score, feedback,
                                                  diagnosis, parts, tuple(json.loads(matches)), error)
        return found


def class_files(out: Path) -> list[Path]:
    """The class-level files a run writes into `out` (see write_class_outputs)."""
    try:
        module = importlib.import_module("cvgrader.outputs.classwriters")
    except ImportError:
        return [out / GRADES_FILE]
    return [out / module.CLASS_WRITERS[name].filename for name in module.CLASS_WRITERS]


def write_class_outputs(results: ClassResults, out: Path, *, templates: Path | None = None) -> tuple[list[Path], list[str]]:
    """Every class-level file in `out`: each writer of cvgrader.outputs.classwriters' registry (grades.csv,
    the LMS exports, the class report) where that package is installed, else grades.csv alone,
    written here. Returns the files written and the notes for the instructor (students left out
    of an export, and why; a file a writer could not make with these settings, the others being
    written all the same). Raises OutputError for a destination behind a link."""
    try:
        module = importlib.import_module("cvgrader.outputs.classwriters")
    except ImportError:
        return [write_grades_csv(results, out)], []
    options = module.ClassOutputOptions(templates=templates)
    written, notes = [], []
    for name in module.CLASS_WRITERS:
        entry = module.CLASS_WRITERS[name]
        try:
            notes += list(entry.write_to(results, out, options) or ())
        except module.ClassOutputError as error:
            notes.append(f"{entry.filename} was not written: {error}")
            continue
        written.append(out / entry.filename)
    return written, notes


def check_class_outputs(results: ClassResults) -> None:
    """Make every class-level file of a class with no submissions, and keep none: a setting a writer cannot
    use (a Canvas id that is not a number, say) is refused before a class is graded, not after.

    Raises ClassOutputError naming the file and the setting.
    """
    try:
        module = importlib.import_module("cvgrader.outputs.classwriters")
    except ImportError:
        return
    empty = dataclasses.replace(results, records=())
    options = module.ClassOutputOptions()
    for name in module.CLASS_WRITERS:
        entry = module.CLASS_WRITERS[name]
        try:
            entry.write(empty, io.StringIO(), options)
        except module.ClassOutputError as error:
            raise module.ClassOutputError(f"{entry.filename}: {error}") from None


def class_output_notes(results: ClassResults, *, templates: Path | None = None) -> list[str]:
    """The notes write_class_outputs would give (students left out of an export, and why), with
    nothing written: a rerun that changes no file still tells the instructor before an upload."""
    try:
        module = importlib.import_module("cvgrader.outputs.classwriters")
    except ImportError:
        return []
    options = module.ClassOutputOptions(templates=templates)
    notes: list[str] = []
    for name in module.CLASS_WRITERS:
        notes += list(module.CLASS_WRITERS[name].write(results, io.StringIO(), options) or ())
    return notes


GRADES_FILE = "grades.csv"


def write_grades_csv(results: ClassResults, out: Path) -> Path:
    """OUT/grades.csv: a row per student, a column per exercise, the total, percent and grading status."""
    buffer = io.StringIO()
    table = csv.writer(buffer, lineterminator="\n")
    ids = [exercise.id for exercise in results.exercises]
    table.writerow(["student", *map(text_cell, ids), "total", "max", "percent", "late_days", "penalty", "grading_status", "reason"])
    for record in results.records:
        scores = {item.exercise.id: item.score for item in record.graded.items} if record.graded else {}
        percent = 100 * record.score / results.max_score if results.max_score else 0.0
        table.writerow([text_cell(record.student), *(points(scores[i]) if i in scores else "" for i in ids),
                        points(record.score), points(results.max_score), f"{percent:.1f}", record.late_days,
                        f"{record.penalty:g}", record.status.value, text_cell(record.reason or "")])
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
