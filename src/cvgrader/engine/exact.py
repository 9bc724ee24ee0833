"""Exact values from what an instructor writes in a spec: numbers, expressions, vectors, products."""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from cvgrader.core.errors import CvgraderError
from cvgrader.parsing import FormatFailure, parse_expression, parse_product
from cvgrader.core.values import Product


class ValueProblem(CvgraderError, ValueError):
    """A spec value that cannot be read; the message says what was expected."""


def scalar(raw: object, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
    """The exact value of a number or expression a spec writes. Raises ValueProblem saying what was expected."""
    if isinstance(raw, bool) or raw is None:
        raise ValueProblem(f"expected a number, got {describe(raw)}")
    if isinstance(raw, sympy.Rational):
        return raw  # drawn by a variant, already exact
    if isinstance(raw, int):
        return sympy.Integer(raw)
    if isinstance(raw, float):
        if raw != raw or raw in (float("inf"), float("-inf")):
            raise ValueProblem(f"expected a finite number, got {raw}")
        # repr gives the shortest decimal that reads back as this float: 0.1 -> 1/10 exactly.
        return sympy.Rational(repr(raw))
    if isinstance(raw, str):
        parsed = parse_expression(raw, symbols=symbols)
        if isinstance(parsed, FormatFailure):
            raise ValueProblem(f"cannot read {raw!r}: {parsed.message}")
        return parsed
    raise ValueProblem(f"expected a number, got {describe(raw)}")


def vector(raw: object, symbols: Mapping[str, sympy.Symbol]) -> tuple[sympy.Expr, ...]:
    """A spec's list of numbers as a tuple of exact values. Raises ValueProblem naming the bad entry."""
    if not isinstance(raw, list) or not raw:
        raise ValueProblem(f"expected a list of numbers, got {describe(raw)}")
    return tuple(_entry(item, index, symbols) for index, item in enumerate(raw))


def matrix(raw: object, symbols: Mapping[str, sympy.Symbol]) -> sympy.ImmutableMatrix:
    """A spec's list of rows as an exact ImmutableMatrix. Raises ValueProblem for ragged or unreadable rows."""
    if not isinstance(raw, list) or not raw or not all(isinstance(row, list) for row in raw):
        raise ValueProblem(f"expected a list of rows, got {describe(raw)}")
    widths = {len(row) for row in raw}
    if len(widths) != 1:
        raise ValueProblem(f"rows have different lengths: {', '.join(str(len(row)) for row in raw)}")
    return sympy.ImmutableMatrix([vector(row, symbols) for row in raw])


def _entry(item: object, index: int, symbols: Mapping[str, sympy.Symbol]) -> sympy.Expr:
    try:
        return scalar(item, symbols)
    except ValueProblem as problem:
        raise ValueProblem(f"entry {index + 1}: {problem}") from None


def product(text: object, arity: Mapping[str, int], symbols: Mapping[str, sympy.Symbol]) -> Product:
    """A product of transforms such as "R(45) T(1, 2)", read by the students' own grammar (degrees for R)."""
    if not isinstance(text, str):
        raise ValueProblem(f"expected a product of transforms such as R(45) T(1, 2), got {describe(text)}")
    parsed = parse_product(text, arity=arity, symbols=symbols)
    if isinstance(parsed, FormatFailure):
        raise ValueProblem(f"cannot read the product {text!r}: {parsed.message}")
    return parsed


def describe(raw: object) -> str:
    """A value as an error message names it: nothing, true, a mapping, a list, or its repr."""
    if raw is None:
        return "nothing"
    if isinstance(raw, bool):
        return "true" if raw else "false"
    if isinstance(raw, dict):
        return "a mapping"
    if isinstance(raw, list):
        return "a list"
    return repr(raw)
