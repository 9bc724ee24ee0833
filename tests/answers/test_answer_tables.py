"""Answer tests in the spirit of STACK's fixtures: (exercise, student answer) -> verdict and diagnosis.

Each row grades a raw answer, exactly as it would come out of answers.yaml, against the real
Assignment 1 bank.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.results import Status

from budget import call_budget, linear_bound

BANK = {exercise.id: exercise for exercise in load_assignment()}
# The angle rows also grade lecture 12's angles and fixtures that set `angles` and `unit`.
_ROOT = Path(__file__).resolve().parents[2]
BANK |= {exercise.id: exercise for exercise in load_assignment(exercises=_ROOT / "exercises" / "lecture-12")
         if exercise.id in ("l12-03", "l12-08", "l12-21")}
BANK |= {exercise.id: exercise for exercise in load_assignment(exercises=_ROOT / "tests" / "fixtures" / "angles")}
SOLUTIONS = {exercise_id: solve(exercise) for exercise_id, exercise in BANK.items()}

C, P, I, V, M = Status.CORRECT, Status.PARTIAL, Status.INCORRECT, Status.INVALID, Status.MANUAL


def grade(exercise_id: str, raw):
    return grade_exercise(BANK[exercise_id], raw, SOLUTIONS[exercise_id])


# (exercise, raw answer, status, diagnosis, note)
ROWS = [
    # numbers and vectors: notation
    ("1a", [30, 20], C, None, "plain list"),
    ("1a", "(30, 20)", C, None, "tuple in a string"),
    ("1a", "30, 20", C, None, "bare comma list"),
    ("1a", ["3e1", "2.0e1"], C, None, "scientific notation"),
    ("1e", "(1/2, 1/2)", C, None, "fractions"),
    ("1e", [0.5, 0.5], C, None, "decimals"),
    ("1i", [1.8, 4.6], C, None, "exact decimals of 9/5, 23/5"),
    ("2c", [0, "√2"], C, None, "unicode root"),
    ("2c", [0, "2/sqrt(2)"], C, None, "unsimplified but equal"),
    ("2c", ["0", "2 cos(45°)"], C, None, "degrees inside a function"),
    ("2c", [0, 1.414], C, None, "rounded to 4 significant figures"),
    ("2d", [2, "2 - sqrt(2)"], C, None, "exact surd"),
    ("2d", ["2", "2 − √2"], C, None, "unicode minus and root"),
    ("2d", [2, 0.586], C, None, "three significant figures"),
    ("2k", [1.17, 2.93], C, None, "34/29 written 1.17 is right"),
    ("2k", ["34/29", "85/29"], C, None, "exact"),
    # numbers and vectors: mistakes
    ("1a", [-30, -20], P, "image_plane_behind", "spec mistake: plane behind the COP"),
    ("1a", [3, 2], I, "focal_length_forgotten", "spec mistake via formula"),
    ("1a", [20, 30], P, "swapped_coordinates", "generic: swapped"),
    ("1a", [31, 20], I, None, "plain wrong"),
    ("1a", [30, 20, 1], P, "not_dehomogenised", "homogeneous form given"),
    ("1i", [18, 46, 10], P, "not_dehomogenised", "forgot to divide by w"),
    ("1i", [-1.8, -4.6], I, "sign_flip", "every sign flipped"),
    ("2k", [1.2, 2.9], P, "rounded_too_coarsely", "1.2 is not 34/29"),
    ("2k", ["17/sqrt(29)*2/sqrt(29)", "17/29*5"], C, None, "worked but equal"),
    ("2k", ["34/sqrt(29)", "85/sqrt(29)"], P, "divided_by_length_once", "spec mistake"),
    ("2c", [0, "-sqrt(2)"], I, None, "wrong sign on one entry only is not a sign flip"),
    ("2c", ["sqrt(2)", 0], P, "clockwise", "spec mistake: rotated clockwise"),
    ("2d", [0, "sqrt(2)"], I, "rotated_about_origin", "spec mistake: forgot the centre"),
    ("2d", [0, "-sqrt(2)"], P, "not_moved_back", "spec mistake: did not translate back"),
    ("2a", [-1, -2], I, "subtracted_translation", "spec mistake"),
    ("1e", [2, 2], I, "multiplied_by_w", "spec mistake"),
    # homogeneous points and directions
    ("1d", {"homogeneous": [2, 2, 2], "another": [3, 3, 3]}, C, None, "any representatives"),
    ("1d", {"homogeneous": [1, 1, 1], "another": [1, 1, 1]}, P, "same_representative", "another must differ"),
    ("1d", {"homogeneous": [1, 1, 1], "another": [0, 0, 0]}, P, None, "zero vector is no point"),
    ("1d", {"homogeneous": [1, 1, 0], "another": [-1, -1, -1]}, P, None, "w = 0 is a point at infinity"),
    ("2j", [-3, 1], C, None, "the usual"),
    ("2j", [6, -2], C, None, "any multiple"),
    ("2j", ["3/2", "-1/2"], C, None, "fractional multiple"),
    ("2j", [3, 1], I, None, "not perpendicular"),
    ("2j", [0, 0], I, None, "zero vector"),
    # matrices
    ("2h", [["1/3", 0, 0], [0, 0.5, 0], [0, 0, 1]], C, None, "mixed notation"),
    ("2h", [[0.333, 0, 0], [0, 0.5, 0], [0, 0, 1]], C, None, "0.333 for 1/3"),
    ("2h", [[2, 0, 0], [0, 3, 0], [0, 0, 6]], P, "up_to_scale", "a multiple of the inverse"),
    ("2h", [[-3, 0, 0], [0, -2, 0], [0, 0, 1]], I, "negated_scale", "spec mistake"),
    ("2h", [[1, 0], [0, 1]], I, None, "wrong shape"),
    ("3e", [["ku", 0, 512], [0, "kv", 512], [0, 0, 1]], C, None, "declared aliases"),
    ("3e", [["k_u", 0, "2^9"], [0, "k_v", 512], [0, 0, 1]], C, None, "512 as a power"),
    ("3e", [["1/k_u", 0, 512], [0, "1/k_v", 512], [0, 0, 1]], P, "pixel_size_inverted", "spec mistake"),
    ("3e", [["ku", 0, 0], [0, "kv", 0], [512, 512, 1]], P, "transposed", "generic: transposed"),
    ("3e", [["ku", 0, -512], [0, "kv", -512], [0, 0, 1]], P, "translation_negated", "spec mistake"),
    ("3c", [["x_1", "y_1", "z_1"], ["x_2", "y_2", "z_2"], ["x_3", "y_3", "z_3"]], C, None, "axes as columns"),
    ("3c", [["x_1", "x_2", "x_3"], ["y_1", "y_2", "y_3"], ["z_1", "z_2", "z_3"]], P, "transposed", "that is R^T"),
    # expressions
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^4", C, None, "as written in the course"),
    ("4b", "π L d² cos⁴(α) / (4 f²)", C, None, "unicode and superscripts"),
    ("4b", "0.7854 L (d/f)^2 cos(a)^4", C, None, "decimal for pi/4, alias a"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^2", P, "cosine_squared", "spec mistake"),
    ("4b", "L*pi/4*(f/d)^2*cos(alpha)^4", P, "ratio_inverted", "spec mistake"),
    ("4b", "L*pi/4*cos(alpha)^4", I, None, "missing d and f"),
    # transform products
    ("2e", "T R", C, None, "side by side"),
    ("2e", "T*R", C, None, "star"),
    ("2e", "T @ R", C, None, "matmul operator"),
    ("2e", "TR", C, None, "juxtaposed letters"),
    ("2e", "R T", I, "reversed_order", "generic: reversed"),
    ("2i", "T(-1, -2) R(-45)", C, None, "as the key writes it"),
    ("2i", "T(-1,-2)*R(-45°)", C, None, "degree sign"),
    ("2i", "R(45)^-1 T(1, 2)^-1", P, "reversed_order", "inverses in the original order"),
    ("2i", "T(1, 2)^-1 R(45)^-1", C, None, "inverses in reversed order are right"),
    ("2i", "inv(R(45) T(1, 2))", I, "form_elementary_factors", "restating the question is not an answer"),
    ("2i", "(R(45) T(1, 2))^-1", I, "form_elementary_factors", "restating it with a power"),
    ("2i", "(R(45°) T(1, 2))⁻¹", I, "form_elementary_factors", "restating it in Unicode"),
    ("2i", "T(-1, -2) R(-45)", C, None, "the product written out"),
    ("2i", "T(1, 2)^-1 * R(45)^-1", C, None, "elementary inverses are elementary factors"),
    ("2i", "R(-45) T(-1, -2)", P, "reversed_order", "the spec sets this detector's credit and feedback"),
    ("2i", "T(1, 2) R(45)", I, None, "not inverted"),
    ("3b", "R^T (P - T)", C, None, "as in the lecture"),
    ("3b", "Rᵀ(P − T)", C, None, "unicode transpose and minus"),
    ("3b", "R^-1 (P - T)", C, None, "inverse of a rotation is its transpose"),
    ("3b", "R^T P - R^T T", C, None, "distributed"),
    ("3b", "R*(P - T)", P, "rotation_not_inverted", "spec mistake"),
    ("3b", "R^T P - T", P, "translation_after_rotation", "spec mistake"),
    # dimensions
    ("1h", {"M": "3x4", "K": "3×3", "I": "3 x 3", "0": "3 by 1"}, C, None, "x, × and by"),
    ("1h", {"M": "4x3", "K": "3x3", "I": "3x3", "0": "3x1"}, P, "transposed", "columns x rows"),
    ("1h", {"M": "3x3", "K": "3x3", "I": "3x3", "0": "3x1"}, P, "M_square", "spec mistake, like the seed sheet"),
    # choices
    ("1c", {"focal_length": "bigger", "distance": "smaller"}, C, None, "both right"),
    ("1c", {"focal_length": "BIGGER", "distance": "smaller"}, C, None, "ids are case-insensitive"),
    ("1c", {"focal_length": "smaller", "distance": "smaller"}, P, "chose_smaller", "one part wrong"),
    ("4e", "greys", C, None, "single choice"),
    ("3f", {"intrinsic": ["K"], "extrinsic": ["R", "T"]}, C, None, "select all, computed by the kind"),
    ("3f", {"intrinsic": "K", "extrinsic": "R, T"}, C, None, "select all as text"),
    ("3f", {"intrinsic": ["K"], "extrinsic": ["R"]}, P, "incomplete", "select all, one missed"),
    ("3f", {"intrinsic": ["K", "R"], "extrinsic": ["R", "T"]}, P, "chose_R", "select all, one extra"),
    ("2f", {"transform": "scaling", "parameters": [3, 2]}, C, None, "structured answer"),
    ("2f", {"transform": "scaling", "parameters": [2, 3]}, P, "swapped_coordinates", "parameters swapped"),
    ("2f", {"transform": "translation", "parameters": [3, 2]}, P, "chose_translation", "wrong type"),
    ("2g", {"transform": "translation", "parameters": "(1, 2)"}, C, None, "parameters as a tuple"),
    ("1f", {"meaning": "point_at_infinity", "direction": [2, 2]}, C, None, "direction up to scale"),
    # missing and unreadable
    ("1a", None, Status.MISSING, None, "no answer"),
    ("1a", "thirty, twenty", V, None, "words"),
    ("1a", "__import__('os').system('echo pwned')", V, None, "code is data"),
    ("1a", "9**9**9**9", V, None, "power tower"),
    ("1a", "<script>alert(1)</script>", V, None, "markup"),
    ("1a", True, V, None, "YAML yes/no"),
    ("1a", [[30, 20]], V, None, "a matrix for a vector"),
    ("4e", "purple", V, None, "not an option"),
    ("4e", ["greys", "white_only"], V, None, "several options for a single choice"),
    ("2e", "T Q", V, None, "a name the question does not use"),
    ("2e", 42, V, None, "a number for a product"),
    ("1c", "bigger", V, None, "a single value for a multi-part question"),
]

_COS30 = [["cos 30", "-sin 30", 0, 0], ["sin 30", "cos 30", 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
_L12_21 = {"centre": [1200, -300, 430], "height": 430, "tilt": "-8.171°"}
_SMALL = [[1, "-3°", "2°"], ["3°", 1, "-1°"], ["-2°", "1°", 1]]
# Angles read as the student meant them: (exercise, raw answer, status, diagnosis, whether the feedback
# suggests the degree sign, note). Each row is in ROWS too.
DEGREES_READ = [
    # where the exercise's angles are in degrees, a bare number under sin, cos and tan is in degrees
    ("2c", ["cos 45 - sin 45", "sin 45 + cos 45"], C, None, True, "the seed student's bare 45 is 45°"),
    ("2c", ["cos(45) - sin(45)", "sin(45) + cos(45)"], C, None, True, "in parentheses, the same"),
    ("2c", ["cos 45° - sin 45°", "sin 45° + cos 45°"], C, None, False, "the degree sign: nothing to suggest"),
    ("2c", ["cos 45deg - sin 45deg", "sin(45 deg) + cos(45 deg)"], C, None, False, "deg is a degree sign"),
    ("2c", ["cos(pi/4) - sin(pi/4)", "sin(pi/4) + cos(pi/4)"], C, None, False, "pi/4 is radians, as written"),
    ("2c", ["cos(pi/4) - sin 45", "sin(pi/4) + cos 45"], C, None, True, "mixed: each argument is read on its own"),
    ("2c", ["cos 45 + sin 45", "sin 45 + cos 45"], I, None, True, "a wrong answer is told how it was read too"),
    ("2c", ["cos(45 rad) - sin(45 rad)", "sin(45 rad) + cos(45 rad)"], P, "degrees_as_radians", False,
     "45 rad is radians: the detector still fires"),
    ("2c", [-0.3256, 1.3762], P, "degrees_as_radians", False, "a calculator left in radians"),
    ("2c-radians", ["cos 45 - sin 45", "sin 45 + cos 45"], P, "degrees_as_radians", False,
     "angles: radians: a bare 45 is radians, no note"),
    ("2c-radians", ["cos 45° - sin 45°", "sin 45° + cos 45°"], C, None, False, "45° is degrees everywhere"),
    ("2d", ["2 + (1 - 2) cos 45 - (1 - 2) sin 45", "2 + (1 - 2) sin 45 + (1 - 2) cos 45"], C, None, True,
     "the seed student's worked form"),
    ("l12-03", {"matrix": _COS30, "inverse": [list(row) for row in zip(*_COS30)]}, C, None, True,
     "matrix entries cos 30 and sin 30"),
    # where a part asks for an angle, its unit: a bare number, 45°, 0.8 rad and atan(x) are in it
    ("heading-degrees", "-157.38°", C, None, False, "the degree sign on a degrees part"),
    ("heading-degrees", "-157.38 deg", C, None, False, "deg on a degrees part"),
    ("heading-degrees", "−157.38°", C, None, False, "a Unicode minus"),
    ("heading-degrees", "-157.38", C, None, False, "a bare number is in the part's unit"),
    ("heading-degrees", -157.38, C, None, False, "a YAML number"),
    ("heading-degrees", "-2.7468 rad", C, None, False, "radians, said so, are converted"),
    ("heading-degrees", "atan(5/12) - 180", C, None, False, "atan gives degrees on a degrees part"),
    ("heading-degrees", "-2.7468", I, None, False, "radians unsaid: wrong, told to convert"),
    ("heading-radians", "-2.7468", C, None, False, "a bare number on a radians part"),
    ("heading-radians", "-157.38°", C, None, False, "degrees, said so, are converted"),
    ("heading-radians", "-157.38", I, None, False, "degrees unsaid: wrong, told to convert"),
    ("l12-21", {**_L12_21, "heading": "157.38°"}, C, None, False, "lecture 12's heading, with the sign"),
    ("l12-21", {**_L12_21, "heading": "2.7468 rad"}, C, None, False, "lecture 12's heading in radians, said so"),
    ("l12-08", {"small_angle": _SMALL}, C, None, False, "a radians part: 3° is pi/60"),
]
ROWS += [(*row[:4], row[5]) for row in DEGREES_READ]


@pytest.mark.parametrize(("exercise_id", "raw", "status", "diagnosis", "note"), ROWS,
                         ids=[f"{row[0]}-{row[4]}" for row in ROWS])
def test_answer_table(exercise_id, raw, status, diagnosis, note):
    result = grade(exercise_id, raw)
    assert result.status is status, [(part.name, part.verdict) for part in result.parts]
    found = {part.verdict.diagnosis for part in result.parts} - {None}
    assert found == ({diagnosis} if diagnosis is not None else set()), note
    if status is Status.CORRECT:
        assert result.score == result.max_score
    elif status in (Status.INCORRECT, Status.INVALID, Status.MISSING):
        assert result.score == 0
    else:
        assert 0 < result.score < result.max_score


@pytest.mark.parametrize(("exercise_id", "raw", "status", "diagnosis", "suggested", "note"), DEGREES_READ,
                         ids=[f"{row[0]}-{row[5]}" for row in DEGREES_READ])
def test_a_bare_angle_read_in_degrees_suggests_the_degree_sign(exercise_id, raw, status, diagnosis, suggested, note):
    feedback = " ".join(part.verdict.feedback for part in grade(exercise_id, raw).parts)
    assert ("to be unambiguous" in feedback) is suggested, (note, feedback)


def test_the_degree_note_names_the_angle_written():
    [part] = grade("2c", ["cos(30 + 15) - sin 45", "sin 45 + cos 45"]).parts
    assert "the angles 30 + 15 and 45 without a unit" in part.verdict.feedback
    assert "write (30 + 15)° (or (30 + 15)deg)" in part.verdict.feedback


@pytest.mark.parametrize(("exercise_id", "raw", "asked", "given"), [
    ("heading-degrees", "-2.7468", "degrees", "radians"), ("heading-radians", "-157.38", "radians", "degrees")])
def test_an_angle_in_the_other_unit_is_told_to_convert(exercise_id, raw, asked, given):
    [part] = grade(exercise_id, raw).parts
    assert part.verdict.status is Status.INCORRECT
    told = f"Your number is the angle in {given}, but this question asks for {asked}: convert it"
    assert told in part.verdict.feedback


def test_matrix_verdict_marks_the_wrong_entry():
    result = grade("2h", [["1/3", 0, 0], [0, "1/2", 0], [0, 5, 1]])
    [part] = result.parts
    wrong = [entry.index for entry in part.verdict.entries if not entry.correct]
    assert wrong == [(2, 1)]
    assert "(3, 2)" in part.verdict.feedback


def test_shape_mismatch_says_what_shape_was_expected():
    result = grade("2h", [[1, 0], [0, 1]])
    assert "a 3x3 matrix is expected" in result.parts[0].verdict.feedback
    result = grade("1e", [1, 2, 3])
    assert "2 are expected" in result.parts[0].verdict.feedback


def test_unreadable_answer_has_a_caret_and_an_example():
    result = grade("1a", "[30, 20 +]")
    failure = result.parts[0].verdict.failure
    assert failure is not None and failure.offset is not None
    text, caret = failure.caret().splitlines()
    assert caret.index("^") == failure.offset
    assert result.parts[0].verdict.feedback  # says what to write


HOSTILE_ANSWERS = [
    ("9" * 100_000, "characters long"),
    ("(" * 10_000 + "1" + ")" * 10_000, "characters long"),
    ("10^10^10^10", "too large"),
    ("1e999999999", "power of ten"),
]


@pytest.mark.parametrize(("raw", "refusal"), HOSTILE_ANSWERS, ids=lambda value: repr(value)[:20])
def test_hostile_answers_are_refused_within_a_work_bound(raw, refusal):
    with call_budget(linear_bound(raw)) as calls:
        result = grade("1a", raw)
    assert calls.count <= calls.limit
    assert result.status is Status.INVALID
    assert refusal in result.parts[0].verdict.failure.message


def test_deeply_nested_yaml_list_is_refused():
    raw: list = [30]
    for _ in range(2000):
        raw = [raw]
    assert grade("1a", raw).status is Status.INVALID


def test_free_text_is_recorded_for_manual_review():
    from pathlib import Path

    from cvgrader.spec import load_exercise

    exercise = load_exercise(Path(__file__).parent.parent / "fixtures" / "free-text" / "1b.yaml")
    result = grade_exercise(exercise, {"explanation": "One is upside down.", "physical": "behind"}, solve(exercise))
    assert [part.verdict.status for part in result.parts] == [M, C]
    assert result.status is M and result.score == 1.0  # the choice part's point; the text awaits a person
    assert result.parts[0].expected is not None and "inverted" in result.parts[0].expected.text


# What YAML does to an answer must not change it: (exercise, raw as YAML gives it, status, words in the feedback)
YAML_READINGS = [
    ("l12-12", {"equations": 10, "unknowns": 11, "minimum_points": 6, "enough": False, "why": "underdetermined"},
     None, "unquoted no is YAML false: read back as the option no"),
    ("2k", [1, 17, 2, 93], "comma as a decimal point", "1,17, 2,93 in a flow list is four entries"),
    ("1d", {"homogenous": [1, 1, 1], "another": [2, 2, 2]}, "did you mean 'homogeneous'", "a misspelled part"),
    ("1d", {"homogeneous": [1, 1, 1], "another": [2, 2, 2], "extra": 1}, None, "a stray part beside right ones"),
]


@pytest.mark.parametrize("exercise_id, raw, words, note", YAML_READINGS, ids=[row[3] for row in YAML_READINGS])
def test_yaml_readings_are_the_answer_meant_or_a_message(exercise_id, raw, words, note):
    from cvgrader.grading.submission import grade_submission

    if exercise_id.startswith("l12"):
        from pathlib import Path

        bank = {e.id: e for e in load_assignment(exercises=Path(__file__).resolve().parents[2] / "exercises" / "lecture-12")}
    else:
        bank = BANK
    graded = grade_submission([bank[exercise_id]], {exercise_id: raw}, student=None, assignment="t")
    item = graded.items[0]
    text = " ".join([item.feedback, *(part.verdict.feedback for part in item.parts), *graded.warnings])
    if words is None:
        enough = [part for part in item.parts if part.name == "enough"]
        assert all(part.verdict.status is Status.CORRECT for part in enough or item.parts[:2]), note
    else:
        assert words in text, (note, text)
