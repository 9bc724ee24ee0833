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
from datetime import datetime, timedelta, timezone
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
CREATE TABLE IF NOT EXISTS server_lti_state (
    key TEXT PRIMARY KEY,            -- an LTI login's state and nonce, a launch, a user's LMS id, a service address
    value TEXT NOT NULL,             -- JSON
    expires TEXT                     -- NULL: kept
);
CREATE TABLE IF NOT EXISTS server_lti_scores (
    assignment TEXT NOT NULL,
    student TEXT NOT NULL,
    score REAL NOT NULL,             -- what goes to the LMS line item: after any late penalty
    max_score REAL NOT NULL,
    state TEXT NOT NULL,             -- waiting or sent
    tries INTEGER NOT NULL,          -- failed posts of this score
    error TEXT,                      -- why the last post failed
    queued_at TEXT NOT NULL,
    sent_at TEXT,
    sent_score REAL,                 -- the score the LMS last accepted
    gradebook_score REAL,            -- the batch gradebook's score last queued (a regrade or review changes it)
    PRIMARY KEY (assignment, student)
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


    # --- LTI: the login's state and nonces, launches, LMS ids, and the scores going to the LMS -----

    def lti_put(self, key: str, value: Any, *, seconds: int | None = None) -> None:
        stamp = datetime.now(timezone.utc)
        expires = None if seconds is None else (stamp + timedelta(seconds=seconds)).isoformat()
        with self._backend.transaction() as run:
            # Logins' states and nonces last minutes: the expired go as new ones come, so the table stays small.
            run("DELETE FROM server_lti_state WHERE expires IS NOT NULL AND expires < ?", (stamp.isoformat(),))
            run("INSERT INTO server_lti_state (key, value, expires) VALUES (?, ?, ?) ON CONFLICT (key) "
                "DO UPDATE SET value = excluded.value, expires = excluded.expires", (key, json.dumps(value), expires))

    def lti_get(self, key: str, *, take: bool = False) -> Any:
        """The value at `key` (None when missing or expired); with `take`, also removed, so it is used once."""
        with self._backend.transaction() as run:
            rows = run("SELECT value, expires FROM server_lti_state WHERE key = ?", (key,))
            if take and rows:
                run("DELETE FROM server_lti_state WHERE key = ?", (key,))
        if not rows or (rows[0][1] is not None and rows[0][1] < datetime.now(timezone.utc).isoformat()):
            return None
        return json.loads(rows[0][0])

    def lti_keys(self, prefix: str) -> dict[str, Any]:
        rows = self._backend.query("SELECT key, value FROM server_lti_state WHERE key LIKE ? AND expires IS NULL",
                                   (prefix.replace("%", "") + "%",))
        return {key: json.loads(value) for key, value in rows}

    def queue_score(self, assignment: str, student: str, score: float, max_score: float, *,
                    gradebook: bool = False) -> bool:
        """Queue `score` for the LMS unless it is what the LMS already holds; returns whether it waits now.
        With `gradebook`, the batch gradebook's score, queued only when it differs from the last one queued."""
        with self._backend.transaction() as run:
            rows = run("SELECT state, score, sent_score, gradebook_score FROM server_lti_scores "
                       "WHERE assignment = ? AND student = ?", (assignment, student))
            if gradebook and rows and rows[0][3] == score:
                return False
            if rows and rows[0][2] == score and rows[0][1] == score and rows[0][0] == "sent":
                if gradebook:
                    run("UPDATE server_lti_scores SET gradebook_score = ? WHERE assignment = ? AND student = ?",
                        (score, assignment, student))
                return False
            seen = score if gradebook else (rows[0][3] if rows else None)
            run("INSERT INTO server_lti_scores (assignment, student, score, max_score, state, tries, queued_at, "
                "gradebook_score) VALUES (?, ?, ?, ?, 'waiting', 0, ?, ?) ON CONFLICT (assignment, student) DO UPDATE "
                "SET score = excluded.score, max_score = excluded.max_score, state = 'waiting', tries = 0, "
                "error = NULL, queued_at = excluded.queued_at, gradebook_score = excluded.gradebook_score",
                (assignment, student, score, max_score, now(), seen))
        return True

    def lti_scores(self, assignment: str | None = None, *, waiting: bool = False) -> list[dict[str, Any]]:
        query = ("SELECT assignment, student, score, max_score, state, tries, error, queued_at, sent_at, sent_score "
                 "FROM server_lti_scores WHERE 1 = 1")
        args: tuple[Any, ...] = ()
        if assignment is not None:
            query, args = query + " AND assignment = ?", (assignment,)
        if waiting:
            query += " AND state = 'waiting'"
        names = ("assignment", "student", "score", "max_score", "state", "tries", "error", "queued_at", "sent_at",
                 "sent_score")
        return [dict(zip(names, row)) for row in self._backend.query(query + " ORDER BY assignment, student", args)]

    def score_posted(self, assignment: str, student: str, score: float, *, error: str | None) -> None:
        """Record one post of `score`: sent, or (with `error`) still waiting, one more try counted. A newer score
        queued while this one was on its way stays waiting."""
        with self._backend.transaction() as run:
            if error is None:
                run("UPDATE server_lti_scores SET state = CASE WHEN score = ? THEN 'sent' ELSE state END, "
                    "sent_at = ?, sent_score = ?, error = NULL WHERE assignment = ? AND student = ?",
                    (score, now(), score, assignment, student))
            else:
                run("UPDATE server_lti_scores SET tries = tries + 1, error = ? WHERE assignment = ? AND student = ? "
                    "AND score = ?", (error[:500], assignment, student, score))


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
