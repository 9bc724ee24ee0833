"""Products of 2D transforms and matrix expressions via parse_matrix_expression."""

import pytest
import sympy

from cvgrader.parsing import FormatFailure, degrees_argument, evaluate, parse_matrix_expression
from cvgrader.parsing.held import Held


def translation(tx, ty):
    return sympy.ImmutableMatrix([[1, 0, tx], [0, 1, ty], [0, 0, 1]])


def rotation(angle):
    theta = degrees_argument(angle) * sympy.pi / 180
    c, s = sympy.cos(theta), sympy.sin(theta)
    return sympy.ImmutableMatrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def scaling(sx, sy):
    return sympy.ImmutableMatrix([[sx, 0, 0], [0, sy, 0], [0, 0, 1]])


R3, T3, P3 = sympy.MatrixSymbol("R", 3, 3), sympy.MatrixSymbol("T", 3, 3), sympy.MatrixSymbol("P", 3, 1)
V2 = sympy.MatrixSymbol("v", 2, 1)
TRANSFORMS = {"R": R3, "T": T3, "P": P3, "v": V2}
CONSTRUCTORS = {"T": translation, "R": rotation, "S": scaling}
theta = sympy.Symbol("theta")

# Frame change: R is a 2x2 rotation, P and T are 2x1 points.
R2, P2, T2 = sympy.MatrixSymbol("R", 2, 2), sympy.MatrixSymbol("P", 2, 1), sympy.MatrixSymbol("T", 2, 1)
FRAME = {"R": R2, "P": P2, "T": T2}


def transforms(text):
    return parse_matrix_expression(text, matrices=TRANSFORMS, functions=CONSTRUCTORS, symbols={"θ": theta})


def matrices_equal(a, b) -> bool:
    if isinstance(a, Held):  # held unevaluated (an inverse of a non-rational matrix): compare numerically
        a_value, b_value = evaluate.settle(a), evaluate.settle(sympy.ImmutableMatrix(b))
        return all(abs(a_value[i, j] - b_value[i, j]) < 1e-20 for i in range(3) for j in range(3))
    difference = sympy.ImmutableMatrix(a) - sympy.ImmutableMatrix(b)
    return all(sympy.simplify(entry) == 0 for entry in difference)


CONCRETE = [
    ("T(-1, -2) R(-45)", translation(-1, -2) * rotation(-45)),
    ("T(-1,-2)*R(-45)", translation(-1, -2) * rotation(-45)),
    ("R(-45°)*T(-1,-2)", rotation(-45) * translation(-1, -2)),
    ("R(−45°) @ T(−1, −2)", rotation(-45) * translation(-1, -2)),
    ("R(pi/4)", rotation(45)),
    ("T(1,2)^-1", translation(-1, -2)),
    ("T(1,2)^(-1)", translation(-1, -2)),
    ("T(1,2)⁻¹", translation(-1, -2)),
    ("T(1,2)**-1", translation(-1, -2)),
    ("inv(R(45))", rotation(-45)),
    ("transpose(R(45))", rotation(-45)),
    ("R(45)ᵀ", rotation(-45)),
    ("R(30)^T", rotation(-30)),
    ("S(2, 3) T(1, 1)", scaling(2, 3) * translation(1, 1)),
    ("2 S(1, 1)", 2 * sympy.eye(3)),
    ("R(90)^2", rotation(180)),
    ("R(45) × T(1/2, 0.5)", rotation(45) * translation(sympy.Rational(1, 2), sympy.Rational(1, 2))),
]


@pytest.mark.parametrize(("text", "expected"), CONCRETE)
def test_concrete_products(text, expected):
    value = transforms(text)
    assert not isinstance(value, FormatFailure), value
    assert matrices_equal(value, expected)


SYMBOLIC = [
    ("T R", T3 * R3),
    ("TR", T3 * R3),
    ("T*R", T3 * R3),
    ("T·R", T3 * R3),
    ("T × R", T3 * R3),
    ("R^-1", R3.I),
    ("R⁻¹ T", R3.I * T3),
    ("inv(R)", R3.I),
    ("R^T", R3.T),
    ("Rᵀ", R3.T),
    ("transpose(R)", R3.T),
    ("R P", R3 * P3),
    ("T R P", T3 * R3 * P3),
    ("2R", 2 * R3),
    ("R/2", R3 / 2),
    ("-R", -R3),
    ("R + T", R3 + T3),
    ("R - T", R3 - T3),
    ("T^2", sympy.MatPow(T3, 2)),
]


@pytest.mark.parametrize(("text", "expected"), SYMBOLIC)
def test_symbolic_products(text, expected):
    assert transforms(text) == expected


@pytest.mark.parametrize("text", ["R^T (P - T)", "Rᵀ(P − T)", "R^T*(P-T)", "transpose(R) (P - T)", "R^T P - R^T T"])
def test_frame_change(text):
    value = parse_matrix_expression(text, matrices=FRAME)
    assert not isinstance(value, FormatFailure), value
    assert sympy.expand(value - R2.T * (P2 - T2)) == sympy.ZeroMatrix(2, 1) or value == R2.T * (P2 - T2) \
        or value == R2.T * P2 - R2.T * T2


def test_mixed_symbol_and_constructor():
    value = transforms("R(45) T(1, 2) P")
    assert value == rotation(45) * translation(1, 2) * P3


def test_constructor_receives_symbol_argument():
    assert matrices_equal(transforms("R(θ)"), rotation(theta))
    assert matrices_equal(transforms("R(θ°)"), rotation(theta))


REFUSED = [
    ("R v", "You multiplied R (3×3) by v (2×1)", 2),
    ("R + P", "shapes differ", 2),
    ("R + 2", "number 2 and the matrix R", 2),
    ("P / R", "divide by the matrix R", 2),
    ("P^2", "not square", 0),
    ("inv(P)", "not square", 4),
    ("R^(1/2)", "whole-number power", 2),
    ("R^100", "too large", 2),
    ("2^R", "matrix as a power", 2),
    ("sqrt(R)", "take sqrt of the matrix R", 5),
    ("T(1)", "takes 2 values, but you gave 1", 0),
    ("T(R)", "takes numbers", 2),
    ("S(0, 0)^-1", "no inverse", 0),
    ("inv(2)", "takes one matrix", 0),
    ("2", "single number", None),
    ("Q", "You wrote 'Q'", 0),
    ("T, R", "in a list", 0),
    ("R°", "degree sign", 1),
    ("T R (", "ends too early", 5),
    ("(T R", "never closed", 0),
]


@pytest.mark.parametrize(("text", "fragment", "offset"), REFUSED)
def test_refused_matrix_expressions(text, fragment, offset):
    failure = transforms(text)
    assert isinstance(failure, FormatFailure), failure
    assert fragment in failure.message
    assert failure.offset == offset


def test_call_versus_product_needs_explicit_star():
    failure = parse_matrix_expression("R (P - T)", matrices={**FRAME}, functions={"R": rotation})
    assert isinstance(failure, FormatFailure) and "R*(P - T)" in failure.example


def test_column_vector_literal():
    assert transforms("R [1, 2, 1]") == R3 * sympy.ImmutableMatrix([1, 2, 1])


@pytest.mark.parametrize(("angle", "degrees"), [
    (sympy.pi / 4, 45), (-sympy.pi / 4, -45), (sympy.Integer(45), 45), (sympy.Integer(0), 0),
    (theta, theta), (theta * sympy.pi / 180, theta), (sympy.Rational(61, 2), sympy.Rational(61, 2)),
])
def test_degrees_argument(angle, degrees):
    assert degrees_argument(angle) == degrees
