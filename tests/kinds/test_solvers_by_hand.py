"""Every solver against values worked by hand from Assignment 1."""

from __future__ import annotations

import pytest
import sympy
from sympy import Integer as I
from sympy import Rational as Q
from sympy import sqrt

from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.camera import P, R, T
from cvgrader.core.values import Dimensions, Factor, Product


def solve(kind: str, **params):
    return KINDS[kind].solve(params)


def v(*entries):
    return tuple(sympy.sympify(entry) for entry in entries)  # trusted test literals, never student text


def m(rows):
    return sympy.ImmutableMatrix(rows)


ku, kv, L, d, f, alpha = sympy.symbols("k_u k_v L d f alpha")

CASES = [
    ("1a", "pinhole_projection", dict(f=I(10), P=v(3, 2, 1), plane="front"), v(30, 20)),
    ("1a behind", "pinhole_projection", dict(f=I(10), P=v(3, 2, 1), plane="behind"), v(-30, -20)),
    ("1d", "to_homogeneous", dict(point=v(1, 1), scale=I(2)), {"homogeneous": v(1, 1, 1), "another": v(2, 2, 2)}),
    ("1e", "from_homogeneous", dict(point=v(1, 1, 2)), v(Q(1, 2), Q(1, 2))),
    ("1f", "point_at_infinity", dict(point=v(1, 1, 0)), {"meaning": frozenset({"point_at_infinity"}), "direction": v(1, 1)}),
    ("1h", "projection_dimensions", dict(space=I(3)),
     {"M": Dimensions(3, 4), "K": Dimensions(3, 3), "I": Dimensions(3, 3), "0": Dimensions(3, 1)}),
    ("1i", "matrix_projection", dict(M=m([[1, 2, 3, 4], [5, 6, 7, 8], [1, 2, 1, 2]]), P=v(1, 2, 3)), v(Q(9, 5), Q(23, 5))),
    ("2a", "translate_2d", dict(point=v(1, 1), t=v(2, 3)), v(3, 4)),
    ("2b", "scale_2d", dict(point=v(1, 1), s=v(2, 2)), v(2, 2)),
    ("2c", "rotate_2d", dict(point=v(1, 1), angle=I(45)), (I(0), sqrt(2))),
    ("2d", "rotate_about_point", dict(point=v(1, 1), angle=I(45), centre=v(2, 2)), (I(2), 2 - sqrt(2))),
    ("2e", "composition_order", dict(steps=("R", "T")), Product((Factor("T"), Factor("R")))),
    ("2f", "identify_transform", dict(M=m([[3, 0, 0], [0, 2, 0], [0, 0, 1]])),
     {"transform": frozenset({"scaling"}), "parameters": v(3, 2)}),
    ("2g", "identify_transform", dict(M=m([[1, 0, 1], [0, 1, 2], [0, 0, 1]])),
     {"transform": frozenset({"translation"}), "parameters": v(1, 2)}),
    ("2h", "inverse_matrix", dict(M=m([[3, 0, 0], [0, 2, 0], [0, 0, 1]])), m([[Q(1, 3), 0, 0], [0, Q(1, 2), 0], [0, 0, 1]])),
    ("2i", "inverse_product", dict(product=Product((Factor("R", v(45)), Factor("T", v(1, 2))))),
     Product((Factor("T", v(-1, -2)), Factor("R", v(-45))))),
    ("2j", "perpendicular_vector", dict(v=v(1, 3)), v(-3, 1)),
    ("2k", "vector_projection", dict(u=v(1, 3), v=v(2, 5)), v(Q(34, 29), Q(85, 29))),
    ("3b", "world_to_camera", {}, R.T * (P - T)),
    ("3e", "camera_to_image", dict(k_u=ku, k_v=kv, u0=I(512), v0=I(512)), m([[ku, 0, 512], [0, kv, 512], [0, 0, 1]])),
    ("3f", "intrinsic_extrinsic_split", {}, {"intrinsic": frozenset({"K"}), "extrinsic": frozenset({"R", "T"})}),
    ("4b", "radiometry", dict(L=L, d=d, f=f, alpha=alpha), L * sympy.pi / 4 * (d / f) ** 2 * sympy.cos(alpha) ** 4),
    ("4g", "cie_rgb_to_xyz", dict(rgb=v(1, 0, 0)), {"XYZ": (Q("0.49"), Q("0.17697"), I(0)), "Y": Q("0.17697")}),
]


@pytest.mark.parametrize(("label", "kind", "params", "expected"), CASES, ids=[case[0] for case in CASES])
def test_solver_gives_the_hand_worked_answer(label, kind, params, expected):
    assert solve(kind, **params) == expected


def test_results_stay_exact():
    # 2 - sqrt(2) must stay a surd, not become 0.5857...
    x, y = solve("rotate_about_point", point=v(1, 1), angle=I(45), centre=v(2, 2))
    assert y.has(sqrt(2)) and not y.has(sympy.Float)
    assert solve("matrix_projection", M=m([[1, 2, 3, 4], [5, 6, 7, 8], [1, 2, 1, 2]]), P=v(1, 2, 3))[0] == Q(9, 5)


def test_camera_rotation_has_the_axes_as_columns():
    axes = {f"{name}_axis": tuple(sympy.symbols(f"{name}_1:4")) for name in "xyz"}
    rotation = solve("camera_rotation", **axes)
    for column, name in enumerate("xyz"):
        assert tuple(rotation[:, column]) == axes[f"{name}_axis"]


def test_white_has_unit_luminance():
    assert solve("cie_rgb_to_xyz", rgb=v(1, 1, 1))["Y"] == 1
