"""An expression in the exercise's symbols, equivalent by evaluation at random points or expansion."""

from __future__ import annotations

from typing import Any

from cvgrader.answers.base import Context, Match, answer_type
from cvgrader.answers.hints import expression_relation
from cvgrader.answers.number import NumberAnswer, shows_key


@answer_type
class ExpressionAnswer(NumberAnswer):
    """Read and compared like a number (a scalar); what differs is what a wrong one is told."""

    name = "expression"
    memoisable = True
    numeric = False  # a formula in symbols, not numbers to fingerprint
    example = "Write one expression, e.g. L*pi/4*(d/f)^2*cos(alpha)^4."
    hint = "an expression, e.g. L*pi/4"
    wanted = "one expression"

    def form_example(self, context: Context) -> str:
        """How to write one, in the exercise's own symbols, with a value that is not the key."""
        names = sorted({name for name in context.exercise.symbols if name.isascii() and name.isidentifier()})
        if not names:
            return super().form_example(context)
        x = names[0]
        for example in (f"2*{x}^2/3 + sqrt({x})", f"pi*{x}/4 - 1", f"3*cos({x})^2"):
            if not shows_key(example, context):
                return f"Write one expression, e.g. {example}."
        return f"Write one expression, e.g. {x}^3 - 5."

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        missing = sorted(str(symbol) for symbol in context.expected.free_symbols - answer.free_symbols)
        if missing:
            return f"Your expression does not depend on {', '.join(missing)}, but the right one does."
        how = expression_relation(answer, context.expected)
        return "Your expression is not equivalent to the expected one. " + (
            how or "They differ at some values of the symbols: try a value, e.g. every symbol 1, in both.")
