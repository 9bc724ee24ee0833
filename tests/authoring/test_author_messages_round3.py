"""Spec numbers are finite where a number is meant, and messages an author can act on: declarations,
constraints, steps in prompts and names, bracketed formulas, and `cvgrade check`'s solutions."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.spec import SpecError, load_exercise

PE04 = paths.bundled("exercises") / "projective-extras" / "pe-04.yaml"
A1 = paths.bundled("exercises") / "assignment-1"


def _problems(path: Path) -> list[str]:
    with pytest.raises(SpecError) as refused:
        load_exercise(path)
    return [str(problem) for problem in refused.value.problems]


def _spec(tmp_path: Path, source: Path, old: str, new: str) -> Path:
    text = source.read_text(encoding="utf-8")
    assert old in text, old
    folder = tmp_path / source.parent.name
    folder.mkdir(exist_ok=True)
    path = folder / source.name
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


# --- every number finite -------------------------------------------------------------------------

@pytest.mark.parametrize("old, new, where", [
    ("points: 2", "points: 2\ntolerance: {relative: .inf}", "tolerance.relative"),
    ("points: 2", "points: 2\ntolerance: {relative: 0.01, absolute: .nan}", "tolerance.absolute"),
    ("points: 2", "points: 2\ntolerance: {absolute: -.inf}", "tolerance.absolute"),
    ("points: 2", "points: 2\ntolerance: {relative: 1.0e+999}", "tolerance.relative"),  # overflows to inf
    ("points: 2", "points: .inf", "points"),
    ("  f: 10", "  f: .inf", "params.f"),
    ("  P: [3, 2, 1]", "  P: [3, .nan, 1]", "params.P.1"),
    ("    credit: 0.5", "    credit: .nan", "mistakes.0.credit"),
])
def test_a_non_finite_number_anywhere_in_a_spec_is_refused_where_it_is(tmp_path, old, new, where):
    path = _spec(tmp_path, A1 / "1a.yaml", old, new)
    found = [problem for problem in _problems(path) if "expected a finite number" in problem]
    assert found and any(f": {where}: " in problem for problem in found), _problems(path)


@pytest.mark.parametrize("old, new", [
    ("    A: {entries: [{range: [-3, 3]}", "    A: {entries: [{range: [-3, .inf]}"),
    ("{range: [1, 5]}]}\n    B:", "{range: [1, 5], step: .nan}]}\n    B:"),
])
def test_a_non_finite_number_in_a_draw_is_refused(tmp_path, old, new):
    path = _spec(tmp_path, PE04, old, new)
    assert any("expected a finite number" in problem and "variants.draw" in problem for problem in _problems(path))


# --- messages an author can act on -------------------------------------------------------------------

@pytest.mark.parametrize("declaration, shape", [
    ("matrix3x4", (3, 4)), ("matrix 3x4", (3, 4)), ("matrix 3 x 4", (3, 4)), ("matrix3×4", (3, 4)),
])
def test_a_matrix_declared_without_blanks_is_a_matrix(tmp_path, declaration, shape):
    path = _spec(tmp_path, PE04, "P: {type: matrix 3x4, doc: the camera's projection matrix}",
                 f"P: {{type: {declaration}}}")
    exercise = load_exercise(path)
    assert exercise.kind.param("P").shape == shape


@pytest.mark.parametrize("declaration", ["vector3", "vector 3"])
def test_a_vector_declared_without_blanks_is_a_vector(tmp_path, declaration):
    path = _spec(tmp_path, PE04, "  A: vector 3", f"  A: {declaration}")
    assert load_exercise(path).kind.param("A").length == 3


@pytest.mark.parametrize("test", ["bigger", "nonzer", "positiv"])
def test_an_unknown_constraint_is_said_once_with_the_known_ones(tmp_path, test):
    path = _spec(tmp_path, PE04, '    - nonzero: "norm(cross(a, b))"', f'    - {test}: "norm(cross(a, b))"')
    found = _problems(path)
    assert any("unknown key" in problem and "nonzero" in problem for problem in found), found
    assert not any("unpack" in problem for problem in found), found


def test_a_step_shown_in_a_prompt_says_that_steps_are_not_shown(tmp_path):
    path = _spec(tmp_path, PE04, "Find the image of the line,", "With $a = {{a}}$, find the image of the line,")
    (found,) = _problems(path)
    assert "{{a}} is a where: step" in found and "never a step" in found


@pytest.mark.parametrize("name, meaning", [("R", "rotation"), ("T", "translation"), ("pi", "constant")])
def test_a_step_named_like_the_language_says_what_the_name_is(tmp_path, name, meaning):
    path = _spec(tmp_path, PE04, "  a: P hom(A)\n", f"  {name}: P hom(A)\n  a: P hom(A)\n")
    found = [problem for problem in _problems(path) if f"where.{name}:" in problem]
    assert found and meaning in found[0] and "name the step otherwise" in found[0]
    assert "T(...)" not in found[0] or name == "T"


@pytest.mark.parametrize("formula", ["[a, b] * 2", "[a[1], b[1]] / 2", "{a} + 1", "[1, 2]x"])
def test_an_unquoted_bracketed_formula_says_to_quote_it(tmp_path, formula):
    path = _spec(tmp_path, PE04, "formula: cross(a, b)", f"formula: {formula}")
    (found,) = _problems(path)
    assert "read as a YAML" in found and f'put it in quotes: "{formula}"' in found and ":25:" in found


def test_a_bracket_left_open_is_still_an_open_bracket(tmp_path):
    path = _spec(tmp_path, PE04, "formula: cross(a, b)", "formula: [a, b")
    (found,) = _problems(path)
    assert "never closed" in found


def _repository(tmp_path: Path) -> tuple[Path, Path]:
    exercises = Path(shutil.copytree(A1, tmp_path / "exercises" / "assignment-1"))
    solutions = tmp_path / "solutions"
    solutions.mkdir()
    shutil.copy(paths.bundled("solutions") / "assignment-1.yaml", solutions / "assignment-1.yaml")
    return exercises, solutions


@pytest.mark.slow
def test_check_does_not_cascade_a_broken_spec_into_unknown_answers(tmp_path):
    exercises, solutions = _repository(tmp_path)
    (exercises / "1a.yaml").write_text((exercises / "1a.yaml").read_text().replace("kind: pinhole_projection",
                                                                                   "kind: pinhole_projectio"))
    report = api.check(directory=exercises, solutions=solutions, samples=1)
    messages = [str(finding) for finding in report.findings]
    assert any("1a.yaml" in message and "kind" in message for message in messages)
    assert not any("does not have" in message for message in messages), messages


@pytest.mark.slow
@pytest.mark.parametrize("wrong, expected", [("1a: [30, 20]", "[30, 20]"), ("2a: [3, 4]", None)])
def test_a_wrong_key_shows_the_expected_value(tmp_path, wrong, expected):
    exercises, solutions = _repository(tmp_path)
    key = solutions / "assignment-1.yaml"
    text = key.read_text()
    if wrong not in text:
        pytest.skip(f"the key has no {wrong}")
    key.write_text(text.replace(wrong, wrong.split(":")[0] + ": [1, 1]"))
    report = api.check(directory=exercises, solutions=solutions, samples=1)
    (found,) = [str(finding) for finding in report.findings if wrong.split(":")[0] + ":" in str(finding)]
    assert "the spec expects" in found
    if expected:
        assert expected in found.replace(" ", "").replace(",", ", ")


def test_the_check_command_says_it_runs_a_pull_requests_extensions():
    from click.testing import CliRunner

    from cvgrader.cli import main

    shown = CliRunner().invoke(main, ["check", "--help"]).output
    assert "extensions" in shown and "pull_request_target" in shown
