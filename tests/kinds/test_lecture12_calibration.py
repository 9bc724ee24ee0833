"""Calibration by least squares against numpy (lstsq, SVD), and the noisy checkerboard of l12-15/16."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy
import yaml

from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.calibration import calibrate
from cvgrader.spec import load_exercise

ROOT = Path(__file__).resolve().parents[2]
GENERATOR = ROOT / "examples" / "lecture-12" / "make_calibration_data.py"
SET = ROOT / "exercises" / "lecture-12"


def random_camera(rng: np.random.Generator) -> np.ndarray:
    """A random finite camera in the lecture's form, with the world in front of it."""
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = Q * np.sign(np.linalg.det(Q))
    f_x, f_y = rng.uniform(400, 1200, size=2)
    o_x, o_y = rng.uniform(200, 500, size=2)
    T = np.array([*rng.uniform(-50, 50, size=2), rng.uniform(500, 1500)])
    K = np.array([[-f_x, 0, o_x], [0, -f_y, o_y], [0, 0, 1]])
    return K @ np.column_stack([R, T])


def project(M: np.ndarray, world: np.ndarray) -> np.ndarray:
    h = np.column_stack([world, np.ones(len(world))]) @ M.T
    return h[:, :2] / h[:, 2:]


def exact(matrix: np.ndarray, digits: int = 3) -> sympy.ImmutableMatrix:
    """Data as an instructor writes it: decimals, read exactly."""
    return sympy.ImmutableMatrix([[sympy.Rational(f"{value:.{digits}f}") for value in row] for row in matrix])


def numpy_a44(world: np.ndarray, image: np.ndarray) -> np.ndarray:
    rows, b = [], []
    for (X, Y, Z), (x, y) in zip(world, image):
        rows.append([X, Y, Z, 1, 0, 0, 0, 0, -x * X, -x * Y, -x * Z])
        rows.append([0, 0, 0, 0, X, Y, Z, 1, -y * X, -y * Y, -y * Z])
        b += [x, y]
    return np.append(np.linalg.lstsq(np.array(rows), np.array(b), rcond=None)[0], 1).reshape(3, 4)


def numpy_unit(world: np.ndarray, image: np.ndarray) -> np.ndarray:
    rows = []
    for (X, Y, Z), (x, y) in zip(world, image):
        rows.append([X, Y, Z, 1, 0, 0, 0, 0, -x * X, -x * Y, -x * Z, -x])
        rows.append([0, 0, 0, 0, X, Y, Z, 1, -y * X, -y * Y, -y * Z, -y])
    p = np.linalg.svd(np.array(rows))[2][-1]
    return (p * np.sign(p[-1])).reshape(3, 4)


def as_float(matrix) -> np.ndarray:
    return np.array(sympy.Matrix(matrix).evalf(), dtype=float)


@pytest.mark.parametrize("seed", range(6))
def test_least_squares_agrees_with_numpy_on_random_cameras(seed):
    rng = np.random.default_rng(seed)
    M = random_camera(rng)
    world = rng.uniform(-200, 200, size=(12, 3))
    image = project(M, world) + rng.normal(0, 0.5, size=(12, 2))
    W, I = exact(world), exact(image)
    world, image = as_float(W), as_float(I)  # the very data the solver sees
    a44 = as_float(calibrate(W, I, "a44"))
    assert np.allclose(a44, numpy_a44(world, image), rtol=1e-7, atol=1e-10)
    unit = as_float(calibrate(W, I, "unit"))
    assert np.allclose(unit, numpy_unit(world, image), rtol=1e-6, atol=1e-12)
    assert np.isclose(np.linalg.norm(unit), 1.0) and unit[2, 3] > 0


@pytest.mark.parametrize("seed", range(4))
def test_exact_correspondences_recover_the_camera_exactly_up_to_scale(seed):
    rng = np.random.default_rng(100 + seed)
    M = sympy.ImmutableMatrix(rng.integers(-9, 10, size=(3, 4)).tolist())
    points, rows = [], []
    while len(points) < 8:  # points in the camera's focal plane have no image: draw others
        point = rng.integers(-5, 6, size=3).tolist()
        h = M * sympy.Matrix([*point, 1])
        if h[2] != 0:
            points.append(point)
            rows.append([h[0] / h[2], h[1] / h[2]])
    world, image = sympy.ImmutableMatrix(points), sympy.ImmutableMatrix(rows)
    if KINDS["dlt_calibration"].check({"world": world, "image": image}):
        pytest.skip("a degenerate configuration")
    found = calibrate(world, image, "a44")
    assert all(entry.is_Rational for entry in found)  # exact data, exact answer
    if M[2, 3] != 0:
        assert found == M / M[2, 3]
    unit = calibrate(world, image, "unit")
    assert sympy.simplify(sum(entry**2 for entry in unit) - 1) == 0
    assert sympy.Matrix(unit).rank() == 3 and sympy.simplify(sympy.Matrix(unit) * found[0, 0] - sympy.Matrix(found) * unit[0, 0]) == sympy.zeros(3, 4)


def test_one_correspondence_gives_rows_the_true_camera_satisfies():
    rng = np.random.default_rng(7)
    M = sympy.ImmutableMatrix(rng.integers(-9, 10, size=(3, 4)).tolist())
    P = (2, -1, 3)
    h = M * sympy.Matrix([*P, 1])
    found = KINDS["dlt_equations"].solve({"world": tuple(map(sympy.Integer, P)), "image": (h[0] / h[2], h[1] / h[2])})
    p = sympy.Matrix(list(M))
    assert found["homogeneous"] * p == sympy.zeros(2, 1)
    q = p / M[2, 3]
    assert found["a44_fixed"][:, :11] * q[:11, :] == found["a44_fixed"][:, 11]


def test_fewer_than_six_points_or_coplanar_points_are_refused():
    check = KINDS["dlt_calibration"].check
    five = sympy.ImmutableMatrix([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    assert "at least 6" in check({"world": five, "image": sympy.ImmutableMatrix([[1, 1]] * 5)})[0][1]
    plane = sympy.ImmutableMatrix([[x, y, 0] for x in range(3) for y in range(3)])
    image = sympy.ImmutableMatrix([[x + 1, y + 2] for x in range(3) for y in range(3)])
    assert "coplanar" in check({"world": plane, "image": image})[0][1]
    counts = KINDS["dlt_point_count"].solve({"n": sympy.Integer(5)})
    assert counts["equations"] == 10 and counts["unknowns"] == 11 and counts["enough"] == {"no"}


def _generator():
    spec = importlib.util.spec_from_file_location("make_calibration_data", GENERATOR)
    module = importlib.util.module_from_spec(spec)
    sys.modules["make_calibration_data"] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def generator():
    return _generator()


@pytest.fixture(scope="module")
def printed(generator):
    """What the generator prints (the data and, in comments, the tolerances), run once."""
    return generator.yaml_block()


@pytest.mark.parametrize("exercise_id", ["l12-15", "l12-16"])
def test_the_specs_carry_the_data_the_generator_makes(printed, exercise_id):
    printed = yaml.safe_load(printed)["params"]
    spec = yaml.safe_load((SET / f"{exercise_id}.yaml").read_text(encoding="utf-8"))["params"]
    assert spec["world"] == printed["world"]
    assert spec["image"] == printed["image"]


def test_the_stated_tolerances_are_the_generators(printed):
    tolerances = {name.strip(): float(value) for name, value in
                  (line.lstrip("#").split(":") for line in printed.splitlines() if line.startswith("#   "))}
    spec = yaml.safe_load((SET / "l12-16.yaml").read_text(encoding="utf-8"))
    for part in ("f_x", "f_y", "o_x", "o_y", "centre"):
        assert spec["answer"]["parts"][part]["tolerance"]["absolute"] == tolerances[part]
    assert yaml.safe_load((SET / "l12-15.yaml").read_text(encoding="utf-8"))["tolerance"]["relative"] == \
        tolerances["matrix_relative"]


def test_noisy_calibration_recovers_the_camera_within_the_stated_tolerance(generator):
    exercise = load_exercise(SET / "l12-16.yaml")
    found = KINDS["calibrate_and_decompose"].solve(exercise.params)
    truth = {"f_x": generator.F_X, "f_y": generator.F_Y, "o_x": generator.O_X, "o_y": generator.O_Y}
    for name, value in truth.items():
        assert abs(float(found[name]) - value) <= exercise.parts[name].tolerance.value, name
    centre = np.array([float(c) for c in found["centre"]])
    assert np.abs(centre - generator.CENTRE).max() <= exercise.parts["centre"].tolerance.value
    # The matrix of l12-15: the true camera (a44 = 1) and the unit-norm estimate are inside its tolerance.
    matrix_exercise = load_exercise(SET / "l12-15.yaml")
    key = as_float(KINDS["dlt_calibration"].solve(matrix_exercise.params))
    true = generator.camera()[2]
    unit = as_float(calibrate(matrix_exercise.params["world"], matrix_exercise.params["image"], "unit"))
    relative = matrix_exercise.tolerance.value
    for other in (true / true[2, 3], unit / unit[2, 3]):
        assert np.all(np.abs(other - key) <= relative * np.abs(key))
