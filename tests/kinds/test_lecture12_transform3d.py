"""Lecture 12's 3D transformations against independent numpy computations."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from cvgrader.engine.kinds import KINDS

small = st.integers(min_value=-20, max_value=20)
nonzero = small.filter(lambda value: value != 0)
angles = st.sampled_from([0, 15, 30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -90, 270])


def solve(kind, **params):
    return KINDS[kind].solve(params)


def as_float(matrix) -> np.ndarray:
    return np.array(sympy.Matrix(matrix).evalf(), dtype=float)


def numpy_rotation(axis: str, degrees: float) -> np.ndarray:
    """Counter-clockwise about an axis, written from the right-hand rule: e_x -> e_y about z, etc."""
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]  # the axis turns e_i towards e_j
    R = np.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
    return R


@given(small, small, small)
def test_translation_and_its_inverse_multiply_to_the_identity(a, b, c):
    found = solve("translation_3d", t=(sympy.Integer(a), sympy.Integer(b), sympy.Integer(c)))
    assert found["inverse"] * found["matrix"] == sympy.eye(4)
    point = np.array([1.0, 2.0, 3.0, 1.0])
    assert np.allclose(as_float(found["matrix"]) @ point, [1 + a, 2 + b, 3 + c, 1])


@given(nonzero, nonzero, nonzero)
def test_scaling_inverse_agrees_with_numpy(a, b, c):
    found = solve("scaling_3d", s=(sympy.Integer(a), sympy.Integer(b), sympy.Integer(c)))
    assert np.allclose(as_float(found["inverse"]), np.linalg.inv(as_float(found["matrix"])))


def test_scaling_by_zero_is_refused():
    assert KINDS["scaling_3d"].check({"s": (sympy.Integer(2), sympy.Integer(0), sympy.Integer(1))})


@settings(max_examples=40)
@given(st.sampled_from("xyz"), angles)
def test_rotation_matches_numpy_and_its_inverse_is_its_transpose(axis, angle):
    found = solve("rotation_3d", axis=axis, angle=sympy.Integer(angle))
    R = as_float(found["matrix"])
    assert np.allclose(R[:3, :3], numpy_rotation(axis, angle))
    assert np.allclose(as_float(found["inverse"]), np.linalg.inv(R))
    assert found["inverse"] == found["matrix"].T


@pytest.mark.slow
@settings(max_examples=30)
@given(angles, angles, angles)
def test_euler_rotation_is_orthonormal_and_matches_numpy(alpha, beta, gamma):
    found = solve("euler_angles", alpha=sympy.Integer(alpha), beta=sympy.Integer(beta), gamma=sympy.Integer(gamma))
    R = as_float(found["rotation"])
    expected = numpy_rotation("z", gamma) @ numpy_rotation("y", beta) @ numpy_rotation("x", alpha)
    assert np.allclose(R, expected)
    assert np.allclose(R @ R.T, np.eye(3)) and math.isclose(np.linalg.det(R), 1.0)
    rows = solve("orthonormality", R=sympy.ImmutableMatrix(found["rotation"]))
    assert rows["orthonormal"] == {"yes"} and sympy.simplify(rows["determinant"] - 1) == 0


@pytest.mark.parametrize("degrees", [0.1, 0.5, 1.0])
def test_small_angle_form_approximates_the_rotation_to_second_order(degrees):
    a = sympy.Rational(str(degrees))
    found = solve("euler_angles", alpha=a, beta=2 * a, gamma=3 * a)
    error = np.abs(as_float(found["rotation"]) - as_float(found["small_angle"])).max()
    assert error < 10 * math.radians(3 * degrees) ** 2


@settings(max_examples=30)
@given(st.lists(small, min_size=9, max_size=9))
def test_orthonormality_table_is_the_gram_matrix(entries):
    R = sympy.ImmutableMatrix(3, 3, entries)
    if R.det() == 0:
        assert KINDS["orthonormality"].check({"R": R})
        return
    found = solve("orthonormality", R=R)
    A = np.array(entries, dtype=float).reshape(3, 3)
    assert np.allclose(as_float(found["dots"]), A @ A.T)
    assert np.allclose(as_float(found["inverse"]), np.linalg.inv(A))
    assert found["orthonormal"] == ({"yes"} if np.allclose(A @ A.T, np.eye(3)) else {"no"})
