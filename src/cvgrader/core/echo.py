"""A student's answer echoed as they typed it, and whether the reading is worth showing beside it.

cvgrader reads 0.154 exactly, as 77/500; shown back that way a student does not recognise their
own entry. What was typed is shown; the reading only where its form differs from the typing (an
expression worked out, a MATLAB matrix laid out), not where it is the same numbers in other digits.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

_MAX_DEPTH = 4  # a matrix of entries is two levels: anything deeper is shown as text

# A number as a student types one: a sign (ASCII or Unicode minus), digits, a decimal point, an
# exponent. Such an entry reads as itself; nothing about its reading is news to the student.
_PLAIN_NUMBER = re.compile(r"\s*[-+−]?\s*(\d+(\.\d*)?|\.\d+)([eE][-+−]?\d+)?\s*")


def written(raw: Any, *, depth: int = 0) -> str:
    """The raw answer as text the way it was typed: 0.154 stays 0.154, a list is [a, b]."""
    if isinstance(raw, bool):
        return "true" if raw else "false"
    if isinstance(raw, float):
        return repr(raw)  # the shortest text that reads back as this float: what YAML was given
    if isinstance(raw, (list, tuple)) and depth < _MAX_DEPTH:
        return "[" + ", ".join(written(entry, depth=depth + 1) for entry in raw) + "]"
    if isinstance(raw, Mapping) and depth < _MAX_DEPTH:
        return "{" + ", ".join(f"{key}: {written(value, depth=depth + 1)}" for key, value in raw.items()) + "}"
    return str(raw)


def plain_numbers(raw: Any, *, depth: int = 0) -> bool:
    """Whether the raw answer is only numbers as typed (a number, or lists of them): its reading
    then says nothing the student did not write."""
    if isinstance(raw, bool):
        return False
    if isinstance(raw, (int, float)):
        return True
    if isinstance(raw, str):
        return _PLAIN_NUMBER.fullmatch(raw) is not None
    if isinstance(raw, (list, tuple)) and raw and depth < _MAX_DEPTH:
        return all(plain_numbers(entry, depth=depth + 1) for entry in raw)
    return False


def entry_texts(raw: Any) -> tuple[tuple[str, ...], ...] | None:
    """A list (or list of rows) answer's entries as typed, one tuple per row (a vector is one row), or None."""
    if not isinstance(raw, (list, tuple)) or not raw:
        return None
    if all(isinstance(row, (list, tuple)) for row in raw):
        if any(isinstance(entry, (list, tuple, Mapping)) for row in raw for entry in row):
            return None
        return tuple(tuple(written(entry) for entry in row) for row in raw)
    if any(isinstance(entry, (list, tuple, Mapping)) for entry in raw):
        return None
    return (tuple(written(entry) for entry in raw),)


__all__ = ["entry_texts", "plain_numbers", "written"]
