"""When each generic detector applies: only where its sentence is true of the quantity asked.

The rule, per detector, is in docs/notation.md ("When a generic detector applies"); each row here is an
answer a student could plausibly write, with the verdict that keeps the feedback true.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.results import Status
from cvgrader.spec import load_exercise

ROOT = Path(__file__).resolve().parents[2]
BANK = {exercise.id: exercise for exercise in api.load_assignment()}
BANK |= {exercise.id: exercise for exercise in api.load_assignment(exercises=ROOT / "exercises" / "lecture-12")}
C, P, I = Status.CORRECT, Status.PARTIAL, Status.INCORRECT


def diagnosis_of(exercise_id: str, raw: object) -> tuple[Status, str | None]:
    item = grade_exercise(BANK[exercise_id], raw, solve(BANK[exercise_id]))
    part_diagnoses = [part.verdict.diagnosis for part in item.parts if part.verdict.diagnosis]
    return item.status, part_diagnoses[0] if part_diagnoses else None


# (exercise, raw answer, status, diagnosis, note)
ROWS = [
    # up_to_scale: only a homogeneous quantity is "the same in homogeneous terms"
    ("1e", [1, 1], I, None, "(1, 1, 2) with w dropped, not divided: a Cartesian point is no multiple"),
    ("2a", [6, 8], I, None, "twice a translated point is another point"),
    ("2k", [2, 5], I, "given_back", "the bare direction is not the projection: it is the given one"),
    ("2b", [4, 6], I, None, "a multiple of a scaled point is another point"),
    ("2h", [[2, 0, 0], [0, 3, 0], [0, 0, 6]], P, "up_to_scale", "a 2D homogeneous transform at another scale"),
    ("l12-14", None, None, None, "placeholder replaced below: a DLT matrix at another scale"),
    ("l12-20", {"f_x": 800, "f_y": 640, "M_int": [[-1600, 0, 640], [0, -1280, 480], [0, 0, 2]]}, P, "up_to_scale",
     "a camera's intrinsic matrix at another scale"),
    ("l12-09", {"matrix": [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, -1/25, 2]],
                "homogeneous": [100, 200, 1050, -20], "image": [-5, -10]}, P, "up_to_scale",
     "a perspective matrix at another scale"),
    ("l12-09", {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1/50, 1]],
                "homogeneous": [100, 200, 1050, -20], "image": [-10, -20]}, P, None,
     "twice the image point: Cartesian, so no up_to_scale"),
    # sign_flip: every entry negated, said of numbers, points and matrices alike
    ("1i", [-1.8, -4.6], I, "sign_flip", "every sign flipped"),
    ("2c", [0, "-sqrt(2)"], I, None, "one sign only is not a sign flip"),
    # swapped_coordinates: a 2-vector with x and y exchanged
    ("1a", [20, 30], P, "swapped_coordinates", "x and y exchanged"),
    ("2c", ["sqrt(2)", 0], P, "clockwise", "the spec's own mistake is tried first"),
    # not_dehomogenised: one more entry whose division is the point
    ("1a", [30, 20, 1], P, "not_dehomogenised", "w left on"),
    ("1a", [60, 40, 2], P, "not_dehomogenised", "w left on, not 1"),
    ("1a", [30, 20, 0], I, None, "w = 0 divides nothing"),
    # transposed: a matrix (or shape) read the other way round
    ("3c", [["x_1", "x_2", "x_3"], ["y_1", "y_2", "y_3"], ["z_1", "z_2", "z_3"]], P, "transposed", "R^T"),
    ("1h", {"M": "4x3", "K": "3x3", "I": "3x3", "0": "3x1"}, P, "transposed", "columns x rows"),
    # rounded_too_coarsely: close, and each entry rounded to 1 or 2 significant figures
    ("2k", [1.2, 2.9], P, "rounded_too_coarsely", "two significant figures"),
    ("2k", [1.3, 2.9], I, None, "not a rounding of 34/29"),
    # reversed_order: the right transforms, the other way round
    ("2e", "R T", I, "reversed_order", "reversed"),
    # degrees_as_radians: the numbers of a calculator left in radians
    ("2c", [-0.3256, 1.3762], P, "degrees_as_radians", "calculator in radians"),
    ("2c", ["cos(45 rad) - sin(45 rad)", "sin(45 rad) + cos(45 rad)"], P, "degrees_as_radians",
     "45 written in radians"),
    ("2c", ["cos 45 - sin 45", "sin 45 + cos 45"], C, None, "a bare 45 is read in degrees here: no such mistake"),
    # given_back: a value the question gives, written back, earns nothing, before any partial credit
    ("1e", [1, 1, 2], I, "given_back", "issue 18: 1e's point written back, no longer 0.5 as not_dehomogenised"),
    ("1e", "(1, 1, 2)", I, "given_back", "the same point, as a string"),
    ("2c", [1, 1], I, "given_back", "the point to rotate, not rotated"),
    ("1a", [3, 2, 1], I, "given_back", "the world point, not projected"),
    ("2i", "R(45) T(1, 2)", I, "given_back", "the product to invert, not inverted"),
    ("l12-03", {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "inverse": 30}, I, None,
     "a number part's 30 is the angle, but the part is a matrix: no comparison across shapes"),
    ("1e", [2, 2, 4], P, "not_dehomogenised", "a multiple of the given point is not the given point"),
    ("2c", [0, 1], I, None, "a 1 that is also in the point is a coincidence, never given_back"),
]
ROWS = [row for row in ROWS if row[1] is not None]


@pytest.mark.parametrize("exercise_id, raw, status, diagnosis, note", ROWS, ids=[f"{r[0]}-{r[4]}" for r in ROWS])
def test_each_generic_detector_applies_only_where_its_sentence_is_true(exercise_id, raw, status, diagnosis, note):
    assert diagnosis_of(exercise_id, raw) == (status, diagnosis), note


def test_given_back_names_what_was_given_and_a_spec_can_reweight_it(tmp_path: Path) -> None:
    item = grade_exercise(BANK["1e"], [1, 1, 2], solve(BANK["1e"]))
    assert item.score == 0 and "a value the question gives you (the homogeneous point" in item.feedback
    source = (paths.assignment_dir() / "1e.yaml").read_text(encoding="utf-8")
    (tmp_path / "1e.yaml").write_text(source + "detectors:\n  given_back: {credit: 0.1}\n", encoding="utf-8")
    reweighted = load_exercise(tmp_path / "1e.yaml")
    assert grade_exercise(reweighted, [1, 1, 2], solve(reweighted)).score == pytest.approx(0.1)
    (tmp_path / "1e.yaml").write_text(source + "detectors:\n  given_back: off\n", encoding="utf-8")
    off = load_exercise(tmp_path / "1e.yaml")
    assert grade_exercise(off, [1, 1, 2], solve(off)).diagnosis == "not_dehomogenised"


def test_a_dlt_matrix_at_another_scale_is_up_to_scale():
    exercise = BANK["l12-14"]
    expected = solve(exercise).expected
    doubled = [[str(2 * expected[i, j]) for j in range(expected.cols)] for i in range(expected.rows)]
    assert diagnosis_of("l12-14", doubled) == (P, "up_to_scale")


def test_a_spec_can_switch_a_detector_off(tmp_path: Path) -> None:
    source = (paths.assignment_dir() / "1a.yaml").read_text(encoding="utf-8")
    for spelling in ("off", "'off'", "false"):
        path = tmp_path / "1a.yaml"
        path.write_text(source + f"detectors:\n  swapped_coordinates: {spelling}\n", encoding="utf-8")
        exercise = load_exercise(path)
        item = grade_exercise(exercise, [20, 30], solve(exercise))
        assert (item.status, item.diagnosis) == (I, None), spelling
        assert "swapped" not in item.feedback


def test_a_detector_that_never_applies_to_the_answer_type_is_refused(tmp_path: Path) -> None:
    source = (paths.assignment_dir() / "1a.yaml").read_text(encoding="utf-8")
    (tmp_path / "1a.yaml").write_text(source + "detectors:\n  reversed_order: off\n", encoding="utf-8")
    with pytest.raises(api.SpecError, match="the reversed_order detector never applies to a vector answer"):
        load_exercise(tmp_path / "1a.yaml")
