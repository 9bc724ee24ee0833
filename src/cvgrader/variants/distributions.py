"""Distributions a spec draws a student's numbers from: choices, (stepped) ranges, readable angles,
vectors, matrices and formatted text."""

from __future__ import annotations

import functools
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import sympy

from .stream import Stream, VariantError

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
        fields = {name: draw_value(value, stream) for name, value in distribution["with"].items()}
        return distribution["format"].format(**fields)
    raise VariantError(f"unknown distribution {dict(distribution)}")


@functools.lru_cache(maxsize=1024)
def _grid(bounds: tuple[str, str], step_text: str, exclude: tuple[str, ...]) -> tuple[Fraction, Fraction, int, frozenset]:
    """A range's first value, step, number of values and excluded values, read once per spelling."""
    low, high = (Fraction(bound) for bound in bounds)
    step = Fraction(step_text)
    if step <= 0 or high < low:
        raise VariantError(f"the range {list(bounds)} with step {step_text} has no values")
    count = int((high - low) / step) + 1
    excluded = frozenset(Fraction(value) for value in exclude)
    if count <= len(excluded) and all(low + i * step in excluded for i in range(count)):
        raise VariantError(f"the range {list(bounds)} has no values once {list(exclude)} are excluded")
    return low, step, count, excluded
