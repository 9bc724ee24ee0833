"""Colour: CIE 1931 RGB to XYZ, whose Y is the luminance."""

from __future__ import annotations

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, column, kind

# CIE 1931 RGB -> XYZ, in the form without the 1/0.17697 prefactor, so that equal-energy white
# (1, 1, 1) maps to (1, 1, 1); each row of Y sums to 1. Exact decimals, kept exact.
CIE_RGB_TO_XYZ = sympy.ImmutableMatrix([
    [sympy.Rational("0.49"), sympy.Rational("0.31"), sympy.Rational("0.20")],
    [sympy.Rational("0.17697"), sympy.Rational("0.81240"), sympy.Rational("0.01063")],
    [sympy.Rational(0), sympy.Rational("0.01"), sympy.Rational("0.99")],
])


@kind(
    params=(Param("rgb", ParamType.VECTOR, "a CIE RGB colour (r, g, b)", length=3),),
    answer={"XYZ": "vector", "Y": "number"},
)
def cie_rgb_to_xyz(params: Params) -> dict[str, object]:
    """XYZ = C · RGB; Y, the luminance, weighs green most because the eye is most sensitive to it."""
    xyz = CIE_RGB_TO_XYZ * column(params["rgb"])
    return {"XYZ": tuple(xyz), "Y": xyz[1]}
