"""No position or length of an option gives a choice question's answer away.

Each student sees the options in their own order (drawn from the student id, and the course
secret where there is one); answers are graded by id. Blind strategies — always the first option
shown, always the last, always the longest, always the shortest — should earn about what guessing
earns, over a class.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io.course import Course
from cvgrader.grading.submission import grade_submission

ROOT = Path(__file__).resolve().parents[1]
SETS = [None, ROOT / "exercises" / "lecture-12"]
STUDENTS = [f"student{index:03d}" for index in range(200)]
STRATEGIES = {
    "first": lambda options: options[0],
    "last": lambda options: options[-1],
    "longest": lambda options: max(options, key=lambda option: len(option.text)),
    "shortest": lambda options: min(options, key=lambda option: len(option.text)),
}


def _single_choices(exercise):
    return {name: settings for name, settings in exercise.answer_settings().items()
            if settings.type == "choice" and settings.select == "one" and len(settings.options) > 1}


def _class_mean(folder, course: Course, pick) -> tuple[float, float]:
    """The mean choice points a blind strategy earns over the class, and what guessing earns."""
    bank = api.load_assignment(exercises=folder)
    earned = 0.0
    chance = 0.0
    for student in STUDENTS:
        mine = api.Assignment(bank, course).variants(student)
        answers = {}
        for variant in mine:
            exercise = variant.exercise
            picks = {name: pick(settings.options).id for name, settings in _single_choices(exercise).items()}
            if picks:
                answers[exercise.id] = picks[None] if None in picks else picks
        graded = grade_submission([v.exercise for v in mine], answers, student=student, assignment="fairness",
                                  solutions={v.exercise.id: v.solution for v in mine})
        for item in graded.items:
            for part in item.parts:
                if part.name in _single_choices(item.exercise) or (part.name is None and _single_choices(item.exercise)):
                    earned += part.score
                    chance += part.max_score / len(part.settings.options)
    return earned / len(STUDENTS), chance / len(STUDENTS)


@pytest.mark.slow
@pytest.mark.parametrize("folder", SETS, ids=["assignment-1", "lecture-12"])
@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("secret", [None, "a course secret of 24 chars"], ids=["no-secret", "secret"])
def test_a_blind_strategy_earns_about_what_guessing_earns(folder, strategy, secret):
    course = Course(secret=secret)
    mean, chance = _class_mean(folder, course, STRATEGIES[strategy])
    if strategy in ("first", "last"):
        assert 0.7 * chance <= mean <= 1.3 * chance, (strategy, mean, chance)  # positions are drawn per student
    else:
        assert mean <= 1.5 * chance, (strategy, mean, chance)  # lengths are the same for everyone: no gain


def test_each_student_sees_their_own_order_and_the_same_one_each_time():
    bank = api.load_assignment()
    orders = {}
    for student in STUDENTS[:20]:
        first = api.Assignment(bank, Course()).variants(student)
        again = api.Assignment(bank, Course()).variants(student)
        order = tuple(option.id for v in first for s in _single_choices(v.exercise).values() for option in s.options)
        assert order == tuple(option.id for v in again for s in _single_choices(v.exercise).values() for option in s.options)
        orders[student] = order
    assert len(set(orders.values())) == len(orders)
    secret_order = tuple(option.id for v in api.Assignment(bank, Course(secret="x" * 20)).variants(STUDENTS[0])
                         for s in _single_choices(v.exercise).values() for option in s.options)
    assert secret_order != orders[STUDENTS[0]]  # the secret changes the draw: it cannot be worked out without it


def test_the_sheet_shows_options_in_the_students_order(tmp_path):
    bank = api.load_assignment()
    mine = {v.exercise.id: v.exercise for v in api.Assignment(bank, Course()).variants("jdoe")}
    sheet = api.sheet(student="jdoe").text
    ids = [option.id for option in mine["4e"].answer.options]
    positions = [sheet.index(f"`{option_id}`", sheet.index("## 4e.")) for option_id in ids]
    assert positions == sorted(positions)
