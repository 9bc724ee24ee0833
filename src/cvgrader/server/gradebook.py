"""The server's checks into the batch gradebook: each student's counted answers become one answers file,
graded by the batch run (`cvgrade grade`), so exports, the class report, regrade and review work on it.

A student whose counted answers have not changed adds nothing: the gradebook keys an attempt by
the file's hash. The policy is "last": the newest file holds every item's counted check.
"""

from __future__ import annotations

import os
import tempfile
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from cvgrader import api
from cvgrader.batch.discovery import safe_id
from cvgrader.server.grader import ServedCourse
from cvgrader.server.groups import apply_group_grades
from cvgrader.server.settings import ServerSettings
from cvgrader.server.store import Store, counted_check
from cvgrader.server.typed import raw_item

if TYPE_CHECKING:
    from cvgrader.batch import BatchSummary

ANSWERS_FOLDER = "server-answers"  # inside the gradebook's folder: one <student>.yaml each
GRADEBOOK_FILE = "gradebook.sqlite"


def gradebook_folder(settings: ServerSettings, assignment: str) -> Path:
    """Where an assignment's gradebook and class files go: beside a SQLite database, else the working folder."""
    base = Path(settings.db).parent if "://" not in settings.db else Path.cwd()
    return base / f"gradebook-{assignment}"


def counted_answers(store: Store, bank: ServedCourse, assignment: str) -> dict[str, dict[str, Any]]:
    """Each student's answers file content: every item's counted answers, and when the last of them was checked."""
    chosen = bank.assignments[assignment]
    policy = bank.course.attempts.counts
    by_student: dict[str, dict[str, list[Any]]] = {}
    for check in store.checks(None, assignment):
        by_student.setdefault(check.student, {}).setdefault(check.exercise, []).append(check)
    files = {}
    for student, items in sorted(by_student.items()):
        answers: dict[str, Any] = {}
        latest = ""
        for exercise in chosen.exercises:
            counted = counted_check(items.get(exercise.id, []), policy)
            if counted is None:
                continue
            raw = raw_item(counted.answers, list(exercise.answer_settings()))
            if raw is not None:
                answers[exercise.id] = raw
            latest = max(latest, counted.checked_at)
        files[student] = {"student": student, "assignment": assignment, "submitted": latest, "answers": answers}
    return files


def write_gradebook(*, store: Store, bank: ServedCourse, settings: ServerSettings, assignment: str,
                    out: Path | None = None) -> BatchSummary:
    """Write (or bring up to date) the assignment's batch gradebook, reports and class files; returns the
    run's summary. Raises what api.grade raises (GradebookBusy while another run holds it)."""
    out = out if out is not None else gradebook_folder(settings, assignment)
    folder = out / ANSWERS_FOLDER
    folder.mkdir(parents=True, exist_ok=True)
    for student, content in counted_answers(store, bank, assignment).items():
        _write_if_changed(folder / f"{safe_id(student)}.yaml", content)
    roster = settings.roster if settings.roster is not None and settings.roster.suffix.casefold() == ".csv" else None
    summary = api.grade(submissions=[folder], out=out, db=out / GRADEBOOK_FILE, policy="last",
                        exercises=bank.assignments[assignment].folder, config=settings.config, roster=roster,
                        templates=settings.templates, ids="file")  # the server's own files: their student: is true
    # A person's grades of answer groups reach the members' newest attempts too.
    apply_group_grades(store=store, bank=bank, assignment=assignment, db=out / GRADEBOOK_FILE, out=out)
    return summary


def _write_if_changed(path: Path, content: dict[str, Any]) -> None:
    content = {**content, "submitted": datetime.fromisoformat(content["submitted"]).isoformat()}
    text = yaml.safe_dump(content, sort_keys=False, allow_unicode=True)
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return  # unchanged: its modification time, and the gradebook, stay as they are
    handle = tempfile.NamedTemporaryFile("w", encoding="utf-8", dir=path.parent, delete=False, suffix=".tmp")
    with handle:
        handle.write(text)
    os.replace(handle.name, path)
