"""A spec's `angles` and `unit` settings: validated, and one reading of angles wherever answers are compared."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.cli import main
from cvgrader.grading.copies import right_for
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.parsing import AngleUnit
from cvgrader.core.results import Status
from cvgrader.spec.soundness import check_spec
from cvgrader.spec import SpecError, load_exercise

# Assignment 1's 2c with a literal mistake: the point turned by 90° instead of 45°, written with bare angles.
ROTATE = """\
id: 2c
title: Rotating a point about the origin
topic: modeling transformations
points: 1
kind: rotate_2d
prompt: Rotate (1, 1) by 45° about the origin.
params: {point: [1, 1], angle: 45}
answer:
  type: vector
mistakes:
  - name: turned_twice_as_far
    answer: ["cos 90 - sin 90", "sin 90 + cos 90"]
    printed_only: true
    feedback: You turned by twice the angle.
"""


def spec(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "2c.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_an_unknown_unit_is_refused_at_its_line(tmp_path):
    path = spec(tmp_path, ROTATE.replace("kind: rotate_2d\n", "kind: rotate_2d\nangles: gradians\n"))
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1
    assert f"{path.name}:6: angles: expected one of: degrees, radians; got 'gradians'" in result.output


def test_unit_is_a_setting_of_numeric_answers_only(tmp_path):
    text = ROTATE.replace("  type: vector\n", "  type: vector\n  unit: degrees\n")
    assert load_exercise(spec(tmp_path, text)).answer.unit is AngleUnit.DEGREES
    choice = (Path(__file__).resolve().parents[2] / "exercises" / "assignment-1" / "4e.yaml").read_text("utf-8")
    path = tmp_path / "4e.yaml"
    path.write_text(choice.replace("  type: choice\n", "  type: choice\n  unit: degrees\n", 1), encoding="utf-8")
    with pytest.raises(SpecError) as caught:
        load_exercise(path)
    assert any("answer.unit" in str(problem) and "not a choice" in str(problem) for problem in caught.value.problems)


def test_a_literal_mistake_is_read_as_a_student_answer_is(tmp_path):
    exercise = load_exercise(spec(tmp_path, ROTATE))
    # Read in degrees, the mistake is (-1, 1): a student who turned by 90° is told so.
    item = grade_exercise(exercise, ["-1", "1"], solve(exercise))
    assert item.parts[0].verdict.diagnosis == "turned_twice_as_far"
    radians = load_exercise(spec(tmp_path, ROTATE.replace("kind: rotate_2d\n", "kind: rotate_2d\nangles: radians\n")))
    assert grade_exercise(radians, ["-1", "1"], solve(radians)).parts[0].verdict.diagnosis is None


def test_a_literal_mistake_that_is_the_key_read_in_degrees_is_refused(tmp_path):
    text = ROTATE.replace('["cos 90 - sin 90", "sin 90 + cos 90"]', '["cos 45 - sin 45", "sin 45 + cos 45"]')
    with pytest.raises(SpecError) as caught:
        load_exercise(spec(tmp_path, text))
    assert any("gives the right answer for the printed numbers" in str(problem) for problem in caught.value.problems)
    assert load_exercise(spec(tmp_path, text.replace("kind: rotate_2d\n", "kind: rotate_2d\nangles: radians\n")))


def test_copy_checks_read_angles_as_grading_does(tmp_path):
    exercise = load_exercise(spec(tmp_path, ROTATE))
    bare = ["cos 45 - sin 45", "sin 45 + cos 45"]
    assert right_for(exercise, bare, solve(exercise))
    assert grade_exercise(exercise, bare, solve(exercise)).status is Status.CORRECT
    radians = load_exercise(spec(tmp_path, ROTATE.replace("kind: rotate_2d\n", "kind: rotate_2d\nangles: radians\n")))
    assert not right_for(radians, bare, solve(radians))


def test_soundness_reads_a_literal_mistake_as_grading_does(tmp_path):
    # A varying prompt shows each student's own angle (validate refuses the printed 45 there).
    varying = ROTATE.replace("by 45°", "by {{angle}}°") + "variants:\n  draw:\n    angle: {choices: [45, 90]}\n"
    found = check_spec(load_exercise(spec(tmp_path, varying)), samples=20, secret="s" * 16)
    # For a student whose angle is 90°, the mistake read in degrees is their right answer.
    assert any("turned_twice_as_far gives the right answer" in problem for problem in found.problems)
    radians = varying.replace("kind: rotate_2d\n", "kind: rotate_2d\nangles: radians\n")
    assert check_spec(load_exercise(spec(tmp_path, radians)), samples=20, secret="s" * 16).problems == ()
