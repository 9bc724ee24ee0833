"""Products of transforms (T R, T(-1, -2) R(-45), Rᵀ(P − T)), compared on random concrete transforms."""

from __future__ import annotations

import random
from typing import Any

import sympy

from ..transforms import ELEMENTARY, rotation, scaling, translation
from ..parsing import FormatFailure, degrees_argument, parse_matrix_expression
from ..results import Shown
from ..model import AnswerSettings
from ..values import Factor, Product
from . import tolerance as tol
from .base import GENERIC, AnswerType, Context, Match, ShapeError, answer_type
from .numeric import TEXT_SCHEMA

TRIALS = 3
# Constructors a student may write; R takes degrees whether or not the student adds a ° sign.
FUNCTIONS = {"T": translation, "S": scaling, "R": lambda angle: rotation(degrees_argument(angle))}


def _symbols_of(expected: Any) -> dict[str, sympy.MatrixSymbol]:
    if isinstance(expected, Product):
        return {factor.name: sympy.MatrixSymbol(factor.name, 3, 3) for factor in expected.factors if not factor.args}
    return {symbol.name: symbol for symbol in expected.free_symbols if isinstance(symbol, sympy.MatrixSymbol)}


def as_matrix_expression(value: Any) -> Any:
    """A Product as a SymPy matrix expression: symbols stay symbols, T(1, 2) becomes its matrix."""
    if not isinstance(value, Product):
        return value
    factors = []
    for factor in value.factors:
        matrix = ELEMENTARY[factor.name](*factor.args) if factor.args else sympy.MatrixSymbol(factor.name, 3, 3)
        if factor.transpose:
            matrix = matrix.T
        if factor.inverse:
            matrix = matrix.inv() if factor.args else sympy.Inverse(matrix)
        factors.append(matrix)
    return sympy.MatMul(*factors) if len(factors) > 1 else factors[0]


def _pythagorean(generator: random.Random) -> tuple[sympy.Rational, sympy.Rational]:
    m, n = generator.randint(2, 9), generator.randint(1, 8)
    m, n = max(m, n + 1), min(m - 1, n) if m > n else n
    a, b, c = m * m - n * n, 2 * m * n, m * m + n * n
    sign = generator.choice([1, -1])
    return sympy.Rational(a, c), sympy.Rational(sign * b, c)


def _concrete(symbol: sympy.MatrixSymbol, planar: bool, generator: random.Random) -> sympy.ImmutableMatrix:
    """An exact random matrix that behaves like the transform its letter names (R orthogonal, ...)."""
    rows, cols = symbol.shape
    ints = lambda: sympy.Integer(generator.choice([-5, -4, -3, -2, 2, 3, 4, 5, 7]))  # noqa: E731
    if symbol.name == "R" and (rows, cols) == (3, 3):
        if planar:
            c, s = _pythagorean(generator)
            return sympy.ImmutableMatrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        # Cayley transform of a skew-symmetric matrix: an exact rational rotation.
        a, b, c = (sympy.Rational(generator.randint(-4, 4), generator.randint(1, 4)) for _ in range(3))
        skew = sympy.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])
        return sympy.ImmutableMatrix((sympy.eye(3) - skew).inv() * (sympy.eye(3) + skew))
    if planar and symbol.name == "T" and (rows, cols) == (3, 3):
        return translation(ints(), ints())
    if planar and symbol.name == "S" and (rows, cols) == (3, 3):
        return scaling(ints(), ints())
    return sympy.ImmutableMatrix(rows, cols, lambda i, j: ints())


def _evaluate(expression: Any, values: dict[sympy.MatrixSymbol, sympy.ImmutableMatrix]) -> sympy.ImmutableMatrix | None:
    try:
        result = expression.xreplace(values) if values else expression
        result = result.doit() if hasattr(result, "doit") else result
        return sympy.ImmutableMatrix(result.as_explicit() if hasattr(result, "as_explicit") else result)
    except (ValueError, TypeError, ArithmeticError, sympy.matrices.exceptions.NonInvertibleMatrixError):
        return None


@answer_type
class TransformProductAnswer(AnswerType):
    name = "transform_product"
    example = "Write a product of transforms, e.g. T(1, 2) R(45) or R^T (P - T)."
    hint = "a product such as T(1, 2) R(45)"
    generic = ("reversed_order",)

    def conform(self, value: Any, context: Context) -> Any:
        if not isinstance(value, Product) and not getattr(value, "is_Matrix", False):
            raise ShapeError(f"expected a product of transforms or a matrix expression, got {type(value).__name__}")
        return value

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return TEXT_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        if not isinstance(raw, str):
            return FormatFailure("Write the product as text, e.g. T R or T(1, 2) R(45).", str(raw), None, self.example)
        # Constructors only where the answer is a product of 2D transforms; in Rᵀ(P − T), "R (" is
        # a product with a bracket, not a call.
        functions = FUNCTIONS if isinstance(context.expected, Product) else {}
        return parse_matrix_expression(raw, matrices=_symbols_of(context.expected), functions=functions,
                                       symbols=context.exercise.symbols)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        target_expression = as_matrix_expression(target)
        if getattr(answer, "shape", None) != getattr(target_expression, "shape", None):
            return Match(False)
        symbols = sorted(_symbols_of(context.expected).values(), key=str)
        planar = isinstance(context.expected, Product)
        generator = random.Random(1214)
        for _ in range(TRIALS if symbols else 1):
            values = {symbol: _concrete(symbol, planar, generator) for symbol in symbols}
            a, e = _evaluate(answer, values), _evaluate(target_expression, values)
            if a is None or e is None or a.shape != e.shape:
                return Match(False)
            if not all(tol.close(x, y, context.tolerance) for x, y in zip(a, e)):
                return Match(False)
        return Match(True)

    def detectors(self, answer: Any, context: Context):
        expected = context.expected
        if isinstance(expected, Product) and len(expected.factors) > 1:
            if self.match(answer, Product(tuple(reversed(expected.factors))), context).equal:
                yield GENERIC["reversed_order"].found()

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        return "Your product is not the expected transform: it moves points differently."

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, _product_forms)


def _product_forms(value: Any) -> tuple[str, str]:
    if isinstance(value, (Product, Factor)):
        return str(value), value.latex()
    return sympy.sstr(value), sympy.latex(value)
