"""The exercise model: frozen records of an exercise kind, and of a loaded, validated exercise spec."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

import sympy

from cvgrader.core.angles import AngleUnit


# --- exercise kinds: what a spec's `kind:` names --------------------------------------------

class ParamType(Enum):
    """How a parameter is written in a spec and what exact value it becomes."""

    NUMBER = "number"  # 10, 0.5, "sqrt(2)", "k_u" -> sympy.Expr
    VECTOR = "vector"  # [3, 2, 1] -> tuple of sympy.Expr
    MATRIX = "matrix"  # [[1, 0], [0, 1]] -> sympy.ImmutableMatrix
    WORD = "word"  # one of `choices` -> str
    WORDS = "words"  # a list of words, e.g. the order transforms are applied in
    PRODUCT = "product"  # "R(45) T(1, 2)" -> values.Product


REQUIRED: Any = object()

# The course default for follow-through credit; docs/credit.md argues the value.
FOLLOW_THROUGH = 0.75


@dataclass(frozen=True, slots=True)
class Param:
    """One parameter a kind reads from a spec's `params:`."""

    name: str
    type: ParamType
    doc: str
    default: Any = REQUIRED
    length: int | None = None  # vectors: exact length, when the kind needs one
    shape: tuple[int, int] | None = None  # matrices: exact shape, when the kind needs one
    choices: tuple[str, ...] = ()  # words: the allowed words
    unit: str | None = None  # "degrees" marks an angle, for the degrees-read-as-radians detector

    @property
    def required(self) -> bool:
        return self.default is REQUIRED


Params = Mapping[str, Any]


@dataclass(frozen=True, slots=True)
class Kind:
    """An exercise kind: a small pure solver from exact parameters to the exact answer.

    `answer` is the answer type of a single answer, or a mapping part name -> answer type for a
    kind whose answer has named parts. `check` returns problems with a set of parameters that the
    types alone cannot express (a depth of zero, a point that is not at infinity), each as
    (parameter name, message).
    """

    name: str
    summary: str
    params: tuple[Param, ...]
    answer: str | Mapping[str, str]
    solve: Callable[[Params], Any]
    check: Callable[[Params], list[tuple[str, str]]] = lambda params: []
    # Names a spec's mistake formulas may use, as exact values; the default offers every
    # scalar parameter, each vector entry as name1, name2, ... (P1, P2, P3) and each matrix entry
    # as name<row><col> (M11, M12, ...), counting from 1.
    namespace: Callable[[Params], dict[str, sympy.Expr]] | None = None
    choice_ids: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # part -> ids it can return
    # Whether the solver gives the right answer for symbolic parameters, so a spec can be solved
    # once for all variants; False where it branches on values (identify_transform reads zeros).
    symbolic: bool = True
    # The answer parts (None: the single answer) that are homogeneous quantities, the same at any
    # nonzero scale: homogeneous transforms, camera and DLT matrices, homogeneous image vectors.
    # Only for these does "a multiple of the expected one" (the up_to_scale detector) say something true.
    homogeneous: frozenset[str | None] = frozenset()
    # The kind's own formula language for mistakes, overrides and constraints: (params, formula as
    # written) -> value. None: answer-shaped formulas over formula_names, read like a student's answer.
    evaluate: Callable[[Params, Any], Any] | None = None
    # Solves again with some answer parts' values given (a student's own earlier steps) in place of
    # the computed ones, for follow-through credit: (params, part -> value) -> every part.
    follow: Callable[[Params, Mapping[str, Any]], Any] | None = None

    def __hash__(self) -> int:
        return hash(self.name)  # registered names are unique; the fields hold unhashable mappings

    def param(self, name: str) -> Param | None:
        return next((param for param in self.params if param.name == name), None)

    def formula_names(self, params: Params) -> dict[str, sympy.Expr]:
        if self.namespace is not None:
            return self.namespace(params)
        names: dict[str, sympy.Expr] = {}
        for param in self.params:
            value = params.get(param.name)
            if param.type is ParamType.NUMBER:
                names[param.name] = value
            elif param.type is ParamType.VECTOR:
                for index, entry in enumerate(value, start=1):
                    names[f"{param.name}{index}"] = entry
            elif param.type is ParamType.MATRIX:
                for row in range(value.rows):
                    for col in range(value.cols):
                        names[f"{param.name}{row + 1}{col + 1}"] = value[row, col]
        return names


# --- the exercise and its answer --------------------------------------------------------------


class ToleranceMode(Enum):
    """How close a decimal answer must be to the exact value."""

    RELATIVE = "relative"  # |a - e| <= value * |e|, or <= absolute near zero
    ABSOLUTE = "absolute"  # |a - e| <= value
    SIGFIGS = "sigfigs"  # a agrees with e rounded to `value` significant figures
    DECIMALS = "decimals"  # a agrees with e rounded to `value` decimal places


@dataclass(frozen=True, slots=True)
class Tolerance:
    """Accepts the usual rounding by default: 34/29 written 1.17 is right, 1.2 is not."""

    mode: ToleranceMode = ToleranceMode.RELATIVE
    value: float = 0.005
    absolute: float = 1e-9  # floor for values whose exact answer is 0


class Reveal(Enum):
    """How much a report may show of what was expected."""

    ANSWER = "answer"  # the expected answer, feedback and diagnosis
    FEEDBACK = "feedback"  # feedback and diagnosis, not the expected answer
    VERDICT = "verdict"  # right or wrong and the score only


@dataclass(frozen=True, slots=True)
class ChoiceOption:
    id: str
    text: str
    correct: bool | None = None  # None when the kind computes the right option
    feedback: str | None = None


@dataclass(frozen=True, slots=True)
class AnswerSettings:
    """The answer type of one answer (or one part of it) and the type's settings."""

    type: str
    label: str | None = None
    options: tuple[ChoiceOption, ...] = ()
    select: str = "one"  # choice: "one" option or "all" that apply
    model: str | None = None  # text: the model answer shown beside a free-text answer
    up_to_scale: bool = False  # vector/matrix: any nonzero multiple is right
    distinct_from: str | None = None  # homogeneous part that must be another representative
    tolerance: Tolerance | None = None  # overrides the exercise's tolerance for this part
    # Settings of an answer type a course registered, as its own schema fragment declares them.
    extra: Mapping[str, Any] = field(default_factory=dict)
    form: tuple[str, ...] = ()  # forms a right answer must be written in (answers.forms), e.g. elementary_factors
    # What a right value written in another form earns: the value is the skill, the form the
    # finish (docs/credit.md argues the default).
    form_credit: float = 0.5
    # The earlier parts this one is computed from: a part wrong but right for the student's own
    # values of these earns the exercise's follow_through credit.
    uses: tuple[str, ...] = ()
    angles: AngleUnit | None = None  # a bare number under sin, cos and tan is in this unit; None: the exercise's
    unit: AngleUnit | None = None  # the unit of the angle this answer is, where it is one: 45° is then 45 or pi/4
    # The key written in the spec itself (a choice's right options, a model answer), where no kind
    # computes one; set by the spec loader from the answer type.
    key: Any = None

    def option(self, option_id: str) -> ChoiceOption | None:
        return next((option for option in self.options if option.id == option_id), None)


@dataclass(frozen=True, slots=True)
class Mistake:
    """A typical wrong answer, computed like the right one, with what to tell the student."""

    name: str
    feedback: str
    credit: float  # fraction of the exercise's (or part's) points
    part: str | None = None
    params: Mapping[str, Any] | None = None  # solve the same kind with these parameters replaced
    formula: Any = None  # an answer-shaped value of expressions over the kind's formula names
    answer: Any = None  # a literal answer, read by the answer type's parser
    reveals_key: bool = False  # its feedback spells out the answer: hidden while the course hides the key


@dataclass(frozen=True, slots=True)
class LiteralAnswer:
    """A mistake written as a student would write it; the answer type's reader reads it when grading."""

    raw: Any


@dataclass(frozen=True, slots=True)
class VariantRules:
    """What a spec says about variants: which parameters are drawn, how, and under what constraints."""

    fixed: bool = False  # the numbers are the question's point: every student gets the printed ones
    draw: Mapping[str, Any] = field(default_factory=dict)  # parameter -> distribution, as written
    constraints: tuple[Mapping[str, Any], ...] = ()

    @property
    def varies(self) -> bool:
        return not self.fixed and bool(self.draw)


@dataclass(frozen=True, slots=True)
class Exercise:
    id: str
    title: str
    prompt: str
    topic: str
    points: float
    kind: Kind
    params: Mapping[str, Any]  # exact values, defaults filled in
    raw_params: Mapping[str, Any]  # as written, for variants and mistakes that override some
    symbols: Mapping[str, sympy.Symbol]  # every accepted spelling -> its symbol
    answer: AnswerSettings | None  # a single answer, or None when the answer has parts
    parts: Mapping[str, AnswerSettings] = field(default_factory=dict)
    tolerance: Tolerance = Tolerance()
    reveal: Reveal = Reveal.ANSWER
    mistakes: tuple[Mistake, ...] = ()
    source: Path | None = None
    variants: VariantRules | None = None  # None: every student gets the printed numbers
    # A spec's own feedback and credit for generic detectors: name -> (credit or None, feedback or None).
    detectors: Mapping[str, tuple[float | None, str | None]] = field(default_factory=dict)
    detectors_off: frozenset[str] = frozenset()  # generic detectors the spec switches off
    # Detectors whose feedback here spells out the answer: hidden while the course hides the key.
    detectors_revealing: frozenset[str] = frozenset()
    angles: AngleUnit | None = None  # a bare number under sin, cos and tan is in this unit; None: as the kind's angles
    # What a part earns that is wrong but right for the student's own earlier answers (docs/credit.md).
    follow_through: float = FOLLOW_THROUGH

    @property
    def has_parts(self) -> bool:
        return self.answer is None

    def answer_settings(self) -> dict[str | None, AnswerSettings]:
        """Part name -> its settings, with the single answer of a one-part exercise under None."""
        return dict(self.parts) if self.answer is None else {None: self.answer}
