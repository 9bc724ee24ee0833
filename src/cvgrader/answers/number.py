"""A single number, exact or decimal, compared within tolerance."""

from __future__ import annotations

from typing import Any

from .base import AnswerType, Context, Match, answer_type
from ..model import AnswerSettings
from ..parsing import FormatFailure, parse_expression
from .bounds import Undecided
from .numeric import SCALAR_SCHEMA, common_detectors, conform_scalar, read_shaped, same

# Examples of a number's form, tried in turn: the first that is not the key is shown.
_NUMBER_EXAMPLES = (("0.177", "34/29"), ("0.25", "5/7"), ("0.6", "3/8"))


@answer_type
class NumberAnswer(AnswerType):
    name = "number"
    example = "Write a number, e.g. 0.177 or 34/29."
    hint = "a number, e.g. 0.177 or 34/29"
    generic = ("sign_flip", "rounded_too_coarsely", "degrees_as_radians")
    wanted = "one number"

    def conform(self, value: Any, context: Context) -> Any:
        return conform_scalar(value, self.wanted)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return SCALAR_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        return read_shaped(raw, context, "scalar", self.wanted, self.form_example(context))

    def form_example(self, context: Context) -> str:
        """How to write one, with values that are not the key."""
        for decimal, fraction in _NUMBER_EXAMPLES:
            if not (shows_key(decimal, context) or shows_key(fraction, context)):
                return f"Write a number, e.g. {decimal} or {fraction}."
        return "Write a number, e.g. 0.6 or 3/8."

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        # tolerance.equivalent compares constants within tolerance and expressions at random points
        return Match(same(answer, target, context.tolerance))

    def detectors(self, answer: Any, context: Context):
        yield from common_detectors((answer,), (context.expected,), context)


def shows_key(text: str, context: Context) -> bool:
    """Whether an example, as text, would be graded right: an example must never tell the answer."""
    value = parse_expression(text, symbols=context.exercise.symbols)
    if isinstance(value, FormatFailure) or context.expected is None:
        return False
    try:
        return same(value, context.expected, context.tolerance)
    except Undecided:
        return True
