"""Matrix dimensions written as rows x columns: 3x4, 3×4, 3 by 4."""

from __future__ import annotations

import re
from typing import Any

from cvgrader.core.model import AnswerSettings
from cvgrader.parsing import FormatFailure, describe_raw
from cvgrader.core.values import Dimensions
from cvgrader.answers.base import AnswerType, Context, Diagnosis, Match, ShapeError, answer_type

_DIMENSIONS = re.compile(r"^\s*\(?\s*(\d{1,4})\s*(?:x|X|×|\*|by|,)\s*(\d{1,4})\s*\)?\s*$")


@answer_type
class DimensionsAnswer(AnswerType):
    name = "dimensions"
    memoisable = True
    example = "Write rows x columns, e.g. 2x5."  # not 3x4, the projection matrix's own: an example is never a key
    hint = "rows x columns, e.g. 2x5"
    generic = ("transposed",)

    def conform(self, value: Any, context: Context) -> Any:
        if not isinstance(value, Dimensions):
            raise ShapeError(f"expected dimensions such as 3x4, got {type(value).__name__}")
        return value

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return {"anyOf": [{"type": "string", "maxLength": 40},
                          {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 1000},
                           "minItems": 2, "maxItems": 2}]}

    def read(self, raw: Any, context: Context) -> Any:
        if isinstance(raw, list) and len(raw) == 2 and all(isinstance(n, int) and not isinstance(n, bool) for n in raw):
            rows, cols = raw
        elif isinstance(raw, str) and len(raw) <= 40 and (match := _DIMENSIONS.match(raw)):
            rows, cols = int(match.group(1)), int(match.group(2))
        else:
            return FormatFailure("You did not write dimensions as rows x columns.", describe_raw(raw), None, self.example)
        if not (0 < rows <= 1000 and 0 < cols <= 1000):
            return FormatFailure("Dimensions are whole numbers from 1 to 1000.", describe_raw(raw), None, self.example)
        return Dimensions(rows, cols)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(answer == target)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        return f"A {answer} matrix is not right here; count the rows, then the columns."

    def detectors(self, answer: Any, context: Context):
        expected = context.expected
        if answer == Dimensions(expected.cols, expected.rows) and expected.rows != expected.cols:
            # Named like the matrix detector, with feedback and credit that fit a shape.
            yield Diagnosis("transposed", "You wrote columns x rows. Dimensions are written rows x columns.", 0.0)
