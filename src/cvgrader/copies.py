"""Copy checks: a wrong answer that is right for another student's numbers, a sign of copying."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from typing import Any

from .answers import ANSWER_TYPES, AnswerType, Context
from .answers.base import read_and_match
from .engine import Solution
from .model import Exercise, LiteralAnswer
from .registry import Registry
from .results import GradedSubmission, Status
from .variants import for_student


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


def note_other_variants(graded: GradedSubmission, answers: Mapping[str, Any], bank: Iterable[Exercise], *,
                        roster: Iterable[str], secret: str) -> GradedSubmission:
    """The graded submission with each wrong answer that is right for a classmate's numbers marked
    (`matches_variant_of`), for the instructor; the report and table never show it."""
    printed_by_id = {exercise.id: exercise for exercise in bank}
    roster = tuple(roster)
    items = []
    for item in graded.items:
        raw, printed = answers.get(item.exercise.id), printed_by_id[item.exercise.id]
        others: tuple[str, ...] = ()
        if item.status is not Status.CORRECT and raw is not None and printed.variants is not None \
                and printed.variants.varies:
            theirs = ((other, for_student(printed, other, secret)) for other in roster if other != graded.student)
            others = tuple(other for other, variant in theirs if right_for(variant.exercise, raw, variant.solution))
        items.append(dataclasses.replace(item, matches_variant_of=others) if others else item)
    return dataclasses.replace(graded, items=tuple(items))
