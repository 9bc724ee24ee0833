"""Calibration by the direct linear transform: the equations of one correspondence, counting them, and
the least-squares camera matrix from n >= 6 world <-> image correspondences (a44 = 1, or unit norm)."""

from __future__ import annotations

import functools
import math
import operator
from fractions import Fraction

import mpmath
import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, kind

# The unknowns in the order of the lecture's vector: rows 1, 2 and 4 of the 4x4 camera matrix A
# (row 3 produces ch3, which carries no image information and is never solved for).
UNKNOWNS = tuple(f"a{row}{col}" for row in (1, 2, 4) for col in range(1, 5))
MINIMUM_POINTS = 6  # 2 equations per point, 11 unknowns once a44 = 1 is fixed: ceil(11 / 2)
DIGITS = 15  # significant digits of a least-squares answer from noisy data (its tolerance is far coarser)


def dlt_row_pair(X: object, Y: object, Z: object, x: object, y: object) -> list[list[object]]:
    """The two homogeneous equations of one correspondence, over (a11 .. a14, a21 .. a24, a41 .. a44)."""
    return [[X, Y, Z, 1, 0, 0, 0, 0, -x * X, -x * Y, -x * Z, -x],
            [0, 0, 0, 0, X, Y, Z, 1, -y * X, -y * Y, -y * Z, -y]]


def _fractions(value: sympy.Expr) -> Fraction:
    if not value.is_Rational:
        raise ValueError(f"calibration data must be rational numbers, got {value}")
    return Fraction(int(value.p), int(value.q))


def system(world: sympy.MatrixBase, image: sympy.MatrixBase) -> list[list[Fraction]]:
    """The 2n x 12 homogeneous system C p = 0, in exact fractions."""
    rows: list[list[Fraction]] = []
    for i in range(world.rows):
        X, Y, Z = (_fractions(world[i, j]) for j in range(3))
        x, y = _fractions(image[i, 0]), _fractions(image[i, 1])
        rows.extend(dlt_row_pair(X, Y, Z, x, y))
    return [[Fraction(entry) for entry in row] for row in rows]


def _eliminate(matrix: list[list[Fraction]]) -> tuple[list[list[Fraction]], list[int]]:
    """Reduced row echelon form by exact Gauss-Jordan elimination; returns it and the pivot columns."""
    rows = [row[:] for row in matrix]
    pivots: list[int] = []
    r = 0
    for c in range(len(rows[0]) if rows else 0):
        pivot = next((i for i in range(r, len(rows)) if rows[i][c] != 0), None)
        if pivot is None:
            continue
        rows[r], rows[pivot] = rows[pivot], rows[r]
        lead = rows[r][c]
        rows[r] = [entry / lead for entry in rows[r]]
        for i in range(len(rows)):
            if i != r and rows[i][c] != 0:
                factor = rows[i][c]
                rows[i] = [a - factor * b for a, b in zip(rows[i], rows[r])]
        pivots.append(c)
        r += 1
        if r == len(rows):
            break
    return rows, pivots


def rank(matrix: list[list[Fraction]]) -> int:
    """The rank of a tall matrix, as the rank of its (small, integer) Gram matrix AᵀA."""
    if not matrix:
        return 0
    columns = list(zip(*_integer_rows(matrix)))
    gram = [[Fraction(sum(map(operator.mul, u, v))) for v in columns] for u in columns]
    return len(_eliminate(gram)[1])


def _integer_rows(C: list[list[Fraction]]) -> list[list[int]]:
    """Every equation times one common denominator: the same least-squares problem, in integers.

    One factor for all rows, never one per row: scaling rows differently would weight the equations."""
    scale = math.lcm(*(entry.denominator for row in C for entry in row))
    return [[int(entry * scale) for entry in row] for row in C]


def _solve_square(A: list[list[int]], b: list[int]) -> list[Fraction] | None:
    """A x = b for a square integer A by exact elimination; None when A is singular."""
    augmented = [[Fraction(v) for v in row] + [Fraction(rhs)] for row, rhs in zip(A, b)]
    reduced, pivots = _eliminate(augmented)
    if pivots != list(range(len(A))):
        return None
    return [reduced[i][-1] for i in range(len(A))]


def least_squares_a44(C: list[list[Fraction]]) -> list[Fraction]:
    """a44 = 1: D q = b with D the first 11 columns and b = -(last column), solved by DᵀD q = Dᵀb."""
    rows = _integer_rows(C)
    D = [row[:11] for row in rows]
    b = [-row[11] for row in rows]
    columns = list(zip(*D))
    normal = [[sum(map(operator.mul, columns[i], columns[j])) for j in range(11)] for i in range(11)]
    rhs = [sum(map(operator.mul, columns[i], b)) for i in range(11)]
    q = _solve_square(normal, rhs)
    if q is None:
        raise ValueError("the normal equations DᵀD q = Dᵀb are singular: the points do not fix the camera")
    return q + [Fraction(1)]


def _consistent(C: list[list[Fraction]], p: list[Fraction]) -> bool:
    return all(sum(a * b for a, b in zip(row, p)) == 0 for row in C)


def unit_norm(C: list[list[Fraction]]) -> tuple[sympy.Expr, ...]:
    """min |C p| with |p| = 1: exact when the data are consistent (a 1-D null space), else the eigenvector
    of CᵀC for its smallest eigenvalue, to DIGITS digits; the sign is chosen so that a44 > 0."""
    reduced, pivots = _eliminate(C)
    if len(pivots) == 11:
        free = next(c for c in range(12) if c not in pivots)
        p = [Fraction(0)] * 12
        p[free] = Fraction(1)
        for row, c in zip(reduced, pivots):
            p[c] = -row[free]
        exact = [sympy.Rational(v.numerator, v.denominator) for v in p]
        norm = sympy.sqrt(sum(v**2 for v in exact))
        values = [sympy.radsimp(v / norm) for v in exact]
    else:
        # Noisy data: the eigenvector of CᵀC for its smallest eigenvalue, by inverse iteration from
        # the a44 = 1 solution (the eigenvalue is far below the next, so a few steps converge).
        rows = _integer_rows(C)
        columns = list(zip(*rows))
        with mpmath.workdps(40):
            CtC = mpmath.matrix([[sum(map(operator.mul, columns[i], columns[j])) for j in range(12)]
                                 for i in range(12)])
            x = mpmath.matrix([mpmath.mpf(v.numerator) / v.denominator for v in least_squares_a44(C)])
            for _ in range(4):
                x = mpmath.lu_solve(CtC, x)
                x = x / mpmath.norm(x)
            values = [sympy.Float(mpmath.nstr(x[i], DIGITS + 5), DIGITS) for i in range(12)]
    sign = next((1 if v > 0 else -1 for v in reversed(values) if v != 0), 1)
    return tuple(sign * v for v in values)


def _as_matrix(values: tuple[sympy.Expr, ...] | list[sympy.Expr]) -> sympy.ImmutableMatrix:
    return sympy.ImmutableMatrix(3, 4, list(values))


@functools.lru_cache(maxsize=64)
def calibrate(world: sympy.ImmutableMatrix, image: sympy.ImmutableMatrix,
              normalisation: str = "a44") -> sympy.ImmutableMatrix:
    """The 3x4 camera matrix (rows a1, a2, a4 of the lecture's A) by least squares."""
    C = system(world, image)
    if normalisation == "unit":
        return _as_matrix(unit_norm(C))
    q = least_squares_a44(C)
    if _consistent(C, q):
        return _as_matrix([sympy.Rational(v.numerator, v.denominator) for v in q])
    # Noisy data: the exact least-squares solution has fractions of a hundred digits, no answer a
    # student could compare with; DIGITS significant digits are far finer than its tolerance.
    return _as_matrix([sympy.Rational(v.numerator, v.denominator).evalf(DIGITS) for v in q[:11]] + [sympy.Integer(1)])


def check_correspondences(params: Params) -> list[tuple[str, str]]:
    """Problems with a calibration's world and image points, as (parameter, message)."""
    world, image = params["world"], params["image"]
    if world.cols != 3:
        return [("world", f"each world point needs 3 coordinates (X, Y, Z), got {world.cols}")]
    if image.cols != 2:
        return [("image", f"each image point needs 2 coordinates (x, y), got {image.cols}")]
    if world.rows != image.rows:
        return [("image", f"{image.rows} image points for {world.rows} world points; they must correspond one to one")]
    if world.rows < MINIMUM_POINTS:
        return [("world", f"{world.rows} points give {2 * world.rows} equations for 11 unknowns; the DLT needs "
                          f"at least {MINIMUM_POINTS} points")]
    try:
        homogeneous = [[_fractions(world[i, j]) for j in range(3)] + [Fraction(1)] for i in range(world.rows)]
        C = system(world, image)
    except ValueError as error:
        return [("world", str(error))]
    if rank(homogeneous) < 4:
        return [("world", "the world points are all coplanar: then the DLT has a family of solutions "
                          "(use a second plane or a 3D calibration object)")]
    if rank(C) < 11:
        return [("image", "the correspondences do not determine the camera (the system has rank below 11)")]
    return []


def _matrix_names(params: Params) -> dict[str, sympy.Expr]:
    """Formula names: the expected matrix's entries a11 .. a44, and each correspondence's coordinates."""
    M = calibrate(params["world"], params["image"], params["normalisation"])
    return dict(zip(UNKNOWNS, M))


_WORLD = Param("world", ParamType.MATRIX, "the world points, one [X, Y, Z] per row")
_IMAGE = Param("image", ParamType.MATRIX, "their image points, one [x, y] per row, in the same order")


@kind(
    params=(_WORLD, _IMAGE,
            Param("normalisation", ParamType.WORD, "a44: fix a44 = 1 and solve DᵀD q = Dᵀb; unit: |p| = 1, a44 > 0",
                  default="a44", choices=("a44", "unit"))),
    answer="matrix",
    check=check_correspondences,
    namespace=_matrix_names,
    homogeneous=frozenset({None}),
)
def dlt_calibration(params: Params) -> sympy.ImmutableMatrix:
    """The least-squares camera matrix [[a11 .. a14], [a21 .. a24], [a41 .. a44]] from n >= 6 correspondences."""
    return calibrate(params["world"], params["image"], params["normalisation"])


@kind(
    params=(Param("world", ParamType.VECTOR, "the world point (X, Y, Z)", length=3),
            Param("image", ParamType.VECTOR, "its image point (x, y)", length=2)),
    answer={"homogeneous": "matrix", "a44_fixed": "matrix"},
    homogeneous=frozenset({"homogeneous", "a44_fixed"}),
)
def dlt_equations(params: Params) -> dict[str, sympy.ImmutableMatrix]:
    """The 2x12 rows one correspondence adds to C p = 0, and the 2x11 rows and right side with a44 = 1."""
    (X, Y, Z), (x, y) = params["world"], params["image"]
    rows = sympy.ImmutableMatrix(dlt_row_pair(X, Y, Z, x, y))
    fixed = sympy.ImmutableMatrix(rows[:, :11].row_join(-rows[:, 11]))
    return {"homogeneous": rows, "a44_fixed": fixed}


@kind(
    params=(Param("n", ParamType.NUMBER, "the number of correspondences"),),
    answer={"equations": "number", "unknowns": "number", "minimum_points": "number", "enough": "choice"},
    choice_ids={"enough": ("yes", "no")},
    check=lambda params: [] if params["n"].is_Integer and params["n"] > 0 else [("n", "expected a positive whole number")],
    symbolic=False,  # `enough` compares n with 6
)
def dlt_point_count(params: Params) -> dict[str, object]:
    """2n equations for the 11 unknowns left once a44 = 1: at least 6 points are needed."""
    n = params["n"]
    return {"equations": 2 * n, "unknowns": sympy.Integer(11), "minimum_points": sympy.Integer(MINIMUM_POINTS),
            "enough": frozenset({"yes" if n >= MINIMUM_POINTS else "no"})}
