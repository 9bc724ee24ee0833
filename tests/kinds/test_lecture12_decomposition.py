"""Decomposition, camera centre and orientation against numpy (SVD) and OpenCV."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy

from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.decomposition import decompose

# Rotations with rational entries (from Pythagorean quadruples via the Euler-Rodrigues formula), so
# that a camera built from them has an exact matrix the decomposition must recover exactly.


def rational_rotation(a: int, b: int, c: int, d: int) -> sympy.ImmutableMatrix:
    n = a * a + b * b + c * c + d * d
    R = sympy.Matrix([
        [a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
        [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
        [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d],
    ]) / n
    return sympy.ImmutableMatrix(R)


def lecture_camera(R, f_x, f_y, o_x, o_y, T) -> sympy.ImmutableMatrix:
    K = sympy.Matrix([[-f_x, 0, o_x], [0, -f_y, o_y], [0, 0, 1]])
    return sympy.ImmutableMatrix(K * sympy.Matrix(R).row_join(sympy.Matrix(T)))


CASES = [((1, 2, 3, 4), 800, 600, 320, 240, (30, -60, 900), -3),
         ((2, 1, 0, 5), 1200, 1100, 640, 360, (-100, 40, 2500), sympy.Rational(1, 7)),
         ((3, 1, 1, 1), 500, 500, 256, 256, (0, 0, 400), -1),
         ((1, 0, 0, 0), 1000, 1000, 500, 500, (10, 20, -700), 2)]  # the last has its world origin behind


@pytest.mark.parametrize("quaternion, f_x, f_y, o_x, o_y, T, gamma", CASES)
def test_decomposition_recovers_an_exact_camera_at_any_scale(quaternion, f_x, f_y, o_x, o_y, T, gamma):
    R = rational_rotation(*quaternion)
    M = lecture_camera(R, f_x, f_y, o_x, o_y, T) * gamma
    origin = "front" if T[2] > 0 else "behind"
    found = KINDS["decompose_camera"].solve({"M": M, "origin": origin})
    assert found["sigma"] == (1 if gamma > 0 else -1)
    assert found["scale"] == abs(gamma)
    assert (found["f_x"], found["f_y"], found["o_x"], found["o_y"]) == (f_x, f_y, o_x, o_y)
    assert found["R"] == R and found["T"] == tuple(sympy.Integer(t) for t in T)
    assert (found["T_x"], found["T_y"], found["T_z"]) == found["T"]
    assert sympy.Matrix(found["centre"]) == -R.T * sympy.Matrix(T)
    assert KINDS["camera_centre_from_pose"].solve({"R": R, "T": tuple(map(sympy.Integer, T))}) == found["centre"]


@pytest.mark.parametrize("seed", range(5))
def test_random_float_cameras_against_numpy(seed):
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = Q * np.sign(np.linalg.det(Q))
    f_x, f_y, o_x, o_y = rng.uniform(300, 1500), rng.uniform(300, 1500), rng.uniform(100, 600), rng.uniform(100, 600)
    T = np.array([*rng.uniform(-100, 100, 2), rng.uniform(200, 2000)])
    M = np.array([[-f_x, 0, o_x], [0, -f_y, o_y], [0, 0, 1]]) @ np.column_stack([R, T]) * rng.uniform(-5, 5)
    exact = sympy.ImmutableMatrix([[sympy.Float(float(v), 30) for v in row] for row in M])
    found = decompose(exact, "front")
    assert np.allclose([float(found[k]) for k in ("f_x", "f_y", "o_x", "o_y")], [f_x, f_y, o_x, o_y], rtol=1e-9)
    assert np.allclose(np.array(found["R"], dtype=float), R, atol=1e-9)
    null = np.linalg.svd(M)[2][-1]
    assert np.allclose([float(c) for c in found["centre"]], null[:3] / null[3], rtol=1e-7)


def test_camera_location_heading_and_tilt_against_numpy():
    M = sympy.ImmutableMatrix([[-3932, -23012, -1920, -1359600], [-9249, -3854, 18420, 2022000],
                               [-12, -5, -2, 13760]])
    for scale in (1, -3):
        found = KINDS["camera_location"].solve({"M": M * scale, "visible": (0, 0, 0)})
        A = np.array(M, dtype=float)
        null = np.linalg.svd(A)[2][-1]
        assert np.allclose([float(c) for c in found["centre"]], null[:3] / null[3])
        view = A[2, :3]
        assert math.isclose(float(found["heading"]), math.degrees(math.atan2(view[1], view[0])))
        assert math.isclose(float(found["tilt"]), math.degrees(math.atan2(view[2], math.hypot(view[0], view[1]))))
        assert found["height"] == 430


def test_a_camera_whose_origin_lies_in_its_focal_plane_is_refused():
    M = sympy.ImmutableMatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])
    assert KINDS["decompose_camera"].check({"M": M, "origin": "front"})


@pytest.fixture(scope="module")
def cv2():
    """OpenCV, for the cross-checks only: without it they skip and the tests above still run."""
    return pytest.importorskip("cv2", reason="OpenCV cross-checks need the opencv extra: pip install -e '.[opencv]'")


FLIP = np.diag([-1.0, -1.0, 1.0])  # the lecture's image axes point the other way from OpenCV's


@pytest.mark.parametrize("quaternion, f_x, f_y, o_x, o_y, T, gamma", CASES[:3])
def test_decomposition_agrees_with_opencv(cv2, quaternion, f_x, f_y, o_x, o_y, T, gamma):
    R = rational_rotation(*quaternion)
    M = lecture_camera(R, f_x, f_y, o_x, o_y, T) * gamma
    found = KINDS["decompose_camera"].solve({"M": M, "origin": "front"})
    K, R_cv, C_cv = cv2.decomposeProjectionMatrix(np.array(M, dtype=float))[:3]
    K = K / K[2, 2]
    # OpenCV's K is unnormalised in sign: make its diagonal positive and move the signs into R.
    D = np.diag([np.sign(K[0, 0]), np.sign(K[1, 1]), 1.0])
    K, R_cv = K @ D, D @ R_cv
    assert np.allclose(K, [[f_x, 0, o_x], [0, f_y, o_y], [0, 0, 1]], atol=1e-6)
    # OpenCV's camera, u = f_x X_c / Z_c + o_x, is the lecture's turned by 180° about the optical axis.
    assert np.allclose(FLIP @ R_cv, np.array(found["R"], dtype=float), atol=1e-9)
    assert np.allclose((C_cv[:3] / C_cv[3]).ravel(), np.array(found["centre"], dtype=float))


@pytest.mark.parametrize("quaternion, f_x, f_y, o_x, o_y, T, gamma", CASES[:3])
def test_lecture_projection_agrees_with_opencv_project_points(cv2, quaternion, f_x, f_y, o_x, o_y, T, gamma):
    R = np.array(rational_rotation(*quaternion), dtype=float)
    K = np.array([[f_x, 0, o_x], [0, f_y, o_y], [0, 0, 1]], dtype=float)
    rng = np.random.default_rng(3)
    world = rng.uniform(-100, 100, size=(10, 3))
    composed = KINDS["compose_camera"].solve({"f": sympy.Integer(f_x), "s_x": sympy.Integer(1),
                                              "s_y": sympy.Rational(f_x, f_y), "o_x": sympy.Integer(o_x),
                                              "o_y": sympy.Integer(o_y), "R": rational_rotation(*quaternion),
                                              "T": tuple(map(sympy.Integer, T))})
    for point in world:
        exact = tuple(sympy.Rational(f"{v:.6f}") for v in point)
        h = composed["M"] * sympy.Matrix([*exact, 1])
        ours = np.array([float(h[0] / h[2]), float(h[1] / h[2])])
        theirs = cv2.projectPoints(np.array([exact], dtype=float), cv2.Rodrigues(FLIP @ R)[0],
                                   FLIP @ np.array(T, dtype=float), K, None)[0].ravel()
        assert np.allclose(ours, theirs, atol=1e-6)
