"""Prompts that say what they mean: the lecture-12 keys agree with the story their prompts tell.

Each test is one agreement a careful reader checked by hand: the image of a landmark said to be in
the picture lies inside the frame, a centre defined as the null space is keyed as the null space,
a direction whose sense is asked is graded with that sense, for every variant a student can draw.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import sympy
import yaml

from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.calibration import calibrate
from cvgrader.engine.kinds.decomposition import decompose
from cvgrader.core.results import Status
from cvgrader.spec import load_exercise

SET = Path(__file__).resolve().parents[1] / "exercises" / "lecture-12"


def load(exercise_id: str):
    exercise = load_exercise(SET / f"{exercise_id}.yaml")
    return exercise, solve(exercise)


def matrix_choices(exercise_id: str) -> list[sympy.Matrix]:
    """The printed M and every M a variant can draw."""
    raw = yaml.safe_load((SET / f"{exercise_id}.yaml").read_text(encoding="utf-8"))
    drawn = raw.get("variants", {}).get("draw", {}).get("M", {}).get("choices", [])
    return [sympy.Matrix(m) for m in [raw["params"]["M"], *drawn]]


def test_the_landmark_said_to_be_in_the_picture_is_imaged_inside_the_frame():
    exercise, _ = load("l12-21")
    width, height = map(int, re.search(r"(\d+) × (\d+) pixel", exercise.prompt).groups())
    M = exercise.params["M"]
    found = decompose(M, "front")
    # The decomposed principal point is the middle of the frame the prompt names.
    assert (found["o_x"], found["o_y"]) == (sympy.Rational(width, 2), sympy.Rational(height, 2))
    x, y = (M[row, 3] / M[2, 3] for row in (0, 1))  # the image of the world origin
    assert 0 < x < width and 0 < y < height
    assert M[2, 3] > 0  # the origin is in front, as the prompt and the mistakes' feedback say


def test_the_noisy_camera_centre_is_keyed_as_the_null_space_the_prompt_defines():
    exercise, solution = load("l12-16")
    assert "null space" in exercise.prompt
    M = np.array(calibrate(exercise.params["world"], exercise.params["image"], "a44"), dtype=float)
    null = np.linalg.svd(M)[2][-1]
    key = np.array([float(c) for c in solution.expected["centre"]])
    assert np.allclose(key, null[:3] / null[3], rtol=0, atol=1e-6)
    # -RᵀT with the decomposed, not quite orthonormal R is another point, though inside the tolerance.
    found = KINDS["calibrate_and_decompose"].solve(exercise.params)
    other = -np.array(found["R"], dtype=float).T @ np.array(found["T"], dtype=float)
    assert 0.001 < np.abs(other - key).max() < exercise.parts["centre"].tolerance.value


@pytest.mark.parametrize("M", matrix_choices("l12-18"), ids=lambda m: f"a44={m[2, 3]}")
def test_the_facing_direction_points_at_the_visible_origin_in_every_variant(M):
    found = KINDS["camera_location"].solve({"M": M, "visible": (0, 0, 0)})
    facing, centre = sympy.Matrix(found["facing"]), sympy.Matrix(found["centre"])
    assert facing.dot(sympy.zeros(3, 1) - centre) > 0
    assert facing in (sympy.Matrix(M[2, :3]).T, -sympy.Matrix(M[2, :3]).T)


# (facing as answered, status, diagnosis, note)
FACING = [
    ([-1, 2, 2], Status.CORRECT, None, "the way the camera looks"),
    ([-3, 6, 6], Status.CORRECT, None, "a positive multiple"),
    (["-1/3", "2/3", "2/3"], Status.CORRECT, None, "the unit vector"),
    ([1, -2, -2], Status.PARTIAL, "facing_backwards", "(a41, a42, a43) as printed points behind: a44 < 0"),
    ([2, -4, -4], Status.PARTIAL, "facing_backwards", "a multiple of the backward normal"),
    ([1920, -1440, 960], Status.INCORRECT, "first_row_as_normal", "the first row"),
    ([-1, 2, 3], Status.INCORRECT, None, "not the normal"),
]


@pytest.mark.parametrize(("raw", "status", "diagnosis", "note"), FACING, ids=[row[3] for row in FACING])
def test_the_facing_part_is_graded_with_the_sense_it_asks(raw, status, diagnosis, note):
    exercise, solution = load("l12-18")
    result = grade_exercise(exercise, {"centre": [320, -550, -640], "facing": raw}, solution)
    [verdict] = [part.verdict for part in result.parts if part.name == "facing"]
    assert (verdict.status, verdict.diagnosis) == (status, diagnosis), note


def test_an_oriented_direction_without_a_spec_mistake_says_it_points_the_other_way(tmp_path: Path) -> None:
    source = (SET / "l12-18.yaml").read_text(encoding="utf-8")
    start = source.index("  - name: facing_backwards")
    end = source.index("  - name: first_row_as_normal")
    (tmp_path / "l12-18.yaml").write_text(source[:start] + source[end:], encoding="utf-8")
    exercise = load_exercise(tmp_path / "l12-18.yaml")
    result = grade_exercise(exercise, {"centre": [320, -550, -640], "facing": [1, -2, -2]}, solve(exercise))
    [verdict] = [part.verdict for part in result.parts if part.name == "facing"]
    assert verdict.status is Status.INCORRECT
    assert "points the opposite way" in verdict.feedback


def test_the_decomposition_scale_is_defined_on_the_matrix_given():
    exercise, solution = load("l12-19")
    # q3 is a row of M̂/|γ|, of length 1: |γ| is the length of M̂'s own (m31, m32, m33).
    assert "|q_3|" not in exercise.prompt
    M = exercise.params["M"]
    assert solution.expected["scale"] == sympy.sqrt(sum(M[2, j] ** 2 for j in range(3)))
