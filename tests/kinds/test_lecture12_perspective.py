"""The lecture's 4x4 perspective matrix and camera chain against numpy."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cvgrader.engine.kinds import KINDS

small = st.integers(min_value=-20, max_value=20)
nonzero = small.filter(lambda value: value != 0)
angles = st.sampled_from([0, 30, 45, 60, 90, 120, 135, 180, -30, -60, -90])


def ints(*values):
    return tuple(sympy.Integer(value) for value in values)


def floats(values) -> np.ndarray:
    return np.array([float(value) for value in values])


@given(nonzero, small, small, small)
def test_perspective_image_is_f_x_over_f_minus_z(f, X, Y, Z):
    assume(Z != f)
    found = KINDS["perspective_projection"].solve({"f": sympy.Integer(f), "P": ints(X, Y, Z)})
    assert found["image"] == (sympy.Rational(f * X, f - Z), sympy.Rational(f * Y, f - Z))
    P = np.eye(4)
    P[3, 2] = -1 / f
    h = P @ np.array([X, Y, Z, 1.0])
    assert np.allclose(floats(found["homogeneous"]), h)
    assert np.allclose(floats(found["image"]), h[:2] / h[3])


def test_a_point_in_the_lens_plane_is_refused():
    assert KINDS["perspective_projection"].check({"f": sympy.Integer(2), "P": ints(1, 1, 2)})


def _translation(t) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = t
    return T


def _turn(axis: int, degrees: float) -> np.ndarray:
    """The world turned by −θ about an axis (the camera turned by +θ), from cos/sin directly."""
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R = np.eye(4)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, s, -s, c
    return R


@pytest.mark.slow
@settings(max_examples=40)
@given(st.tuples(small, small, small), angles, angles, st.tuples(small, small, small), nonzero,
       st.tuples(small, small, small))
def test_camera_chain_agrees_with_numpy(G, theta, alpha, C, f, P):
    params = {"G": ints(*G), "theta": sympy.Integer(theta), "alpha": sympy.Integer(alpha), "C": ints(*C),
              "f": sympy.Integer(f), "P": ints(*P)}
    perspective = np.eye(4)
    perspective[3, 2] = -1 / f
    A = perspective @ _translation(-np.array(C)) @ _turn(0, alpha) @ _turn(2, theta) @ _translation(-np.array(G))
    h = A @ np.array([*P, 1.0])
    if KINDS["camera_chain"].check(params):
        assert abs(h[3]) < 1e-9
        return
    assume(abs(h[3]) > 1e-6)
    found = KINDS["camera_chain"].solve(params)
    assert np.allclose(np.array(sympy.Matrix(found["matrix"]).evalf(), dtype=float), A)
    assert np.allclose(floats(found["image"]), h[:2] / h[3])
