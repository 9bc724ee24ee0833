"""Photometric image formation: the radiometry equation between scene radiance and image irradiance."""

from __future__ import annotations

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, kind


@kind(
    params=(
        Param("L", ParamType.NUMBER, "scene radiance"),
        Param("d", ParamType.NUMBER, "lens diameter"),
        Param("f", ParamType.NUMBER, "focal length"),
        Param("alpha", ParamType.NUMBER, "angle between the optical axis and the ray to the point, in radians"),
    ),
    answer="expression",
)
def radiometry(params: Params) -> sympy.Expr:
    """E = L · (π/4) · (d/f)² · cos⁴α."""
    L, d, f, alpha = (params[name] for name in ("L", "d", "f", "alpha"))
    return L * sympy.pi / 4 * (d / f) ** 2 * sympy.cos(alpha) ** 4
