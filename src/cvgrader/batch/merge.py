"""Combining the gradebooks of shards (`cvgrade grade --shard i/N`) into one, with its reports, copy checks and class files."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from cvgrader.io.course import LmsSettings
from cvgrader.io.paths import display_path
from cvgrader.batch.classexport import check_class_outputs, write_if_changed
from cvgrader.batch.gradebook import Gradebook, GradebookError
from cvgrader.batch.grader import GRADED
from cvgrader.batch.runner import (REPORT, RESULTS, BatchSummary, _grader_for, check_copies, refresh, student_folder,
                     summarise)
from cvgrader.batch.settings import Options, class_export, memory, settings_for

GRADEBOOK = "gradebook.sqlite"
_COPIED_META = ("assignment", "exercises", "config", "spec_hash", "policy", "roster", "lms")


def merge(*, shards: Sequence[Path], out: Path, db: Path | None = None, exercises: Path | None = None,
          config: Path | None = None, templates: Path | None = None, roster: Path | None = None,
          lms: LmsSettings | None = None) -> BatchSummary:
    """Add every shard's attempts (each once, keyed by name and file hash) to the gradebook in `out`,
    copy the counted attempts' reports, check copies across the whole class and write the class
    files, with the exercises, roster and exports' settings given, else those the gradebook (or
    the shards') remember. Running it again adds nothing twice. Raises GradebookError for a shard
    without a gradebook or of another assignment, GradebookBusy, OutputError, RosterError,
    ClassOutputError."""
    out.mkdir(parents=True, exist_ok=True)
    db = db if db is not None else out / GRADEBOOK
    notes: list[str] = []
    sources: dict[tuple[str, str], Path] = {}  # (name, hash) -> the shard folder that graded it
    with Gradebook.open(db) as book:
        for shard in shards:
            path = shard / GRADEBOOK
            if path.resolve() == db.resolve():
                continue
            with Gradebook.open(path, write=False, create=False) as part:
                _check_same_assignment(book, part, shard, notes)
                sources.update({key: shard for key in part.known()})
                _copy_attempts(book, part)
        chosen = settings_for(memory(book), Options(exercises, config, templates, roster, lms or LmsSettings()))
        notes += chosen.notes
        grader = _grader_for(chosen.setup)
        export = class_export(grader, chosen.lms)
        check_class_outputs(export.results(grader, ()))
        book.set_meta(**chosen.to_remember())
        policy = book.meta("policy") or "best"
        check_copies(book, grader, policy)
        for student, attempt in book.counted(policy).items():
            if attempt.status != GRADED:
                continue
            shard = sources.get((attempt.name, attempt.file_hash))
            if shard is None or not _copy_reports(shard, out, student):
                refresh(book, grader, attempt, out)
        summary = summarise(book, grader, out, db, policy, len(book.attempts()), 0, notes, export=export)
    return summary


def _check_same_assignment(book: Gradebook, part: Gradebook, shard: Path, notes: list[str]) -> None:
    mine, theirs = book.meta("assignment"), part.meta("assignment")
    if mine is not None and theirs is not None and mine != theirs:
        raise GradebookError(f"{display_path(shard)} graded {theirs}, not {mine}: merge shards of one assignment")
    if mine is not None and book.meta("spec_hash") != part.meta("spec_hash"):
        notes.append(f"{display_path(shard)} was graded with other versions of the exercises; run cvgrade regrade "
                     "on the merged gradebook")
    book.set_meta(**{key: value for key in _COPIED_META if (value := part.meta(key)) is not None
                     and book.meta(key) is None})


def _copy_attempts(book: Gradebook, part: Gradebook) -> None:
    known = book.known()
    source = part.db
    for row in source.execute("SELECT * FROM attempts ORDER BY id").fetchall():
        columns = [column[0] for column in source.execute("SELECT * FROM attempts LIMIT 0").description]
        values = dict(zip(columns, row))
        if (values["name"], values["file_hash"]) in known:
            continue
        old_id = values.pop("id")
        with book.transaction() as db:  # one submission, one transaction, as when it was graded
            db.execute("INSERT OR IGNORE INTO students (id) VALUES (?)", (values["student"],))
            cursor = db.execute(f"INSERT INTO attempts ({', '.join(values)}) VALUES ({', '.join('?' * len(values))})",
                                tuple(values.values()))
            new_id = cursor.lastrowid
            for table in ("items", "parts", "reviews"):
                rows = source.execute(f"SELECT * FROM {table} WHERE attempt = ?", (old_id,)).fetchall()
                if rows:
                    width = len(rows[0])
                    db.executemany(f"INSERT INTO {table} VALUES ({', '.join('?' * width)})",
                                   [(new_id, *row[1:]) for row in rows])
    with book.transaction() as db:
        db.executemany("INSERT OR IGNORE INTO fingerprints VALUES (?, ?, ?, ?, ?)",
                       source.execute("SELECT * FROM fingerprints").fetchall())


def _copy_reports(shard: Path, out: Path, student: str) -> bool:
    """Copy a student's reports from a shard's folder; False when they are not there to copy."""
    copied = []
    for name in (REPORT, RESULTS):
        source = shard / student / name
        if source.is_symlink() or not source.is_file() or (shard / student).is_symlink():
            return False
        copied.append(source)
    folder = student_folder(out, student)
    for source in copied:
        target = folder / source.name
        if source.resolve() != target.resolve():
            write_if_changed(target, source.read_text(encoding="utf-8"))
    return True
