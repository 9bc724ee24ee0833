"""Notations students use and confuse, graded against the real banks: what is read, and what is refused with the likely fix."""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.results import Status

ROOT = Path(__file__).resolve().parents[2]
BANK = {exercise.id: exercise for exercise in
        [*load_assignment(), *load_assignment(exercises=ROOT / "exercises" / "lecture-12")]}
SOLUTIONS: dict[str, object] = {}

C, P, I, V = Status.CORRECT, Status.PARTIAL, Status.INCORRECT, Status.INVALID


def grade_part(exercise_id: str, part: str | None, raw):
    """The verdict on one part, the other parts left unanswered."""
    exercise = BANK[exercise_id]
    if exercise_id not in SOLUTIONS:
        SOLUTIONS[exercise_id] = solve(exercise)
    result = grade_exercise(exercise, raw if part is None else {part: raw}, SOLUTIONS[exercise_id])
    return next(item for item in result.parts if item.name == part).verdict


# Read: (exercise, part, raw answer, status, diagnosis, note), grouped by the class of notation.
READ = [
    # MATLAB-style vectors and matrices, where a vector or matrix is asked
    ("1a", None, "[30 20]", C, None, "entries apart by spaces"),
    ("1a", None, "[30; 20]", C, None, "a column, rows apart by ';'"),
    ("1a", None, "[30 20]'", C, None, "a row transposed is a column"),
    ("2d", None, "[2 2 - sqrt(2)]", C, None, "spaces on both sides of a minus: one entry"),
    ("2c", None, "[cos(45°) - sin(45°) sin(45°) + cos(45°)]", C, None, "expressions as entries"),
    ("2h", None, "[1/3 0 0; 0 1/2 0; 0 0 1]", C, None, "a matrix, rows apart by ';'"),
    ("2h", None, "[1/3, 0, 0; 0, 0.5, 0; 0, 0, 1]", C, None, "commas and ';' together"),
    ("3e", None, "[ku 0 512; 0 kv 512; 0 0 1]", C, None, "symbols as entries"),
    ("3e", None, "[ku 0 0; 0 kv 0; 512 512 1]'", C, None, "a transposed matrix is transposed"),
    ("3e", None, "[ku 0 0; 0 kv 0; 512 512 1]", P, "transposed", "without the transpose, the generic detector"),
    ("1d", "homogeneous", "[2 2 2]", C, None, "a homogeneous point"),
    ("1d", "homogeneous", "[3; 3; 3]", C, None, "a homogeneous point as a column"),
    ("2j", None, "[6 -2]", C, None, "a direction: [6 -2] is two entries"),
    ("l12-05", "inverse", "[2/3 2/3 -1/3; -1/3 2/3 2/3; 2/3 -1/3 2/3]", C, None, "signs stuck to numbers"),
    ("l12-05", "inverse", "[2/3 -1/3 2/3; 2/3 2/3 -1/3; -1/3 2/3 2/3]'", C, None, "R' of an orthonormal R"),
    ("l12-11", "homogeneous", "[2 1 3 1 0 0 0 0 -8 -4 -12 -4; 0 0 0 0 2 1 3 1 -10 -5 -15 -5]", C, None,
     "equations, one row each"),
    # [1 -2] is two entries (as in MATLAB), [1 - 2] one
    ("1a", None, "[-30 -20]", P, "image_plane_behind", "[-30 -20] is two negative entries"),
    ("1a", None, "[30 -20]", I, None, "two entries, the second negative"),
    ("1a", None, "[30 - 20]", I, None, "one entry, 10: a vector of one entry"),
    ("1a", None, "[30, 20 -0]", C, None, "with commas, spaces do not separate: 20 - 0"),
    # R' is the transpose, read exactly
    ("3b", None, "R' (P - T)", C, None, "R' is Rᵀ"),
    ("3b", None, "R'*(P - T)", C, None, "with a star"),
    ("3b", None, "R' P - R' T", C, None, "distributed"),
    ("3b", None, "R’ (P − T)", C, None, "a typographic apostrophe"),
    ("3b", None, "(R')' (P - T)", P, "rotation_not_inverted", "transposed twice is R again"),
    ("2e", None, "(R' T')'", C, None, "the transpose of a product reverses it, exactly"),
    ("2i", None, "T(1, 2)' R(45)'", I, None, "a translation's transpose is not its inverse"),
    ("2i", None, "T(-1, -2) R(45)'", I, "form_elementary_factors", "R(45)' = R(-45), but not written as a factor"),
    # ** and ^ are both powers, in every kind of answer
    ("2d", None, [2, "2 - 2**(1/2)"], C, None, "** in a number"),
    ("2d", None, [2, "2 - 2^(1/2)"], C, None, "^ in a number"),
    ("2h", None, "[3**-1 0 0; 0 2^-1 0; 0 0 1]", C, None, "** and ^ in a matrix"),
    ("3b", None, "R**-1 (P - T)", C, None, "** in a product"),
    ("2i", None, "T(1, 2)**-1 R(45)**-1", C, None, "** on elementary factors"),
    # sqrt2 and sqrt 2 are the root of 2
    ("2c", None, [0, "sqrt2"], C, None, "sqrt2"),
    ("2c", None, "[0 sqrt2]", C, None, "sqrt2 as a MATLAB-style entry"),
    ("2c", None, [0, "2/sqrt2"], C, None, "2/sqrt2"),
    ("2d", None, [2, "2 - sqrt 2"], C, None, "sqrt 2"),
    ("2c", None, "[0 sqrt 2]", C, None, "sqrt 2 inside MATLAB-style brackets"),
    # a/b c: with a space, (a/b)·c
    ("4b", None, "1/4 pi L (d/f)^2 cos(alpha)^4", C, None, "1/4 pi, with a space, is (1/4)·π"),
    ("4b", None, "(1/4) pi L (d/f)^2 cos(alpha)^4", C, None, "the fraction in parentheses"),
]


@pytest.mark.parametrize(("exercise_id", "part", "raw", "status", "diagnosis", "note"), READ,
                         ids=[f"{row[0]}-{row[5]}" for row in READ])
def test_notation_is_read(exercise_id, part, raw, status, diagnosis, note):
    verdict = grade_part(exercise_id, part, raw)
    assert (verdict.status, verdict.diagnosis) == (status, diagnosis), (note, verdict.feedback)


# Refused: (exercise, part, raw, words of the message, the fix suggested (as shown), the answer
# with that fix, and how that answer is graded). The fix is built from the student's own text,
# never from the key, and is itself an answer of the expected form: graded, it is read, and right
# or wrong as the student's own numbers make it.
REFUSED = [
    # space where a comma was meant, in a vector or point
    ("1i", None, "(9/5 23/5)", "Did you mean a comma between 9/5 and 23/5?", "(9/5, 23/5)", "(9/5, 23/5)", C),
    ("1a", None, "(30 20)", "comma between 30 and 20", "(30, 20)", "(30, 20)", C),
    ("1a", None, "30 20", "comma between 30 and 20", "30, 20", "30, 20", C),
    ("2c", None, "(cos(45°) 1.414)", "comma between cos(45°) and 1.414", "(cos(45°), 1.414)", "(cos(45°), 1.414)", I),
    ("2i", None, "T(1 2)^-1 R(45)^-1", "comma between 1 and 2", "T(1, 2)^-1 R(45)^-1", "T(1, 2)^-1 R(45)^-1", C),
    # ... and where the list is already as long as asked, an operator
    ("1a", None, "[30, 20 1]", "two numbers side by side (20 1)", "20*1", "[30, 20*1]", C),
    ("4g", "Y", "0.177 1", "two numbers side by side", "0.177*1", "0.177*1", C),
    # a sign between two terms without a comma: one entry or two?
    ("1a", None, "(30 -20)", "unclear whether you mean one entry, 30 - 20, or two entries",
     "(30, -20) for two entries, or (30 - 20) for one", "(30, -20)", I),
    ("2d", None, "(2 -0.586)", "or two entries, 2 and -0.586", "(2, -0.586)", "(2, -0.586)", I),
    ("2i", None, "T(-1 -2) R(-45)", "or two values, -1 and -2", "T(-1, -2) R(-45)", "T(-1, -2) R(-45)", C),
    # ';' where ',' was meant, or ';' outside square brackets
    ("1a", None, "(30; 20)", "only inside square brackets", "(30, 20)", "(30, 20)", C),
    ("1a", None, "30; 20", "only inside square brackets", "30, 20", "30, 20", C),
    ("2h", None, "(1/3 0 0; 0 1/2 0; 0 0 1)", "only inside square brackets", "[1/3 0 0; 0 1/2 0; 0 0 1]",
     "[1/3 0 0; 0 1/2 0; 0 0 1]", C),
    ("2h", None, "1/3 0 0; 0 1/2 0; 0 0 1", "only inside square brackets", "[1/3 0 0; 0 1/2 0; 0 0 1]",
     "[1/3 0 0; 0 1/2 0; 0 0 1]", C),
    ("2i", None, "T(-1; -2) R(-45)", "';' between the values of a function", "T(-1, -2) R(-45)",
     "T(-1, -2) R(-45)", C),
    ("2h", None, "[1/3 0 0; 0 1/2 0; 0 0 1;]", "';' with no row after it", "[1/3 0 0; 0 1/2 0; 0 0 1]",
     "[1/3 0 0; 0 1/2 0; 0 0 1]", C),
    # a closing bracket missing
    ("1a", None, "[30, 20", "never closed", "[30, 20]", "[30, 20]", C),
    ("2h", None, "[[1/3, 0, 0], [0, 1/2, 0], [0, 0, 1]", "never closed", "[[1/3, 0, 0], [0, 1/2, 0], [0, 0, 1]]",
     "[[1/3, 0, 0], [0, 1/2, 0], [0, 0, 1]]", C),
    ("2d", None, ["2", "2 - sqrt(2"], "In entry 2: You opened '(' but never closed it", "2 - sqrt(2)",
     ["2", "2 - sqrt(2)"], C),
    ("4b", None, "L*pi/4*(d/f^2*cos(alpha)^4", "never closed", "L*pi/4*(d/f^2*cos(alpha)^4)",
     "L*pi/4*(d/f^2*cos(alpha)^4)", I),
    # unbalanced brackets: a closer too many, or the wrong one
    ("1a", None, "30, 20]", "without a matching '['", "[30, 20], or remove the ']'", "[30, 20]", C),
    ("1e", None, "(1/2, 1/2]", "closed it with ']'", "(1/2, 1/2)", "(1/2, 1/2)", C),
    ("4b", None, "L*pi/4*(d/f))^2*cos(alpha)^4", "without a matching '('", "(L*pi/4*(d/f))^2*cos(alpha)^4",
     "(L*pi/4*(d/f))^2*cos(alpha)^4", I),
    ("2h", None, "[1/3 0 0; 0 1/2 0; 0 0 1)", "closed it with ')'", "[1/3 0 0; 0 1/2 0; 0 0 1]",
     "[1/3 0 0; 0 1/2 0; 0 0 1]", C),
    # x for times, where x is no symbol of the question
    ("4g", "Y", "1.7697x10^-1", "Did you mean to multiply?", "1.7697*10^-1", "1.7697*10^-1", C),
    ("4g", "Y", "17697 x 10^-5", "Did you mean to multiply?", "17697 * 10^-5", "17697 * 10^-5", C),
    ("2c", None, ["0", "2 x cos(45°)"], "In entry 2: You wrote 'x' after 2", "2 * cos(45°)", ["0", "2 * cos(45°)"], C),
    # a decimal comma in a number
    ("4g", "Y", "0,177", "Did you use a comma as a decimal point?", "0.177", "0.177", C),
    ("2k", None, ["1,17", "2,93"], "In entry 1: You wrote 1,17", "1.17", ["1.17", "2.93"], C),
    # a/bc: (a/b)·c or a/(bc)?
    ("4b", None, "1/4pi L (d/f)^2 cos(alpha)^4", "unclear whether 1/4pi divides by 4 alone or by 4pi",
     "(1/4) pi", "(1/4) pi L (d/f)^2 cos(alpha)^4", C),
    ("2c", None, [0, "2/2sqrt(2)"], "unclear whether 2/2sqrt(2)", "2/(2 sqrt(2))", [0, "2/(2 sqrt(2))"], I),
    # MATLAB-style forms that are not read
    ("2h", None, "[1/3 0 0; 0 1/2 0; 0 0]", "rows of different lengths: row 1 has 3 entries, row 3 has 2",
     "[1 2; 3 4]", None, None),
    ("2h", None, "[[1/3 0 0] [0 1/2 0] [0 0 1]]", "inside a matrix written with spaces or ';'", "[1 2; 3 4]", None,
     None),
    ("4b", None, "L'", "transpose, which only makes sense for matrices", "e.g. 2*L^2/3 + sqrt(L)", None, None),
    ("4g", "Y", "0;177", "a single value is expected", "e.g. 0.25 or 5/7", None, None),
    ("2e", None, "T; R", "no place in a product of transforms", "e.g. T(1, 2) R(45)", None, None),
]


@pytest.mark.parametrize(("exercise_id", "part", "raw", "words", "shown", "fixed", "fixed_status"), REFUSED,
                         ids=[f"{row[0]}-{row[2]}" for row in REFUSED])
def test_unreadable_notation_is_told_the_likely_fix(exercise_id, part, raw, words, shown, fixed, fixed_status):
    verdict = grade_part(exercise_id, part, raw)
    assert verdict.status is V, verdict.feedback
    assert words in verdict.feedback
    assert shown in verdict.feedback
    assert verdict.feedback.count(verdict.failure.message) == 1
    if fixed is not None:
        assert grade_part(exercise_id, part, fixed).status is fixed_status


def test_messages_speak_to_the_student():
    for exercise_id, part, raw, *_ in REFUSED:
        assert grade_part(exercise_id, part, raw).failure.message.startswith(("You", "Your", "In ", "It is unclear"))


# Every answer that can be given a shape it does not have, and the raw answer of the wrong shape.
WRONG_SHAPE = {"number": "[1, 2]", "expression": "[1, 2]", "vector": "[1 2; 3 4]",
               "homogeneous": "[1 2; 3 4]", "direction": "[1 2; 3 4]", "matrix": "7"}


def _examples(feedback: str) -> list[str]:
    """The values an example shows after 'e.g.': 0.25 or 5/7; [[1, 2], [3, 4]], or as [1 2; 3 4]."""
    shown = feedback.split("e.g. ", 1)[1].split("; any", 1)[0].removesuffix(".")
    return [value for both in shown.split(", or as ") for value in both.split(" or ")]


PARTS = [(exercise_id, part, settings.type) for exercise_id, exercise in BANK.items()
         for part, settings in exercise.answer_settings().items() if settings.type in WRONG_SHAPE]


@pytest.mark.parametrize(("exercise_id", "part", "answer_type"), PARTS, ids=[f"{e}-{p}" for e, p, _ in PARTS])
def test_the_example_of_the_form_is_readable_and_never_the_answer(exercise_id, part, answer_type):
    verdict = grade_part(exercise_id, part, WRONG_SHAPE[answer_type])
    assert verdict.status is V and "is expected" in verdict.feedback
    examples = _examples(verdict.feedback)
    assert examples
    for example in examples:
        graded = grade_part(exercise_id, part, example)
        assert graded.status is not V, (example, graded.feedback)
        assert graded.status is not C, f"the example {example} is the answer to {exercise_id} {part}"
