"""From a camera matrix to the camera: its intrinsic and extrinsic parameters step by step, its
centre (the null space, where back-projected rays meet) and its orientation (the plane ch4 = 0)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, kind
from cvgrader.engine.kinds.calibration import calibrate, check_correspondences

# The lecture's form (Trucco & Verri): camera coordinates P_c = R P_w + T, image coordinates
# x_im = -x / s_x + o_x, y_im = -y / s_y + o_y, with f_x = f / s_x, f_y = f / s_y, so
# M = [[-f_x r1 + o_x r3, -f_x T_x + o_x T_z], [-f_y r2 + o_y r3, -f_y T_y + o_y T_z], [r3, T_z]].

STEPS = ("scale", "sigma", "T_z", "r3", "o_x", "o_y", "f_x", "f_y", "r1", "r2", "T_x", "T_y")


def _s(value: sympy.Expr) -> sympy.Expr:
    """Simplified exact values (radsimp puts 1/sqrt(2) as sqrt(2)/2); decimals from noisy data stay decimals."""
    if value.is_Number:
        return value
    if value.has(sympy.Float):
        return value.evalf()
    return sympy.radsimp(value)  # exact camera matrices give rationals and square roots: no simplify() needed


def _dot(u: sympy.MatrixBase, v: sympy.MatrixBase) -> sympy.Expr:
    return sum((a * b for a, b in zip(u, v)), sympy.Integer(0))


def decompose(M: sympy.MatrixBase, origin: str = "front", given: Mapping[str, Any] | None = None) -> dict[str, object]:
    """Every step of the decomposition, as the lecture takes them, plus R, T and the centre (the null space of M).

    `given` puts a student's own values of earlier steps (scale, sigma, o_x, o_y, f_x, f_y) in place
    of the computed ones, so each later step is what a student who carried them on would get.
    """
    given = given or {}
    M = sympy.Matrix(M)
    scale = given.get("scale", _s(sympy.sqrt(_dot(M[2, :3], M[2, :3]))))
    N = M / scale
    m34 = N[2, 3]
    sign_m34 = 1 if m34 > 0 else -1
    sigma = given.get("sigma", sympy.Integer(sign_m34 if origin == "front" else -sign_m34))
    q1, q2, q3 = N[0, :3], N[1, :3], N[2, :3]
    o_x, o_y = given.get("o_x", _s(_dot(q1, q3))), given.get("o_y", _s(_dot(q2, q3)))
    f_x = given.get("f_x", _s(sympy.sqrt(_dot(q1, q1) - o_x**2)))
    f_y = given.get("f_y", _s(sympy.sqrt(_dot(q2, q2) - o_y**2)))
    r1 = tuple(_s(sigma * (o_x * q3[i] - q1[i]) / f_x) for i in range(3))
    r2 = tuple(_s(sigma * (o_y * q3[i] - q2[i]) / f_y) for i in range(3))
    r3 = tuple(_s(sigma * q3[i]) for i in range(3))
    T = (_s(sigma * (o_x * m34 - N[0, 3]) / f_x), _s(sigma * (o_y * m34 - N[1, 3]) / f_y), _s(sigma * m34))
    R = sympy.ImmutableMatrix([r1, r2, r3])
    # The lecture's centre is where M (X, Y, Z, 1) = 0. It is -RᵀT only while R is exactly orthonormal,
    # which a matrix calibrated from noisy data never gives.
    centre = tuple(_s(entry) for entry in M[:, :3].LUsolve(-M[:, 3]))
    return {"scale": scale, "sigma": sigma, "T_z": T[2], "r3": r3, "o_x": o_x, "o_y": o_y, "f_x": f_x, "f_y": f_y,
            "r1": r1, "r2": r2, "T_x": T[0], "T_y": T[1], "R": R, "T": T, "centre": centre}


def _decomposable(M: sympy.MatrixBase) -> list[tuple[str, str]]:
    q3 = M[2, :3]
    if all(entry == 0 for entry in q3):
        return [("M", "the third row starts (0, 0, 0): |q3| = 0 and the matrix is no camera")]
    if M[2, 3] == 0:
        return [("M", "m34 = 0: the world origin lies in the camera's focal plane and the sign σ is undetermined")]
    if M[:, :3].det() == 0:
        return [("M", "the first three columns are singular: the centre is at infinity, so this is no camera "
                      "of the lecture's form")]
    N = M / sympy.sqrt(_dot(q3, q3))
    for row, name in ((0, "f_x"), (1, "f_y")):
        o = _dot(N[row, :3], N[2, :3])
        if sympy.simplify(_dot(N[row, :3], N[row, :3]) - o**2) <= 0:
            return [("M", f"q{row + 1}·q{row + 1} − o² is not positive, so {name} has no real value")]
    return []


_ORIGIN = Param("origin", ParamType.WORD, "whether the world origin is in front of the camera (T_z > 0) or behind it",
                default="front", choices=("front", "behind"))
_DECOMPOSED = {**{step: "number" for step in STEPS}, "r1": "vector", "r2": "vector", "r3": "vector",
               "R": "matrix", "T": "vector", "centre": "vector"}


def _step_names(found: dict[str, object]) -> dict[str, sympy.Expr]:
    """Formula names for the steps: scale, sigma, T_x ..., o_x ..., r11 .. r13 (r1), ..., c1 .. c3 (centre)."""
    names: dict[str, sympy.Expr] = {}
    for step in STEPS:
        value = found[step]
        if isinstance(value, tuple):
            names.update({f"{step}{i + 1}": entry for i, entry in enumerate(value)})
        else:
            names[step] = value
    names.update({f"c{i + 1}": entry for i, entry in enumerate(found["centre"])})
    return names


def _matrix_names(params: Params) -> dict[str, sympy.Expr]:
    M = params["M"]
    names = {f"m{i + 1}{j + 1}": M[i, j] for i in range(M.rows) for j in range(M.cols)}
    names.update(_step_names(decompose(M, params.get("origin", "front"))))
    return names


@kind(
    params=(Param("M", ParamType.MATRIX, "the camera matrix, known up to a scale factor", shape=(3, 4)), _ORIGIN),
    answer=_DECOMPOSED,
    check=lambda params: _decomposable(params["M"]),
    namespace=_matrix_names,
    follow=lambda params, given: decompose(params["M"], params["origin"], given),
)
def decompose_camera(params: Params) -> dict[str, object]:
    """|q3|, σ, T_z and r3, o_x = q1·q3, o_y = q2·q3, f_x, f_y, r1, r2, T_x, T_y from a camera matrix."""
    return decompose(params["M"], params["origin"])


def _compose_check(params: Params) -> list[tuple[str, str]]:
    R = params["R"]
    if sympy.simplify(R * R.T - sympy.eye(3)) != sympy.zeros(3):
        return [("R", "R is not orthonormal (R Rᵀ ≠ I), so it is no rotation")]
    if params["s_x"] == 0 or params["s_y"] == 0:
        return [("s_x", "a pixel size must not be 0")]
    return []


@kind(
    params=(
        Param("f", ParamType.NUMBER, "the focal length, in mm"),
        Param("s_x", ParamType.NUMBER, "the width of a pixel, in mm"),
        Param("s_y", ParamType.NUMBER, "the height of a pixel, in mm"),
        Param("o_x", ParamType.NUMBER, "the image centre's column, in pixels"),
        Param("o_y", ParamType.NUMBER, "the image centre's row, in pixels"),
        Param("R", ParamType.MATRIX, "the rotation world -> camera", shape=(3, 3)),
        Param("T", ParamType.VECTOR, "the translation world -> camera (P_c = R P_w + T)", length=3),
    ),
    answer={"f_x": "number", "f_y": "number", "M_int": "matrix", "M": "matrix"},
    check=_compose_check,
    homogeneous=frozenset({"M", "M_int"}),
)
def compose_camera(params: Params) -> dict[str, object]:
    """f_x = f/s_x, f_y = f/s_y, M_int = [[-f_x, 0, o_x], [0, -f_y, o_y], [0, 0, 1]] and M = M_int [R | T]."""
    f_x, f_y = params["f"] / params["s_x"], params["f"] / params["s_y"]
    M_int = sympy.ImmutableMatrix([[-f_x, 0, params["o_x"]], [0, -f_y, params["o_y"]], [0, 0, 1]])
    extrinsic = sympy.Matrix(params["R"]).row_join(sympy.Matrix(params["T"]))
    return {"f_x": f_x, "f_y": f_y, "M_int": M_int, "M": sympy.ImmutableMatrix(M_int * extrinsic)}


@kind(
    params=(Param("R", ParamType.MATRIX, "the rotation world -> camera", shape=(3, 3)),
            Param("T", ParamType.VECTOR, "the translation world -> camera (P_c = R P_w + T)", length=3)),
    answer="vector",
    check=lambda params: _compose_check({**params, "s_x": 1, "s_y": 1}),
)
def camera_centre_from_pose(params: Params) -> tuple[sympy.Expr, ...]:
    """The camera centre in world coordinates: R C + T = 0, so C = −Rᵀ T (not T)."""
    return tuple(sympy.radsimp(entry) for entry in -params["R"].T * sympy.Matrix(params["T"]))


def centre(M: sympy.MatrixBase) -> tuple[sympy.Expr, ...]:
    """The null space of M, dehomogenised: the point every back-projected ray passes through."""
    null = sympy.Matrix(M).nullspace()
    if len(null) != 1 or null[0][3] == 0:
        raise ValueError("the camera matrix has no single finite centre")
    return tuple(_s(entry / null[0][3]) for entry in null[0][:3])


def _location_check(params: Params) -> list[tuple[str, str]]:
    M = sympy.Matrix(params["M"])
    if M.rank() != 3:
        return [("M", "the camera matrix has rank below 3, so its centre is not one point")]
    null = M.nullspace()[0]
    if null[3] == 0:
        return [("M", "the centre is at infinity (an affine camera): it has no location")]
    if _dot(M[2, :], (*params["visible"], 1)) == 0:
        return [("visible", "this point lies in the plane ch4 = 0 through the camera: it cannot be in the picture")]
    return []


@kind(
    params=(Param("M", ParamType.MATRIX, "the camera matrix (rows a1, a2, a4 of A), up to scale", shape=(3, 4)),
            Param("visible", ParamType.VECTOR, "a world point seen in the picture, which fixes the front", length=3)),
    answer={"centre": "vector", "normal": "vector", "facing": "vector", "height": "number", "heading": "number",
            "tilt": "number"},
    check=_location_check,
    namespace=lambda params: {f"a{r}{c + 1}": params["M"][i, c] for i, r in enumerate((1, 2, 4)) for c in range(4)},
)
def camera_location(params: Params) -> dict[str, object]:
    """Where the camera is (the null space of M) and how it is turned (the normal (a41, a42, a43) of ch4 = 0,
    and `facing`, that normal's sign that points at the visible point: where the camera looks)."""
    M = params["M"]
    C = centre(M)
    normal = tuple(M[2, :3])
    depth = _dot(M[2, :], (*params["visible"], 1))
    view = [entry * (1 if depth > 0 else -1) for entry in normal]
    horizontal = sympy.sqrt(view[0] ** 2 + view[1] ** 2)
    heading = sympy.expand(sympy.atan2(view[1], view[0]) * 180 / sympy.pi)
    tilt = sympy.expand(sympy.atan2(view[2], horizontal) * 180 / sympy.pi)
    return {"centre": C, "normal": normal, "facing": tuple(view), "height": C[2], "heading": heading, "tilt": tilt}


@kind(
    params=(Param("world", ParamType.MATRIX, "the world points, one [X, Y, Z] per row"),
            Param("image", ParamType.MATRIX, "their image points, one [x, y] per row, in the same order"),
            _ORIGIN),
    answer=_DECOMPOSED,
    check=check_correspondences,
    namespace=lambda params: _step_names(decompose(calibrate(params["world"], params["image"], "a44"),
                                                   params["origin"])),
)
def calibrate_and_decompose(params: Params) -> dict[str, object]:
    """Calibrate by least squares (a44 = 1), then decompose: the camera the correspondences recover."""
    return decompose(calibrate(params["world"], params["image"], "a44"), params["origin"])
