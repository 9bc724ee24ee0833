"""Forms a spec requires of a right answer, checked on what the student wrote."""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.results import Status
from cvgrader.spec import load_exercise

C, P, I = Status.CORRECT, Status.PARTIAL, Status.INCORRECT


def with_form(tmp_path: Path, exercise_id: str, form: str):
    source = (paths.assignment_dir() / f"{exercise_id}.yaml").read_text(encoding="utf-8")
    path = tmp_path / f"{exercise_id}.yaml"
    source = "\n".join(line for line in source.splitlines() if not line.startswith("  form:"))  # 2i has one
    path.write_text(source.replace("answer:\n  type: ", f"answer:\n  form: [{form}]\n  type: ", 1), encoding="utf-8")
    return load_exercise(path)


# (form, exercise, raw answer, status, note)
ROWS = [
    ("simplified", "2c", [0, "sqrt(2)"], C, "as simple as the key"),
    ("simplified", "2c", [0, 1.414], C, "a decimal leaves no arithmetic undone"),
    ("simplified", "2c", [0, "2/sqrt(2)"], P, "a division left to do"),
    ("simplified", "2c", ["cos(45°) - sin(45°)", "sin(45°) + cos(45°)"], P, "the rotation not worked out"),
    ("simplified", "2c", "(0, 2/sqrt(2))", P, "the same, as one string"),
    ("simplified", "2d", [2, "2 - sqrt(2)"], C, "the key's own form"),
    ("simplified", "2d", [2, "-sqrt(2) + 2"], C, "a leading minus is a sign, not an operation"),
    ("exact", "2k", ["34/29", "85/29"], C, "fractions"),
    ("exact", "2k", [1.17, 2.93], P, "decimals"),
    ("exact", "2k", ["1.17", "85/29"], P, "one decimal entry"),
    ("exact", "2k", ["3.4e1/29", "85/29"], P, "scientific notation"),
    ("no_inverse_of_product", "2i", "T(-1, -2) R(-45)", C, "worked out"),
    ("no_inverse_of_product", "2i", "(R(45) T(1, 2))^-1", I, "an inverse of a product"),
    ("no_inverse_of_product", "2i", "inv(R(45)*T(1, 2))", I, "inv of a product"),
]


@pytest.mark.parametrize("form, exercise_id, raw, status, note", ROWS, ids=[f"{r[0]}-{r[4]}" for r in ROWS])
def test_a_right_value_in_another_form_earns_the_forms_credit(tmp_path, form, exercise_id, raw, status, note):
    exercise = with_form(tmp_path, exercise_id, form)
    item = grade_exercise(exercise, raw, solve(exercise))
    assert item.status is status, (note, item.feedback)
    if status is not C:
        assert item.diagnosis == f"form_{form}" and "the question asks for" in item.feedback


def test_dehomogenised_asks_for_the_last_coordinate_one(tmp_path):
    source = (paths.assignment_dir() / "1d.yaml").read_text(encoding="utf-8")
    (tmp_path / "1d.yaml").write_text(source.replace("      type: homogeneous\n      label: the point",
                                                     "      type: homogeneous\n      form: [dehomogenised]\n"
                                                     "      label: the point"), encoding="utf-8")
    exercise = load_exercise(tmp_path / "1d.yaml")
    graded = {part.name: part.verdict for part in grade_exercise(exercise, {"homogeneous": [2, 2, 2], "another": [3, 3, 3]},
                                                                 solve(exercise)).parts}
    assert graded["homogeneous"].status is P and graded["homogeneous"].diagnosis == "form_dehomogenised"
    assert graded["another"].status is C


def test_a_form_that_cannot_apply_to_the_answer_type_is_refused(tmp_path):
    with pytest.raises(api.SpecError, match="the elementary_factors form does not apply to a vector answer"):
        with_form(tmp_path, "1a", "elementary_factors")
