"""Verdicts on a student's own numbers: (exercise, the student's parameters, raw answer) -> score and diagnoses.

Each row grades an answer against a variant of the real bank (the printed numbers where the
parameters are None), so a named mistake or detector is shown to follow each student's numbers,
not only the printed ones. Rows for one class of issue 18 sit together, the issue's case first.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.engine.parameters import convert_params

_ROOT = Path(__file__).resolve().parents[2]
BANK = {exercise.id: exercise for folder in ("assignment-1", "lecture-12", "projective-extras")
        for exercise in load_assignment(exercises=_ROOT / "exercises" / folder)}


def graded(exercise_id: str, params: dict | None, raw):
    exercise = BANK[exercise_id]
    if params:
        mine = {**exercise.raw_params, **params}
        exercise = dataclasses.replace(exercise, params=convert_params(exercise.kind, mine, exercise.symbols),
                                       raw_params=mine)
    return grade_exercise(exercise, raw, solve(exercise))


def diagnoses(item) -> dict[str | None, str | None]:
    return {part.name: part.verdict.diagnosis for part in item.parts if part.raw is not None}


# (exercise, the student's parameters or None, raw answer, share of the points, diagnoses of the answered parts, note)
ROWS = [
    # follow-through credit: a later step right for the student's own earlier values (1)
    ("l12-19", None, {"scale": 3, "sigma": 1, "T_z": -900, "r3": ["1/3", "-2/3", "-2/3"], "o_x": 320, "o_y": 240,
                      "f_x": 800, "f_y": 600, "r1": ["-2/3", "1/3", "-2/3"], "r2": ["-2/3", "-2/3", "1/3"], "T_x": -30,
                      "T_y": 60}, 4.75 / 6,
     {"scale": None, "sigma": "sigma_wrong_sigma", "T_z": "follow_through", "r3": "follow_through", "o_x": None,
      "o_y": None, "f_x": None, "f_y": None, "r1": "follow_through", "r2": "follow_through", "T_x": "follow_through",
      "T_y": "follow_through"}, "issue 18: σ = 1 carried through, 4.75 of 6 (2.5 before)"),
    ("l12-19", None, {"o_x": 300, "f_x": "20 sqrt(1631)"}, 0.75 / 12, {"o_x": None, "f_x": "follow_through"},
     "a wrong o_x carried into f_x"),
    ("l12-19", {"M": [[-2024, -2512, -976, 2394000], [1032, -2184, 1668, 1971000], [-2, -1, 2, 4500]]},
     {"sigma": -1, "T_z": -1500, "r3": ["2/3", "1/3", "-2/3"]}, 1.5 / 12,
     {"sigma": "sigma_wrong_sigma", "T_z": "follow_through", "r3": "follow_through"},
     "a student's own M̂ (m̂34 = 4500): σ = −1 carried into T_z and r3"),
    ("l12-19", None, {"sigma": 1, "T_z": -950}, 0, {"sigma": "sigma_wrong_sigma", "T_z": None},
     "not right for the student's σ either: no credit"),
    ("l12-19", None, {"T_z": -900}, 0, {"T_z": "sigma_wrong_T_z"}, "no σ given: nothing to follow through"),
    ("l12-03", None, {"matrix": [["sqrt(3)/2", "1/2", 0, 0], ["-1/2", "sqrt(3)/2", 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
                      "inverse": [["sqrt(3)/2", "-1/2", 0, 0], ["1/2", "sqrt(3)/2", 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]},
     0.5, {"matrix": "clockwise_rotation", "inverse": "follow_through"}, "the inverse of the student's clockwise R"),
    ("l12-01", None, {"matrix": [[1, 0, 0, -2], [0, 1, 0, 3], [0, 0, 1, -5], [0, 0, 0, 1]],
                      "inverse": [[1, 0, 0, 2], [0, 1, 0, -3], [0, 0, 1, 5], [0, 0, 0, 1]]},
     0.375, {"matrix": None, "inverse": "follow_through"}, "T built with −t, then inverted right"),
    ("l12-10", None, {"homogeneous": [2, 4, 6, 2], "image": [1, 2]}, 0.375,
     {"homogeneous": None, "image": "follow_through"}, "the image of the student's own C_h"),
    # degrees_as_radians on every part, about the student's own angle (4)
    ("l12-03", None, {"matrix": [[0.154, 0.988, 0, 0], [-0.988, 0.154, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, 0.125,
     {"matrix": "degrees_as_radians"}, "issue 18: l12-03's matrix with 30 read as radians"),
    ("l12-03", {"angle": 150}, {"inverse": [["cos(150 rad)", "sin(150 rad)", 0, 0], ["-sin(150 rad)", "cos(150 rad)", 0, 0],
                                            [0, 0, 1, 0], [0, 0, 0, 1]]}, 0.125,
     {"inverse": "degrees_as_radians"}, "the inverse part, a student's own 150°"),
    ("l12-04", None, {"matrix": [["cos(45 rad)", 0, "sin(45 rad)", 0], [0, 1, 0, 0], ["-sin(45 rad)", 0, "cos(45 rad)", 0],
                                 [0, 0, 0, 1]]}, 0.125, {"matrix": "degrees_as_radians"}, "about y"),
    ("l12-07", None, {"rotation": [[-0.2354, 0.0597, 0.9701], [0.4696, 0.8808, 0.0597], [-0.8509, 0.4696, -0.2354]]},
     0.25, {"rotation": "degrees_as_radians"}, "euler_angles: all three read as radians"),
    ("l12-07", {"alpha": 20, "beta": 60, "gamma": 30},
     {"rotation": [[-0.1469, 0.3603, -0.9212], [0.941, 0.3379, -0.0179], [0.3048, -0.8695, -0.3887]]},
     0.25, {"rotation": "degrees_as_radians"}, "euler_angles, a student's own angles"),
    ("2c", {"angle": 150}, ["cos(150 rad) - sin(150 rad)", "sin(150 rad) + cos(150 rad)"], 0.25,
     {None: "degrees_as_radians"}, "issue 18: 2c on a 150° question"),
    # named mistakes for the common slips (7)
    ("1i", None, [6, 15.33], 0, {None: "divided_by_Z"}, "issue 18: divided by the point's Z (3), not w (10)"),
    ("1i", None, ["18/3", "46/3"], 0, {None: "divided_by_Z"}, "the same, as fractions"),
    ("1i", {"M": [[1, 2, 3, 4], [5, 6, 7, 8], [1, 0, 0, 1]], "P": [2, 1, -3]}, [0.333, -1], 0, {None: "divided_by_Z"},
     "a student's own numbers: Z = -3, w = 3"),
    ("l12-01", None, {"inverse": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [2, -3, 5, 1]]}, 0,
     {"inverse": "transpose_as_inverse"}, "issue 18: the transpose taken as a translation's inverse"),
    ("l12-01", {"t": [-4, 1, 6]}, {"inverse": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-4, 1, 6, 1]]}, 0,
     {"inverse": "transpose_as_inverse"}, "a student's own translation"),
    ("l12-01", {"t": [1, 1, 1]}, {"inverse": "[1 0 0 0; 0 1 0 0; 0 0 1 0; 1 1 1 1]"}, 0,
     {"inverse": "transpose_as_inverse"}, "written as in MATLAB"),
    ("l12-10", None, {"image": [1, 1]}, 0, {"image": "divided_by_ch3"}, "issue 18: divided by c_h3, not c_h4"),
    ("l12-10", {"G": [2, -1, 1], "theta": -90, "alpha": 90, "C": [0, 0, 2], "f": 3, "P": [4, -2, 5]},
     {"image": [-0.25, -1]}, 0, {"image": "divided_by_ch3"}, "a student's own chain"),
    ("l12-10", {"G": [-3, 0, 2], "theta": 180, "alpha": -90, "C": [0, 0, 1], "f": 2, "P": [1, 6, 0]},
     {"image": ["4/7", "-2/7"]}, 0, {"image": "divided_by_ch3"}, "another, as fractions"),
    ("4g", {"rgb": [0.2, 0.1, 0.1]}, {"Y": 0.665}, 0, {"Y": "divided_by_0_17697"},
     "issue 18: the weights normalised twice (0.665 for 0.1177)"),
    ("4g", None, {"Y": 1}, 0, {"Y": "divided_by_0_17697"}, "the printed red: 0.17697 / 0.17697"),
    ("4g", {"rgb": [0.5, 0.5, 0.5]}, {"Y": 2.825}, 0, {"Y": "divided_by_0_17697"}, "a grey"),
    ("l12-21", None, {"heading": -202.62}, 0.125, {"heading": "angle_wrapped"},
     "issue 18: −202.62° for 157.38°, outside −180 to 180"),
    ("l12-21", None, {"heading": 517.38}, 0.125, {"heading": "angle_wrapped"}, "a turn the other way"),
    ("l12-21", None, {"tilt": 351.83}, 0.125, {"tilt": "angle_wrapped"}, "the tilt, −8.17° as 351.83°"),
    ("l12-21", None, {"heading": -157.38}, 0, {"heading": "sign_flip"}, "not a full turn: no angle_wrapped"),
    ("2j", None, [2, 6], 0, {None: "parallel_not_perpendicular"}, "issue 18: parallel to v = (1, 3)"),
    ("2j", None, [1, 3], 0, {None: "parallel_not_perpendicular"}, "v itself: parallel says more than given_back"),
    ("2j", {"v": [2, -5]}, [-4, 10], 0, {None: "parallel_not_perpendicular"}, "a student's own v"),
    ("2j", {"v": [2, -5]}, [5, 2], 1, {None: None}, "perpendicular: right"),
]


def test_follow_through_feedback_names_the_students_own_value():
    item = graded("l12-19", None, {"sigma": 1, "T_z": -900})
    feedback = {part.name: part.verdict.feedback for part in item.parts}
    assert feedback["T_z"].startswith("Right for your sigma = 1; sigma itself is wrong"), feedback["T_z"]


def test_a_spec_sets_its_follow_through_credit_and_uses_only_earlier_parts(tmp_path):
    from cvgrader.api import SpecError
    from cvgrader.spec import load_exercise

    source = (_ROOT / "exercises" / "lecture-12" / "l12-19.yaml").read_text(encoding="utf-8")
    (tmp_path / "l12-19.yaml").write_text(source + "follow_through: 0.5\n", encoding="utf-8")
    half = load_exercise(tmp_path / "l12-19.yaml")
    item = grade_exercise(half, {"sigma": 1, "T_z": -900}, solve(half))
    assert item.score == pytest.approx(0.5 * half.points / 12)
    (tmp_path / "l12-19.yaml").write_text(source.replace("uses: [scale, sigma]}", "uses: [scale, T_y]}", 1),
                                          encoding="utf-8")
    with pytest.raises(SpecError, match="'T_y' is no earlier part of this answer"):
        load_exercise(tmp_path / "l12-19.yaml")


@pytest.mark.parametrize("exercise_id, params, angle, radians", [
    ("2c", {"angle": 150}, "150", "5π/6"), ("2c", {"angle": 30}, "30", "π/6"), ("l12-03", None, "30", "π/6"),
    ("2c", {"angle": -45}, "-45", "-π/4")])
def test_degrees_as_radians_speaks_of_the_students_own_angle(exercise_id, params, angle, radians):
    turn = f"{angle} rad"
    raw = ([f"cos({turn}) - sin({turn})", f"sin({turn}) + cos({turn})"] if exercise_id == "2c" else
           {"matrix": [[f"cos({turn})", f"-sin({turn})", 0, 0], [f"sin({turn})", f"cos({turn})", 0, 0], [0, 0, 1, 0],
                       [0, 0, 0, 1]]})
    item = graded(exercise_id, params, raw)
    feedback = next(part.verdict.feedback for part in item.parts if part.raw is not None)
    assert f"{angle} means {angle}° = {radians} rad" in feedback, feedback
    assert angle.lstrip("-") == "45" or " 45 means" not in feedback


@pytest.mark.parametrize("exercise_id, params, raw, share, named, note", ROWS, ids=[f"{r[0]}-{r[5]}" for r in ROWS])
def test_verdicts_on_a_students_own_numbers(exercise_id, params, raw, share, named, note):
    item = graded(exercise_id, params, raw)
    assert diagnoses(item) == named, (note, [part.verdict.feedback for part in item.parts])
    assert item.score == pytest.approx(share * item.max_score), (note, item.score)
