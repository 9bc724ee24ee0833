"""Exact answer values as text a student would write, as LaTeX, and as decimals."""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import sympy

from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.core.values import Dimensions, Product

DECIMAL_DIGITS = 6


def plain(value: Any) -> str:
    """The value as a student would write it in answers.yaml."""
    if isinstance(value, (Dimensions, Product)):
        return str(value)
    if isinstance(value, frozenset):
        return ", ".join(sorted(value))
    if isinstance(value, str):
        return value
    if isinstance(value, sympy.MatrixBase):
        entries = value.tolist()
        return "[" + ", ".join("[" + ", ".join(plain(entry) for entry in row) + "]" for row in entries) + "]"
    if isinstance(value, tuple):
        return "[" + ", ".join(plain(entry) for entry in value) + "]"
    if isinstance(value, sympy.MatrixExpr):
        return _matrix_expression(value)
    return _printed(sympy.sstr, value)


def latex(value: Any) -> str:
    """The value as LaTeX, for reports and sheets."""
    if isinstance(value, (Dimensions, Product)):
        return value.latex()
    if isinstance(value, frozenset):
        return r",\ ".join(_text(option) for option in sorted(value))
    if isinstance(value, str):
        return _text(value)
    if isinstance(value, tuple):
        return r"\left(" + ", ".join(_printed(sympy.latex, entry) for entry in value) + r"\right)"
    if isinstance(value, sympy.MatrixBase):
        return _matrix_latex(value)
    return sympy.latex(value)


def _matrix_latex(matrix: sympy.MatrixBase) -> str:
    """sympy.latex(matrix), made from its entries' LaTeX, each printed once (see _printed)."""
    rows = [" & ".join(_printed(sympy.latex, entry) for entry in row) for row in matrix.tolist()]
    environment = "matrix" if matrix.cols <= 10 else "array"  # as SymPy chooses
    columns = "{" + "c" * matrix.cols + "}" if environment == "array" else ""
    return rf"\left[\begin{{{environment}}}{columns}" + "\\\\".join(rows) + rf"\end{{{environment}}}\right]"


# A class's matrices differ from student to student while their entries (0, 1, √2/2, the drawn
# numbers) repeat. Structurally equal SymPy values print alike, except Floats, whose precision
# (which equality ignores) shows in their digits: those are printed afresh.
@lru_cache(maxsize=16384)
def _printed_exactly(printer: Callable[[Any], str], entry: sympy.Basic) -> str:
    return printer(entry)


def _printed(printer: Callable[[Any], str], entry: Any) -> str:
    if isinstance(entry, sympy.Basic) and not entry.has(sympy.Float):
        return _printed_exactly(printer, entry)
    return printer(entry)


def decimal(value: Any) -> str | None:
    """Decimal form of a numeric value; None where decimals say nothing (text, shapes, symbols)."""
    if isinstance(value, tuple):
        entries = [decimal(entry) for entry in value]
        return None if None in entries else "[" + ", ".join(entries) + "]"  # type: ignore[arg-type]
    if isinstance(value, sympy.MatrixBase):
        rows = [decimal(tuple(value.row(i))) for i in range(value.rows)]
        return None if None in rows else "[" + ", ".join(rows) + "]"  # type: ignore[arg-type]
    if isinstance(value, sympy.Expr) and not isinstance(value, sympy.MatrixExpr) and not value.free_symbols:
        number = sympy.N(value, DECIMAL_DIGITS)
        if number.is_real:
            return _trim(str(number))
    return None


_LATEX_SPECIALS = {ch: "\\" + ch for ch in "_&%$#{}"} | {"\\": r"\textbackslash{}", "~": r"\textasciitilde{}",
                                                        "^": r"\textasciicircum{}"}


def _text(value: str) -> str:
    return r"\text{" + "".join(_LATEX_SPECIALS.get(ch, ch) for ch in value) + "}"


def _trim(text: str) -> str:
    if "." in text and "e" not in text:
        text = text.rstrip("0").rstrip(".")
    return text


def _matrix_expression(value: sympy.MatrixExpr) -> str:
    text = sympy.sstr(value)
    return text.replace(".T", "^T").replace("*", " ")


def describe(value: Any, settings: AnswerSettings | None = None) -> dict[str, Any]:
    """Text, LaTeX and decimal forms of one expected answer; an answer with options adds their texts."""
    forms = {"text": plain(value), "latex": latex(value), "decimal": decimal(value)}
    if settings is not None and settings.options and isinstance(value, frozenset):
        forms["options"] = {option_id: option.text for option_id in sorted(value)
                            if (option := settings.option(option_id)) is not None}
    return forms


def describe_solution(exercise: Exercise, expected: Any) -> dict[str, Any]:
    """describe() for every part of an exercise's expected answer, keyed by part name (None if single)."""
    return {name: describe(expected if name is None else expected[name], settings)
            for name, settings in exercise.answer_settings().items()}


def points(value: float) -> str:
    """A score as people write it: 2, 1.5, 0.67."""
    return f"{value:.2f}".rstrip("0").rstrip(".")
