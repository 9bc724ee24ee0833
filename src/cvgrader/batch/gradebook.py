"""The gradebook: one SQLite file of students, attempts, item and part results, reviews and copy-check fingerprints.

Every attempt is keyed by (name, file hash), so a run killed and started again, or run twice on the
same files, adds nothing twice; each submission is stored in one transaction; one run at a time
holds the gradebook's lock.
"""

from __future__ import annotations

import json
import os
import sqlite3
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: SQLite's own locking still keeps the file whole
    fcntl = None  # type: ignore[assignment]

from cvgrader.core.errors import CvgraderError, ExitCode
from cvgrader.io.paths import display_path

POLICIES = ("best", "last", "first")
# The schema as the first gradebooks had it: every gradebook made before migrations is this one,
# marked only by meta's schema = 1 (its PRAGMA user_version is still 0).
_SCHEMA_1 = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS students (id TEXT PRIMARY KEY);
CREATE TABLE IF NOT EXISTS attempts (
    id INTEGER PRIMARY KEY,
    student TEXT NOT NULL REFERENCES students(id),
    name TEXT NOT NULL,              -- the id the file or folder name gives
    drawn_for TEXT NOT NULL,         -- the id as written, which a student's numbers are drawn for
    file_hash TEXT NOT NULL,
    source TEXT NOT NULL,
    submitted TEXT NOT NULL,         -- ISO 8601 with its time zone
    submitted_from TEXT NOT NULL,    -- the source named: "file <name>", field, commit, mtime, clock; none: no source (not late)
    graded_at TEXT NOT NULL,
    status TEXT NOT NULL,            -- graded, unreadable file, error
    reason TEXT,
    raw_score REAL NOT NULL,
    max_score REAL NOT NULL,
    late_days INTEGER NOT NULL,
    penalty REAL NOT NULL,
    score REAL NOT NULL,             -- raw_score less the late penalty, reviews included
    cvgrader_version TEXT NOT NULL,
    spec_hash TEXT NOT NULL,
    id_warning TEXT,
    warnings TEXT NOT NULL,          -- JSON list
    UNIQUE (name, file_hash)
);
CREATE INDEX IF NOT EXISTS attempts_by_student ON attempts (student);
CREATE TABLE IF NOT EXISTS items (
    attempt INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,
    exercise TEXT NOT NULL,
    position INTEGER NOT NULL,
    raw TEXT NOT NULL,               -- the answer as JSON, exactly as the file held it (null: none)
    status TEXT NOT NULL,
    score REAL NOT NULL,
    max_score REAL NOT NULL,
    feedback TEXT NOT NULL,
    diagnosis TEXT,
    error TEXT,
    matches TEXT NOT NULL DEFAULT '[]', -- JSON list of classmates whose numbers this answer is right for
    PRIMARY KEY (attempt, exercise)
);
CREATE TABLE IF NOT EXISTS parts (
    attempt INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,
    exercise TEXT NOT NULL,
    part TEXT NOT NULL,              -- '' for a single answer
    raw TEXT NOT NULL,
    answer TEXT,                     -- the answer as read, as text
    status TEXT NOT NULL,
    score REAL NOT NULL,
    max_score REAL NOT NULL,
    feedback TEXT NOT NULL,
    diagnosis TEXT,
    probe TEXT,                      -- JSON ranges for the copy check of a wrong numeric answer
    PRIMARY KEY (attempt, exercise, part)
);
CREATE TABLE IF NOT EXISTS reviews (
    attempt INTEGER NOT NULL REFERENCES attempts(id) ON DELETE CASCADE,
    exercise TEXT NOT NULL,
    part TEXT NOT NULL,
    score REAL NOT NULL,
    comment TEXT NOT NULL,
    reviewed_at TEXT NOT NULL,
    PRIMARY KEY (attempt, exercise, part)
);
CREATE TABLE IF NOT EXISTS fingerprints (
    student TEXT NOT NULL,           -- the id a variant is drawn for
    exercise TEXT NOT NULL,
    part TEXT NOT NULL,
    spec_hash TEXT NOT NULL,
    points TEXT NOT NULL,            -- JSON list of points
    PRIMARY KEY (student, exercise, part, spec_hash)
);
"""


@dataclass(frozen=True, slots=True)
class Migration:
    """One step of the gradebook's schema: from the version before it to `version`."""

    version: int
    why: str
    sql: str


# In order; a gradebook at version N is upgraded by every migration after N, all in one transaction,
# so a gradebook is either wholly upgraded or left as it was. Never edit a migration once released:
# add the next one.
MIGRATIONS: tuple[Migration, ...] = (
    Migration(1, "the first schema", _SCHEMA_1),
    Migration(2, "reviews say who gave them, and parts are found by question (review export, answer groups)",
              """
ALTER TABLE reviews ADD COLUMN reviewer TEXT NOT NULL DEFAULT '';
CREATE INDEX IF NOT EXISTS parts_by_question ON parts (exercise, part);
"""),
)
SCHEMA_VERSION = MIGRATIONS[-1].version


def _statements(sql: str) -> list[str]:
    """The SQL statements of a migration, one by one (executescript would commit between them)."""
    statements, pending = [], ""
    for line in sql.splitlines(keepends=True):
        pending += line
        if sqlite3.complete_statement(pending):
            statements.append(pending.strip())
            pending = ""
    if pending.strip():
        raise ValueError(f"an incomplete statement in a migration: {pending.strip()[:80]}")
    return [statement for statement in statements if statement]


class GradebookBusy(CvgraderError):
    """Another run holds the gradebook: wait, then run again."""

    exit_code = ExitCode.BUSY


class GradebookError(CvgraderError):
    """A gradebook that cannot be used: none there, a file that is not one, one of a newer schema, or one that
    remembers a folder or file that is gone."""


@dataclass(frozen=True, slots=True)
class Attempt:
    """One attempt's row."""

    id: int
    student: str
    name: str
    drawn_for: str
    file_hash: str
    source: str
    submitted: datetime
    submitted_from: str
    graded_at: str
    status: str
    reason: str | None
    raw_score: float
    max_score: float
    late_days: int
    penalty: float
    score: float
    cvgrader_version: str
    spec_hash: str
    id_warning: str | None
    warnings: tuple[str, ...]


_ATTEMPT_COLUMNS = ("id, student, name, drawn_for, file_hash, source, submitted, submitted_from, graded_at, status, reason, "
                    "raw_score, max_score, late_days, penalty, score, cvgrader_version, spec_hash, id_warning, warnings")


def _attempt(row: Sequence[Any]) -> Attempt:
    values = list(row)
    values[6] = datetime.fromisoformat(values[6])
    values[19] = tuple(json.loads(values[19]))
    return Attempt(*values)


def now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


class Gradebook:
    """An open gradebook. Open it with `Gradebook.open`, as a context manager."""

    def __init__(self, path: Path, connection: sqlite3.Connection, lock: Any = None):
        self.path = path
        self.db = connection
        self._lock = lock

    @classmethod
    def open(cls, path: Path, *, write: bool = True, create: bool = True) -> Gradebook:
        """Open (and with `create`, make) the gradebook at `path`; a writer takes its lock first.

        Raises GradebookBusy when another run holds the lock, GradebookError for a file that is not a
        gradebook or when it does not exist and `create` is off.
        """
        if not create and not path.exists():
            raise GradebookError(f"{display_path(path)}: no gradebook there", path=display_path(path))
        lock = _lock(path) if write else None
        try:
            connection = sqlite3.connect(path, timeout=60, isolation_level=None)
            try:
                # WAL: readers (a review export) never wait for the writer. NORMAL: a commit does not
                # wait for the disk; a killed process loses nothing, a power cut at most the last commits.
                connection.execute("PRAGMA journal_mode=WAL")
                connection.execute("PRAGMA synchronous=NORMAL")
                connection.execute("PRAGMA foreign_keys=ON")
                book = cls(path, connection, lock)
                version = book.schema_version()
                if version is None or version == 0 and not write:
                    raise GradebookError(f"{display_path(path)} is not a cvgrader gradebook")
                if version > SCHEMA_VERSION:
                    raise GradebookError(f"{display_path(path)} has gradebook schema {version}; this cvgrader "
                                         f"reads schemas up to {SCHEMA_VERSION}: use a newer cvgrader")
                if version < SCHEMA_VERSION:
                    book.migrate(version)
            except sqlite3.DatabaseError as error:
                connection.close()
                raise GradebookError(f"{display_path(path)} is not a cvgrader gradebook: {error}") from None
            except BaseException:
                connection.close()
                raise
        except BaseException:
            if lock is not None:
                lock.close()
            raise
        return book

    def close(self) -> None:
        self.db.close()
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def __enter__(self) -> Gradebook:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """All or nothing: committed when the block ends, rolled back when it raises."""
        self.db.execute("BEGIN IMMEDIATE")
        try:
            yield self.db
        except BaseException:
            self.db.execute("ROLLBACK")
            raise
        self.db.execute("COMMIT")

    # --- meta ---------------------------------------------------------------------------------

    def schema_version(self) -> int | None:
        """The gradebook's schema version; 0 for an empty file, None for a database that is not a gradebook."""
        version = self.db.execute("PRAGMA user_version").fetchone()[0]
        if version:
            return int(version)
        tables = {row[0] for row in self.db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        if not tables:
            return 0
        marked = self.meta("schema")  # gradebooks made before migrations say so only here
        return int(marked) if marked is not None and marked.isdigit() else None

    def migrate(self, version: int) -> None:
        """Upgrade the gradebook from schema `version` to SCHEMA_VERSION, in one transaction.

        A reader upgrades too, holding the writers' lock while it does, so two processes never
        migrate one file at once.
        """
        lock = self._lock if self._lock is not None else _lock(self.path)
        try:
            current = self.schema_version() or 0  # another process may have upgraded it while we waited
            pending = [migration for migration in MIGRATIONS if migration.version > current]
            if not pending:
                return
            self.db.execute("BEGIN IMMEDIATE")
            try:
                for migration in pending:
                    for statement in _statements(migration.sql):
                        self.db.execute(statement)
                    # user_version lives in the file's header and is set within the transaction.
                    self.db.execute(f"PRAGMA user_version = {int(migration.version)}")
                self.db.execute("INSERT OR REPLACE INTO meta (key, value) VALUES ('schema', ?)", (str(SCHEMA_VERSION),))
                self.db.execute("COMMIT")
            except sqlite3.Error as error:
                self.db.execute("ROLLBACK")
                raise GradebookError(f"{display_path(self.path)} could not be upgraded from gradebook schema {current} "
                                     f"to {SCHEMA_VERSION} ({error}); it was left as it was") from None
            except BaseException:
                self.db.execute("ROLLBACK")
                raise
        finally:
            if lock is not None and lock is not self._lock:
                lock.close()

    def meta(self, key: str) -> str | None:
        try:
            row = self.db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        except sqlite3.OperationalError:
            return None
        return None if row is None else row[0]

    def set_meta(self, **values: str) -> None:
        changed = {key: value for key, value in values.items() if self.meta(key) != value}
        if changed:  # a run that changes nothing writes nothing
            with self.transaction() as db:
                db.executemany("INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", changed.items())

    # --- attempts -----------------------------------------------------------------------------

    def known(self) -> set[tuple[str, str]]:
        """(name, file hash) of every attempt stored."""
        return set(self.db.execute("SELECT name, file_hash FROM attempts"))

    def attempts(self, student: str | None = None) -> list[Attempt]:
        query = f"SELECT {_ATTEMPT_COLUMNS} FROM attempts"
        rows = self.db.execute(query + " WHERE student = ? ORDER BY id", (student,)) if student is not None \
            else self.db.execute(query + " ORDER BY student, id")
        return [_attempt(row) for row in rows]

    def attempt(self, attempt_id: int) -> Attempt | None:
        row = self.db.execute(f"SELECT {_ATTEMPT_COLUMNS} FROM attempts WHERE id = ?", (attempt_id,)).fetchone()
        return None if row is None else _attempt(row)

    def insert(self, db: sqlite3.Connection, record: StoredAttempt) -> int:
        """Store one attempt with its items, parts and fingerprints (inside the caller's transaction)."""
        db.execute("INSERT OR IGNORE INTO students (id) VALUES (?)", (record.student,))
        cursor = db.execute(
            "INSERT INTO attempts (student, name, drawn_for, file_hash, source, submitted, submitted_from, graded_at, "
            "status, reason, raw_score, max_score, late_days, penalty, score, cvgrader_version, spec_hash, id_warning, "
            "warnings) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (record.student, record.name, record.drawn_for, record.file_hash, record.source, record.submitted, record.submitted_from,
             record.graded_at, record.status, record.reason, record.raw_score, record.max_score, record.late_days,
             record.penalty, record.score, record.version, record.spec_hash, record.id_warning,
             json.dumps(list(record.warnings))))
        attempt_id = int(cursor.lastrowid)
        self.replace_results(db, attempt_id, record.items, record.parts)
        self.store_fingerprints(db, record.student, record.spec_hash, record.fingerprints)
        return attempt_id

    def replace_results(self, db: sqlite3.Connection, attempt_id: int, items: Iterable[Sequence[Any]],
                        parts: Iterable[Sequence[Any]]) -> None:
        db.execute("DELETE FROM items WHERE attempt = ?", (attempt_id,))
        db.execute("DELETE FROM parts WHERE attempt = ?", (attempt_id,))
        db.executemany("INSERT INTO items (attempt, exercise, position, raw, status, score, max_score, feedback, "
                       "diagnosis, error, matches) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                       [(attempt_id, *row) for row in items])
        db.executemany("INSERT INTO parts (attempt, exercise, part, raw, answer, status, score, max_score, feedback, "
                       "diagnosis, probe) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                       [(attempt_id, *row) for row in parts])

    def store_fingerprints(self, db: sqlite3.Connection, student: str, spec_hash: str,
                           rows: Iterable[tuple[str, str, str]]) -> None:
        db.executemany("INSERT OR IGNORE INTO fingerprints (student, exercise, part, spec_hash, points) "
                       "VALUES (?, ?, ?, ?, ?)", [(student, exercise, part, spec_hash, points)
                                                  for exercise, part, points in rows])

    def counted(self, policy: str) -> dict[str, Attempt]:
        """Each student's attempt that counts under `policy`: among the graded ones, the best score
        (the earliest of equals), the last or the first submitted; a student with no graded attempt
        is represented by their latest unusable one."""
        by_student: dict[str, list[Attempt]] = {}
        for attempt in self.attempts():
            by_student.setdefault(attempt.student, []).append(attempt)
        return {student: choose(attempts, policy) for student, attempts in by_student.items()}

    def items(self, attempt_id: int) -> list[sqlite3.Row]:
        return self._rows("SELECT * FROM items WHERE attempt = ? ORDER BY position", attempt_id)

    def parts(self, attempt_id: int) -> list[sqlite3.Row]:
        return self._rows("SELECT * FROM parts WHERE attempt = ? ORDER BY rowid", attempt_id)

    def reviews(self, attempt_id: int) -> dict[tuple[str, str], tuple[float, str]]:
        rows = self.db.execute("SELECT exercise, part, score, comment FROM reviews WHERE attempt = ?", (attempt_id,))
        return {(exercise, part): (score, comment) for exercise, part, score, comment in rows}

    def _rows(self, query: str, *args: Any) -> list[sqlite3.Row]:
        cursor = self.db.cursor()
        cursor.row_factory = sqlite3.Row
        return cursor.execute(query, args).fetchall()


def choose(attempts: Sequence[Attempt], policy: str) -> Attempt:
    """The attempt that counts among one student's (see Gradebook.counted)."""
    graded = [attempt for attempt in attempts if attempt.status == "graded"]
    if not graded:
        return max(attempts, key=lambda attempt: (attempt.submitted, attempt.id))
    if policy == "best":
        return max(graded, key=lambda attempt: (attempt.score, -attempt.submitted.timestamp(), -attempt.id))
    if policy == "first":
        return min(graded, key=lambda attempt: (attempt.submitted, attempt.id))
    return max(graded, key=lambda attempt: (attempt.submitted, attempt.id))


@dataclass(frozen=True, slots=True)
class StoredAttempt:
    """An attempt as it goes into the gradebook: plain values, cheap to send between processes."""

    student: str
    name: str
    drawn_for: str
    file_hash: str
    source: str
    submitted: str
    submitted_from: str
    graded_at: str
    status: str
    reason: str | None
    raw_score: float
    max_score: float
    late_days: int
    penalty: float
    score: float
    version: str
    spec_hash: str
    id_warning: str | None
    warnings: tuple[str, ...]
    items: tuple[tuple[Any, ...], ...]  # exercise, position, raw, status, score, max, feedback, diagnosis, error, matches
    parts: tuple[tuple[Any, ...], ...]  # exercise, part, raw, answer, status, score, max, feedback, diagnosis, probe
    fingerprints: tuple[tuple[str, str, str], ...]  # exercise, part, points (JSON)


class _Lock:
    """An exclusive lock on `<gradebook>.lock`, held while the file is open."""

    def __init__(self, path: Path):
        self.path = path
        self.handle = open(path, "a+", encoding="utf-8")  # noqa: SIM115 - held open for the run

    def close(self) -> None:
        if not self.handle.closed:
            self.handle.close()  # closing releases the lock


def _lock(path: Path) -> _Lock | None:
    if fcntl is None:
        return None
    path.parent.mkdir(parents=True, exist_ok=True)
    lock = _Lock(path.with_name(path.name + ".lock"))
    try:
        fcntl.flock(lock.handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        lock.handle.seek(0)
        holder = lock.handle.read().strip() or "another process"
        lock.close()
        raise GradebookBusy(f"{display_path(path)} is in use by another cvgrade run ({holder}); wait for it to "
                            "finish, then run this again (nothing was changed)") from None
    lock.handle.seek(0)
    lock.handle.truncate()
    lock.handle.write(f"pid {os.getpid()}, since {now()}\n")
    lock.handle.flush()
    return lock
