"""The formula language of formula specs: exact values, the course's functions, faults pointed at, work bounded."""

from __future__ import annotations

import numpy as np
import pytest
import sympy

from cvgrader.parsing import FormatFailure
from cvgrader.parsing.formulas import FUNCTION_DOCS, MAX_ENTRIES, evaluate, signature

M = sympy.ImmutableMatrix
VALUES = {
    "K": M([[800, 0, 320], [0, 800, 240], [0, 0, 1]]),
    "d": M([1, -1, 2]),
    "p": M([1, 2]),
    "q": M([4, 3]),
    "a": sympy.Integer(30),
    "B": M([[2, 1, 0, 0], [1, 3, 1, 0], [0, 1, 4, 1], [0, 0, 1, 5]]),
}
K = np.array(VALUES["K"], dtype=float)
D, P, Q = (np.array(VALUES[name], dtype=float).reshape(-1) for name in ("d", "p", "q"))


def value(text: str) -> object:
    result = evaluate(text, VALUES)
    assert not isinstance(result, FormatFailure), result.message
    return result.value


def floats(exact: object) -> np.ndarray:
    return np.array(sympy.N(exact), dtype=float).reshape(-1) if isinstance(exact, sympy.MatrixBase) \
        else np.array([float(exact)])


def rotation_z(degrees: float) -> np.ndarray:
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


# Each formula beside the same computation in numpy.
CASES = [
    ("dehom(K d)", (K @ D)[:2] / (K @ D)[2]),
    ("K*d", K @ D),
    ("cross(hom(p), hom(q))", np.cross(np.append(P, 1), np.append(Q, 1))),
    ("dot(p, q)", P @ Q),
    ("p^T q", P @ Q),
    ("norm(d)", np.linalg.norm(D)),
    ("det(K)", np.linalg.det(K)),
    ("inv(K)^T", np.linalg.inv(K).T),
    ("K^-1 K", np.eye(3)),
    ("K^2", K @ K),
    ("transpose(K) - K^T", np.zeros((3, 3))),
    ("hcat(K, d)", np.hstack([K, D.reshape(3, 1)])),
    ("vcat(p, q)", np.concatenate([P, Q])),
    ("vcat(p^T, q^T)", np.vstack([P, Q])),
    ("[p, q]", np.vstack([P, Q])),
    ("[[1, 2], [3, 4]]", np.array([[1, 2], [3, 4]])),
    ("entry(K, 1, 3) + entry(d, 3)", 322),
    ("row(K, 2)", K[1]),
    ("col(K, 3)", K[:, 2]),
    ("reshape([1, 2, 3, 4, 5, 6], 2, 3)", np.arange(1, 7).reshape(2, 3)),
    ("solve(inv(K), d)", K @ D),
    ("null([[1, 1, 0], [0, 1, 1]])", np.array([1, -1, 1])),
    ("sin(a) + cos(60) + tan(45°)", 2),
    ("asin(1/2) + atan2(1, 1)", 75),
    ("R(a)", np.array([[np.sqrt(3) / 2, -0.5, 0], [0.5, np.sqrt(3) / 2, 0], [0, 0, 1]])),
    ("T(1, 2) S(3, 4)", np.array([[3, 0, 1], [0, 4, 2], [0, 0, 1]])),
    ("Rz(a) T3(1, 2, 3) S3(2, 2, 2)", rotation_z(30) @ np.array([[2, 0, 0, 1], [0, 2, 0, 2], [0, 0, 2, 3],
                                                               [0, 0, 0, 1]])),
    ("linear(Rx(90))", np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]])),
    ("inv(B)", np.linalg.inv(np.array(VALUES["B"], dtype=float))),
    ("sqrt(abs(-16)) + 2 pi", 4 + 2 * np.pi),
]


@pytest.mark.parametrize(("text", "want"), CASES, ids=[text for text, _ in CASES])
def test_each_formula_is_what_numpy_computes(text, want):
    np.testing.assert_allclose(floats(value(text)), np.ravel(want), atol=1e-9)


def test_values_stay_exact():
    assert value("dehom([1, 2, 3])") == M([sympy.Rational(1, 3), sympy.Rational(2, 3)])
    assert value("cos(30)") == sympy.sqrt(3) / 2
    assert value("dot(p, q)") == 10 and isinstance(value("p^T q"), sympy.Integer)  # a 1×1 product is a number


FAULTS = [
    ("K d + p", "You cannot add or subtract K d (3×1) and p (2×1): their shapes differ.", 4),
    ("crss(p, q)", "You wrote 'crss', which is no parameter, step or function here. Did you mean 'cross'?", 0),
    ("dehom([1, 2, 0])", "divides by its last entry, which is 0: the point is at infinity.", 6),
    ("inv([[1, 2], [2, 4]])", "has no inverse (its determinant is 0).", 4),
    ("cross(p, q)", "cross() needs a 3-vector, but p has 2 entries.", 6),
    ("dot(p, d)", "dot() needs vectors of one length, not 2 and 3.", 0),
    ("entry(d, 4)", "The index 4 must be a whole number from 1 to 3.", 9),
    ("solve([[1, 2], [2, 4]], [1, 1])", "is singular: the system has no unique solution.", 6),
    ("null(K)", "null() needs a null space of one direction, but that of K has 0.", 5),
    ("hcat(K, p)", "hcat() needs blocks with as many rows each: 3×3, 2×1.", 0),
    ("reshape(d, 2, 2)", "reshape() cannot make 3 entries into a 2×2 matrix.", 0),
    ("det(hcat(K, d))", "det() needs a square matrix", 4),
    ("dot(p, q, d)", "'dot' takes 2 arguments, but you gave 3.", 0),
    ("__import__('os')", "You wrote the character", None),
]


@pytest.mark.parametrize(("text", "message", "offset"), FAULTS, ids=[text for text, _, _ in FAULTS])
def test_a_fault_is_pointed_at_with_what_to_do(text, message, offset):
    failure = evaluate(text, VALUES)
    assert isinstance(failure, FormatFailure)
    assert message in failure.message
    if offset is not None:
        assert failure.offset == offset


def test_big_matrices_are_refused_before_they_are_built():
    column = "[" + ", ".join(["1"] * 16) + "]"
    square = f"hcat({', '.join([column] * 16)})"  # 16×16: as big as a matrix may be
    assert not isinstance(evaluate(square, VALUES), FormatFailure)
    failure = evaluate(f"vcat({square}, {column}^T)", VALUES)
    assert isinstance(failure, FormatFailure) and f"at most {MAX_ENTRIES} entries" in failure.message
    thirteen = "hcat(" + ", ".join(["vcat(" + ", ".join(["1"] * 13) + ")"] * 13) + ")"
    failure = evaluate(f"inv({thirteen})", VALUES)
    assert isinstance(failure, FormatFailure) and "at most 12 rows and columns" in failure.message
    assert "at most 16" in evaluate("K^17", VALUES).message


def test_large_solves_are_left_to_numbers_and_flagged_heavy():
    assert evaluate("inv(B)", VALUES).heavy and not evaluate("inv(K)", VALUES).heavy
    symbols = {"X": M(4, 4, sympy.symbols("x0:16"))}
    failure = evaluate("inv(X)", symbols)
    assert isinstance(failure, FormatFailure) and "it needs numbers" in failure.message
    small = evaluate("inv(linear(X))", symbols)  # 3×3 of symbols: cheap enough to solve once for all variants
    assert not isinstance(small, FormatFailure) and not small.heavy
    # Elimination with symbols assumes nonzero pivots: solve and null take numbers only.
    assert "needs numbers, not symbols" in evaluate("solve(linear(X), [1, 2, 3])", symbols).message
    assert evaluate("solve([[2, 0], [0, 4]], [2, 2])", VALUES).heavy


def test_a_formula_reports_the_names_it_read():
    assert evaluate("dehom(K d) + p", VALUES).names == {"K", "d", "p"}


def test_every_documented_function_is_callable():
    names = {piece.split("(")[0].strip() for call, _ in FUNCTION_DOCS for piece in signature(call).split(";")}
    for name in names:
        failure = evaluate(f"{name}()", VALUES)
        # empty brackets are refused by the grammar, not as an unknown name: each name is known
        assert isinstance(failure, FormatFailure) and "empty brackets" in failure.message, name


def test_a_huge_angle_is_refused_before_its_trigonometry_is_worked_out():
    failure = evaluate("sin(10^7)", VALUES)
    assert isinstance(failure, FormatFailure) and "is too large: keep it between -1,000,000 and 1,000,000" in failure.message
    assert value("cos(360 * 1000)") == 1
