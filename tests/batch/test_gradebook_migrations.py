"""Gradebook migrations: a gradebook of an earlier schema is upgraded in place, in one transaction, keyed on PRAGMA user_version."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.batch import gradebook
from cvgrader.batch.gradebook import MIGRATIONS, SCHEMA_VERSION, Gradebook, GradebookError, Migration


def _as_schema_1(db: Path) -> None:
    """Take a gradebook back to the first schema, as every gradebook made before migrations is."""
    connection = sqlite3.connect(db)
    with connection:
        connection.execute("DROP INDEX IF EXISTS parts_by_question")
        connection.execute("ALTER TABLE reviews DROP COLUMN reviewer")
        connection.execute("INSERT OR REPLACE INTO meta (key, value) VALUES ('schema', '1')")
    connection.execute("PRAGMA user_version = 0")
    connection.close()


def _state(db: Path) -> tuple[int, set[str], set[str], str]:
    connection = sqlite3.connect(db)
    try:
        version = connection.execute("PRAGMA user_version").fetchone()[0]
        columns = {row[1] for row in connection.execute("PRAGMA table_info(reviews)")}
        indexes = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type = 'index'")}
        schema = connection.execute("SELECT value FROM meta WHERE key = 'schema'").fetchone()[0]
        return version, columns, indexes, schema
    finally:
        connection.close()


def _rows(db: Path) -> list[tuple]:
    connection = sqlite3.connect(db)
    try:
        return connection.execute("SELECT student, name, file_hash, score FROM attempts ORDER BY student").fetchall()
    finally:
        connection.close()


@pytest.fixture
def graded_class(submissions: Path, tmp_path: Path) -> Path:
    out = tmp_path / "out"
    api.grade(submissions=[submissions], out=out)
    return out / "gradebook.sqlite"


def test_a_new_gradebook_has_the_latest_schema(graded_class: Path) -> None:
    version, columns, indexes, schema = _state(graded_class)
    assert version == SCHEMA_VERSION == MIGRATIONS[-1].version
    assert "reviewer" in columns and "parts_by_question" in indexes and schema == str(SCHEMA_VERSION)


def test_a_schema_1_gradebook_is_upgraded_in_place_by_the_next_run(graded_class: Path, submissions: Path) -> None:
    before = _rows(graded_class)
    _as_schema_1(graded_class)
    assert _state(graded_class)[0] == 0 and "reviewer" not in _state(graded_class)[1]

    api.grade(submissions=[submissions], out=graded_class.parent)  # a rerun: nothing new to grade

    version, columns, indexes, schema = _state(graded_class)
    assert (version, schema) == (SCHEMA_VERSION, str(SCHEMA_VERSION))
    assert "reviewer" in columns and "parts_by_question" in indexes
    assert _rows(graded_class) == before  # every attempt kept as it was


def test_a_reader_upgrades_an_old_gradebook_too(graded_class: Path, tmp_path: Path) -> None:
    _as_schema_1(graded_class)
    api.review_export(db=graded_class, out=tmp_path / "review.csv")  # opens the gradebook to read it
    assert _state(graded_class)[0] == SCHEMA_VERSION


def test_a_failing_migration_leaves_the_gradebook_as_it_was(graded_class: Path, monkeypatch) -> None:
    _as_schema_1(graded_class)
    before = _rows(graded_class)
    # Migration 2 runs first, then a broken 3: neither may remain.
    broken = (*MIGRATIONS, Migration(SCHEMA_VERSION + 1, "broken", "CREATE TABLE attempts (x INTEGER);"))
    monkeypatch.setattr(gradebook, "MIGRATIONS", broken)
    monkeypatch.setattr(gradebook, "SCHEMA_VERSION", SCHEMA_VERSION + 1)
    with pytest.raises(GradebookError, match="could not be upgraded from gradebook schema 1.*left as it was"):
        Gradebook.open(graded_class).close()
    version, columns, indexes, schema = _state(graded_class)
    assert (version, schema) == (0, "1") and "reviewer" not in columns and "parts_by_question" not in indexes
    assert _rows(graded_class) == before


def test_a_gradebook_of_a_newer_schema_is_refused_untouched(graded_class: Path) -> None:
    connection = sqlite3.connect(graded_class)
    connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 5}")
    connection.close()
    with pytest.raises(GradebookError, match=f"schema {SCHEMA_VERSION + 5}.*newer cvgrader"):
        Gradebook.open(graded_class).close()
    assert _state(graded_class)[0] == SCHEMA_VERSION + 5


def test_a_database_that_is_not_a_gradebook_is_refused(tmp_path: Path) -> None:
    other = tmp_path / "other.sqlite"
    connection = sqlite3.connect(other)
    connection.execute("CREATE TABLE songs (title TEXT)")
    connection.commit()
    connection.close()
    with pytest.raises(GradebookError, match="not a cvgrader gradebook"):
        Gradebook.open(other).close()
    assert {row[0] for row in sqlite3.connect(other).execute("SELECT name FROM sqlite_master")} == {"songs"}


def test_every_migration_splits_into_whole_statements() -> None:
    for migration in MIGRATIONS:
        assert gradebook._statements(migration.sql), migration.version
    with pytest.raises(ValueError, match="incomplete statement"):
        gradebook._statements("CREATE TABLE x (a INTEGER")
