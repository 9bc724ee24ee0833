"""Distributions a spec draws a student's numbers from: choices, (stepped) ranges, readable angles,
vectors, matrices and formatted text."""

from __future__ import annotations

import functools
import re
import string
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import sympy

from cvgrader.engine.variants.stream import Stream, VariantError

READABLE_ANGLES = (30, 45, 60, 120, 135, 150)  # exact sines and cosines a student can write by hand


def draw_value(distribution: Any, stream: Stream) -> Any:
    """One raw value (as a spec would write it) from a distribution."""
    if isinstance(distribution, list):
        return [draw_value(entry, stream) for entry in distribution]  # a row of a drawn matrix
    if not isinstance(distribution, Mapping):
        return distribution  # a literal entry, e.g. the zeros of a drawn scaling matrix
    if "choices" in distribution:
        choices = distribution["choices"]
        return choices[stream.below(len(choices))]
    if "family" in distribution:
        return READABLE_ANGLES[stream.below(len(READABLE_ANGLES))]
    if "range" in distribution:
        low, step, count, excluded = _grid(tuple(map(str, distribution["range"])), str(distribution.get("step", 1)),
                                           tuple(map(str, distribution.get("exclude", []))))
        for _ in range(64 * count):  # excluded values are redrawn; the grid is checked to keep some
            value = low + stream.below(count) * step
            if value not in excluded:
                return int(value) if value.denominator == 1 else sympy.Rational(value.numerator, value.denominator)
        raise VariantError(f"the range {distribution['range']} has no values")
    if "entries" in distribution:
        return [draw_value(entry, stream) for entry in distribution["entries"]]
    if "each" in distribution:
        return [draw_value(distribution["each"], stream) for _ in range(int(distribution["length"]))]
    if "rows" in distribution:
        return [draw_value(row, stream) for row in distribution["rows"]]
    if "format" in distribution:
        fields = {name: draw_value(value, stream) for name, value in distribution.get("with", {}).items()}
        return "".join(literal + (str(fields[name]) if name is not None else "")
                       for literal, name in format_pieces(distribution["format"], set(fields)))
    raise VariantError(f"unknown distribution {dict(distribution)}")


MAX_RANGE_VALUES = 100_000  # more values than any class needs, and few enough to draw from exactly
MAX_NUMBER_DIGITS = 30
MAX_FORMAT_LENGTH = 200


_NUMBER = re.compile(r"^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d{1,2})?$|^[+-]?\d+/\d+$")


def _fraction(text: str) -> Fraction:
    """An exact number as a range writes it (3, -2.5, 1e-3, "1/10"); raises VariantError for anything else.

    Checked by its spelling before any arithmetic: Fraction("1e999999999") would build a billion-digit integer.
    """
    text = text.strip()
    if not _NUMBER.match(text) or sum(ch.isdigit() for ch in text) > MAX_NUMBER_DIGITS:
        raise VariantError(f"{text[:40]!r} is not a number such as 3, -2.5 or 1/10 (at most {MAX_NUMBER_DIGITS} digits)")
    try:
        value = Fraction(text)
    except ZeroDivisionError:
        raise VariantError(f"{text!r} divides by zero") from None
    if abs(value.numerator) >= 10**MAX_NUMBER_DIGITS or value.denominator >= 10**MAX_NUMBER_DIGITS:
        raise VariantError(f"{text!r} is too large or too precise for a drawn number")
    return value


@functools.lru_cache(maxsize=1024)
def _grid(bounds: tuple[str, str], step_text: str, exclude: tuple[str, ...]) -> tuple[Fraction, Fraction, int, frozenset]:
    """A range's first value, step, number of values and excluded values, read once per spelling.

    Raises VariantError for a range that is empty, unreadable, or has more than MAX_RANGE_VALUES values.
    """
    low, high = (_fraction(bound) for bound in bounds)
    step = _fraction(step_text)
    if step <= 0 or high < low:
        raise VariantError(f"the range {list(bounds)} with step {step_text} has no values")
    count = int((high - low) / step) + 1
    if count > MAX_RANGE_VALUES:
        raise VariantError(f"the range {list(bounds)} with step {step_text} has {count:,} values; at most "
                           f"{MAX_RANGE_VALUES:,} are drawn from: use a coarser step or a narrower range")
    excluded = frozenset(_fraction(value) for value in exclude)
    if count <= len(excluded) and all(low + i * step in excluded for i in range(count)):
        raise VariantError(f"the range {list(bounds)} has no values once {list(exclude)} are excluded")
    return low, step, count, excluded


def format_pieces(template: str, names: set[str]) -> list[tuple[str, str | None]]:
    """A format such as "R({a}) T({x}, {y})" as (literal text, field name) pieces.

    Only plain fields naming a drawn value are allowed: no attribute access ({a.real}), no index,
    no conversion and no format spec (a width of 900000000 is a way to fill memory). Raises
    VariantError naming what is wrong.
    """
    if len(template) > MAX_FORMAT_LENGTH:
        raise VariantError(f"the format is {len(template)} characters long; at most {MAX_FORMAT_LENGTH} are allowed")
    try:
        parsed = list(string.Formatter().parse(template))
    except ValueError as error:
        raise VariantError(f"cannot read the format {template!r}: {error}") from None
    pieces = []
    for literal, field, spec, conversion in parsed:
        if field is None:
            pieces.append((literal, None))
            continue
        if not field.isidentifier():
            raise VariantError(f"the format field {{{field}}} must be a plain name such as {{a}}")
        if spec or conversion:
            raise VariantError(f"the format field {{{field}}} may not have a format spec or conversion; write {{{field}}}")
        if field not in names:
            raise VariantError(f"the format field {{{field}}} names no value under `with` "
                               f"({', '.join(sorted(names)) or 'none'})")
        pieces.append((literal, field))
    return pieces


def check_distribution(distribution: Any) -> list[str]:
    """Every problem of a distribution as written in a spec, found without drawing from it."""
    problems: list[str] = []
    if isinstance(distribution, list):
        for entry in distribution:
            problems += check_distribution(entry)
        return problems
    if not isinstance(distribution, Mapping):
        return problems
    try:
        if "range" in distribution:
            _grid(tuple(map(str, distribution["range"])), str(distribution.get("step", 1)),
                  tuple(map(str, distribution.get("exclude", []))))
        if "format" in distribution:
            format_pieces(distribution["format"], set(distribution.get("with", {})))
    except VariantError as error:
        problems.append(str(error))
    for key in ("entries", "rows"):
        for entry in distribution.get(key, []):
            problems += check_distribution(entry)
    for key in ("each",):
        if key in distribution:
            problems += check_distribution(distribution[key])
    for entry in distribution.get("with", {}).values():
        problems += check_distribution(entry)
    return problems


def drawn_shape(distribution: Any) -> tuple[int, ...] | None:
    """The length of a drawn vector (n,) or the shape of a drawn matrix (rows, cols); None for a
    number, a word or a distribution whose shape is only known by drawing (choices of lists)."""
    if isinstance(distribution, list):
        return (len(distribution),)
    if not isinstance(distribution, Mapping):
        return None
    if "entries" in distribution:
        return (len(distribution["entries"]),)
    if "each" in distribution:
        return (int(distribution.get("length", 0)),)
    if "rows" in distribution:
        widths = {drawn_shape(row) for row in distribution["rows"]}
        if len(widths) == 1 and (width := widths.pop()) is not None:
            return (len(distribution["rows"]), width[0])
        return (len(distribution["rows"]), -1)  # rows of different widths
    return None
