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
from cvgrader.spec.bank import Bank

MISSING_FEEDBACK = "You gave no answer."
ERROR_FEEDBACK = ("cvgrader could not grade this answer because of a fault of its own, not of yours; "
                  "a person has to grade it: tell your teacher, unless they gave you this report.")


def grade_submission(exercises: Sequence[Exercise], answers: Mapping[str, Any], *, student: str | None,
                     assignment: str, solutions: Mapping[str, Solution] | None = None,
                     answer_types: Registry[AnswerType] = ANSWER_TYPES,
                     timings: dict[str, float] | None = None, bank: Bank | None = None) -> GradedSubmission:
    """Grade every exercise (each a student's variant, or the spec as printed) against its solution.

    Returns the graded submission; ids in `answers` that no exercise has become warnings, and
    `solutions` default to the `bank`'s (or to solving each exercise). Never raises for a student's answer: an item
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
        solution = (solutions or {}).get(exercise.id)
        if solution is None and bank is not None:
            solution = bank.solution(exercise)
        items.append(grade_isolated(exercise, answers.get(exercise.id), solution, answer_types, bank=bank))
        if timings is not None:
            timings[exercise.id] = time.perf_counter() - start
    return GradedSubmission(student, assignment, tuple(items), tuple(warnings))


def unknown_answers(exercises: Sequence[Exercise], answers: Mapping[str, Any]) -> tuple[str, ...]:
    """The warning for answers to exercises the assignment does not have, if there are any."""
    known = {exercise.id for exercise in exercises}
    unknown = sorted(str(key) for key in answers if str(key) not in known)
    return (f"These answers are for exercises this assignment does not have: {', '.join(unknown)}",) if unknown else ()


def grade_isolated(exercise: Exercise, raw: Any, solution: Solution | None,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES, *, bank: Bank | None = None) -> ItemResult:
    """grade_exercise, with any unexpected exception turned into an item of status error."""
    try:
        return grade_exercise(exercise, raw, solution if solution is not None else solve(exercise), answer_types,
                              bank=bank)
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


UNREAD_FEEDBACK = "Not graded: your answers file could not be read. Fix the problem it names, then push again."


def unusable_submission(exercises: Sequence[Exercise], reason: str, *, student: str | None, assignment: str,
                        title: str | None = None) -> GradedSubmission:
    """What the CI outputs say of an answers file that cannot be read at all: every exercise unreadable,
    0 of the assignment's points (so a platform records a 0, not nothing), and why as the one warning."""
    items = []
    for exercise in exercises:
        settings = exercise.answer_settings()
        points_each = exercise.points / len(settings) if settings else exercise.points
        verdict = Verdict(Status.INVALID, 0.0, UNREAD_FEEDBACK)
        parts = tuple(PartResult(name, part_settings, None, None, None, verdict, 0.0, points_each)
                      for name, part_settings in settings.items())
        items.append(ItemResult(exercise, Status.INVALID, 0.0, exercise.points, UNREAD_FEEDBACK, None, parts))
    return GradedSubmission(student, assignment, tuple(items), (reason,), title=title, unreadable=reason)


def grade_exercise(exercise: Exercise, raw: Any, solution: Solution,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES, *, bank: Bank | None = None) -> ItemResult:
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
        part = _grade_part(exercise, name, part_raw, solution, points_each, read_answers, answer_types, bank, earlier)
        if name is not None:
            earlier[name] = part
        if part.verdict.status is Status.MISSING and unknown:
            part = dataclasses.replace(part, verdict=dataclasses.replace(
                part.verdict, feedback=f"{MISSING_FEEDBACK} {unknown_parts_sentence(unknown, list(settings))}"))
        parts.append(part)
    return _item(exercise, tuple(parts))


def meant_part(written: str, names: Sequence[str]) -> str | None:
    """The part name a misspelled `written` most likely means: one that differs only in case (m for M), else
    the closest spelling (diference for difference); None when none is close."""
    same = [name for name in names if name.casefold() == written.casefold()]
    if same:
        return same[0]
    close = difflib.get_close_matches(written, names, 1, 0.6) or difflib.get_close_matches(
        written.casefold(), [name.casefold() for name in names], 1, 0.6)
    if not close:
        return None
    return next((name for name in names if name == close[0] or name.casefold() == close[0]), None)


def unknown_parts_sentence(unknown: list[str], parts: list[str | None]) -> str:
    """What to tell a student whose answer names parts the question does not have (a misspelling, mostly)."""
    names = [name for name in parts if name is not None]
    guesses = [f"'{name}' (did you mean '{close}'?)" if (close := meant_part(name, names)) else f"'{name}'"
               for name in unknown]
    return (f"Your answer has {'a part' if len(unknown) == 1 else 'parts'} {', '.join(guesses)} that this question "
            f"does not have; its parts are: {', '.join(names)}.")


def _grade_part(exercise: Exercise, name: str | None, raw: Any, solution: Solution, points: float,
                read_answers: dict[str, Any], answer_types: Registry[AnswerType], bank: Bank | None,
                earlier: Mapping[str, PartResult] | None = None) -> PartResult:
    settings = exercise.answer_settings()[name]
    answer_type = answer_types[settings.type]
    expected = solution.part(name)
    context = Context.for_part(
        exercise, name, expected,
        mistakes=tuple((mistake, solution.mistakes[mistake.name]) for mistake in exercise.mistakes
                       if mistake.part == name),
        resolve=lambda replaced: _resolve(exercise, name, replaced, bank),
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
        verdict = Verdict(verdict.status, verdict.credit, "", None, verdict.entries)  # nothing left to conceal
    elif exercise.reveal is Reveal.FEEDBACK and verdict.concealed is not None:
        # A spec that never shows its answer never shows feedback that spells it out either.
        verdict = dataclasses.replace(verdict, feedback=verdict.concealed, concealed=None)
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
    if not notes:
        return verdict
    return dataclasses.replace(verdict, feedback=" ".join((verdict.feedback, *notes)),
                               concealed=None if verdict.concealed is None else " ".join((verdict.concealed, *notes)))


def _in_form(verdict: Verdict, raw: Any, value: Any, context: Context) -> Verdict:
    """A right value written in a form the question does not ask for earns the part's form_credit, and is told why."""
    credit = context.settings.form_credit
    for name in context.settings.form:
        form = FORMS[name]
        if not form.holds(raw, value, context):
            status = Status.PARTIAL if credit > 0 else Status.INCORRECT
            return Verdict(status, credit, form.feedback(credit), f"form_{name}", verdict.entries)
    return verdict


def _resolve(exercise: Exercise, part: str | None, replaced: dict[str, Any], bank: Bank | None) -> Any:
    """A detector's re-solve of the exercise with other parameters (degrees taken as radians): the
    bank remembers it for the class, since every wrong answer to the question asks it again."""
    if bank is not None:
        return bank.resolve(exercise, part, replaced)
    return part_of(exercise.kind.solve({**exercise.params, **replaced}), part)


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
