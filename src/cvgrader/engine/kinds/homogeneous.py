"""Homogeneous coordinates: cartesian to homogeneous and back, equivalent points, points at infinity."""

from __future__ import annotations

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, dehomogenise, kind


@kind(
    params=(
        Param("point", ParamType.VECTOR, "the cartesian point"),
        Param("scale", ParamType.NUMBER, "the factor the key uses for 'another' representative", default=2),
    ),
    answer={"homogeneous": "homogeneous", "another": "homogeneous"},
    check=lambda params: [] if params["scale"] not in (0, 1) else [("scale", "expected a factor other than 0 and 1")],
)
def to_homogeneous(params: Params) -> dict[str, tuple[sympy.Expr, ...]]:
    """Append w = 1; any nonzero multiple of that is another homogeneous form of the same point."""
    point = (*params["point"], sympy.Integer(1))
    return {"homogeneous": point, "another": tuple(params["scale"] * entry for entry in point)}


@kind(
    params=(Param("point", ParamType.VECTOR, "the homogeneous point (..., w)"),),
    answer="vector",
    check=lambda params: [] if params["point"][-1] != 0 else [("point", "w = 0: a point at infinity has no cartesian form")],
)
def from_homogeneous(params: Params) -> tuple[sympy.Expr, ...]:
    """Divide by w and drop it: (x, y, w) -> (x/w, y/w)."""
    return dehomogenise(params["point"])


@kind(
    params=(Param("point", ParamType.VECTOR, "a homogeneous point whose last coordinate is 0"),),
    answer={"meaning": "choice", "direction": "direction"},
    check=lambda params: [] if params["point"][-1] == 0 else [("point", "expected a point at infinity (last coordinate 0)")],
    choice_ids={"meaning": ("point_at_infinity", "finite_point")},
)
def point_at_infinity(params: Params) -> dict[str, object]:
    """(x, y, 0) is the point at infinity in the direction (x, y): where parallel lines of that direction meet."""
    return {"meaning": frozenset({"point_at_infinity"}), "direction": tuple(params["point"][:-1])}
