"""Answer types: each reads what a student wrote, compares it, and names the mistake it shows."""

from cvgrader.answers import choice, dimensions, expression, homogeneous, matrix, number, text, transform_product, vector  # noqa: F401
from cvgrader.answers import equations  # noqa: F401
from cvgrader.answers.base import ANSWER_TYPES, AnswerType, Context

__all__ = ["ANSWER_TYPES", "AnswerType", "Context"]
