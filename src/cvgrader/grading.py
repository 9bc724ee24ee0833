"""Grading a submission: each answer read, compared and diagnosed, part by part, into results."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from .answers import ANSWER_TYPES, Context
from .answers.base import Undecided, invalid
from .engine import Solution, part_of, solve
from .model import Exercise, Reveal
from .parsing import FormatFailure, describe_raw
from .results import GradedSubmission, ItemResult, PartResult, Status, Verdict

MISSING_FEEDBACK = "You gave no answer."


def grade_submission(exercises: Sequence[Exercise], answers: Mapping[str, Any], *, student: str | None,
                     assignment: str, solutions: Mapping[str, Solution] | None = None) -> GradedSubmission:
    """Grade every exercise (each a student's variant, or the spec as printed) against its solution.

    Ids in `answers` that no exercise has become warnings; `solutions` default to solving each one.
    """
    known = {exercise.id for exercise in exercises}
    unknown = sorted(str(key) for key in answers if str(key) not in known)
    warnings = (f"These answers are for exercises this assignment does not have: {', '.join(unknown)}",) if unknown else ()
    items = tuple(grade_exercise(exercise, answers.get(exercise.id),
                                 (solutions or {}).get(exercise.id) or solve(exercise))
                  for exercise in exercises)
    return GradedSubmission(student, assignment, items, warnings)


def right_for(exercise: Exercise, raw: Any, solution: Solution) -> bool:
    """Whether an answer is fully right against some variant's solution (another student's, say).

    Reads and compares only, with no diagnosis: it runs for every wrong answer against a whole roster.
    """
    if raw is None:
        return False
    specs = exercise.answer_specs()
    if exercise.has_parts and not isinstance(raw, Mapping):
        return False
    for name, spec in specs.items():
        if spec.type == "text":
            continue  # a person grades it, and it is the same question for everyone
        part_raw = raw if name is None else raw.get(name)
        if part_raw is None:
            return False
        answer_type = ANSWER_TYPES[spec.type]
        expected = solution.part(name)
        context = Context.for_part(exercise, name, expected)
        value = answer_type.read(part_raw, context)
        if isinstance(value, FormatFailure):
            return False
        try:
            if not answer_type.match(value, expected, context).equal:
                return False
        except Undecided:
            return False  # not known to be right for that variant: nothing to note

    return True


def grade_exercise(exercise: Exercise, raw: Any, solution: Solution) -> ItemResult:
    specs = exercise.answer_specs()
    points_each = exercise.points / len(specs) if specs else exercise.points
    if exercise.has_parts and raw is not None and not isinstance(raw, Mapping):
        failure = FormatFailure(f"This question has parts ({', '.join(specs)}); answer each by name.", describe_raw(raw),
                                None, "Write e.g. {" + ", ".join(f"{name}: ..." for name in specs) + "}.")
        return _item(exercise, tuple(PartResult(name, spec, raw, None, None, invalid(failure), 0.0, points_each)
                                     for name, spec in specs.items()))
    read_answers: dict[str, Any] = {}
    parts = []
    for name, spec in specs.items():
        part_raw = raw if name is None else (raw or {}).get(name)
        parts.append(_grade_part(exercise, name, part_raw, solution, points_each, read_answers))
    return _item(exercise, tuple(parts))


def _grade_part(exercise: Exercise, name: str | None, raw: Any, solution: Solution, points: float,
                read_answers: dict[str, Any]) -> PartResult:
    spec = exercise.answer_specs()[name]
    answer_type = ANSWER_TYPES[spec.type]
    expected = solution.part(name)
    context = Context.for_part(
        exercise, name, expected,
        mistakes=tuple((mistake, solution.mistakes[mistake.name]) for mistake in exercise.mistakes
                       if mistake.part == name),
        resolve=lambda replaced: _resolve(exercise, name, replaced),
        sibling=read_answers.get,
    )
    shown_expected = answer_type.show(expected, context) if exercise.reveal is Reveal.ANSWER else None
    if raw is None:
        return PartResult(name, spec, None, None, shown_expected, Verdict(Status.MISSING, 0.0, MISSING_FEEDBACK), 0.0, points)
    value = answer_type.read(raw, context)
    if isinstance(value, FormatFailure):
        return PartResult(name, spec, raw, None, shown_expected, invalid(value), 0.0, points)
    if name is not None:
        read_answers[name] = value
    verdict = answer_type.grade(value, context)
    if exercise.reveal is Reveal.VERDICT:
        verdict = Verdict(verdict.status, verdict.credit, "", None, verdict.entries)
    return PartResult(name, spec, raw, answer_type.show(value, context), shown_expected, verdict,
                      verdict.credit * points, points)


def _resolve(exercise: Exercise, part: str | None, replaced: dict[str, Any]) -> Any:
    return part_of(exercise.kind.solve({**exercise.params, **replaced}), part)


def _item(exercise: Exercise, parts: tuple[PartResult, ...]) -> ItemResult:
    score = sum(part.score for part in parts)
    statuses = {part.verdict.status for part in parts}
    if statuses == {Status.CORRECT}:
        status = Status.CORRECT
    elif statuses == {Status.MISSING}:
        status = Status.MISSING
    elif Status.MANUAL in statuses and statuses <= {Status.MANUAL, Status.CORRECT}:
        status = Status.MANUAL
    elif Status.UNDECIDED in statuses:
        status = Status.UNDECIDED  # a person has to look before the item's score means anything
    elif score > 0:
        status = Status.PARTIAL
    elif statuses <= {Status.INVALID, Status.MISSING}:
        status = Status.INVALID
    else:
        status = Status.INCORRECT
    wrong = [part for part in parts if part.verdict.status is not Status.CORRECT]
    first = wrong[0] if wrong else parts[0]
    feedback = first.verdict.feedback
    if status is Status.MISSING:
        feedback = MISSING_FEEDBACK
    elif first.name is not None and wrong:
        feedback = f"{first.name}: {feedback}"
    diagnosis = next((part.verdict.diagnosis for part in parts if part.verdict.diagnosis), None)
    return ItemResult(exercise, status, score, exercise.points, feedback, diagnosis, parts)


__all__ = ["grade_exercise", "grade_submission"]
