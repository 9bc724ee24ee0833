"""A single number, exact or decimal, compared within tolerance."""

from __future__ import annotations

from typing import Any

from .base import AnswerType, Context, Match, answer_type
from ..model import AnswerSettings
from .numeric import SCALAR_SCHEMA, common_detectors, conform_scalar, read_shaped, same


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
        return read_shaped(raw, context, "scalar", self.wanted, self.example)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        # tolerance.equivalent compares constants within tolerance and expressions at random points
        return Match(same(answer, target, context.tolerance))

    def detectors(self, answer: Any, context: Context):
        yield from common_detectors((answer,), (context.expected,), context)
