"""The calibration data of exercises l12-15 and l12-16: a seeded, noisy view of a two-plane checkerboard.

A known camera, in the lecture's form M = [[-f_x r1 + o_x r3, -f_x T_x + o_x T_z],
[-f_y r2 + o_y r3, -f_y T_y + o_y T_z], [r3, T_z]], photographs the corners of an L-shaped
checkerboard rig (40 mm squares on the floor Z = 0 and on the wall X = 0, so the points are not
coplanar and the DLT is well posed). Gaussian noise of SIGMA pixels is added to every image
coordinate, which is then written to 0.01 px.

The tolerances follow from the noise: the same camera is photographed TRIALS more times with fresh
noise, each set calibrated by least squares (a44 = 1) and decomposed; a tolerance is three standard
deviations of the estimate across trials, rounded up to two significant figures. An answer within it is
as good as the data allow: another sound method (unit norm, normalised DLT, OpenCV) lands inside it, and
so does the true camera.

Run it to print the YAML block pasted into the specs:  python3 examples/lecture-12/make_calibration_data.py
"""

from __future__ import annotations

import math

import numpy as np

SEED = 20121029  # the day of the lecture
SIGMA = 0.5  # pixels, per image coordinate
TRIALS = 2000
SQUARE = 40  # mm

F_X, F_Y, O_X, O_Y = 800.0, 780.0, 320.0, 240.0
CENTRE = np.array([480.0, 450.0, 360.0])  # the camera centre in world coordinates, mm
TARGET = np.array([110.0, 110.0, 60.0])  # where it looks


def rig() -> np.ndarray:
    """6 x 5 corners on the floor (Z = 0) and 6 x 5 on the wall (X = 0), none on the shared edge."""
    floor = [(SQUARE * i, SQUARE * j, 0) for j in range(1, 6) for i in range(1, 7)]
    wall = [(0, SQUARE * i, SQUARE * j) for j in range(1, 6) for i in range(1, 7)]
    return np.array(floor + wall, dtype=float)


def camera() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """R (world -> camera rows r1, r2, r3), T = -R C, and the 3x4 matrix in the lecture's form."""
    r3 = TARGET - CENTRE
    r3 /= np.linalg.norm(r3)
    r1 = np.cross(r3, [0.0, 0.0, 1.0])
    r1 /= np.linalg.norm(r1)
    r2 = np.cross(r3, r1)
    R = np.array([r1, r2, r3])
    T = -R @ CENTRE
    M_int = np.array([[-F_X, 0, O_X], [0, -F_Y, O_Y], [0, 0, 1]])
    return R, T, M_int @ np.column_stack([R, T])


def project(M: np.ndarray, world: np.ndarray) -> np.ndarray:
    h = np.column_stack([world, np.ones(len(world))]) @ M.T
    return h[:, :2] / h[:, 2:]


def calibrate(world: np.ndarray, image: np.ndarray) -> np.ndarray:
    """The lecture's least squares with a44 = 1: D q = b, q = (DᵀD)⁻¹Dᵀb (here by numpy's lstsq)."""
    rows, b = [], []
    for (X, Y, Z), (x, y) in zip(world, image):
        rows.append([X, Y, Z, 1, 0, 0, 0, 0, -x * X, -x * Y, -x * Z])
        rows.append([0, 0, 0, 0, X, Y, Z, 1, -y * X, -y * Y, -y * Z])
        b += [x, y]
    q = np.linalg.lstsq(np.array(rows), np.array(b), rcond=None)[0]
    return np.append(q, 1.0).reshape(3, 4)


def decompose(M: np.ndarray) -> dict[str, float]:
    """The lecture's steps (world origin in front of the camera)."""
    N = M / np.linalg.norm(M[2, :3])
    sigma = 1.0 if N[2, 3] > 0 else -1.0
    q1, q2, q3 = N[0, :3], N[1, :3], N[2, :3]
    o_x, o_y = q1 @ q3, q2 @ q3
    f_x, f_y = math.sqrt(q1 @ q1 - o_x**2), math.sqrt(q2 @ q2 - o_y**2)
    # The centre is the null space of M, as the lecture (and the key of l12-16) take it: -RᵀT would
    # differ, since the R of a noisy calibration is not quite orthonormal.
    _, _, vt = np.linalg.svd(M)
    centre = vt[-1, :3] / vt[-1, 3]
    del sigma  # the centre and the intrinsics do not depend on it
    return {"f_x": f_x, "f_y": f_y, "o_x": o_x, "o_y": o_y, "c1": centre[0], "c2": centre[1], "c3": centre[2]}


def data() -> tuple[np.ndarray, np.ndarray]:
    world = rig()
    _, _, M = camera()
    rng = np.random.default_rng(SEED)
    image = project(M, world) + rng.normal(0.0, SIGMA, size=(len(world), 2))
    return world, np.round(image, 2)


def _round_up(value: float, figures: int = 2) -> float:
    place = 10 ** (math.floor(math.log10(value)) - figures + 1)
    return round(math.ceil(value / place) * place, 10)


def tolerances() -> dict[str, float]:
    """Three standard deviations of each estimate over TRIALS fresh noise draws, rounded up."""
    world = rig()
    _, _, M = camera()
    clean = project(M, world)
    rng = np.random.default_rng(SEED + 1)
    estimates: dict[str, list[float]] = {}
    matrices = []
    for _ in range(TRIALS):
        A = calibrate(world, clean + rng.normal(0.0, SIGMA, size=clean.shape))
        matrices.append(A)
        for name, value in decompose(A).items():
            estimates.setdefault(name, []).append(value)
    spread = {name: 3 * float(np.std(values)) for name, values in estimates.items()}
    tol = {name: _round_up(value) for name, value in spread.items() if not name.startswith("c")}
    tol["centre"] = _round_up(max(spread["c1"], spread["c2"], spread["c3"]))
    stack = np.array(matrices)
    relative = 3 * stack.std(axis=0) / np.abs(stack.mean(axis=0))
    tol["matrix_relative"] = _round_up(float(relative.max()), 1)
    return tol


def yaml_block() -> str:
    world, image = data()
    lines = ["params:", "  world:"]
    lines += [f"    - [{', '.join(f'{v:g}' for v in point)}]" for point in world]
    lines.append("  image:")
    lines += [f"    - [{x:.2f}, {y:.2f}]" for x, y in image]
    lines.append(f"# noise: sigma = {SIGMA} px, seed {SEED}; tolerances (3 sd over {TRIALS} draws, rounded up):")
    lines += [f"#   {name}: {value:g}" for name, value in tolerances().items()]
    return "\n".join(lines)


if __name__ == "__main__":
    print(yaml_block())
