"""Equations answers: a set of homogeneous equations, right in any order and each row up to a nonzero factor.

Each row grades one part of l12-11 (the two DLT equations of one correspondence), the other part
answered right, exactly as the answers would come out of answers.yaml.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.results import Status
from cvgrader.spec import load_exercise

ROOT = Path(__file__).resolve().parents[2]
SET = ROOT / "exercises" / "lecture-12"
EXERCISE = load_exercise(SET / "l12-11.yaml")
SOLUTION = solve(EXERCISE)
C, P, I, V = Status.CORRECT, Status.PARTIAL, Status.INCORRECT, Status.INVALID

# The key of the printed numbers, world (2, 1, 3) imaged at (4, 5).
X_ROW = [2, 1, 3, 1, 0, 0, 0, 0, -8, -4, -12, -4]
Y_ROW = [0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, -5]
X_FIXED = [2, 1, 3, 1, 0, 0, 0, 0, -8, -4, -12, 4]
Y_FIXED = [0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, 5]
KEY = {"homogeneous": [X_ROW, Y_ROW], "a44_fixed": [X_FIXED, Y_FIXED]}


def times(k, row):
    return [k * entry for entry in row]


# (part, the part's answer, status, diagnosis, words in the feedback, note)
ROWS = [
    ("homogeneous", [X_ROW, Y_ROW], C, None, None, "as the key writes it"),
    ("homogeneous", [Y_ROW, X_ROW], C, None, None, "reordered rows"),
    ("homogeneous", [times(-1, X_ROW), Y_ROW], C, None, None, "one row negated: x ch4 - ch1 = 0 is the same"),
    ("homogeneous", [times(-1, Y_ROW), times(-1, X_ROW)], C, None, None, "both negated and reordered"),
    ("homogeneous", [times(3, X_ROW), times(-2, Y_ROW)], C, None, None, "each row by its own factor"),
    ("homogeneous", [[str(entry / 2) for entry in X_ROW], Y_ROW], C, None, None, "a row halved, in decimals"),
    ("homogeneous", [X_ROW, [0] * 12], I, None, "Row 2 is all zeros", "a zero row is no equation"),
    ("homogeneous", [X_ROW, times(2, X_ROW)], I, None, "Row 2 repeats an equation", "a row duplicated instead of the other"),
    ("homogeneous", [X_ROW, X_ROW], I, None, "Row 2 repeats an equation", "the same row twice"),
    ("homogeneous", [X_ROW, [0, 0, 0, 0, 2, 1, 3, 1, -10, -5, -15, 5]], I, None,
     "Row 2 is not one of the equations", "a wrong row: one coefficient's sign"),
    ("homogeneous", [[1] * 12, [0] * 12], I, None, "Row 1 is not one of the equations", "a wrong row and a zero row"),
    ("homogeneous", [times(-1, [0, 0, 0, 0, 2, 1, 3, 1, 10, 5, 15, 5]), [2, 1, 3, 1, 0, 0, 0, 0, 8, 4, 12, 4]], P,
     "image_terms_sign", None, "the spec's mistake, found in any order and sign"),
    ("homogeneous", [list(column) for column in zip(X_ROW, Y_ROW)], P, "transposed", None, "equations as columns"),
    ("homogeneous", [X_ROW], I, None, "2 rows of 12 are expected", "one equation missing"),
    ("homogeneous", [X_ROW, Y_ROW, times(2, X_ROW)], I, None, "2 rows of 12 are expected", "a third row"),
    ("homogeneous", [X_ROW[:11], Y_ROW[:11]], I, None, "2 rows of 12 are expected", "a coefficient short"),
    ("homogeneous", [X_ROW, "a b c"], V, None, None, "unreadable"),
    ("a44_fixed", [times(-1, Y_FIXED), X_FIXED], C, None, None, "[D | b] rows reordered, one negated"),
    ("a44_fixed", [times(5, X_FIXED), times(-1, Y_FIXED)], C, None, None, "[D | b] rows scaled"),
    ("a44_fixed", [times(-1, Y_ROW), X_ROW], P, "right_side_sign", None, "the right side negated, rows reordered"),
    ("a44_fixed", [X_FIXED, X_FIXED], I, None, "Row 2 repeats an equation", "a [D | b] row duplicated"),
]


@pytest.mark.parametrize(("part", "raw", "status", "diagnosis", "words", "note"), ROWS,
                         ids=[f"{row[0]}-{row[5]}" for row in ROWS])
def test_equations_table(part, raw, status, diagnosis, words, note):
    result = grade_exercise(EXERCISE, {**KEY, part: raw}, SOLUTION)
    [verdict] = [found.verdict for found in result.parts if found.name == part]
    assert verdict.status is status, (note, verdict)
    assert verdict.diagnosis == diagnosis, note
    if words is not None:
        assert words in verdict.feedback, (note, verdict.feedback)
    if status is C:
        assert verdict.credit == 1
    elif status is P:
        assert 0 < verdict.credit < 1
    else:
        assert verdict.credit == 0


def test_a_negated_row_was_the_example_of_the_issue():
    """The one the issue names: a negated DLT row earned 0 with a sign-flip diagnosis; it is right."""
    result = grade_exercise(EXERCISE, {**KEY, "homogeneous": [times(-1, X_ROW), times(-1, Y_ROW)]}, SOLUTION)
    assert result.status is C and result.score == result.max_score
    assert all(part.verdict.diagnosis is None for part in result.parts)


def test_the_report_marks_the_wrong_row_whole():
    result = grade_exercise(EXERCISE, {**KEY, "homogeneous": [Y_ROW, [1] * 12]}, SOLUTION)
    [verdict] = [part.verdict for part in result.parts if part.name == "homogeneous"]
    wrong = {entry.index for entry in verdict.entries if not entry.correct}
    assert wrong == {(1, j) for j in range(12)}


def test_mismatch_feedback_names_rows_not_the_key():
    result = grade_exercise(EXERCISE, {**KEY, "homogeneous": [[1] * 12, [2] * 12]}, SOLUTION)
    [verdict] = [part.verdict for part in result.parts if part.name == "homogeneous"]
    assert "Rows 1 and 2 are not equations" in verdict.feedback
    assert "-8" not in verdict.feedback and "-12" not in verdict.feedback  # the key is not revealed


def test_an_equations_spec_may_configure_transposed_but_not_sign_flip(tmp_path: Path) -> None:
    source = (SET / "l12-11.yaml").read_text(encoding="utf-8")
    (tmp_path / "l12-11.yaml").write_text(source + "detectors:\n  transposed: {credit: 0.5}\n", encoding="utf-8")
    exercise = load_exercise(tmp_path / "l12-11.yaml")
    columns = [list(column) for column in zip(X_ROW, Y_ROW)]
    [verdict] = [p.verdict for p in grade_exercise(exercise, {**KEY, "homogeneous": columns}, solve(exercise)).parts
                 if p.name == "homogeneous"]
    assert (verdict.diagnosis, verdict.credit) == ("transposed", 0.5)
    (tmp_path / "l12-11.yaml").write_text(source + "detectors:\n  sign_flip: off\n", encoding="utf-8")
    with pytest.raises(api.SpecError, match="sign_flip"):
        load_exercise(tmp_path / "l12-11.yaml")
