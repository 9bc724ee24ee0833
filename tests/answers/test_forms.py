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
    source = "\n".join(line for line in source.splitlines() if not line.startswith(("  form:", "  form_credit:")))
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
    ("no_inverse_of_product", "2i", "(R(45) T(1, 2))^-1", P, "an inverse of a product: the form's credit"),
    ("no_inverse_of_product", "2i", "inv(R(45)*T(1, 2))", P, "inv of a product: the form's credit"),
]


@pytest.mark.parametrize("form, exercise_id, raw, status, note", ROWS, ids=[f"{r[0]}-{r[4]}" for r in ROWS])
def test_a_right_value_in_another_form_earns_the_forms_credit(tmp_path, form, exercise_id, raw, status, note):
    exercise = with_form(tmp_path, exercise_id, form)
    item = grade_exercise(exercise, raw, solve(exercise))
    assert item.status is status, (note, item.feedback)
    if status is not C:
        assert item.diagnosis == f"form_{form}" and "the question asks for" in item.feedback
        assert item.score == pytest.approx(0.5 * item.max_score), "form_credit defaults to half the points"
        assert "in another form it earns half of the points" in item.feedback


def _variant_of_2i(product: str):
    import dataclasses

    from cvgrader.engine.solve import solve
    from cvgrader.engine.parameters import convert_params

    exercise = {exercise.id: exercise for exercise in api.load_assignment()}["2i"]
    raw = {**exercise.raw_params, "product": product}
    mine = dataclasses.replace(exercise, params=convert_params(exercise.kind, raw, exercise.symbols), raw_params=raw)
    return mine, solve(mine)


# 2i as it ships (form: [elementary_factors]), for the printed product and a student's own:
# (the student's product, raw answer, status, credit, note)
ELEMENTARY_ROWS = [
    ("R(135) T(3, -5)", "inv(T(3, -5)) inv(R(135))", C, 1.0, "issue 18: each factor inverted with inv() is in form"),
    ("R(135) T(3, -5)", "T(3, -5)^-1 R(135)^-1", C, 1.0, "each factor inverted with ^-1, as before"),
    ("R(135) T(3, -5)", "T(-3, 5) R(-135)", C, 1.0, "the factors worked out"),
    ("R(45) T(1, 2)", "inv(T(1, 2)) R(45)⁻¹", C, 1.0, "both spellings of an inverted factor mixed"),
    ("R(135) T(3, -5)", "inv(R(135) T(3, -5))", I, 0.0, "the question restated: 2i sets form_credit 0, and says so"),
    ("R(45) T(1, 2)", "(R(45) T(1, 2))^-1", I, 0.0, "the same with ^-1"),
    ("R(30) T(-2, 4)", "inv(R(30) * T(-2, 4))", I, 0.0, "the same, multiplied with *"),
    ("R(135) T(3, -5)", "inv(R(135)) inv(T(3, -5))", P, 0.5, "not the inverse: the spec's reversed_order, not a form"),
]


@pytest.mark.parametrize("product, raw, status, credit, note", ELEMENTARY_ROWS, ids=[r[4] for r in ELEMENTARY_ROWS])
def test_a_form_requirement_lowers_the_credit_and_says_why(product, raw, status, credit, note):
    exercise, solution = _variant_of_2i(product)
    item = grade_exercise(exercise, raw, solution)
    assert (item.status, item.score / item.max_score) == (status, credit), (note, item.feedback)
    if item.diagnosis == "form_elementary_factors":
        assert "in another form it earns no points" in item.feedback
        assert "Your value is right, but the question asks for the transform as a product of elementary" in item.feedback


@pytest.mark.parametrize("form_credit, status, words", [(0, I, "it earns no points"), (0.25, P, "a quarter"),
                                                        (1, C, None)])
def test_a_spec_sets_its_form_credit(tmp_path, form_credit, status, words):
    source = (paths.assignment_dir() / "2i.yaml").read_text(encoding="utf-8")
    (tmp_path / "2i.yaml").write_text(source.replace("  form_credit: 0 ", f"  form_credit: {form_credit} "),
                                      encoding="utf-8")
    exercise = load_exercise(tmp_path / "2i.yaml")
    item = grade_exercise(exercise, "(R(45) T(1, 2))^-1", solve(exercise))
    assert item.score == pytest.approx(form_credit * item.max_score)
    if words:
        assert item.status is status and words in item.feedback


def test_a_form_credit_outside_0_to_1_is_refused(tmp_path):
    source = (paths.assignment_dir() / "2i.yaml").read_text(encoding="utf-8")
    (tmp_path / "2i.yaml").write_text(source.replace("  form_credit: 0 ", "  form_credit: 2 "), encoding="utf-8")
    with pytest.raises(api.SpecError, match="form_credit"):
        load_exercise(tmp_path / "2i.yaml")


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
