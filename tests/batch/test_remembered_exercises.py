"""The exercises folder and course config a gradebook was graded with are its defaults afterwards, and the commands say so."""

from __future__ import annotations

import csv
import json
import shutil
import sqlite3
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.io import paths
from cvgrader.io.paths import display_path
from cvgrader.cli import main

KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.fixture
def setup(tmp_path: Path) -> dict[str, Path]:
    """Two students, and a copy of Assignment 1 whose 1a is worth 4 points (62 in all, not 60)."""
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    for student in ("ann", "ben"):
        (submissions / f"{student}.yaml").write_text(KEY.read_text().replace("student: answer-key",
                                                                             f"student: {student}"))
    exercises = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    spec = exercises / "1a.yaml"
    spec.write_text(spec.read_text().replace("points: 2", "points: 4"))
    return {"submissions": submissions, "exercises": exercises, "out": tmp_path / "out", "home": tmp_path}


def run(*arguments: object) -> tuple[int, str]:
    result = CliRunner().invoke(main, [str(argument) for argument in arguments])
    return result.exit_code, result.output


def max_score(out: Path, student: str = "ann") -> float:
    return json.loads((out / student / "results.json").read_text())["max_score"]


def meta(db: Path, key: str) -> str:
    return sqlite3.connect(db).execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()[0]


def test_a_rerun_of_grade_uses_the_remembered_exercises_and_says_so(setup) -> None:
    out = setup["out"]
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet", "--exercises", setup["exercises"])
    assert code == 0 and max_score(out) == 62
    assert "remembers" not in output  # a first run has nothing to remember
    assert meta(out / "gradebook.sqlite", "exercises") == str(setup["exercises"].resolve())
    (setup["submissions"] / "cat.yaml").write_text(KEY.read_text().replace("student: answer-key", "student: cat"))
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet")
    assert code == 0, output
    assert max_score(out, "cat") == 62  # not the bundled Assignment 1's 60
    assert ("using what this gradebook remembers of earlier runs: the exercises "
            f"{display_path(setup['exercises'])}") in output


def test_regrade_and_review_import_use_the_remembered_exercises_and_say_so(setup) -> None:
    out, db = setup["out"], setup["out"] / "gradebook.sqlite"
    assert run("grade", setup["submissions"], "--out", out, "--quiet", "--exercises", setup["exercises"])[0] == 0
    spec = setup["exercises"] / "1b.yaml"
    spec.write_text(spec.read_text().replace("points: 2", "points: 3", 1))
    code, output = run("regrade", "--db", db)
    assert code == 0 and "using what this gradebook remembers of earlier runs: the exercises" in output
    assert "ann (attempt 1, counted): 62 → 63 (+1)" in output  # the remembered folder, with its fix
    code, output = run("regrade", "--db", db, "--yes")
    assert code == 0 and max_score(out) == 63
    review = setup["home"] / "review.csv"
    review.write_text("student,attempt,exercise,part,score,comment\nann,1,1a,,2,Half: show the division by Z.\n")
    code, output = run("review", "import", review, "--db", db)
    assert code == 0 and "using what this gradebook remembers of earlier runs: the exercises" in output
    assert max_score(out) == 63 and json.loads((out / "ann" / "results.json").read_text())["score"] == 61


def test_another_folder_given_is_used_and_remembered_with_a_note_on_the_spec_hash(setup) -> None:
    out, db = setup["out"], setup["out"] / "gradebook.sqlite"
    assert run("grade", setup["submissions"], "--out", out, "--quiet")[0] == 0  # the bundled Assignment 1
    old_hash = meta(db, "spec_hash")
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet", "--exercises", setup["exercises"])
    assert code == 0, output
    shown = display_path(paths.assignment_dir())  # as messages name a path: from here where it is below here
    assert f"the exercises are now {display_path(setup['exercises'])}, not {shown} as this gradebook" in output
    assert f"their specs differ (spec hash {old_hash} → {meta(db, 'spec_hash')})" in output
    assert "run cvgrade regrade to grade them again" in output and old_hash != meta(db, "spec_hash")
    assert meta(db, "exercises") == str(setup["exercises"].resolve())
    code, output = run("regrade", "--db", db, "--yes")
    assert code == 0 and max_score(out) == 62  # regrade now takes the folder given last
    # The same specs in yet another folder: used, and said to be the same.
    same = Path(shutil.copytree(setup["exercises"], setup["home"] / "elsewhere"))
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet", "--exercises", same)
    assert code == 0 and "their specs are the same" in output


def test_the_gradebook_named_by_db_remembers_too(setup) -> None:
    db = setup["home"] / "books" / "class.sqlite"
    db.parent.mkdir()
    args = ("grade", setup["submissions"], "--db", db, "--quiet")
    assert run(*args, "--out", setup["out"], "--exercises", setup["exercises"])[0] == 0
    code, output = run(*args, "--out", setup["home"] / "again")
    assert code == 0 and max_score(setup["home"] / "again") == 62 and "remembers" in output


def test_a_remembered_folder_that_is_gone_asks_for_another(setup) -> None:
    out = setup["out"]
    assert run("grade", setup["submissions"], "--out", out, "--quiet", "--exercises", setup["exercises"])[0] == 0
    shutil.rmtree(setup["exercises"])
    code, output = run("regrade", "--db", out / "gradebook.sqlite")
    assert code == 2 and "which is not there any more; give --exercises DIR" in output
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet")
    assert code == 2 and "which is not there any more" in output


def test_the_course_config_is_remembered_too(setup) -> None:
    out = setup["out"]
    config = setup["home"] / "course" / "cvgrade.toml"
    config.parent.mkdir()
    config.write_text("[deadline]\ndue = 2020-01-01T00:00:00+00:00\npenalty_per_day = 1\n")  # long past: scores 0
    assert run("grade", setup["submissions"], "--out", out, "--quiet", "--config", config,
               "--times-from", "mtime")[0] == 0  # the files' clocks: named, and remembered with the config
    (setup["submissions"] / "cat.yaml").write_text(KEY.read_text().replace("student: answer-key", "student: cat"))
    code, output = run("grade", setup["submissions"], "--out", out, "--quiet")
    assert code == 0 and f"the course config {display_path(config)}" in output
    totals = {row["student"]: row["total"] for row in csv.DictReader((out / "grades.csv").open())}
    assert totals["cat"] == "0" and totals["ann"] == "0"  # the remembered deadline applies to the newcomer too
    assert any("after the deadline" in warning for warning in
               json.loads((out / "cat" / "results.json").read_text())["warnings"])
