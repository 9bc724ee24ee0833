"""The elementary 2D transforms of the course as exact 3x3 homogeneous matrices: T, R (degrees) and S."""

from __future__ import annotations

from collections.abc import Callable

import sympy


def degrees(angle: sympy.Expr) -> sympy.Expr:
    """An angle in degrees as an exact angle in radians (45 -> pi/4)."""
    return angle * sympy.pi / 180


def translation(tx: sympy.Expr, ty: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 3x3 homogeneous translation by (tx, ty)."""
    return sympy.ImmutableMatrix([[1, 0, tx], [0, 1, ty], [0, 0, 1]])


def scaling(sx: sympy.Expr, sy: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 3x3 homogeneous scaling by (sx, sy) about the origin."""
    return sympy.ImmutableMatrix([[sx, 0, 0], [0, sy, 0], [0, 0, 1]])


def rotation(angle_degrees: sympy.Expr) -> sympy.ImmutableMatrix:
    """Counter-clockwise rotation about the origin; the course states angles in degrees."""
    c, s = sympy.cos(degrees(angle_degrees)), sympy.sin(degrees(angle_degrees))
    return sympy.ImmutableMatrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


# The elementary transforms a student (or a spec) may write in a product, by the course's letters.
ELEMENTARY: dict[str, Callable[..., sympy.ImmutableMatrix]] = {"T": translation, "R": rotation, "S": scaling}
ELEMENTARY_ARITY = {"T": 2, "R": 1, "S": 2}
