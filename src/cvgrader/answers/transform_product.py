"""Products of transforms (T R, T(-1, -2) R(-45), Rᵀ(P − T)), compared on random concrete transforms."""

from __future__ import annotations

import dataclasses
import random
from functools import lru_cache
from typing import Any

import sympy

from cvgrader.parsing import Expecting, FormatFailure, degrees_argument, describe_raw, evaluate, parse_matrix_expression
from cvgrader.parsing.held import Held
from cvgrader.core.transforms import ELEMENTARY, rotation, scaling, translation
from cvgrader.core.results import Shown
from cvgrader.core.model import AnswerSettings
from cvgrader.core.values import Factor, Product
from cvgrader.answers import tolerance as tol
from cvgrader.answers.base import GENERIC, AnswerType, Context, Match, ShapeError, answer_type
from cvgrader.answers.bounds import Undecided
from cvgrader.answers.numeric import TEXT_SCHEMA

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


def _trials(context: Context) -> list[dict[sympy.Basic, Any]]:
    """The concrete values every comparison gives the symbols: the same on every call, seeded.

    Matrix symbols get exact random transforms of their kind; the exercise's scalar symbols (R(θ))
    get random numbers, as for expressions.
    """
    return _trials_for(_trials_key(context))


def _trials_key(context: Context) -> tuple[Any, ...]:
    symbols = tuple(sorted(_symbols_of(context.expected).values(), key=str))
    scalars = tuple(sorted({symbol for symbol in context.exercise.symbols.values()}, key=str))
    return symbols, scalars, isinstance(context.expected, Product)


# The trials depend only on which symbols there are; making them (exact random rotations) cost
# more than comparing an answer, and every answer of a class asks for the same ones.
@lru_cache(maxsize=256)
def _trials_for(key: tuple[Any, ...]) -> list[dict[sympy.Basic, Any]]:
    symbols, scalars, planar = key
    generator = random.Random(1214)
    trials = []
    for _ in range(TRIALS if symbols or scalars else 1):
        values: dict[sympy.Basic, Any] = {symbol: _concrete(symbol, planar, generator) for symbol in symbols}
        values.update({symbol: generator.uniform(0.5, 1.5) for symbol in scalars})
        trials.append(values)
    return trials


# The key's (and a mistake's) values on the trials: the same for every answer compared with it.
@lru_cache(maxsize=1024)
def _target_values(target: Any, key: tuple[Any, ...]) -> tuple[Any, ...] | evaluate.NotComputable:
    try:
        return tuple(_value(target, values) for values in _trials_for(key))
    except evaluate.NotComputable as problem:
        return problem.with_traceback(None)  # kept: not the frames it was raised in


def _value(expression: Any, values: dict[sympy.Basic, Any]):
    """The numeric matrix expression stands for with these values; raises evaluate.NotComputable."""
    matrices = {symbol: value for symbol, value in values.items() if isinstance(symbol, sympy.MatrixSymbol)}
    point = {symbol: value for symbol, value in values.items() if not isinstance(symbol, sympy.MatrixSymbol)}
    return evaluate.settle(expression, point, matrices=matrices)


@answer_type
class TransformProductAnswer(AnswerType):
    name = "transform_product"
    example = "Write a product of transforms, e.g. T(1, 2) R(45) or R^T (P - T)."
    hint = "a product such as T(1, 2) R(45)"
    generic = ("given_back", "reversed_order")

    def conform(self, value: Any, context: Context) -> Any:
        if not isinstance(value, Product) and not getattr(value, "is_Matrix", False):
            raise ShapeError(f"expected a product of transforms or a matrix expression, got {type(value).__name__}")
        return value

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return TEXT_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        if not isinstance(raw, str):
            return FormatFailure("Write the product as text, e.g. T R or T(1, 2) R(45).", describe_raw(raw), None,
                                 self.example)
        # Constructors only where the answer is a product of 2D transforms; in Rᵀ(P − T), "R (" is
        # a product with a bracket, not a call.
        functions = FUNCTIONS if isinstance(context.expected, Product) else {}
        value = parse_matrix_expression(raw, matrices=_symbols_of(context.expected), functions=functions,
                                        symbols=context.exercise.symbols, expecting=Expecting("product"))
        if isinstance(value, FormatFailure):
            return value if value.example else dataclasses.replace(value, example=self.example)
        # Tried once on the first concrete transforms, so that an answer too large to check is told
        # so now, while the student can still simplify it.
        try:
            _value(value, _trials(context)[0])
        except evaluate.TooLarge:
            return FormatFailure("Your product is too large to check: simplify it.", raw, None,
                                 "Combine repeated factors: R(1)^64 R(1)^64 is R(128).")
        except evaluate.TooMuchWork:
            return FormatFailure("Your product has too many factors to check: simplify it.", raw, None,
                                 "Combine repeated factors: R(1)^64 R(1)^64 is R(128).")
        except evaluate.Imprecise:
            return FormatFailure("Your product cannot be computed reliably (it is nearly singular, or large "
                                 "terms cancel): simplify it.", raw, None, self.example)
        except evaluate.NotComputable:
            pass  # undefined for these transforms only (a singular sum of them): graded as usual
        return value

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        target_expression = as_matrix_expression(target)
        if getattr(answer, "shape", None) != getattr(target_expression, "shape", None):
            return Match(False)
        key = _trials_key(context)
        try:
            targets = _target_values(target_expression, key)
        except TypeError:  # an unhashable (mutable) matrix: worked out afresh
            targets = _target_values.__wrapped__(target_expression, key)
        if isinstance(targets, evaluate.NotComputable):
            raise Undecided("the expected transform could not be computed") from targets
        for values, e in zip(_trials_for(key), targets):
            try:
                a = _value(answer, values)
            except evaluate.Undefined:
                return Match(False)  # e.g. the inverse of a matrix that has none, where the key has a value
            except evaluate.NotComputable:
                raise Undecided("your product could not be computed for every set of test transforms") from None
            if (a.rows, a.cols) != (e.rows, e.cols):
                return Match(False)
            if not all(tol.within(a[i, j], e[i, j], context.tolerance)
                       for i in range(e.rows) for j in range(e.cols)):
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
    if isinstance(value, (Product, Factor, Held)):
        return (value.text() if isinstance(value, Held) else str(value)), value.latex()
    return sympy.sstr(value), sympy.latex(value)
