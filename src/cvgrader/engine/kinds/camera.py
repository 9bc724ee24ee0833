"""The general camera model: world to camera, the camera's rotation, camera to image, and K*[R*|T*]."""

from __future__ import annotations

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, kind

# 3b is written in symbols the course uses: R and T are the camera's rotation and position in the
# world, P a world point; only their shapes matter for grading.
R = sympy.MatrixSymbol("R", 3, 3)
T = sympy.MatrixSymbol("T", 3, 1)
P = sympy.MatrixSymbol("P", 3, 1)


@kind(params=(), answer="transform_product")
def world_to_camera(params: Params) -> sympy.MatrixExpr:
    """P' = Rᵀ(P − T): move the camera centre to the origin, then undo the camera's rotation."""
    return R.T * (P - T)


_AXIS = "the camera's {} axis as a unit vector in world coordinates"


@kind(
    params=tuple(Param(f"{axis}_axis", ParamType.VECTOR, _AXIS.format(axis), length=3) for axis in "xyz"),
    answer="matrix",
)
def camera_rotation(params: Params) -> sympy.ImmutableMatrix:
    """The camera's rotation has its axes x̂, ŷ, ẑ (in world coordinates) as columns; Rᵀ has them as rows."""
    columns = [params[f"{axis}_axis"] for axis in "xyz"]
    return sympy.ImmutableMatrix(3, 3, lambda row, col: columns[col][row])


@kind(
    params=(
        Param("k_u", ParamType.NUMBER, "pixels per mm along x"),
        Param("k_v", ParamType.NUMBER, "pixels per mm along y"),
        Param("u0", ParamType.NUMBER, "the optical centre's column, in pixels"),
        Param("v0", ParamType.NUMBER, "the optical centre's row, in pixels"),
    ),
    answer="matrix",
    homogeneous=frozenset({None}),
)
def camera_to_image(params: Params) -> sympy.ImmutableMatrix:
    """Scale mm to pixels, then shift the origin to the optical centre: [[k_u, 0, u0], [0, k_v, v0], [0, 0, 1]]."""
    return sympy.ImmutableMatrix([[params["k_u"], 0, params["u0"]], [0, params["k_v"], params["v0"]], [0, 0, 1]])


@kind(
    params=(),
    answer={"intrinsic": "choice", "extrinsic": "choice"},
    choice_ids={"intrinsic": ("K", "R", "T"), "extrinsic": ("K", "R", "T")},
)
def intrinsic_extrinsic_split(params: Params) -> dict[str, frozenset[str]]:
    """In M = K*[R*|T*], K* holds the intrinsic parameters and R*, T* the extrinsic pose."""
    return {"intrinsic": frozenset({"K"}), "extrinsic": frozenset({"R", "T"})}
