"""An expression in the exercise's symbols, equivalent by expansion or at random points."""

from __future__ import annotations

from typing import Any

from .base import AnswerType, Context, Match, answer_type
from .numeric import common_detectors, read_shaped, same


@answer_type
class ExpressionAnswer(AnswerType):
    name = "expression"
    example = "Write one expression, e.g. L*pi/4*(d/f)^2*cos(alpha)^4."

    def read(self, raw: Any, context: Context) -> Any:
        return read_shaped(raw, context, "scalar", "one expression", self.example)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(same(answer, target, context.tolerance))

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        missing = sorted(str(symbol) for symbol in context.expected.free_symbols - answer.free_symbols)
        if missing:
            return f"Your expression does not depend on {', '.join(missing)}, but the right one does."
        return "Your expression is not equivalent to the expected one: they differ at some values of the symbols."

    def detectors(self, answer: Any, context: Context):
        yield from common_detectors((answer,), (context.expected,), context)
