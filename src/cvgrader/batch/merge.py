"""Combining the gradebooks of shards (`cvgrade grade --shard i/N`) into one, with its reports, copy checks and class files."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from pathlib import Path

from cvgrader.io.answers_file import AnswersFileError, read_answers
from cvgrader.io.course import LmsSettings
from cvgrader.io.paths import display_path
from cvgrader.batch.classexport import check_class_outputs, write_if_changed
from cvgrader.batch.discovery import file_hash, safe_id
from cvgrader.batch.gradebook import Gradebook, GradebookError
from cvgrader.batch.grader import ERROR, GRADED, UNREADABLE
from cvgrader.batch.runner import (REPORT, RESULTS, BatchSummary, _grader_for, check_copies, refresh, student_folder,
                     summarise)
from cvgrader.batch.settings import Options, class_export, memory, settings_for

GRADEBOOK = "gradebook.sqlite"
# What a shard's gradebook may tell the merged one it starts. Not `config`: a course config names
# extensions, Python that would run here; a setting that leads to code comes only from the command
# line or the merged gradebook's own history.
_COPIED_META = ("assignment", "exercises", "spec_hash", "policy", "roster", "lms")
_HASH = re.compile(r"[0-9a-f]{64}")
MAX_PROBLEMS = 50  # shown of a shard that is wrong throughout


class ShardError(GradebookError):
    """A shard whose rows cvgrader would not have written: nothing is merged. `problems` lists each."""

    def __init__(self, problems: list[str]) -> None:
        shown = problems[:MAX_PROBLEMS] + ([f"and {len(problems) - MAX_PROBLEMS} more problems"]
                                          if len(problems) > MAX_PROBLEMS else [])
        super().__init__("; ".join(shown))
        self.problems = shown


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
        parts = [shard for shard in shards if (shard / GRADEBOOK).resolve() != db.resolve()]
        problems: list[str] = []
        for shard in parts:  # every shard checked before anything of any is merged
            with Gradebook.open(shard / GRADEBOOK, write=False, create=False) as part:
                problems += check_shard(part, shard)
        if problems:
            raise ShardError(problems)
        for shard in parts:
            with Gradebook.open(shard / GRADEBOOK, write=False, create=False) as part:
                _check_same_assignment(book, part, shard, notes, given_config=config)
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


def check_shard(part: Gradebook, shard: Path) -> list[str]:
    """What is wrong with a shard's rows, as `file: message` lines; none for rows cvgrader wrote.

    Each attempt's student must be the one its name gives (or, with --ids file, the one its file's
    `student:` gives, noted as a warning); a student other than its name is believed only where the
    submission is here to read and says so. Hashes must be SHA-256, and match the file where it is
    here; scores lie within their points; fingerprints belong to the shard's own students; and a
    shard holds no person's reviews (those are made on the merged gradebook).
    """
    where = display_path(shard / GRADEBOOK)
    problems = []
    drawn: set[str] = set()
    for row in part.db.execute("SELECT id, student, name, drawn_for, file_hash, source, status, raw_score, "
                               "max_score, score, penalty, id_warning FROM attempts ORDER BY id"):
        (number, student, name, drawn_for, digest, source, status, raw, maximum, score, penalty, warning) = row
        at = f"{where}: attempt {number} ({name!r})"
        drawn.add(drawn_for)
        if not isinstance(name, str) or safe_id(name) != name or not isinstance(student, str):
            problems.append(f"{at}: its name is not an id cvgrader makes")
            continue
        if safe_id(drawn_for) != student:
            problems.append(f"{at}: its student {student!r} is not the one its numbers were drawn for ({drawn_for!r})")
        if student != name:
            problem = _other_student(student, source, digest) if warning else "no warning says why"
            if problem:
                problems.append(f"{at}: graded as {student!r}, not as its name says: {problem}")
        if not isinstance(digest, str) or not _HASH.fullmatch(digest):
            problems.append(f"{at}: its file hash is not a SHA-256")
        elif status == GRADED and Path(source).is_file() and not Path(source).is_symlink():
            try:
                if file_hash(Path(source).read_bytes()) != digest:
                    problems.append(f"{at}: {source} is here, and is not the file this attempt graded")
            except OSError:
                pass
        if status not in (GRADED, UNREADABLE, ERROR):
            problems.append(f"{at}: unknown status {status!r}")
        if not _points_ok(raw, maximum) or not _points_ok(score, raw) or not _points_ok(penalty, 1):
            problems.append(f"{at}: scores outside their points ({score!r} of {raw!r} of {maximum!r})")
    for table in ("items", "parts"):
        for number, exercise, score, maximum in part.db.execute(
                f"SELECT attempt, exercise, score, max_score FROM {table}"):
            if not _points_ok(score, maximum):
                problems.append(f"{where}: attempt {number}, {exercise}: score {score!r} outside 0 to {maximum!r}")
    stray = sorted({student for (student,) in part.db.execute("SELECT student FROM fingerprints")} - drawn)
    if stray:
        problems.append(f"{where}: fingerprints of students it graded no attempt of: {', '.join(map(repr, stray[:5]))}")
    if part.db.execute("SELECT COUNT(*) FROM reviews").fetchone()[0]:
        problems.append(f"{where}: holds reviews; a person reviews the merged gradebook (cvgrade review export)")
    return problems


def _points_ok(value: object, maximum: object) -> bool:
    return (isinstance(value, (int, float)) and isinstance(maximum, (int, float)) and math.isfinite(value)
            and math.isfinite(maximum) and 0 <= value <= maximum + 1e-9)


def _other_student(student: str, source: str, digest: str) -> str | None:
    """Why an attempt graded as someone other than its name says is not believed, or None when its
    file is here, is the file graded, and its `student:` line names that student."""
    path = Path(source)
    if not path.is_file() or path.is_symlink():
        return f"its file {source} is not here to check; merge where the submissions are"
    try:
        if file_hash(path.read_bytes()) != digest:
            return f"{source} is not the file this attempt graded"
        written = read_answers(path).student
    except (OSError, AnswersFileError):
        return f"{source} cannot be read to check it"
    return None if written is not None and safe_id(written) == student else f"{source} does not say student: {student}"


def _check_same_assignment(book: Gradebook, part: Gradebook, shard: Path, notes: list[str], *,
                           given_config: Path | None = None) -> None:
    theirs_config = part.meta("config")
    if theirs_config and given_config is None and not book.meta("config"):
        notes.append(f"{display_path(shard)} was graded with the course config {theirs_config}; a merge takes no "
                     "setting that leads to code (a config's extensions) from a shard: give --config to use one")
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
