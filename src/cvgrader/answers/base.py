"""What every answer type does: read a raw answer, match it against a target, name its mistakes."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

from ..engine import LiteralAnswer
from ..model import AnswerSpec, Exercise, Mistake, Tolerance
from ..parsing import FormatFailure
from ..registry import Registry
from ..results import EntryVerdict, Shown, Status, Verdict
from .bounds import UNDECIDED_FEEDBACK, Undecided


@dataclass(frozen=True, slots=True)
class Context:
    """Everything a comparator may consult about the answer it grades."""

    exercise: Exercise
    spec: AnswerSpec
    part: str | None
    expected: Any
    tolerance: Tolerance
    mistakes: tuple[tuple[Mistake, Any], ...] = ()  # this part's spec mistakes with their values
    # Computes the expected answer with the kind's parameters replaced (for generic detectors).
    resolve: Callable[[dict[str, Any]], Any] | None = None
    sibling: Callable[[str], Any] | None = None  # another part's parsed answer, or None

    @classmethod
    def for_part(cls, exercise: Exercise, part: str | None, expected: Any, **more: Any) -> Context:
        """The context of one part, with the part's own tolerance where it sets one."""
        spec = exercise.answer_specs()[part]
        return cls(exercise=exercise, spec=spec, part=part, expected=expected,
                   tolerance=spec.tolerance or exercise.tolerance, **more)


@dataclass(frozen=True, slots=True)
class Match:
    equal: bool
    entries: tuple[EntryVerdict, ...] = ()


@dataclass(frozen=True, slots=True)
class Diagnosis:
    name: str
    feedback: str
    credit: float


RIGHT = "Right."


class AnswerType:
    """Base of the answer types; subclasses set `name` and `example` and override what differs."""

    name = ""
    example = ""

    def read(self, raw: Any, context: Context) -> Any | FormatFailure:
        raise NotImplementedError

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        raise NotImplementedError

    def detectors(self, answer: Any, context: Context) -> Iterator[Diagnosis]:
        """Generic mistakes this type can recognise, tried after the spec's own."""
        return iter(())

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, _plain_and_latex)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        return "Your answer does not match the expected one."

    def grade(self, answer: Any, context: Context) -> Verdict:
        """Right, one of the spec's mistakes, one of the generic mistakes, wrong, or undecided.

        Undecided when a comparison could not be decided within its bounds (a comparator raised
        Undecided), whether for the right answer or for a mistake that could earn credit.
        """
        try:
            return self.graded(answer, context)
        except Undecided as undecided:
            return undecided_verdict(undecided)

    def graded(self, answer: Any, context: Context) -> Verdict:
        match = self.match(answer, context.expected, context)
        if match.equal:
            return Verdict(Status.CORRECT, 1.0, RIGHT, entries=match.entries)
        diagnosis = self.diagnose(answer, context)
        if diagnosis is not None:
            status = Status.PARTIAL if diagnosis.credit > 0 else Status.INCORRECT
            return Verdict(status, diagnosis.credit, diagnosis.feedback, diagnosis.name, entries=match.entries)
        return Verdict(Status.INCORRECT, 0.0, self.mismatch_feedback(answer, match, context), entries=match.entries)

    def diagnose(self, answer: Any, context: Context) -> Diagnosis | None:
        for mistake, value in context.mistakes:
            target = self.read(value.raw, context) if isinstance(value, LiteralAnswer) else value
            if not isinstance(target, FormatFailure) and self.match(answer, target, context).equal:
                return Diagnosis(mistake.name, mistake.feedback, mistake.credit)
        found = next(self.detectors(answer, context), None)
        if found is not None and found.name in context.exercise.detectors:
            credit, feedback = context.exercise.detectors[found.name]
            found = Diagnosis(found.name, feedback or found.feedback, found.credit if credit is None else credit)
        return found


def _plain_and_latex(value: Any) -> tuple[str, str]:
    from .. import formatting

    return formatting.plain(value), formatting.latex(value)


ANSWER_TYPES: Registry[AnswerType] = Registry("answer type")


def answer_type(cls: type[AnswerType]) -> type[AnswerType]:
    """Register one instance of the decorated class under its `name`."""
    ANSWER_TYPES.add(cls.name, cls())
    return cls


@dataclass(frozen=True, slots=True)
class Detector:
    """A generic mistake: its name, what it teaches, and its default partial credit."""

    name: str
    feedback: str
    credit: float

    def found(self) -> Diagnosis:
        return Diagnosis(self.name, self.feedback, self.credit)


GENERIC: dict[str, Detector] = {detector.name: detector for detector in (
    Detector("sign_flip", "Every sign of your answer is flipped. Check where a minus sign enters: a formula "
             "with the wrong sign, or a direction taken the wrong way round.", 0.0),
    Detector("not_dehomogenised", "You gave the homogeneous coordinates. Divide by the last coordinate (w) "
             "and drop it to get the cartesian point.", 0.5),
    Detector("degrees_as_radians", "Your numbers come from reading the angle in degrees as radians. The "
             "course states angles in degrees: 45 means 45° = π/4 rad.", 0.25),
    Detector("transposed", "Your matrix is the transpose of the expected one: its rows are the expected "
             "columns. Check which index runs down and which across.", 0.25),
    Detector("reversed_order", "You have the right transforms in reverse order. A product acts on a point "
             "from right to left: the transform applied first stands rightmost.", 0.0),
    Detector("swapped_coordinates", "You swapped the coordinates: the first entry is x, the second y.", 0.25),
    Detector("rounded_too_coarsely", "Your value is close but rounded too coarsely. Give at least three "
             "significant figures, or the exact value (a fraction or a root).", 0.5),
    Detector("up_to_scale", "Your answer is a multiple of the expected one: the same in homogeneous terms, "
             "but the question asks for exact values (the last entry normalised to 1).", 0.5),
)}


def undecided_verdict(undecided: Undecided) -> Verdict:
    """The verdict on an answer that a person has to check, saying why in the student's words."""
    return Verdict(Status.UNDECIDED, 0.0, f"{UNDECIDED_FEEDBACK} (Why: {undecided.reason}.)")


def invalid(failure: FormatFailure) -> Verdict:
    feedback = failure.message + (f" {failure.example}" if failure.example else "")
    return Verdict(Status.INVALID, 0.0, feedback, failure=failure)


def entries_feedback(entries: tuple[EntryVerdict, ...]) -> str:
    wrong = [entry.index for entry in entries if not entry.correct]
    if not wrong:
        return "Your answer does not match the expected one."
    names = [f"({', '.join(str(i + 1) for i in index)})" if len(index) > 1 else str(index[0] + 1) for index in wrong]
    noun = "entry" if len(names) == 1 else "entries"
    return f"Check {noun} {', '.join(names)}: {'it is' if len(names) == 1 else 'they are'} not right."


__all__ = ["ANSWER_TYPES", "AnswerType", "Context", "Diagnosis", "GENERIC", "Match", "RIGHT", "Undecided",
           "answer_type", "entries_feedback", "invalid", "undecided_verdict"]
