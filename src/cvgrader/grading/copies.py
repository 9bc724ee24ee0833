"""Copy checks: a wrong answer that is right for another student's numbers, a sign of copying, unless a known mistake
explains it."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import read_and_match
from cvgrader.engine.solve import Solution
from cvgrader.core.model import Exercise, LiteralAnswer
from cvgrader.core.registry import Registry
from cvgrader.core.results import GradedSubmission, ItemResult, Status
from cvgrader.engine.variants import for_student
from cvgrader.spec.bank import Bank


def right_for(exercise: Exercise, raw: Any, solution: Solution,
              answer_types: Registry[AnswerType] = ANSWER_TYPES) -> bool:
    """Whether an answer is fully right against some variant's solution (another student's, say).

    Reads and compares only, with no diagnosis: it runs for every wrong answer against a whole
    roster. Parts a person grades are skipped: they are the same question for everyone.
    """
    if raw is None:
        return False
    if exercise.has_parts and not isinstance(raw, Mapping):
        return False
    for name, settings in exercise.answer_settings().items():
        answer_type = answer_types[settings.type]
        if answer_type.graded_by_person:
            continue
        part_raw = raw if name is None else raw.get(name)
        if part_raw is None:
            return False
        expected = solution.part(name)
        if not read_and_match(answer_type, LiteralAnswer(part_raw), expected,
                              Context.for_part(exercise, name, expected)).equal:
            return False
    return True


def explained_by_mistakes(parts: Iterable[tuple[Status, str | None]]) -> bool:
    """Whether a wrong answer's parts, as (status, diagnosis) pairs, are all accounted for without
    copying: each part that is neither right nor left to a person is a recognised mistake (one of
    the spec's, a generic detector's, a right value in the wrong form). A recognised mistake is
    common, not unusual: that it happens to be a classmate's right answer is no evidence."""
    wrong = [diagnosis for status, diagnosis in parts if status is not Status.CORRECT and status is not Status.MANUAL]
    return bool(wrong) and all(diagnosis is not None for diagnosis in wrong)


def explained(item: ItemResult) -> bool:
    """Whether an item's wrong answer is accounted for by recognised mistakes (see explained_by_mistakes)."""
    return explained_by_mistakes((part.verdict.status, part.verdict.diagnosis) for part in item.parts)


def right_for_own(printed: Exercise, raw: Any, student: str, secret: str, bank: Bank | None = None) -> bool:
    """Whether an answer graded wrong is right for the student's own numbers all the same (a right value in
    a form the question does not take, an answer the checker could not decide)."""
    own = bank.variant(printed, student, secret) if bank is not None else for_student(printed, student, secret)
    return right_for(own.exercise, raw, own.solution)


def note_other_variants(graded: GradedSubmission, answers: Mapping[str, Any], bank: Bank | Iterable[Exercise], *,
                        roster: Iterable[str], secret: str) -> GradedSubmission:
    """The graded submission with each wrong answer that is right for a classmate's numbers marked
    (`matches_variant_of`), for the instructor; no output a student sees shows it. An answer a
    recognised mistake explains, or that is right for the student's own numbers (in a form the
    question does not take, say), is not marked: neither is a sign of copying."""
    printed_by_id = {exercise.id: exercise for exercise in bank}
    # A Bank draws from the templates it holds; plain exercises are solved for each classmate.
    drawn = bank if isinstance(bank, Bank) else None
    roster = tuple(roster)
    items = []
    for item in graded.items:
        raw, printed = answers.get(item.exercise.id), printed_by_id[item.exercise.id]
        others: tuple[str, ...] = ()
        if item.status is not Status.CORRECT and raw is not None and printed.variants is not None \
                and printed.variants.varies and not explained(item) \
                and not right_for_own(printed, raw, graded.student, secret, drawn):
            theirs = ((other, drawn.variant(printed, other, secret) if drawn is not None
                       else for_student(printed, other, secret)) for other in roster if other != graded.student)
            others = tuple(other for other, variant in theirs if right_for(variant.exercise, raw, variant.solution))
        items.append(dataclasses.replace(item, matches_variant_of=others) if others else item)
    return dataclasses.replace(graded, items=tuple(items))
