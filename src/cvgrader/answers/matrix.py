"""A matrix, compared entry by entry; entries may be expressions in the exercise's symbols."""

from __future__ import annotations

from typing import Any

import sympy

from cvgrader.parsing import FormatFailure
from cvgrader.core.results import EntryVerdict, Shown
from cvgrader.core.model import AnswerSettings
from cvgrader.answers.base import GENERIC, AnswerType, Context, Match, ShapeError, answer_type, noted
from cvgrader.answers.hints import entries_feedback
from cvgrader.answers.numeric import (ANGLES_SETTING, MATRIX_SCHEMA, UNIT_SETTING, common_detectors, example_numbers, flat,
                      read_with_notes, same, scale_between)


def _rows(value: Any) -> list[tuple]:
    if isinstance(value, sympy.MatrixBase):
        return [tuple(value.row(i)) for i in range(value.rows)]
    return [tuple(row) for row in value]


@answer_type
class MatrixAnswer(AnswerType):
    name = "matrix"
    memoisable = True
    numeric = True
    example = "Write the matrix as a list of rows, e.g. [[1, 0, 0], [0, 1, 0], [0, 0, 1]]."
    hint = "a list of rows, e.g. [[1, 0], [0, 1]]"
    display = "entries"
    settings_schema = {"up_to_scale": {"type": "boolean", "description": "any nonzero multiple is right"},
                       **ANGLES_SETTING, **UNIT_SETTING}
    generic = ("given_back", "transposed", "sign_flip", "rounded_too_coarsely", "up_to_scale", "degrees_as_radians")

    def conform(self, value: Any, context: Context) -> Any:
        if isinstance(value, tuple) and value and all(isinstance(row, tuple) for row in value):
            if len({len(row) for row in value}) == 1:
                value = sympy.ImmutableMatrix([list(row) for row in value])
        if not isinstance(value, sympy.MatrixBase):
            raise ShapeError(f"expected a matrix (a list of rows), got {type(value).__name__}")
        return sympy.ImmutableMatrix(value)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return MATRIX_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        value, notes = read_with_notes(raw, context, "matrix", "a matrix", lambda: self.form_example(context))
        return value if isinstance(value, FormatFailure) else noted(
            sympy.ImmutableMatrix([list(row) for row in value]), notes)

    def form_example(self, context: Context) -> str:
        """How to write one of the key's shape, with numbers that are not the key."""
        rows, cols = sympy.ImmutableMatrix(context.expected).shape if context.expected is not None else (2, 2)
        numbers = example_numbers(context, rows * cols, up_to_scale=bool(context.settings.up_to_scale))
        listed = [numbers[i * cols : (i + 1) * cols] for i in range(rows)]
        by_rows = "[" + ", ".join("[" + ", ".join(map(str, row)) + "]" for row in listed) + "]"
        matlab = "[" + "; ".join(" ".join(map(str, row)) for row in listed) + "]"
        return f"Write the matrix as a list of rows, e.g. {by_rows}, or as {matlab}."

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        target = sympy.ImmutableMatrix(target)
        if answer.shape != target.shape:
            return Match(False)
        if context.settings.up_to_scale:
            return Match(scale_between(flat(answer), flat(target), context.tolerance) is not None)
        entries = tuple(EntryVerdict((i, j), same(answer[i, j], target[i, j], context.tolerance))
                        for i in range(target.rows) for j in range(target.cols))
        return Match(all(entry.correct for entry in entries), entries)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        expected = sympy.ImmutableMatrix(context.expected)
        if answer.shape != expected.shape:
            return (f"Your matrix is {answer.rows}x{answer.cols}; a {expected.rows}x{expected.cols} matrix "
                    "is expected.")
        return entries_feedback(match.entries, flat(answer), flat(expected), context.tolerance)

    def detectors(self, answer: Any, context: Context):
        expected = sympy.ImmutableMatrix(context.expected)
        if answer.shape == expected.T.shape and expected != expected.T:
            transposed = expected.T
            if all(same(answer[i, j], transposed[i, j], context.tolerance)
                   for i in range(answer.rows) for j in range(answer.cols)):
                yield GENERIC["transposed"].found()
        if answer.shape == expected.shape:
            yield from common_detectors(flat(answer), flat(expected), context)

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(sympy.ImmutableMatrix(value), _matrix_forms)


def _matrix_forms(value: sympy.ImmutableMatrix) -> tuple[str, str]:
    text = "[" + ", ".join("[" + ", ".join(sympy.sstr(x) for x in row) + "]" for row in _rows(value)) + "]"
    return text, sympy.latex(value)
