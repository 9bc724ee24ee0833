"""A single number, exact or decimal, compared within tolerance."""

from __future__ import annotations

from typing import Any

from .base import AnswerType, Context, Match, answer_type
from .numeric import common_detectors, read_shaped, same


@answer_type
class NumberAnswer(AnswerType):
    name = "number"
    example = "Write a number, e.g. 0.177 or 34/29."
    wanted = "one number"

    def read(self, raw: Any, context: Context) -> Any:
        return read_shaped(raw, context, "scalar", self.wanted, self.example)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        # tolerance.equivalent compares constants within tolerance and expressions at random points
        return Match(same(answer, target, context.tolerance))

    def detectors(self, answer: Any, context: Context):
        yield from common_detectors((answer,), (context.expected,), context)
