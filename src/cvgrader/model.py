"""The exercise model: frozen records of a loaded, validated exercise spec."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

import sympy

from .kinds.base import Kind

# Answer types a spec may name. Each owns a parser and a comparator (see cvgrader.answers).
ANSWER_TYPES = (
    "number", "vector", "matrix", "homogeneous", "direction", "expression",
    "transform_product", "choice", "dimensions", "text",
)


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
class AnswerSpec:
    """The answer type of one answer (or one part of it) and the type's settings."""

    type: str
    label: str | None = None
    options: tuple[ChoiceOption, ...] = ()
    select: str = "one"  # choice: "one" option or "all" that apply
    model: str | None = None  # text: the model answer shown beside a free-text answer
    up_to_scale: bool = False  # vector/matrix: any nonzero multiple is right
    distinct_from: str | None = None  # homogeneous part that must be another representative
    tolerance: Tolerance | None = None  # overrides the exercise's tolerance for this part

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
    answer: AnswerSpec | None  # a single answer, or None when the answer has parts
    parts: Mapping[str, AnswerSpec] = field(default_factory=dict)
    tolerance: Tolerance = Tolerance()
    reveal: Reveal = Reveal.ANSWER
    mistakes: tuple[Mistake, ...] = ()
    source: Path | None = None
    variants: Any = None  # variants.VariantRules, or None: every student gets the printed numbers
    # A spec's own feedback and credit for generic detectors: name -> (credit or None, feedback or None).
    detectors: Mapping[str, tuple[float | None, str | None]] = field(default_factory=dict)

    @property
    def has_parts(self) -> bool:
        return self.answer is None

    def answer_specs(self) -> dict[str | None, AnswerSpec]:
        """Part name -> spec, with the single answer of a one-part exercise under None."""
        return dict(self.parts) if self.answer is None else {None: self.answer}
