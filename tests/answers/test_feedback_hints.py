"""Feedback that says what to fix: which entries are wrong and how, without the right value."""

from __future__ import annotations

import pytest

from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.core.formatting import plain
from cvgrader.grading.submission import grade_exercise

BANK = {exercise.id: exercise for exercise in load_assignment()}

# (exercise, raw answer, words the feedback must contain, note)
ROWS = [
    ("1a", [30, -20], "Entry 2 has the wrong sign", "one sign"),
    ("1a", [60, 20], "Entry 1 is twice what it should be", "a factor of two"),
    ("1a", [3000, 20], "Entry 1 is a hundred times what it should be", "units: cm for mm"),
    ("1a", [15, 20], "Entry 1 is 1/2 of what it should be", "half"),
    ("1a", [31, 20], "Check entry 1: it is not right", "no relation to name"),
    ("2h", [["-1/3", 0, 0], [0, 1, 0], [0, 0, 1]], "Entry (1, 1) has the wrong sign; entry (2, 2) is twice",
     "two matrix entries, each with its own relation"),
    ("2h", [["1/3", 0, 0], [0, "1/2", 0], [0, 5, 1]], "Check entry (3, 2)", "a matrix entry with no relation"),
    ("2k", ["34/29", "34/29"], "Check entry 2", "one entry wrong of two"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^3", "1 factor of cos(alpha) too few", "a missing power"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^5", "1 factor of cos(alpha) too many", "an extra power"),
    ("4b", "L*pi/2*(d/f)^2*cos(alpha)^4", "twice the right one", "a constant factor"),
    ("4b", "L*pi/4*(d/f)*cos(alpha)^4", "a factor of f/d", "a ratio to the wrong power"),
    ("4b", "L*pi/4*d^2*cos(alpha)^4", "does not depend on f", "a symbol missing"),
]


@pytest.mark.parametrize("exercise_id, raw, words, note", ROWS, ids=[row[3] for row in ROWS])
def test_feedback_names_what_is_wrong_and_how(exercise_id, raw, words, note):
    exercise = BANK[exercise_id]
    item = grade_exercise(exercise, raw, solve(exercise))
    assert words in item.feedback, (note, item.feedback)


@pytest.mark.parametrize("exercise_id, raw, words, note", ROWS, ids=[row[3] for row in ROWS])
def test_feedback_does_not_give_the_answer_away(exercise_id, raw, words, note):
    exercise = BANK[exercise_id]
    expected = solve(exercise).expected
    item = grade_exercise(exercise, raw, solve(exercise))
    entries = expected if isinstance(expected, tuple) else tuple(expected) if hasattr(expected, "rows") else (expected,)
    for entry in entries:
        shown = plain(entry)
        if len(shown) > 1 and shown not in str(raw):  # a value the student did not write themselves
            assert shown not in item.feedback, (note, shown)
