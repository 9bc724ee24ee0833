"""Copy checks from the class index find what the per-roster check finds; discovery of submissions is safe."""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
from pathlib import Path

import pytest
import sympy

from cvgrader import api
from cvgrader.io import paths
from cvgrader.io.answers_file import read_answers
from cvgrader.batch import DiscoveryError, discover, safe_id
from cvgrader.batch.copyindex import ClassIndex, points, ranges
from cvgrader.grading.copies import note_other_variants
from cvgrader.io.course import load_course
from cvgrader.core.model import AnswerSettings, Tolerance

from batchkit import copy_marks

KEY = paths.bundled("solutions") / "assignment-1.yaml"


# With workers, the exact checks run in forked processes: they must mark what one process marks.
@pytest.mark.slow
@pytest.mark.parametrize("workers", [1, 2])
def test_the_class_index_marks_what_checking_every_classmate_marks(variant_course, tmp_path, workers):
    config, generated = variant_course
    submissions = Path(shutil.copytree(generated, tmp_path / "submissions"))
    course = load_course(config)
    # Two students hand in a classmate's right answers: the numbers of s00004 and of s00002.
    for copier, source in (("s00001", "s00004"), ("s00003", "s00002")):
        path = submissions / f"{copier}.yaml"
        text = path.read_text()
        keys = {entry.exercise.id: entry for entry in api.key(student=source, config=config)}
        lines = [f"  {exercise}: {json.dumps(_written(keys[exercise].expected))}" for exercise in ("1a", "2c", "2k")]
        head, _, _ = text.partition("answers:")
        path.write_text(head + "answers:\n" + "\n".join(lines) + "\n")
    api.grade(submissions=[submissions], out=tmp_path / "out", config=config, workers=workers)
    bank = api.load_assignment()
    for path in sorted(submissions.glob("*.yaml")):
        try:
            answers = read_answers(path)
        except Exception:  # noqa: BLE001 - a broken file of the generated class: no items to compare
            continue
        graded = api.submit(answers=path, config=config)
        slow = note_other_variants(graded, answers.answers, bank, roster=course.roster, secret=course.secret)
        expected = {item.exercise.id: list(item.matches_variant_of) for item in slow.items if item.matches_variant_of}
        assert copy_marks(tmp_path / "out" / "gradebook.sqlite", answers.student) == expected, path.name
        # The student's own results name no classmate: those marks are the instructor's.
        stored = json.loads((tmp_path / "out" / answers.student / "results.json").read_text())
        assert not any("matches_variant_of" in item for item in stored["items"]), path.name
    assert {exercise: ids for exercise, ids in copy_marks(tmp_path / "out" / "gradebook.sqlite", "s00001").items()
            if exercise in ("1a", "2c", "2k")} == {"1a": ["s00004"], "2c": ["s00004"], "2k": ["s00004"]}
    for student in ("s00001", "s00003"):
        shown = (tmp_path / "out" / student / "results.json").read_text() + (
            tmp_path / "out" / student / "report.html").read_text()
        assert "s00004" not in shown and "s00002" not in shown


def _written(value):
    return [str(entry) for entry in value] if isinstance(value, tuple) else str(value)


def test_fingerprints_find_answers_within_tolerance_and_across_cell_edges():
    settings, tolerance = AnswerSettings("vector"), Tolerance()
    index = ClassIndex()
    index.add("ann", "x", "", points((sympy.Rational(34, 29), sympy.Integer(3)), settings))
    index.add("ben", "x", "", points((sympy.Integer(7), sympy.Integer(-2)), settings))
    for written in ((1.17, 3), (1.1724, 3.0), (1.175, 2.995)):
        found = ranges(tuple(sympy.Float(v) for v in written), settings, tolerance)
        assert index.candidates("x", {"": found}) == {"ann"}, written
    assert index.candidates("x", {"": ranges((sympy.Integer(7), sympy.Integer(2)), settings, tolerance)}) == set()
    # Any multiple of a homogeneous answer is right: its fingerprint does not depend on the scale.
    homogeneous = AnswerSettings("homogeneous")
    index.add("cat", "h", "", points((sympy.Integer(1), sympy.Integer(2), sympy.Integer(1)), homogeneous))
    scaled = ranges((sympy.Integer(-3), sympy.Integer(-6), sympy.Integer(-3)), homogeneous, tolerance)
    assert index.candidates("h", {"": scaled}) == {"cat"}
    # An answer without numbers cannot be looked up: the index says it cannot tell.
    assert index.candidates("x", {"": None}) is None


def test_ids_become_safe_names_that_stay_apart():
    assert safe_id("jdoe") == "jdoe"
    unsafe = ["../../etc/passwd", "a b", "a_b", "grades.csv", ".hidden", "", "ü" * 3]
    made = [safe_id(raw) for raw in unsafe]
    assert made[3] != "grades.csv" and len(set(made)) == len(made)
    assert all(name and "/" not in name and not name.startswith(".") for name in made)


def test_links_out_of_a_submission_folder_are_not_followed(tmp_path):
    secret = tmp_path / "elsewhere" / "secret.yaml"
    secret.parent.mkdir()
    secret.write_bytes(KEY.read_bytes())
    repos = tmp_path / "repos"
    for name in ("kim", "lee", "max"):
        (repos / name).mkdir(parents=True)
    (repos / "kim" / "answers.yaml").write_bytes(KEY.read_bytes().replace(b"answer-key", b"kim"))
    os.symlink(secret, repos / "lee" / "answers.yaml")
    os.symlink(tmp_path / "elsewhere", repos / "mia")
    found = {submission.name: submission for submission in discover([repos])}
    assert found["kim"].problem is None
    assert "not followed" in found["lee"].problem and "not followed" in found["mia"].problem
    assert "no answers.yaml" in found["max"].problem
    summary = api.grade(submissions=[repos], out=tmp_path / "out")
    assert {student for student, _, _ in summary.failed} == {"lee", "max", "mia"}
    assert sorted(path.name for path in (tmp_path / "out").iterdir() if path.is_dir()) == ["kim"]


# With --ids file the ids come from the files themselves, hostile ones included.
@pytest.mark.parametrize("ids", ["name", "file"])
def test_nothing_is_written_outside_out_whatever_the_ids(tmp_path, ids):
    folder = tmp_path / "in"
    folder.mkdir()
    for number, student in enumerate(["../escaped", "/abs/olute", "gradebook.sqlite", "ok"]):
        (folder / f"f{number}.yaml").write_text(KEY.read_text().replace("student: answer-key",
                                                                          f"student: {json.dumps(student)}"))
    out = tmp_path / "out"
    summary = api.grade(submissions=[folder], out=out, ids=ids)
    assert summary.graded == 4
    assert sorted(path.name for path in tmp_path.iterdir()) == ["in", "out"]
    assert (out / "gradebook.sqlite").is_file()
    assert len([path for path in out.iterdir() if path.is_dir()]) == 4
    warnings = sqlite3.connect(out / "gradebook.sqlite").execute("SELECT id_warning FROM attempts").fetchall()
    assert all("the file says student:" in warning for (warning,) in warnings)


def test_a_folder_of_files_and_a_list_of_files_find_the_same_submissions(generated):
    files = sorted(generated.glob("*.yaml"))
    assert [s.name for s in discover([generated])] == [s.name for s in discover(files)] == [f.stem for f in files]
    with pytest.raises(DiscoveryError, match="no such file or folder"):
        discover([generated / "nobody.yaml"])


def test_looking_up_an_answer_finds_a_handful_of_classmates_to_check_not_the_class():
    import random

    generator = random.Random(12)
    settings, tolerance = AnswerSettings("vector"), Tolerance()
    rights = [(sympy.Rational(generator.randint(-5000, 5000), 100), sympy.Rational(generator.randint(-5000, 5000), 100))
              for _ in range(3000)]
    for size in (30, 3000):
        index = ClassIndex()
        for number, right in enumerate(rights[:size]):
            index.add(f"s{number}", "2k", "", points(right, settings))
        copied = ranges(tuple(sympy.Float(float(v), 4) for v in rights[size - 1]), settings, tolerance)
        found = index.candidates("2k", {"": copied})
        assert f"s{size - 1}" in found and len(found) <= 10  # of 30 or of 3,000: a few cells looked up


def test_a_student_folder_without_answers_yaml_says_what_it_holds(tmp_path):
    root = tmp_path / "repos"
    for student in ("ann", "jon", "kim"):
        (root / student).mkdir(parents=True)
    (root / "ann" / "answers.yaml").write_text(KEY.read_text())
    (root / "jon" / "answer.yaml").write_text(KEY.read_text())
    problems = {submission.name: submission.problem for submission in discover([root])}
    assert problems["ann"] is None
    assert "(it holds answer.yaml); name the answers file answers.yaml" in problems["jon"]
    assert "(it is empty)" in problems["kim"]
