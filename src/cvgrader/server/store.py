"""The server's own records: token hashes, sessions, answers as typed, and every check of an item.

One class over SQLite (a file) or PostgreSQL (for several server processes or machines): the SQL is
written once with `?` placeholders, in the dialect both share, and each backend runs it. Attempts
are numbered inside one transaction, so two checks sent at once cannot both take the last attempt.
"""

from __future__ import annotations

import json
import re
import sqlite3
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from cvgrader.core.errors import CvgraderError
from cvgrader.server.tokens import INSTRUCTOR, ROLES, token_hash

_TABLES = """
CREATE TABLE IF NOT EXISTS server_tokens (
    hash TEXT PRIMARY KEY,           -- SHA-256 of the token; the token itself is never stored
    student TEXT NOT NULL,
    role TEXT NOT NULL,              -- student or instructor
    created TEXT NOT NULL,
    revoked TEXT                     -- when it was revoked; NULL while it works
);
CREATE TABLE IF NOT EXISTS server_sessions (
    hash TEXT PRIMARY KEY,           -- SHA-256 of the session cookie's value
    token TEXT NOT NULL,             -- the token hash it was opened with (revoking it ends the session)
    student TEXT NOT NULL,
    role TEXT NOT NULL,
    csrf TEXT NOT NULL,              -- the session's form token
    created TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS server_answers (
    student TEXT NOT NULL,
    assignment TEXT NOT NULL,
    exercise TEXT NOT NULL,
    part TEXT NOT NULL,              -- '' for a single answer
    text TEXT NOT NULL,              -- exactly as typed
    updated TEXT NOT NULL,
    PRIMARY KEY (student, assignment, exercise, part)
);
CREATE TABLE IF NOT EXISTS server_checks (
    id {serial},
    student TEXT NOT NULL,
    assignment TEXT NOT NULL,
    exercise TEXT NOT NULL,
    attempt INTEGER NOT NULL,        -- 1, 2, ... per student and item
    answers TEXT NOT NULL,           -- JSON: part ('' for a single answer) -> text as typed
    status TEXT NOT NULL,            -- the item's status; 'grading' while the grader works
    score REAL NOT NULL,
    max_score REAL NOT NULL,
    parts TEXT NOT NULL,             -- JSON list of {name, status, score, max_score, answer, preview}
    feedback TEXT,                   -- the feedback HTML shown after the check (made again when reveal changes)
    revealed INTEGER NOT NULL DEFAULT 0, -- whether that HTML shows the expected answers
    checked_at TEXT NOT NULL,
    UNIQUE (student, assignment, exercise, attempt)
);
CREATE TABLE IF NOT EXISTS server_group_grades (
    assignment TEXT NOT NULL,
    exercise TEXT NOT NULL,
    part TEXT NOT NULL,              -- '' for a single answer
    reading TEXT NOT NULL,           -- the group: JSON [answer as read, status]
    score REAL NOT NULL,             -- points of the part, for every member
    comment TEXT NOT NULL,
    graded_at TEXT NOT NULL,
    PRIMARY KEY (assignment, exercise, part, reading)
);
"""
GRADING = "grading"


def now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


@dataclass(frozen=True, slots=True)
class Session:
    """Who a session cookie belongs to, and its form token."""

    student: str
    role: str
    csrf: str

    @property
    def instructor(self) -> bool:
        return self.role == INSTRUCTOR


@dataclass(frozen=True, slots=True)
class Check:
    """One check of one item: its attempt number, the answers checked, and what they earned."""

    id: int
    student: str
    assignment: str
    exercise: str
    attempt: int
    answers: dict[str, str]
    status: str
    score: float
    max_score: float
    parts: tuple[dict[str, Any], ...]
    checked_at: str
    feedback: str | None = None
    revealed: bool = False


class NoAttemptsLeft(Exception):
    """The item's attempts are used up."""


class StoreError(CvgraderError):
    """A database the server cannot use; str() says what to do."""


def counted_check(checks: Sequence[Check], policy: str) -> Check | None:
    """The check that counts among one item's (best score, the earliest of equals; or the last; or the first)."""
    done = [check for check in checks if check.status != GRADING]
    if not done:
        return None
    if policy == "first":
        return min(done, key=lambda check: check.attempt)
    if policy == "last":
        return max(done, key=lambda check: check.attempt)
    return max(done, key=lambda check: (check.score, -check.attempt))


class Store:
    """The server's records in one database; safe to share between the threads of one process."""

    def __init__(self, backend: _Backend):
        self._backend = backend

    @classmethod
    def open(cls, address: str) -> Store:
        """The store at a SQLite path or a postgresql:// address, its tables made when missing."""
        if address.startswith(("postgresql://", "postgres://")):
            backend: _Backend = _Postgres(address)
        else:
            backend = _Sqlite(Path(address))
        return cls(backend)

    def close(self) -> None:
        self._backend.close()

    # --- tokens and sessions --------------------------------------------------------------

    def add_token(self, token: str, *, student: str, role: str) -> None:
        if role not in ROLES:
            raise ValueError(f"unknown role {role!r}")
        with self._backend.transaction() as run:
            run("INSERT INTO server_tokens (hash, student, role, created) VALUES (?, ?, ?, ?)",
                (token_hash(token), student, role, now()))

    def revoke(self, student: str) -> int:
        """Revoke every token of `student` and end their sessions; returns how many tokens were revoked."""
        with self._backend.transaction() as run:
            hashes = [row[0] for row in run("SELECT hash FROM server_tokens WHERE student = ? AND revoked IS NULL",
                                            (student,))]
            run("UPDATE server_tokens SET revoked = ? WHERE student = ? AND revoked IS NULL", (now(), student))
            run("DELETE FROM server_sessions WHERE student = ?", (student,))
        return len(hashes)

    def token_owner(self, token: str) -> tuple[str, str] | None:
        """(student, role) of a token that works, or None."""
        rows = self._backend.query("SELECT student, role FROM server_tokens WHERE hash = ? AND revoked IS NULL",
                                   (token_hash(token),))
        return (rows[0][0], rows[0][1]) if rows else None

    def open_session(self, session_id: str, token: str, csrf: str) -> Session | None:
        """A session for the owner of `token` (None when the token does not work)."""
        owner = self.token_owner(token)
        if owner is None:
            return None
        with self._backend.transaction() as run:
            run("INSERT INTO server_sessions (hash, token, student, role, csrf, created) VALUES (?, ?, ?, ?, ?, ?)",
                (token_hash(session_id), token_hash(token), owner[0], owner[1], csrf, now()))
        return Session(owner[0], owner[1], csrf)

    def session(self, session_id: str) -> Session | None:
        rows = self._backend.query(
            "SELECT s.student, s.role, s.csrf FROM server_sessions s JOIN server_tokens t ON t.hash = s.token "
            "WHERE s.hash = ? AND t.revoked IS NULL", (token_hash(session_id),))
        return Session(*rows[0]) if rows else None

    def close_session(self, session_id: str) -> None:
        with self._backend.transaction() as run:
            run("DELETE FROM server_sessions WHERE hash = ?", (token_hash(session_id),))

    # --- answers as typed -------------------------------------------------------------------

    def save_answers(self, student: str, assignment: str, exercise: str, texts: dict[str, str]) -> None:
        stamp = now()
        with self._backend.transaction() as run:
            for part, text in texts.items():
                run("INSERT INTO server_answers (student, assignment, exercise, part, text, updated) "
                    "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (student, assignment, exercise, part) "
                    "DO UPDATE SET text = excluded.text, updated = excluded.updated",
                    (student, assignment, exercise, part, text, stamp))

    def answers(self, student: str, assignment: str, exercise: str | None = None) -> dict[str, dict[str, str]]:
        """exercise -> part -> text, as last typed."""
        query = "SELECT exercise, part, text FROM server_answers WHERE student = ? AND assignment = ?"
        args: tuple[Any, ...] = (student, assignment)
        if exercise is not None:
            query, args = query + " AND exercise = ?", (*args, exercise)
        found: dict[str, dict[str, str]] = {}
        for ex, part, text in self._backend.query(query, args):
            found.setdefault(ex, {})[part] = text
        return found

    # --- checks -----------------------------------------------------------------------------

    def reserve_check(self, student: str, assignment: str, exercise: str, answers: dict[str, str],
                      *, allowed: int | None) -> tuple[int, int]:
        """Take the next attempt of an item for a check about to be graded; returns the check's id and its
        attempt number.
        Raises NoAttemptsLeft when `allowed` attempts are used (a check in progress counts)."""
        for _ in range(5):  # two processes numbering the same attempt: one insert fails, and tries the next
            try:
                with self._backend.transaction() as run:
                    used = run("SELECT COUNT(*) FROM server_checks WHERE student = ? AND assignment = ? "
                               "AND exercise = ?", (student, assignment, exercise))[0][0]
                    if allowed is not None and used >= allowed:
                        raise NoAttemptsLeft(exercise)
                    rows = run("INSERT INTO server_checks (student, assignment, exercise, attempt, answers, status, "
                               "score, max_score, parts, checked_at) VALUES (?, ?, ?, ?, ?, ?, 0, 0, '[]', ?) "
                               "RETURNING id", (student, assignment, exercise, used + 1,
                                                json.dumps(answers, ensure_ascii=False), GRADING, now()))
                    return int(rows[0][0]), used + 1
            except self._backend.conflict:
                continue
        raise StoreError("the gradebook is too busy to number this attempt; try again")

    def finish_check(self, check_id: int, *, status: str, score: float, max_score: float,
                     parts: list[dict[str, Any]], feedback: str | None = None, revealed: bool = False) -> None:
        with self._backend.transaction() as run:
            run("UPDATE server_checks SET status = ?, score = ?, max_score = ?, parts = ?, feedback = ?, revealed = ?, "
                "checked_at = ? WHERE id = ?",
                (status, score, max_score, json.dumps(parts), feedback, int(revealed), now(), check_id))

    def drop_check(self, check_id: int) -> None:
        """Give an attempt back: its grading never finished (the server's fault, not the student's)."""
        with self._backend.transaction() as run:
            run("DELETE FROM server_checks WHERE id = ? AND status = ?", (check_id, GRADING))

    def checks(self, student: str | None, assignment: str, exercise: str | None = None) -> list[Check]:
        """The checks of one student (or, with None, of everyone), oldest first."""
        query = ("SELECT id, student, assignment, exercise, attempt, answers, status, score, max_score, parts, "
                 "checked_at, feedback, revealed FROM server_checks WHERE assignment = ?")
        args: tuple[Any, ...] = (assignment,)
        if student is not None:
            query, args = query + " AND student = ?", (*args, student)
        if exercise is not None:
            query, args = query + " AND exercise = ?", (*args, exercise)
        return [Check(row[0], row[1], row[2], row[3], row[4], json.loads(row[5]), row[6], row[7], row[8],
                      tuple(json.loads(row[9])), row[10], row[11], bool(row[12]))
                for row in self._backend.query(query + " ORDER BY student, exercise, attempt", args)]


    # --- a person's grade of an answer group --------------------------------------------------

    def grade_group(self, assignment: str, exercise: str, part: str, reading: str, *, score: float,
                    comment: str) -> None:
        with self._backend.transaction() as run:
            run("INSERT INTO server_group_grades (assignment, exercise, part, reading, score, comment, graded_at) "
                "VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (assignment, exercise, part, reading) DO UPDATE SET "
                "score = excluded.score, comment = excluded.comment, graded_at = excluded.graded_at",
                (assignment, exercise, part, reading, score, comment, now()))

    def group_grades(self, assignment: str) -> dict[tuple[str, str, str], tuple[float, str]]:
        """(exercise, part, reading) -> (score, comment) of every group a person graded."""
        return {(row[0], row[1], row[2]): (row[3], row[4]) for row in self._backend.query(
            "SELECT exercise, part, reading, score, comment FROM server_group_grades WHERE assignment = ?",
            (assignment,))}


class _Backend:
    conflict: type[BaseException] = Exception

    def transaction(self) -> Any:
        raise NotImplementedError

    def query(self, sql: str, args: Sequence[Any] = ()) -> list[tuple[Any, ...]]:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError


class _Sqlite(_Backend):
    conflict = sqlite3.IntegrityError

    def __init__(self, path: Path):
        if path.parent and not path.parent.exists():
            raise StoreError(f"{path.parent} does not exist: make the folder, or give --db another path")
        try:
            self._db = sqlite3.connect(path, timeout=30, isolation_level=None, check_same_thread=False)
            # WAL: pages are read while a check is written, and several server processes share the file.
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(_TABLES.replace("{serial}", "INTEGER PRIMARY KEY"))
        except sqlite3.DatabaseError as error:
            raise StoreError(f"{path}: cannot be used as the server's database: {error}") from None
        self._lock = threading.Lock()

    @contextmanager
    def transaction(self) -> Iterator[Any]:
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                yield lambda sql, args=(): self._db.execute(sql, args).fetchall()
            except BaseException:
                self._db.execute("ROLLBACK")
                raise
            self._db.execute("COMMIT")

    def query(self, sql: str, args: Sequence[Any] = ()) -> list[tuple[Any, ...]]:
        with self._lock:
            return self._db.execute(sql, args).fetchall()

    def close(self) -> None:
        self._db.close()


class _Postgres(_Backend):
    def __init__(self, address: str):
        try:
            import psycopg  # lazy for start-up time: only a PostgreSQL server needs it
        except ImportError:
            raise StoreError("a postgresql:// database needs psycopg: pip install 'cvgrader[server]'") from None
        self.conflict = psycopg.errors.UniqueViolation
        try:
            self._db = psycopg.connect(address, autocommit=True)
        except psycopg.Error as error:
            raise StoreError(f"cannot connect to the PostgreSQL database: {error}".strip()) from None
        self._lock = threading.Lock()
        with self._lock, self._db.transaction():
            # One server process at a time makes the tables: an advisory lock, not a race on CREATE.
            self._db.execute("SELECT pg_advisory_xact_lock(7231)")
            script = re.sub(r"--[^\n]*", "", _TABLES.replace("{serial}", "BIGSERIAL PRIMARY KEY"))
            for statement in script.split(";"):
                if statement.strip():
                    self._db.execute(statement)

    @staticmethod
    def _sql(sql: str) -> str:
        return sql.replace("?", "%s")

    @contextmanager
    def transaction(self) -> Iterator[Any]:
        with self._lock, self._db.transaction():
            def run(sql: str, args: Sequence[Any] = ()) -> list[tuple[Any, ...]]:
                cursor = self._db.execute(self._sql(sql), args)
                return cursor.fetchall() if cursor.description is not None else []
            yield run

    def query(self, sql: str, args: Sequence[Any] = ()) -> list[tuple[Any, ...]]:
        with self._lock:
            return self._db.execute(self._sql(sql), args).fetchall()

    def close(self) -> None:
        self._db.close()
