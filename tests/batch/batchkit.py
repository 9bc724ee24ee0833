"""Helpers of the batch tests: the class generator of bench/, and a gradebook's content compared regardless of row ids and times."""

from __future__ import annotations

import importlib.util
import json
import sqlite3
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SECRET = "batch-tests-secret-0123456789"


def _maker():
    spec = importlib.util.spec_from_file_location("make_class", ROOT / "bench" / "make_class.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


make_class = _maker()


def content(db: Path) -> dict[str, list[tuple]]:
    """Every table's rows, attempts named by (name, file hash) instead of their row id, without the
    time each was graded: what must come out the same however a class was graded."""
    connection = sqlite3.connect(db)
    try:
        keys = {row[0]: (row[1], row[2]) for row in connection.execute("SELECT id, name, file_hash FROM attempts")}
        found: dict[str, list[tuple]] = {}
        columns = [column[1] for column in connection.execute("PRAGMA table_info(attempts)")]
        keep = [column for column in columns if column not in ("id", "graded_at")]
        found["attempts"] = sorted(connection.execute(f"SELECT {', '.join(keep)} FROM attempts").fetchall())
        for table in ("items", "parts", "reviews"):
            rows = connection.execute(f"SELECT * FROM {table}").fetchall()
            if table == "reviews":
                rows = [row[:5] for row in rows]  # not the time it was reviewed
            found[table] = sorted((keys[row[0]], *row[1:]) for row in rows)
        found["fingerprints"] = sorted(connection.execute("SELECT * FROM fingerprints").fetchall())
        found["students"] = sorted(connection.execute("SELECT * FROM students").fetchall())
        return found
    finally:
        connection.close()


def copy_marks(db: Path, student: str) -> dict[str, list[str]]:
    """The classmates each of `student`'s counted answers is right for, as the gradebook keeps them
    for the instructor (exercise -> ids; only the exercises with any)."""
    connection = sqlite3.connect(db)
    try:
        rows = connection.execute(
            "SELECT items.exercise, items.matches, attempts.score, attempts.id FROM items JOIN attempts "
            "ON items.attempt = attempts.id WHERE attempts.student = ? AND attempts.status = 'graded'",
            (student,)).fetchall()
    finally:
        connection.close()
    if not rows:
        return {}
    counted = max(rows, key=lambda row: (row[2], -row[3]))[3]  # the best score, the earliest of equals
    return {exercise: json.loads(found) for exercise, found, _, attempt in rows
            if attempt == counted and json.loads(found)}
