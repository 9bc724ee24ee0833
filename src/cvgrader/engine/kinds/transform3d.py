"""3D transformations as 4x4 homogeneous matrices, their inverses, orthonormality and Euler angles."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, degrees, kind


def translation(tx: sympy.Expr, ty: sympy.Expr, tz: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 4x4 homogeneous translation by (tx, ty, tz)."""
    return sympy.ImmutableMatrix([[1, 0, 0, tx], [0, 1, 0, ty], [0, 0, 1, tz], [0, 0, 0, 1]])


def scaling(sx: sympy.Expr, sy: sympy.Expr, sz: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 4x4 homogeneous scaling by (sx, sy, sz)."""
    return sympy.ImmutableMatrix(sympy.diag(sx, sy, sz, 1))


def rotation3(axis: str, angle_degrees: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 3x3 counter-clockwise rotation about a coordinate axis (looking down the axis at the origin)."""
    c, s = sympy.cos(degrees(angle_degrees)), sympy.sin(degrees(angle_degrees))
    if axis == "x":
        rows = [[1, 0, 0], [0, c, -s], [0, s, c]]
    elif axis == "y":
        rows = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    else:
        rows = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    return sympy.ImmutableMatrix(rows)


def homogeneous4(linear: sympy.MatrixBase) -> sympy.ImmutableMatrix:
    """A 3x3 linear map as the 4x4 homogeneous matrix [[A, 0], [0, 1]]."""
    result = sympy.eye(4)
    result[:3, :3] = linear
    return sympy.ImmutableMatrix(result)


def rotation(axis: str, angle_degrees: sympy.Expr) -> sympy.ImmutableMatrix:
    """The 4x4 homogeneous rotation about an axis (x, y or z) by an angle in degrees."""
    return homogeneous4(rotation3(axis, angle_degrees))


_T = Param("t", ParamType.VECTOR, "the translation (dx, dy, dz)", length=3)
_S = Param("s", ParamType.VECTOR, "the scale factors (sx, sy, sz)", length=3)
_AXIS = Param("axis", ParamType.WORD, "the axis rotated about", choices=("x", "y", "z"))
_ANGLE = Param("angle", ParamType.NUMBER, "the rotation angle in degrees, counter-clockwise", unit="degrees")
_PARTS = {"matrix": "matrix", "inverse": "matrix"}


def _with_inverse_of_given(found: dict, given: Mapping[str, Any]) -> dict:
    """Follow-through for (matrix, inverse) kinds: the inverse of the student's own matrix."""
    matrix = given.get("matrix")
    if isinstance(matrix, sympy.MatrixBase) and matrix.is_square and matrix.det() != 0:
        found = {**found, "inverse": sympy.ImmutableMatrix(sympy.Matrix(matrix).inv())}
    return found


@kind(params=(_T,), answer=_PARTS, homogeneous=frozenset(_PARTS),
      follow=lambda params, given: _with_inverse_of_given(translation_3d.solve(params), given))
def translation_3d(params: Params) -> dict[str, sympy.ImmutableMatrix]:
    """The 4x4 translation T(dx, dy, dz) and its inverse T(-dx, -dy, -dz)."""
    t = params["t"]
    return {"matrix": translation(*t), "inverse": translation(*(-entry for entry in t))}


@kind(params=(_S,), answer=_PARTS,
      check=lambda params: [("s", "a scale factor of 0 has no inverse")] if 0 in params["s"] else [],
      homogeneous=frozenset(_PARTS),
      follow=lambda params, given: _with_inverse_of_given(scaling_3d.solve(params), given))
def scaling_3d(params: Params) -> dict[str, sympy.ImmutableMatrix]:
    """The 4x4 scaling S(sx, sy, sz) and its inverse S(1/sx, 1/sy, 1/sz)."""
    s = params["s"]
    return {"matrix": scaling(*s), "inverse": scaling(*(1 / entry for entry in s))}


@kind(params=(_AXIS, _ANGLE), answer=_PARTS, homogeneous=frozenset(_PARTS),
      follow=lambda params, given: _with_inverse_of_given(rotation_3d.solve(params), given))
def rotation_3d(params: Params) -> dict[str, sympy.ImmutableMatrix]:
    """The 4x4 counter-clockwise rotation about x, y or z, and its inverse, which is its transpose."""
    matrix = rotation(params["axis"], params["angle"])
    return {"matrix": matrix, "inverse": sympy.ImmutableMatrix(matrix.T)}


def _square_3(params: Params) -> list[tuple[str, str]]:
    R = params["R"]
    if R.det() == 0:
        return [("R", "the matrix is singular: it is no rotation and has no inverse")]
    return []


@kind(
    params=(Param("R", ParamType.MATRIX, "a 3x3 matrix, a rotation or not", shape=(3, 3)),),
    answer={"dots": "matrix", "orthonormal": "choice", "inverse": "matrix", "determinant": "number"},
    choice_ids={"orthonormal": ("yes", "no")},
    check=_square_3,
)
def orthonormality(params: Params) -> dict[str, object]:
    """Row i · row j of R (the matrix R Rᵀ), whether it is the identity, R⁻¹, and det R."""
    R = params["R"]
    dots = sympy.ImmutableMatrix(sympy.simplify(R * R.T))
    orthonormal = dots == sympy.eye(3)
    inverse = sympy.ImmutableMatrix(R.T) if orthonormal else sympy.ImmutableMatrix(sympy.simplify(R.inv()))
    return {"dots": dots, "orthonormal": frozenset({"yes" if orthonormal else "no"}),
            "inverse": inverse, "determinant": sympy.simplify(R.det())}


def _euler_names(params: Params) -> dict[str, sympy.Expr]:
    # Formula mistakes may use the angles in degrees (alpha, beta, gamma) and in radians (a, b, g).
    names = {name: params[name] for name in ("alpha", "beta", "gamma")}
    names.update({"a": degrees(params["alpha"]), "b": degrees(params["beta"]), "g": degrees(params["gamma"])})
    return names


@kind(
    params=(
        Param("alpha", ParamType.NUMBER, "the rotation about x in degrees", unit="degrees"),
        Param("beta", ParamType.NUMBER, "the rotation about y in degrees", unit="degrees"),
        Param("gamma", ParamType.NUMBER, "the rotation about z in degrees", unit="degrees"),
    ),
    answer={"rotation": "matrix", "small_angle": "matrix"},
    namespace=_euler_names,
)
def euler_angles(params: Params) -> dict[str, sympy.ImmutableMatrix]:
    """R = Rz(γ) Ry(β) Rx(α), and its small-angle form [[1, -γ, β], [γ, 1, -α], [-β, α, 1]] (radians)."""
    alpha, beta, gamma = (params[name] for name in ("alpha", "beta", "gamma"))
    R = rotation3("z", gamma) * rotation3("y", beta) * rotation3("x", alpha)
    a, b, g = degrees(alpha), degrees(beta), degrees(gamma)
    small = sympy.ImmutableMatrix([[1, -g, b], [g, 1, -a], [-b, a, 1]])
    # Angles such as 1° keep cos(pi/180) as it is: expanding those products costs a spec's whole budget.
    tidy = (lambda x: x if x.has(sympy.cos, sympy.sin) else sympy.radsimp(sympy.expand(x)))
    return {"rotation": sympy.ImmutableMatrix(R.applyfunc(tidy)), "small_angle": small}
