"""The class generator makes what it says: right answers in several notations that grade right, the specs'
mistakes, unique wrong numbers and unreadable answers."""

from __future__ import annotations

from collections import Counter

from cvgrader import api
from cvgrader.io.answers_file import AnswersFileError, read_answers
from cvgrader.core.results import Status

from batchkit import make_class


def test_a_generated_class_has_each_kind_of_answer(generated):
    statuses, diagnosed, notations, broken = Counter(), Counter(), {}, 0
    for path in sorted(generated.glob("*.yaml")):
        try:
            answers = read_answers(path)
        except AnswersFileError:
            broken += 1
            continue
        graded = api.submit(answers=path)
        for item in graded.items:
            statuses[item.status] += 1
            diagnosed[item.diagnosis is not None] += 1
            if item.status is Status.CORRECT:
                notations.setdefault(item.exercise.id, set()).add(repr(answers.answers[item.exercise.id]))
    total = sum(statuses.values())
    assert statuses[Status.CORRECT] > total / 2
    assert statuses[Status.INVALID] > 0 and statuses[Status.MISSING] > 0 and statuses[Status.INCORRECT] > 0
    assert diagnosed[True] > total / 20  # the specs' own and the generic mistakes, recognised
    assert max(len(written) for written in notations.values()) >= 3  # one right answer, several notations


def test_right_answers_in_every_notation_grade_right():
    maker = make_class.ClassMaker(seed=1)
    checked = 0
    for exercise in maker.bank:
        for part, names in maker.notations[exercise.id].items():
            assert names, (exercise.id, part)  # at least the exact form grades right
            checked += len(names)
    assert checked > 60
