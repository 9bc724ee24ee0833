"""What every answer type is and does: its metadata, reading a raw answer, matching it, naming its mistakes."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Collection, Iterator, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from cvgrader.core.errors import CvgraderError
from cvgrader.core import formatting
from cvgrader.core.model import AnswerSettings, Exercise, LiteralAnswer, Mistake, Param, ParamType, Tolerance
from cvgrader.engine.prompts import placeholders
from cvgrader.parsing import AngleReading, AngleUnit, FormatFailure
from cvgrader.core.registry import Registry
from cvgrader.core.results import EntryVerdict, Shown, Status, Verdict
from cvgrader.answers.bounds import UNDECIDED_FEEDBACK, Undecided


@dataclass(frozen=True, slots=True)
class Context:
    """Everything a comparator may consult about the answer it grades."""

    exercise: Exercise
    settings: AnswerSettings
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
        settings = exercise.answer_settings()[part]
        return cls(exercise=exercise, settings=settings, part=part, expected=expected,
                   tolerance=settings.tolerance or exercise.tolerance, **more)

    @property
    def angles(self) -> AngleReading:
        """How this part's answers read angles: in the unit the part asks for (`unit`, else radians),
        and a bare number under sin, cos and tan in the unit the part or exercise says (`angles`),
        else in degrees where the exercise's angles or this part are, else in radians."""
        settings, exercise = self.settings, self.exercise
        answer = settings.unit or AngleUnit.RADIANS
        trig = settings.angles or exercise.angles
        if trig is None:
            in_degrees = answer is AngleUnit.DEGREES or any(param.unit == "degrees" for param in exercise.kind.params)
            trig = AngleUnit.DEGREES if in_degrees else AngleUnit.RADIANS
        return AngleReading(trig=trig, answer=answer)


@dataclass(frozen=True, slots=True)
class Match:
    equal: bool
    entries: tuple[EntryVerdict, ...] = ()


@dataclass(frozen=True, slots=True)
class Diagnosis:
    name: str
    feedback: str
    credit: float
    reveals_key: bool = False  # the feedback spells out the answer (the spec says so)


RIGHT = "Right."
# What a student reads instead of a mistake's feedback that spells out the answer, while the key is hidden.
CONCEALED_MISTAKE = ("Your answer matches a common mistake. Its explanation gives the answer away, so you will "
                     "see it when your course shows the answers; until then, check each step of your working.")


class ShapeError(CvgraderError, ValueError):
    """A key or mistake value that is not of its answer type's shape: the spec's fault, found when it loads."""


@dataclass(frozen=True, slots=True)
class Reading:
    """An answer read and matched against a target: the value read, or why it could not be read."""

    value: Any = None
    failure: FormatFailure | None = None
    match: Match | None = None
    undecided: Undecided | None = None  # the comparison could not be decided within its bounds
    notes: tuple[str, ...] = ()  # for the student: how the answer was read (a bare angle taken in degrees)

    @property
    def equal(self) -> bool:
        return self.match is not None and self.match.equal


@dataclass(frozen=True, slots=True)
class Noted:
    """What a reader read, with sentences for the student on how it was read; read_and_match unwraps it."""

    value: Any
    notes: tuple[str, ...]


def noted(value: Any, notes: tuple[str, ...]) -> Any:
    """The value a reader returns: wrapped in Noted when there is something to tell, else the value itself."""
    return Noted(value, notes) if notes and not isinstance(value, FormatFailure) else value


class AnswerType:
    """Base of the answer types: subclasses set the metadata below and override what differs.

    The metadata is everything the rest of cvgrader needs to know of a type, so a new type is one
    module and its registration: the answers template's hint, where its key lives, whether a
    person grades it, which kind answers it can grade, its own spec settings (as a JSON Schema
    fragment) and how a report shows it.
    """

    name: ClassVar[str] = ""
    example: ClassVar[str] = ""  # a sentence showing the form, for an unreadable answer
    hint: ClassVar[str] = ""  # what to write, as a comment in the answers template of the sheet
    keyed_in_spec: ClassVar[bool] = False  # the key is written in the spec (options, model), not computed
    graded_by_person: ClassVar[bool] = False  # recorded for a person; its points wait for them
    # The answer shapes of kinds (Kind.answer) this type can grade; empty means only its own name.
    grades: ClassVar[frozenset[str]] = frozenset()
    display: ClassVar[str] = "math"  # how a report shows an answer: math, entries, choices or text
    # The type's own keys in a spec's answer (or part), as JSON Schema properties.
    settings_schema: ClassVar[Mapping[str, Any]] = {}
    # The generic detectors (GENERIC) this type can recognise, so a spec may configure only these.
    generic: ClassVar[tuple[str, ...]] = ()
    # What a batch run may assume of the type. `memoisable`: what `read` makes of a raw answer depends
    # only on the spec (its symbols and settings), never on a student's numbers, so one reading serves
    # every variant; it counts only where the class itself declares it (see is_memoisable), since a
    # subclass may read in its own way. `numeric`: a value read is a number, vector or matrix of reals
    # (copy checks fingerprint it); `scale_free`: any nonzero multiple of the key is right.
    memoisable: ClassVar[bool] = False
    numeric: ClassVar[bool] = False
    scale_free: ClassVar[bool] = False

    def can_grade(self, kind_answer: str) -> bool:
        return kind_answer in (self.grades or {self.name})

    def check_settings(self, settings: AnswerSettings, *, computed: bool,
                       parts: Collection[str] = ()) -> Iterator[tuple[tuple[str | int, ...], str]]:
        """Problems with a spec's settings for this type, as (path under the answer, message).

        `computed` says whether the kind computes the key; `parts` names the answer's parts.
        """
        return iter(())

    def spec_key(self, settings: AnswerSettings) -> Any:
        """The key written in the spec, for a type that is keyed_in_spec."""
        raise NotImplementedError(f"the {self.name} answer type has no key in the spec")

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        """A JSON Schema fragment of a raw answer of this type as a student writes it in answers.yaml
        (for `cvgrade schema --answers`); the base type accepts anything."""
        return {}

    def template_hint(self, settings: AnswerSettings) -> str:
        """What the answers template says to write for an answer of these settings."""
        return self.hint

    def conform(self, value: Any, context: Context) -> Any:
        """A computed value (a key or a mistake) in the shape this type reads answers into.

        Raises ShapeError naming the shape expected; the spec loader calls it on every key and
        mistake, so grading never meets a value it cannot compare.
        """
        return value

    def read(self, raw: Any, context: Context) -> Any | FormatFailure:
        """The answer read (a Noted one where the student should hear how it was read), or why it cannot be."""
        raise NotImplementedError

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        raise NotImplementedError

    def detectors(self, answer: Any, context: Context) -> Iterator[Diagnosis]:
        """Generic mistakes this type can recognise, tried after the spec's own."""
        return iter(())

    def same_as_given(self, answer: Any, value: Any, context: Context) -> bool:
        """Whether an answer is a given parameter's value as it stands (the given_back detector).

        The type's own match, with any scaling turned off: a multiple of a given vector is
        something done to it (and other detectors may name it), not the given value written back.
        """
        strict = dataclasses.replace(context, settings=dataclasses.replace(context.settings, up_to_scale=False))
        return self.match(answer, self.conform(value, strict), strict).equal

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, _plain_and_latex)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        return "Your answer does not match the expected one."

    def grade(self, answer: Any, context: Context, match: Match | None = None) -> Verdict:
        """Right, one of the spec's mistakes, one of the generic mistakes, wrong, or undecided.

        Undecided when a comparison could not be decided within its bounds (a comparator raised
        Undecided), whether for the right answer or for a mistake that could earn credit.
        """
        try:
            return self.graded(answer, context, match)
        except Undecided as undecided:
            return undecided_verdict(undecided)

    def graded(self, answer: Any, context: Context, match: Match | None = None) -> Verdict:
        match = match if match is not None else self.match(answer, context.expected, context)
        if match.equal:
            return Verdict(Status.CORRECT, 1.0, RIGHT, entries=match.entries)
        diagnosis = self.diagnose(answer, context)
        if diagnosis is not None:
            status = Status.PARTIAL if diagnosis.credit > 0 else Status.INCORRECT
            return Verdict(status, diagnosis.credit, diagnosis.feedback, diagnosis.name, entries=match.entries,
                           concealed=CONCEALED_MISTAKE if diagnosis.reveals_key else None)
        return Verdict(Status.INCORRECT, 0.0, self.mismatch_feedback(answer, match, context), entries=match.entries)

    def diagnose(self, answer: Any, context: Context) -> Diagnosis | None:
        # A value the question gives, written back, earns nothing even where a partial-credit
        # mistake matches it too (1e's given point is also "not dehomogenised"); a spec's own
        # mistake of no credit says more about it, so it still speaks first.
        given = given_back(self, answer, context) if applies("given_back", context) else None
        for mistake, value in context.mistakes:
            reading = read_and_match(self, answer, value, context)
            if reading.undecided is not None and mistake.credit > 0 and given is None:
                raise reading.undecided  # it might be this mistake, which earns credit: a person decides
            if reading.equal:
                if given is not None and mistake.credit > 0:
                    return given
                return Diagnosis(mistake.name, mistake.feedback, mistake.credit, mistake.reveals_key)
        detected = next((found for found in self.detectors(answer, context) if applies(found.name, context)), None)
        found = detected if detected is not None and (given is None or detected.name in _SAYS_MORE_THAN_GIVEN) \
            else given or detected
        if found is not None and found.name in context.exercise.detectors:
            credit, feedback = context.exercise.detectors[found.name]
            found = Diagnosis(found.name, feedback or found.feedback, found.credit if credit is None else credit,
                              found.name in context.exercise.detectors_revealing)
        return found


# Detectors of no credit that say more of a given value written back than given_back does: 2j's
# given v is parallel to v, and that is what the student has to hear.
_SAYS_MORE_THAN_GIVEN = frozenset({"parallel_not_perpendicular"})

_GIVEN_TYPES = frozenset({ParamType.NUMBER, ParamType.VECTOR, ParamType.MATRIX, ParamType.PRODUCT})


def given_parameters(exercise: Exercise) -> list[Param]:
    """The parameters a student is shown: those the prompt or a part's label prints."""
    texts = [exercise.prompt, *(settings.label or "" for settings in exercise.answer_settings().values())]
    shown = {name for text in texts for name in placeholders(text)}
    return [param for param in exercise.kind.params if param.name in shown and param.type in _GIVEN_TYPES]


def given_back(answer_type: AnswerType, answer: Any, context: Context) -> Diagnosis | None:
    """The given_back mistake, naming the parameter, if the answer is a value the question gives."""
    for param in given_parameters(context.exercise):
        value = context.exercise.params.get(param.name)
        if isinstance(value, sympy.Expr) and value in (0, 1, -1):
            continue  # a 0 or a 1 is as likely a coincidence as a copy
        try:
            if not answer_type.same_as_given(answer, value, context):
                continue
        except (ShapeError, Undecided, TypeError, ValueError, AttributeError, IndexError):
            continue  # not of the answer's shape: it cannot have been written back
        return Diagnosis("given_back", GIVEN_BACK.format(doc=param.doc), GENERIC["given_back"].credit)
    return None


def applies(detector: str, context: Context) -> bool:
    """Whether a generic detector's sentence is true of the quantity this part asks for.

    A spec may switch any detector off; `up_to_scale` ("a multiple of the expected one: the same
    in homogeneous terms") is true only of a homogeneous quantity, as its kind declares, or where
    the spec configures it explicitly.
    """
    exercise = context.exercise
    if detector in exercise.detectors_off:
        return False
    if detector == "up_to_scale":
        return context.part in exercise.kind.homogeneous or detector in exercise.detectors
    if detector == "sign_flip":
        # With one nonzero entry among zeros, "every sign is flipped" is one wrong entry.
        return _nonzero_entries(context.expected) != 1 or not _has_several_entries(context.expected)
    return True


def _entries(value: Any) -> list[Any]:
    if hasattr(value, "tolist") and hasattr(value, "rows"):
        return [entry for row in value.tolist() for entry in row]
    if isinstance(value, tuple):
        return [entry for item in value for entry in (item if isinstance(item, tuple) else (item,))]
    return [value]


def _has_several_entries(value: Any) -> bool:
    return len(_entries(value)) > 1


def _nonzero_entries(value: Any) -> int:
    return sum(1 for entry in _entries(value) if getattr(entry, "is_zero", None) is not True)


def read_and_match(answer_type: AnswerType, answer: Any, target: Any, context: Context) -> Reading:
    """Read `answer` and match it against `target`, the one way every part of cvgrader compares answers.

    Either side is an exact value (a key, a mistake, an answer already read) or a LiteralAnswer:
    text as a student writes it, read by the type's reader. Returns a Reading whose failure says
    why a LiteralAnswer could not be read (a failed target reads as no match), whose `undecided`
    says the comparison could not be decided within its bounds, and whose `notes` tell the student
    how `answer` was read (a bare angle taken in degrees, say). Raises ShapeError
    for an exact value of the wrong shape, which a loaded spec never holds.
    """
    value, notes = _resolve(answer_type, answer, context)
    if isinstance(value, FormatFailure):
        return Reading(failure=value)
    target_value, _ = _resolve(answer_type, target, context)
    if isinstance(target_value, FormatFailure):
        return Reading(value, match=Match(False), notes=notes)
    try:
        return Reading(value, match=answer_type.match(value, target_value, context), notes=notes)
    except Undecided as undecided:
        return Reading(value, undecided=undecided, notes=notes)


def _resolve(answer_type: AnswerType, value: Any, context: Context) -> tuple[Any, tuple[str, ...]]:
    if isinstance(value, LiteralAnswer):
        read = answer_type.read(value.raw, context)
        return (read.value, read.notes) if isinstance(read, Noted) else (read, ())
    return answer_type.conform(value, context), ()


def _plain_and_latex(value: Any) -> tuple[str, str]:
    return formatting.plain(value), formatting.latex(value)


ANSWER_TYPES: Registry[AnswerType] = Registry("answer type")


def answer_type(cls: type[AnswerType] | None = None, *, registry: Registry[AnswerType] = ANSWER_TYPES) -> Any:
    """Register one instance of the decorated class under its `name` (in `registry`, default the global one)."""

    def register(cls: type[AnswerType]) -> type[AnswerType]:
        registry.add(cls.name, cls())
        return cls

    return register(cls) if cls is not None else register


@dataclass(frozen=True, slots=True)
class Detector:
    """A generic mistake: its name, what it teaches, and its default partial credit."""

    name: str
    feedback: str
    credit: float

    def found(self) -> Diagnosis:
        return Diagnosis(self.name, self.feedback, self.credit)


GIVEN_BACK = ("Your answer is a value the question gives you ({doc}), written back unchanged, so it earns no "
              "credit. Work out what the question asks for from it.")

GENERIC: dict[str, Detector] = {detector.name: detector for detector in (
    Detector("given_back", GIVEN_BACK.format(doc="one of its parameters"), 0.0),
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
    Detector("angle_wrapped", "Your angle points the right way, but it is outside the range the question asks "
             "for: add or subtract a full turn (360°) to bring it into that range.", 0.5),
    Detector("parallel_not_perpendicular", "Your vector is parallel to the given one, but the question asks for a "
             "perpendicular one: its dot product with the given vector must be 0 (swap the entries and negate one).",
             0.0),
    Detector("up_to_scale", "Your answer is a multiple of the expected one: the same in homogeneous terms, "
             "but the question asks for exact values (the last entry normalised to 1).", 0.5),
)}


def undecided_verdict(undecided: Undecided) -> Verdict:
    """The verdict on an answer that a person has to check, saying why in the student's words."""
    return Verdict(Status.UNDECIDED, 0.0, f"{UNDECIDED_FEEDBACK} (Why: {undecided.reason}.)")


def invalid(failure: FormatFailure) -> Verdict:
    """The verdict of an unreadable answer: no points, the reader's message and an example of the form."""
    feedback = failure.message + (f" {failure.example}" if failure.example else "")
    return Verdict(Status.INVALID, 0.0, feedback, failure=failure)


__all__ = ["ANSWER_TYPES", "AnswerType", "Context", "Diagnosis", "GENERIC", "Match", "Noted", "RIGHT", "Reading",
           "ShapeError", "Undecided", "answer_type", "applies", "given_back", "given_parameters", "invalid", "noted",
           "read_and_match",
           "undecided_verdict"]


def is_memoisable(answer_type: AnswerType) -> bool:
    """Whether `answer_type`'s own class (not merely a base it extends) declares its reading memoisable."""
    return bool(vars(type(answer_type)).get("memoisable", False))
