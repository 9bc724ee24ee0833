"""Spec files: the bundled bank validates, and a broken spec gives errors a user can act on."""

from __future__ import annotations

import json
import subprocess
import sys
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.cli import main
from cvgrader.spec import load_exercise

from spec_files import problems_of

REPO = Path(__file__).resolve().parent.parent
GOOD_2D = """\
id: 2d
title: Rotating a point about another point
topic: modeling transformations
points: 2
kind: rotate_about_point
prompt: Rotate (1, 1) by 45° about (2, 2).
params:
  point: [1, 1]
  angle: 45
  centre: [2, 2]
answer:
  type: vector
"""


@pytest.mark.slow
def test_every_bundled_spec_validates():
    result = api.validate()
    assert result.problems == []
    ids = {exercise.id for exercise in result.exercises}
    expected = {f"1{c}" for c in "abcdefghi"} | {f"2{c}" for c in "abcdefghijk"} | \
        {f"3{c}" for c in "abcdefghi"} | {f"4{c}" for c in "abcdefgh"}
    assert expected <= ids


def test_good_spec_loads_with_exact_params(write_spec):
    exercise = load_exercise(write_spec("2d.yaml", GOOD_2D))
    assert exercise.params["angle"] == 45 and exercise.kind.name == "rotate_about_point"


def test_wrong_type_is_reported_with_file_line_and_path(tmp_path, monkeypatch, write_spec):
    monkeypatch.chdir(tmp_path)
    folder = tmp_path / "exercises" / "assignment-1"
    folder.mkdir(parents=True)
    path = write_spec("2d.yaml", GOOD_2D.replace("angle: 45", "angle: [45]"), folder=folder)
    assert problems_of(path) == ["exercises/assignment-1/2d.yaml:9: params.angle: expected a number, got a list"]


def test_an_unreadable_expression_is_reported_at_its_line(write_spec):
    path = write_spec("2d.yaml", GOOD_2D.replace("angle: 45", "angle: forty five"))
    [problem] = problems_of(path)
    assert ":9: params.angle: cannot read 'forty five'" in problem


def test_all_problems_of_a_file_are_reported_together(write_spec):
    broken = GOOD_2D.replace("  angle: 45\n", "").replace("points: 2", "points: -1").replace(
        "kind: rotate_about_point", "kind: rotate_about_point\ncolour: red")
    problems = problems_of(write_spec("2d.yaml", broken))
    assert len(problems) == 3, problems
    assert any("points: expected a number > 0, got -1" in p for p in problems)
    assert any("colour: unknown key" in p for p in problems)
    assert any("params.angle: missing; the rotate_about_point kind needs it" in p for p in problems)


def test_unknown_kind_lists_the_known_ones(write_spec):
    [problem] = problems_of(write_spec("2d.yaml", GOOD_2D.replace("rotate_about_point", "rotate_abuot_point")))
    assert ":5: kind: unknown exercise kind 'rotate_abuot_point'; known kinds:" in problem
    assert "rotate_about_point" in problem


def test_parameter_a_kind_cannot_use_is_refused(write_spec):
    spec = """\
    id: 1a
    title: t
    topic: t
    points: 1
    kind: pinhole_projection
    prompt: p
    params: {f: 10, P: [3, 2, 0]}
    answer: {type: vector}
    """
    [problem] = problems_of(write_spec("1a.yaml", spec))
    assert "params.P: the point lies in the plane of the centre of projection" in problem


def test_id_must_match_the_file_name(write_spec):
    [problem] = problems_of(write_spec("2e.yaml", GOOD_2D))
    assert "id: '2d' does not match the file name '2e.yaml'" in problem


def test_duplicate_keys_and_bad_yaml_are_reported_not_raised(write_spec):
    [duplicate] = problems_of(write_spec("2d.yaml", GOOD_2D + "points: 3\n"))
    assert ":13: duplicate key 'points'" in duplicate
    [syntax] = problems_of(write_spec("2d.yaml", GOOD_2D + "answer: [unclosed\n"))
    assert "2d.yaml:" in syntax and "not valid YAML" in syntax


def test_choice_needs_a_right_option_and_answer_type_must_fit_the_kind(write_spec):
    spec = """\
    id: 1c
    title: t
    topic: t
    points: 1
    kind: conceptual
    prompt: p
    answer:
      type: choice
      options:
        - {id: a, text: A}
        - {id: a, text: B}
    """
    problems = problems_of(write_spec("1c.yaml", spec))
    assert any("answer.options.1.id: option id 'a' is used twice" in p for p in problems)
    assert any("answer.options: no option is marked correct: true" in p for p in problems)
    wrong_type = GOOD_2D.replace("type: vector", "type: matrix")
    [problem] = problems_of(write_spec("2d.yaml", wrong_type))
    assert "answer.type: the rotate_about_point kind computes a vector; grade it as:" in problem


def test_a_mistake_formula_over_unknown_names_is_refused(write_spec):
    spec = GOOD_2D + "mistakes:\n  - name: m\n    feedback: f\n    formula: [\"angle + q\", 0]\n"
    [problem] = problems_of(write_spec("2d.yaml", spec))
    assert "mistake m: formula:" in problem and "names you can use: angle, centre1, centre2, point1, point2" in problem


def test_validate_command_prints_problems_and_exits_1_without_traceback(tmp_path, write_spec):
    write_spec("2d.yaml", GOOD_2D.replace("angle: 45", "angle: true"))
    write_spec("2a.yaml", GOOD_2D.replace("id: 2d", "id: 2a"))
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1
    assert "params.angle: expected a number, got true" in result.output
    assert "Traceback" not in result.output
    assert "1 of 2 spec files have problems" in result.output


def test_published_schema_file_is_current_and_cli_prints_it():
    published = (REPO / "schema" / "exercise.schema.json").read_text(encoding="utf-8")
    # A fresh process: a course's kinds registered by another test in this one are no part of the schema.
    fresh = subprocess.run([sys.executable, "-m", "cvgrader", "schema"], capture_output=True, text=True, check=True)
    assert published == fresh.stdout, "regenerate with: cvgrade schema > schema/exercise.schema.json"
    result = CliRunner().invoke(main, ["schema"])
    schema = json.loads(result.output)
    assert "rotate_about_point" in schema["properties"]["kind"]["enum"]


def test_bundled_spec_files_satisfy_the_published_schema():
    import jsonschema
    import yaml

    validator = jsonschema.Draft202012Validator(json.loads((REPO / "schema" / "exercise.schema.json").read_text()))
    for path in sorted(paths.assignment_dir().glob("*.yaml")):
        assert list(validator.iter_errors(yaml.safe_load(path.read_text(encoding="utf-8")))) == [], path.name


def test_the_schema_lists_every_generic_detector():
    from cvgrader.answers.base import GENERIC
    from cvgrader.spec import exercise_schema

    assert set(exercise_schema()["properties"]["detectors"]["propertyNames"]["enum"]) == set(GENERIC)


def test_printed_prompts_are_what_the_assignment_prints():
    from cvgrader.engine.prompts import render_prompt

    bank = {exercise.id: exercise for exercise in api.load_assignment()}
    assert "Let $f = 10$ be the focal length of a camera and $P = \\left(3, 2, 1\\right)$" in render_prompt(bank["1a"])
    assert "rotating it by $45°$ about the point\n$\\left(2, 2\\right)$" in render_prompt(bank["2d"])
    assert r"$M = R\left(45^\circ\right)\,T\left(1, 2\right)$" in render_prompt(bank["2i"])


@pytest.mark.parametrize(("tolerance", "mode", "value", "absolute"), [
    ("{relative: 0.01}", "relative", 0.01, 1e-9),
    ("{sigfigs: 3}", "sigfigs", 3, 1e-9),
    ("{decimals: 2, absolute: 0.001}", "decimals", 2, 0.001),
    ("{absolute: 0.05}", "absolute", 0.05, 0.05),
])
def test_tolerance_settings_load(tolerance, mode, value, absolute, write_spec):
    exercise = load_exercise(write_spec("2d.yaml", GOOD_2D + f"tolerance: {tolerance}\n"))
    assert (exercise.tolerance.mode.value, exercise.tolerance.value, exercise.tolerance.absolute) == (mode, value, absolute)


def test_mistake_names_must_be_unique(write_spec):
    spec = GOOD_2D + ("mistakes:\n  - {name: m, feedback: f, formula: [0, 0]}\n"
                      "  - {name: m, feedback: g, formula: [1, 1]}\n")
    [problem] = problems_of(write_spec("2d.yaml", spec))
    assert "mistakes.1.name: mistake name 'm' is used twice" in problem


@pytest.mark.parametrize("spec, old, new, message", [
    ("2c.yaml", "You rotated clockwise.", "You rotated clockwise by 45°.", "states 45, the printed value of angle"),
    ("2c.yaml", "You rotated clockwise.", "For the printed point, you rotated clockwise.",
     "speaks of the printed assignment"),
    ("1e.yaml", "You multiplied by w.", "You multiplied (1, 1, 2) by w.", "states (1, 1, 2), the printed value of point"),
    ("2h.yaml", "Let $M = {{M}}$.", "Let $M = {{M}}$ (in the printed assignment, the matrix of 2f).",
     "speaks of the printed assignment"),
])
def test_a_varying_spec_may_not_speak_of_the_printed_numbers(tmp_path, spec, old, new, message):
    source = (paths.assignment_dir() / spec).read_text(encoding="utf-8")
    assert old in source
    (tmp_path / spec).write_text(source.replace(old, new), encoding="utf-8")
    with pytest.raises(api.SpecError, match=re.escape(message)):
        load_exercise(tmp_path / spec)


def test_a_fixed_spec_may_speak_of_its_printed_numbers(tmp_path):
    source = (paths.assignment_dir() / "2c.yaml").read_text(encoding="utf-8")
    fixed = source.split("variants:")[0] + "variants: {fixed: true}\n"
    (tmp_path / "2c.yaml").write_text(fixed.replace("You rotated clockwise.", "You rotated clockwise by 45°."),
                                      encoding="utf-8")
    assert load_exercise(tmp_path / "2c.yaml").id == "2c"


def test_1h_format_example_is_not_its_answer():
    exercise = {exercise.id: exercise for exercise in api.load_assignment()}["1h"]
    assert "3x4" not in exercise.prompt and "3x3" not in exercise.prompt
