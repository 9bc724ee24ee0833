"""How an answer's angles are read: the unit of a bare number under sin, cos and tan, and the unit the answer is in."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import sympy


class AngleUnit(Enum):
    DEGREES = "degrees"
    RADIANS = "radians"


@dataclass(frozen=True, slots=True)
class AngleReading:
    """The units an answer's angles are read in.

    trig: the unit of a bare number (an integer, decimal or fraction, or arithmetic on them: no π,
        root, name or unit) under sin, cos or tan; `cos 45` is cos 45° where this is degrees.
    answer: the unit the answer's own angles are in: what `45°`, `0.8 rad` and asin(x) become. A
        part that asks for an angle in degrees reads `-157.38°` as -157.38.
    """

    trig: AngleUnit = AngleUnit.RADIANS
    answer: AngleUnit = AngleUnit.RADIANS


RADIANS_READING = AngleReading()
"""How answers have always been read: trigonometry in radians, 45° as π/4."""

_PER_DEGREE = {AngleUnit.DEGREES: sympy.Integer(1), AngleUnit.RADIANS: sympy.pi / 180}


def convert(angle: sympy.Expr, unit: AngleUnit, to: AngleUnit) -> sympy.Expr:
    """The angle, given in `unit`, in the unit `to` (45 degrees to radians is pi/4)."""
    return angle if unit is to else angle * _PER_DEGREE[to] / _PER_DEGREE[unit]
