"""Solvers against identities that must hold for any parameters."""

from __future__ import annotations

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.transform2d import product_matrix, rotation, scaling, translation
from cvgrader.core.values import Factor, Product

small = st.integers(min_value=-20, max_value=20)
nonzero = small.filter(lambda value: value != 0)
angles = st.sampled_from([0, 15, 30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -90, 270])


def solve(kind, **params):
    return KINDS[kind].solve(params)


@given(angles)
def test_rotation_by_minus_theta_undoes_rotation(theta):
    assert sympy.simplify(rotation(sympy.Integer(theta)) * rotation(sympy.Integer(-theta))) == sympy.eye(3)


@settings(max_examples=40)
@given(st.lists(small, min_size=9, max_size=9))
def test_inverse_times_matrix_is_identity(entries):
    M = sympy.ImmutableMatrix(3, 3, entries)
    if M.det() == 0:
        assert KINDS["inverse_matrix"].check({"M": M})
        return
    inverse = solve("inverse_matrix", M=M)
    assert inverse * M == sympy.eye(3)


@settings(max_examples=30)
@given(angles, small, small, small, small)
def test_rotation_about_a_point_leaves_that_point_fixed(theta, cx, cy, px, py):
    centre = (sympy.Integer(cx), sympy.Integer(cy))
    assert solve("rotate_about_point", point=centre, angle=sympy.Integer(theta), centre=centre) == centre
    # and keeps every other point at the same distance from it
    image = solve("rotate_about_point", point=(sympy.Integer(px), sympy.Integer(py)), angle=sympy.Integer(theta), centre=centre)
    before = (px - cx) ** 2 + (py - cy) ** 2
    assert sympy.simplify((image[0] - cx) ** 2 + (image[1] - cy) ** 2 - before) == 0


@pytest.mark.slow
@settings(max_examples=30)
@given(angles, small, small, nonzero, nonzero)
def test_inverse_product_undoes_the_product(theta, tx, ty, sx, sy):
    S = lambda *a: tuple(sympy.Integer(x) for x in a)  # noqa: E731
    product = Product((Factor("R", S(theta)), Factor("T", S(tx, ty)), Factor("S", S(sx, sy))))
    inverse = solve("inverse_product", product=product)
    assert all(factor.name in "TRS" and not factor.inverse for factor in inverse.factors)
    assert sympy.simplify(product_matrix(inverse) * product_matrix(product)) == sympy.eye(3)


@settings(max_examples=30)
@given(st.sampled_from(["translation", "scaling", "rotation"]), nonzero, nonzero, angles)
def test_identify_transform_recovers_type_and_parameters(kind, a, b, theta):
    if kind == "translation":
        matrix, parameters = translation(a, b), (a, b)
    elif kind == "scaling":
        if a == b == 1:
            return
        matrix, parameters = scaling(a, b), (a, b)
    else:
        if theta % 180 == 0:
            return  # R(0) is the identity and R(180) = S(-1, -1): the solver reads both as diagonal
        matrix, parameters = rotation(sympy.Integer(theta)), (sympy.Integer((theta + 180) % 360 - 180),)
    found = solve("identify_transform", M=matrix)
    assert found["transform"] == {kind}
    assert all(sympy.simplify(x - y) == 0 for x, y in zip(found["parameters"], parameters))


@given(nonzero, small)
def test_perpendicular_vector_has_zero_dot_product(a, b):
    u, w = solve("perpendicular_vector", v=(sympy.Integer(a), sympy.Integer(b)))
    assert a * u + b * w == 0 and (u, w) != (0, 0)


@given(small, small, nonzero, small)
def test_vector_projection_is_along_v_and_leaves_a_perpendicular_residual(u1, u2, v1, v2):
    u, v = (sympy.Integer(u1), sympy.Integer(u2)), (sympy.Integer(v1), sympy.Integer(v2))
    p = solve("vector_projection", u=u, v=v)
    assert p[0] * v[1] - p[1] * v[0] == 0  # parallel to v
    assert (u[0] - p[0]) * v[0] + (u[1] - p[1]) * v[1] == 0  # residual perpendicular to v


@given(nonzero, small, small, nonzero)
def test_plane_behind_flips_both_signs(f, X, Y, Z):
    params = dict(f=sympy.Integer(f), P=(sympy.Integer(X), sympy.Integer(Y), sympy.Integer(Z)))
    front = solve("pinhole_projection", **params, plane="front")
    behind = solve("pinhole_projection", **params, plane="behind")
    assert front == tuple(-x for x in behind)
    assert front == (sympy.Rational(f * X, Z), sympy.Rational(f * Y, Z))


@settings(max_examples=30)
@given(st.lists(small, min_size=12, max_size=12), st.lists(small, min_size=3, max_size=3))
def test_matrix_projection_agrees_with_numpy(entries, point):
    M = sympy.ImmutableMatrix(3, 4, entries)
    P = tuple(sympy.Integer(x) for x in point)
    if KINDS["matrix_projection"].check({"M": M, "P": P}):
        return
    image = np.array(entries, dtype=float).reshape(3, 4) @ np.array([*point, 1.0])
    expected = image[:2] / image[2]
    assert np.allclose([float(x) for x in solve("matrix_projection", M=M, P=P)], expected)
