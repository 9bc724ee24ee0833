"""The projective-extras set: every key checked against numpy, for the printed numbers and for drawn ones;
the answer key scores full marks; every mistake is diagnosed as itself; the variants are sound."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import sympy
import yaml

from cvgrader import api
from cvgrader.core import formatting
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.parsing import FormatFailure, parse_value
from cvgrader.spec.soundness import check_spec
from cvgrader.engine.variants import for_student

ROOT = Path(__file__).resolve().parents[2]
SET = ROOT / "exercises" / "projective-extras"
KEY = ROOT / "solutions" / "projective-extras.yaml"
SECRET = "projective-extras-test-secret"


def _hom(v: np.ndarray) -> np.ndarray:
    return np.append(v, 1.0)


def _dehom(v: np.ndarray) -> np.ndarray:
    return v[:-1] / v[-1]


def _rotation(axis: str, degrees: float) -> np.ndarray:
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])}[axis]


def _dlt(p: dict[str, np.ndarray]) -> np.ndarray:
    rows = []
    for i in range(1, 5):
        (x, y), (u, v) = p[f"a{i}"], p[f"b{i}"]
        rows += [[x, y, 1, 0, 0, 0, -u * x, -u * y, -u], [0, 0, 0, x, y, 1, -v * x, -v * y, -v]]
    h = np.linalg.svd(np.array(rows, dtype=float))[2][-1]
    return h.reshape(3, 3) / h[-1]


def _vanishing_through_camera(p: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    camera = p["K"] @ np.hstack([_rotation("y", p["theta"]), p["t"].reshape(3, 1)])
    d = p["B"] - p["A"]
    return {"direction": d, "vanishing_point": _dehom(camera @ np.append(d, 0.0))}


# Each exercise's answer from its parameters, written with numpy alone; True marks an answer that is
# right up to scale (homogeneous coordinates, a direction, a homography).
NUMPY: dict[str, tuple[Callable[[dict[str, np.ndarray]], object], bool]] = {
    "pe-01": (lambda p: _dehom(p["K"] @ p["d"]), False),
    "pe-02": (lambda p: np.cross(_hom(p["p"]), _hom(p["q"])), True),
    "pe-03": (lambda p: {"homogeneous": np.cross(p["l"], p["m"]), "point": _dehom(np.cross(p["l"], p["m"]))}, False),
    "pe-04": (lambda p: np.cross(p["P"] @ _hom(p["A"]), p["P"] @ _hom(p["B"])), True),
    "pe-05": (lambda p: _dehom(p["H"] @ _hom(p["p"])), False),
    "pe-06": (_dlt, True),
    "pe-07": (lambda p: np.linalg.inv(p["K"]).T @ _rotation("x", p["theta"]) @ p["n"], True),
    "pe-08": (lambda p: abs(p["l"] @ _hom(p["p"])) / np.hypot(p["l"][0], p["l"][1]), False),
    "pe-09": (_vanishing_through_camera, False),
}
UP_TO_SCALE_PARTS = {("pe-03", "homogeneous"), ("pe-09", "direction")}


def _floats(value: object) -> np.ndarray:
    """An exact answer (a SymPy number, tuple or matrix) as floats."""
    if isinstance(value, sympy.MatrixBase):
        return np.array(value.evalf(), dtype=float)
    if isinstance(value, tuple):
        return np.array([_floats(entry) for entry in value], dtype=float)
    return np.array(float(sympy.N(value)), dtype=float)


def _numpy_params(raw: dict) -> dict[str, np.ndarray]:
    return {name: np.array(value, dtype=float) for name, value in raw.items()}


def assert_same(got: object, want: object, up_to_scale: bool) -> None:
    got_values, want_values = np.ravel(_floats(got) if not isinstance(got, np.ndarray) else got), np.ravel(want)
    assert got_values.shape == want_values.shape
    if up_to_scale:
        pivot = int(np.argmax(np.abs(want_values)))
        got_values = got_values * (want_values[pivot] / got_values[pivot])
    np.testing.assert_allclose(got_values, want_values, rtol=1e-9, atol=1e-9)


def assert_answer(exercise_id: str, expected: object, params: dict[str, np.ndarray]) -> None:
    compute, up_to_scale = NUMPY[exercise_id]
    want = compute(params)
    if isinstance(want, dict):
        for part, value in want.items():
            assert_same(expected[part], value, (exercise_id, part) in UP_TO_SCALE_PARTS)
    else:
        assert_same(expected, want, up_to_scale)


@pytest.fixture(scope="module")
def bank() -> dict:
    return {exercise.id: exercise for exercise in api.load_assignment(exercises=SET)}


def _printed(exercise_id: str) -> dict:
    return yaml.safe_load((SET / f"{exercise_id}.yaml").read_text(encoding="utf-8"))["params"]


@pytest.mark.slow
def test_the_set_is_nine_formula_exercises_that_validate():
    result = api.validate(exercises=SET)
    assert not result.problems, "\n".join(map(str, result.problems))
    assert {exercise.kind.name for exercise in result.exercises} == {"formula"}
    assert {exercise.id for exercise in result.exercises} == set(NUMPY)


@pytest.mark.parametrize("exercise_id", sorted(NUMPY))
def test_the_printed_key_is_what_numpy_computes(bank, exercise_id):
    assert_answer(exercise_id, solve(bank[exercise_id]).expected, _numpy_params(_printed(exercise_id)))


@pytest.mark.parametrize("exercise_id", sorted(NUMPY))
def test_drawn_keys_are_what_numpy_computes_for_the_drawn_numbers(bank, exercise_id):
    exercise = bank[exercise_id]
    for student in ("ada", "grace", "alan", "edsger", "barbara"):
        mine = for_student(exercise, student, SECRET)
        assert mine.drawn, "every spec of the set varies"
        params = _numpy_params({**_printed(exercise_id), **mine.drawn})
        assert_answer(exercise_id, mine.solution.expected, params)


@pytest.mark.slow
def test_the_answer_key_file_is_what_numpy_computes_and_scores_full_marks():
    key = yaml.safe_load(KEY.read_text(encoding="utf-8"))
    for exercise_id, raw in key["answers"].items():
        read = {part: parse_value(value) for part, value in raw.items()} if isinstance(raw, dict) else parse_value(raw)
        assert not isinstance(read, FormatFailure)
        assert_answer(exercise_id, read, _numpy_params(_printed(exercise_id)))
    graded = api.submit(answers=KEY, exercises=SET)
    assert [item.exercise.id for item in graded.items if item.score != item.max_score] == []
    assert set(key["explanations"]) == set(key["answers"]) == set(NUMPY)
    assert all(len(text) > 120 for text in key["explanations"].values())


@pytest.mark.parametrize("exercise_id", sorted(NUMPY))
def test_each_mistake_written_out_is_diagnosed_as_itself(bank, exercise_id):
    exercise = bank[exercise_id]
    solution = solve(exercise)
    assert exercise.mistakes
    for mistake in exercise.mistakes:
        wrong = formatting.plain(solution.mistakes[mistake.name])
        if exercise.has_parts:
            raw = {part: formatting.plain(solution.part(part)) for part in exercise.parts} | {mistake.part: wrong}
        else:
            raw = wrong
        graded = grade_exercise(exercise, raw, solution)
        assert mistake.name in {part.verdict.diagnosis for part in graded.parts}, (mistake.name, graded.feedback)
        assert graded.score == pytest.approx(mistake.credit * exercise.points / len(exercise.answer_settings())
                                             + sum(part.score for part in graded.parts if part.name != mistake.part))


@pytest.mark.parametrize("exercise_id", sorted(NUMPY))
def test_the_variants_are_sound(bank, exercise_id):
    check = check_spec(bank[exercise_id], samples=25, secret=SECRET)
    assert check.samples == 25 and check.problems == ()
