"""Image formation: pinhole projection, projection by a 3x4 matrix, and the shape of M = K[I|0]."""

from __future__ import annotations

import sympy

from cvgrader.core.values import Dimensions
from cvgrader.engine.kinds.base import Param, Params, ParamType, column, dehomogenise, kind


def _depth_not_zero(params: Params) -> list[tuple[str, str]]:
    if params["P"][2] == 0:
        return [("P", "the point lies in the plane of the centre of projection (Z = 0) and has no image")]
    return []


@kind(
    params=(
        Param("f", ParamType.NUMBER, "focal length"),
        Param("P", ParamType.VECTOR, "the point (X, Y, Z) in camera coordinates", length=3),
        Param("plane", ParamType.WORD, "where the image plane is: in front of or behind the centre of projection",
              default="front", choices=("front", "behind")),
    ),
    answer="vector",
    check=_depth_not_zero,
    namespace=lambda params: {"f": params["f"], "X": params["P"][0], "Y": params["P"][1], "Z": params["P"][2]},
)
def pinhole_projection(params: Params) -> tuple[sympy.Expr, ...]:
    """Pinhole projection (x, y) = ±f (X/Z, Y/Z); the plane behind the centre of projection flips the image."""
    f, (X, Y, Z) = params["f"], params["P"]
    sign = 1 if params["plane"] == "front" else -1
    return (sympy.cancel(sign * f * X / Z), sympy.cancel(sign * f * Y / Z))


def _point_in_front(params: Params) -> list[tuple[str, str]]:
    M, P = params["M"], params["P"]
    # Only w matters here, and this runs for every student's draw: one row, not the whole product.
    w = sum((M[M.rows - 1, j] * P[j] for j in range(len(P))), M[M.rows - 1, M.cols - 1])
    if w == 0:
        return [("P", "M maps this point to a point at infinity (w = 0), which has no 2D coordinates")]
    return []


@kind(
    params=(
        Param("M", ParamType.MATRIX, "the 3x4 projection matrix", shape=(3, 4)),
        Param("P", ParamType.VECTOR, "the 3D point", length=3),
    ),
    answer="vector",
    check=_point_in_front,
)
def matrix_projection(params: Params) -> tuple[sympy.Expr, ...]:
    """Project a 3D point with a 3x4 matrix: p = M (X, Y, Z, 1), then divide by the last coordinate."""
    return dehomogenise(params["M"] * column((*params["P"], sympy.Integer(1))))


@kind(
    params=(Param("space", ParamType.NUMBER, "dimension of the world space being projected", default=3),),
    answer={"M": "dimensions", "K": "dimensions", "I": "dimensions", "0": "dimensions"},
    check=lambda params: [] if params["space"] in (2, 3) else [("space", "expected 2 or 3")],
    symbolic=False,
)
def projection_dimensions(params: Params) -> dict[str, Dimensions]:
    """The shapes in M = K[I|0]: an n-D homogeneous point (n+1 entries) maps to an image point with n entries."""
    n = int(params["space"])
    return {"M": Dimensions(n, n + 1), "K": Dimensions(n, n), "I": Dimensions(n, n), "0": Dimensions(n, 1)}
