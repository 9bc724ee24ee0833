"""Grading a submission: each answer read, compared and diagnosed, part by part, into results.

Items are isolated: an unexpected exception while grading one exercise makes that item's status
`error` (its message kept for the instructor) and the other items are graded as usual.
"""

from __future__ import annotations

import dataclasses
import difflib
import time
from collections.abc import Mapping, Sequence
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import ShapeError, invalid, read_and_match, undecided_verdict
from cvgrader.answers.forms import FORMS
from cvgrader.engine.solve import Solution, part_of, solve
from cvgrader.core.model import Exercise, LiteralAnswer, Reveal
from cvgrader.parsing import FormatFailure, describe_raw
from cvgrader.core.registry import Registry
from cvgrader.core.results import GradedSubmission, ItemResult, PartResult, Status, Verdict

MISSING_FEEDBACK = "You gave no answer."
ERROR_FEEDBACK = ("cvgrader could not grade this answer because of a fault of its own, not of yours; "
                  "your teacher has been told and will grade it.")


def grade_submission(exercises: Sequence[Exercise], answers: Mapping[str, Any], *, student: str | None,
                     assignment: str, solutions: Mapping[str, Solution] | None = None,
                     answer_types: Registry[AnswerType] = ANSWER_TYPES,
                     timings: dict[str, float] | None = None) -> GradedSubmission:
    """Grade every exercise (each a student's variant, or the spec as printed) against its solution.

    Returns the graded submission; ids in `answers` that no exercise has become warnings, and
    `solutions` default to solving each exercise. Never raises for a student's answer: an item
    that fails inside cvgrader gets status `error`. `timings`, when given, receives each
    exercise's grading time in seconds (for reports such as JUnit's; no verdict reads it).
    """
    warnings = list(unknown_answers(exercises, answers))
    for exercise in exercises:
        raw = answers.get(exercise.id)
        if exercise.has_parts and isinstance(raw, Mapping):
            stray = sorted(str(key) for key in raw if str(key) not in exercise.parts)
            if stray:
                warnings.append(f"{exercise.id}: {unknown_parts_sentence(stray, list(exercise.parts))}")
    items = []
    for exercise in exercises:
        start = time.perf_counter()  # for JUnit's `time` only: no verdict reads it
        items.append(grade_isolated(exercise, answers.get(exercise.id), (solutions or {}).get(exercise.id), answer_types))
        if timings is not None:
            timings[exercise.id] = time.perf_counter() - start
    return GradedSubmission(student, assignment, tuple(items), tuple(warnings))


def unknown_answers(exercises: Sequence[Exercise], answers: Mapping[str, Any]) -> tuple[str, ...]:
    """The warning for answers to exercises the assignment does not have, if there are any."""
    known = {exercise.id for exercise in exercises}
    unknown = sorted(str(key) for key in answers if str(key) not in known)
    return (f"These answers are for exercises this assignment does not have: {', '.join(unknown)}",) if unknown else ()


def grade_isolated(exercise: Exercise, raw: Any, solution: Solution | None,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES) -> ItemResult:
    """grade_exercise, with any unexpected exception turned into an item of status error."""
    try:
        return grade_exercise(exercise, raw, solution if solution is not None else solve(exercise), answer_types)
    except Exception as error:  # noqa: BLE001 - one item's fault must not end a submission or a class's batch
        return error_item(exercise, raw, error)


def error_item(exercise: Exercise, raw: Any, error: BaseException) -> ItemResult:
    """The result of an item cvgrader failed to grade: no points, a generic sentence, the cause for the instructor."""
    settings = exercise.answer_settings()
    points_each = exercise.points / len(settings) if settings else exercise.points
    verdict = Verdict(Status.ERROR, 0.0, ERROR_FEEDBACK)
    parts = tuple(PartResult(name, part_settings, raw if name is None else (raw or {}).get(name)
                             if isinstance(raw, Mapping) else raw, None, None, verdict, 0.0, points_each)
                  for name, part_settings in settings.items())
    return ItemResult(exercise, Status.ERROR, 0.0, exercise.points, ERROR_FEEDBACK, None, parts,
                      error=f"{type(error).__name__}: {error}"[:2000])


def grade_exercise(exercise: Exercise, raw: Any, solution: Solution,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES) -> ItemResult:
    """One exercise graded part by part. Returns its result; an exception here is cvgrader's fault."""
    settings = exercise.answer_settings()
    points_each = exercise.points / len(settings) if settings else exercise.points
    if exercise.has_parts and raw is not None and not isinstance(raw, Mapping):
        failure = FormatFailure(f"This question has parts ({', '.join(settings)}); answer each by name.", describe_raw(raw),
                                None, "Write e.g. {" + ", ".join(f"{name}: ..." for name in settings) + "}.")
        return _item(exercise, tuple(PartResult(name, part_settings, raw, None, None, invalid(failure), 0.0, points_each)
                                     for name, part_settings in settings.items()))
    read_answers: dict[str, Any] = {}
    earlier: dict[str, PartResult] = {}
    parts = []
    unknown = sorted(str(key) for key in raw if str(key) not in settings) if exercise.has_parts and raw else []
    for name in settings:
        part_raw = raw if name is None else (raw or {}).get(name)
        part = _grade_part(exercise, name, part_raw, solution, points_each, read_answers, answer_types, earlier)
        if name is not None:
            earlier[name] = part
        if part.verdict.status is Status.MISSING and unknown:
            part = dataclasses.replace(part, verdict=dataclasses.replace(
                part.verdict, feedback=f"{MISSING_FEEDBACK} {unknown_parts_sentence(unknown, list(settings))}"))
        parts.append(part)
    return _item(exercise, tuple(parts))


def unknown_parts_sentence(unknown: list[str], parts: list[str | None]) -> str:
    """What to tell a student whose answer names parts the question does not have (a misspelling, mostly)."""
    names = [name for name in parts if name is not None]
    guesses = [f"'{name}' (did you mean '{close[0]}'?)" if (close := difflib.get_close_matches(name, names, 1, 0.6))
               else f"'{name}'" for name in unknown]
    return (f"Your answer has {'a part' if len(unknown) == 1 else 'parts'} {', '.join(guesses)} that this question "
            f"does not have; its parts are: {', '.join(names)}.")


def _grade_part(exercise: Exercise, name: str | None, raw: Any, solution: Solution, points: float,
                read_answers: dict[str, Any], answer_types: Registry[AnswerType],
                earlier: Mapping[str, PartResult] | None = None) -> PartResult:
    settings = exercise.answer_settings()[name]
    answer_type = answer_types[settings.type]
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
        return PartResult(name, settings, None, None, shown_expected, Verdict(Status.MISSING, 0.0, MISSING_FEEDBACK),
                          0.0, points)
    reading = read_and_match(answer_type, LiteralAnswer(raw), expected, context)
    if reading.failure is not None:
        return PartResult(name, settings, raw, None, shown_expected, invalid(reading.failure), 0.0, points)
    if name is not None:
        read_answers[name] = reading.value
    if reading.undecided is not None:
        return PartResult(name, settings, raw, answer_type.show(reading.value, context), shown_expected,
                          _with_notes(undecided_verdict(reading.undecided), reading.notes), 0.0, points)
    verdict = answer_type.grade(reading.value, context, reading.match)
    if verdict.status is Status.CORRECT:
        verdict = _in_form(verdict, raw, reading.value, context)
    elif settings.uses and earlier:
        verdict = _followed_through(verdict, reading.value, answer_type, context, earlier, read_answers)
    verdict = _with_notes(verdict, reading.notes)
    if exercise.reveal is Reveal.VERDICT:
        verdict = Verdict(verdict.status, verdict.credit, "", None, verdict.entries)
    return PartResult(name, settings, raw, answer_type.show(reading.value, context), shown_expected, verdict,
                      verdict.credit * points, points)


def _followed_through(verdict: Verdict, answer: Any, answer_type: AnswerType, context: Context,
                      earlier: Mapping[str, PartResult], read_answers: Mapping[str, Any]) -> Verdict:
    """A part wrong but right for the student's own values of the earlier parts it uses earns the
    exercise's follow_through credit, and is told so: one slip is marked once, where it is made."""
    exercise, settings = context.exercise, context.settings
    wrong = [used for used in settings.uses if used in earlier and used in read_answers
             and earlier[used].verdict.status is not Status.CORRECT]
    credit = exercise.follow_through
    if not wrong or exercise.kind.follow is None or verdict.credit >= credit:
        return verdict
    given = {used: read_answers[used] for used in settings.uses if used in read_answers}
    try:
        target = part_of(exercise.kind.follow(exercise.params, given), context.part)
        reading = read_and_match(answer_type, answer, target, context)
    except (ValueError, ArithmeticError, TypeError, KeyError, ShapeError):
        return verdict  # the student's values leave this step undefined (a zero scale): no credit to follow
    if not reading.equal:
        return verdict
    yours = ", ".join(f"{used} = {earlier[used].written}" for used in wrong)
    them = " and ".join(wrong)
    feedback = (f"Right for your {yours}; {them} {'itself is' if len(wrong) == 1 else 'themselves are'} wrong, "
                f"so this step earns {credit:.0%} of its points. Correct {them} and this step follows.")
    return Verdict(Status.PARTIAL, credit, feedback, "follow_through", verdict.entries)


def _with_notes(verdict: Verdict, notes: tuple[str, ...]) -> Verdict:
    """The verdict with what the student should know of how their answer was read after its feedback."""
    return dataclasses.replace(verdict, feedback=" ".join((verdict.feedback, *notes))) if notes else verdict


def _in_form(verdict: Verdict, raw: Any, value: Any, context: Context) -> Verdict:
    """A right value written in a form the question does not ask for earns the part's form_credit, and is told why."""
    credit = context.settings.form_credit
    for name in context.settings.form:
        form = FORMS[name]
        if not form.holds(raw, value, context):
            status = Status.PARTIAL if credit > 0 else Status.INCORRECT
            return Verdict(status, credit, form.feedback(credit), f"form_{name}", verdict.entries)
    return verdict


# A detector that re-solves an exercise with other parameters (degrees taken as radians) asks the
# same question for every wrong answer to it: a class's worth of SymPy solves, made once each.
_RESOLVED: dict[tuple[int, str | None, tuple[tuple[str, Any], ...]], tuple[Exercise, Any]] = {}
_RESOLVED_MAX = 1024


def _resolve(exercise: Exercise, part: str | None, replaced: dict[str, Any]) -> Any:
    try:
        key = (id(exercise), part, tuple(sorted(replaced.items())))
        hash(key)
    except TypeError:  # an unhashable parameter (a mutable matrix): solved afresh
        return part_of(exercise.kind.solve({**exercise.params, **replaced}), part)
    found = _RESOLVED.get(key)
    if found is not None and found[0] is exercise:  # the entry holds the exercise: its id is not reused
        return found[1]
    value = part_of(exercise.kind.solve({**exercise.params, **replaced}), part)
    if len(_RESOLVED) >= _RESOLVED_MAX:
        _RESOLVED.pop(next(iter(_RESOLVED)))
    _RESOLVED[key] = (exercise, value)
    return value


def item_result(exercise: Exercise, parts: tuple[PartResult, ...]) -> ItemResult:
    """An exercise's result from its parts' (its status, score, feedback and diagnosis follow from
    theirs): also how a person's score for a part, entered in review, reaches the item."""
    return _item(exercise, parts)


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


__all__ = ["ERROR_FEEDBACK", "MISSING_FEEDBACK", "error_item", "grade_exercise", "grade_isolated", "grade_submission",
           "item_result", "unknown_answers"]
