"""The lecture's 4x4 perspective matrix (−1/f in its last row) and its camera chain P C R_α R_θ G."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, column, kind
from cvgrader.engine.kinds.transform3d import homogeneous4, rotation3, translation


def perspective(f: sympy.Expr) -> sympy.ImmutableMatrix:
    """[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1/f, 1]]: the lens at (0, 0, f), the image plane at z = 0."""
    return sympy.ImmutableMatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1 / f, 1]])


def _image(h: sympy.MatrixBase) -> tuple[sympy.Expr, ...]:
    """The image point (ch1/ch4, ch2/ch4); ch3 carries no image information."""
    x, y, _, w = tuple(h)
    if w == 0:
        raise ValueError("the point lies in the plane of the lens (ch4 = 0) and has no image")
    return (sympy.radsimp(sympy.cancel(x / w)), sympy.radsimp(sympy.cancel(y / w)))


def _from_given(found: dict, point: tuple, given: Mapping[str, Any]) -> dict:
    """Follow-through: C_h from the student's own matrix, the image from their own C_h."""
    found = dict(found)
    if isinstance(given.get("matrix"), sympy.MatrixBase):
        found["homogeneous"] = tuple(sympy.Matrix(given["matrix"]) * column((*point, sympy.Integer(1))))
    h = given.get("homogeneous", found["homogeneous"])
    if isinstance(h, tuple) and len(h) == 4 and h[3] != 0:
        found["image"] = (h[0] / h[3], h[1] / h[3])
    return found


_F = Param("f", ParamType.NUMBER, "the focal length")
_P = Param("P", ParamType.VECTOR, "the world point (X, Y, Z)", length=3)


def _not_in_lens_plane(params: Params) -> list[tuple[str, str]]:
    problems = []
    if params["f"] == 0:
        problems.append(("f", "the focal length must not be 0"))
    elif params["P"][2] == params["f"]:
        problems.append(("P", "the point lies in the plane of the lens (Z = f) and has no image"))
    return problems


@kind(
    params=(_F, _P),
    answer={"matrix": "matrix", "homogeneous": "vector", "image": "vector"},
    check=_not_in_lens_plane,
    namespace=lambda params: {"f": params["f"], "X": params["P"][0], "Y": params["P"][1], "Z": params["P"][2]},
    homogeneous=frozenset({"matrix", "homogeneous"}),
    follow=lambda params, given: _from_given(perspective_projection.solve(params), params["P"], given),
)
def perspective_projection(params: Params) -> dict[str, object]:
    """The perspective matrix, C_h = P (X, Y, Z, 1), and the image point (fX/(f − Z), fY/(f − Z))."""
    P = perspective(params["f"])
    h = P * column((*params["P"], sympy.Integer(1)))
    return {"matrix": P, "homogeneous": tuple(sympy.radsimp(entry) for entry in h), "image": _image(h)}


def chain_matrix(params: Params) -> sympy.ImmutableMatrix:
    """P C R_α R_θ G: translate by −G, turn the world by −θ about z and −α about x, translate by −C, project."""
    G, C = params["G"], params["C"]
    R_theta = homogeneous4(rotation3("z", params["theta"]).T)
    R_alpha = homogeneous4(rotation3("x", params["alpha"]).T)
    product = (perspective(params["f"]) * translation(*(-c for c in C)) * R_alpha * R_theta
               * translation(*(-g for g in G)))
    return sympy.ImmutableMatrix(product.applyfunc(lambda entry: sympy.radsimp(sympy.expand(entry))))


class _ChainNames(Mapping):
    """The parameters' names (G1, theta, C3, f, P2, …) and the chain's homogeneous image ch1..ch4,
    so a mistake can divide by the wrong one of them. The chain is multiplied out only when a
    formula uses ch: constraints, checked for every draw, do not."""

    def __init__(self, params: Params):
        self._params = params
        names: dict[str, Any] = {"theta": params["theta"], "alpha": params["alpha"], "f": params["f"]}
        for vector in ("G", "C", "P"):
            names |= {f"{vector}{index}": entry for index, entry in enumerate(params[vector], start=1)}
        self._names = names
        self._image: tuple[sympy.Expr, ...] | None = None

    def __getitem__(self, name: str) -> Any:
        if name in self._names:
            return self._names[name]
        if name in _CH:
            if self._image is None:
                h = chain_matrix(self._params) * column((*self._params["P"], sympy.Integer(1)))
                self._image = tuple(sympy.radsimp(sympy.expand(entry)) for entry in h)
            return self._image[_CH.index(name)]
        raise KeyError(name)

    def __iter__(self) -> Iterator[str]:
        return iter((*self._names, *_CH))

    def __len__(self) -> int:
        return len(self._names) + len(_CH)


_CH = ("ch1", "ch2", "ch3", "ch4")


def _chain_check(params: Params) -> list[tuple[str, str]]:
    if params["f"] == 0:
        return [("f", "the focal length must not be 0")]
    h = chain_matrix(params) * column((*params["P"], sympy.Integer(1)))
    if sympy.simplify(h[3]) == 0:
        return [("P", "the point lies in the plane of the lens (ch4 = 0) and has no image")]
    return []


@kind(
    params=(
        Param("G", ParamType.VECTOR, "the gimbal centre (X0, Y0, Z0): G translates by its negative", length=3),
        Param("theta", ParamType.NUMBER, "the pan: the camera turned about z by θ degrees, counter-clockwise",
              unit="degrees"),
        Param("alpha", ParamType.NUMBER, "the tilt: the camera turned about x by α degrees, counter-clockwise",
              unit="degrees"),
        Param("C", ParamType.VECTOR, "the offset (r1, r2, r3) of the image plane from the gimbal: C translates "
              "by its negative", length=3),
        _F,
        _P,
    ),
    answer={"matrix": "matrix", "homogeneous": "vector", "image": "vector"},
    check=_chain_check,
    namespace=_ChainNames,
    homogeneous=frozenset({"matrix", "homogeneous"}),
    follow=lambda params, given: _from_given(camera_chain.solve(params), params["P"], given),
)
def camera_chain(params: Params) -> dict[str, object]:
    """The image of a world point through C_h = P C R_α R_θ G W_h, dehomogenised: (ch1/ch4, ch2/ch4)."""
    A = chain_matrix(params)
    h = A * column((*params["P"], sympy.Integer(1)))
    h = tuple(sympy.radsimp(sympy.expand(entry)) for entry in h)
    return {"matrix": A, "homogeneous": h, "image": _image(sympy.Matrix(h))}


__all__ = ["camera_chain", "chain_matrix", "perspective", "perspective_projection"]
