"""Numeric closeness under a tolerance, and equivalence of expressions with free symbols."""

from __future__ import annotations

import cmath
import functools
import math
import random
import time

import mpmath
import sympy

from ..model import Tolerance, ToleranceMode

# Expressions with free symbols are compared at random points; a fixed seed keeps a verdict
# reproducible, and the budget keeps a pathological answer from stalling a whole class's run.
RANDOM_POINTS = 6
EQUIVALENCE_BUDGET_SECONDS = 0.5
_PRECISION = 20  # digits; tolerances are far coarser, and more digits cost evalf time


@functools.lru_cache(maxsize=4096)
def numeric(value: sympy.Expr) -> complex | None:
    """A value as a complex number, or None if it has free symbols or is not finite.

    Memoised: one grading asks for the same expected entries again for every detector it tries.
    """
    if value.is_Rational:
        # Most answers and keys are integers and fractions: no need for arbitrary-precision evalf.
        return complex(value.p / value.q) if abs(value.p) < 10**300 and value.q < 10**300 else None
    if value.free_symbols:
        return None
    try:
        number = complex(sympy.N(value, _PRECISION))
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number.real) and math.isfinite(number.imag) else None


def close(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> bool:
    """Whether a constant answer is within tolerance of a constant expected value."""
    if answer == expected:
        return True
    a, e = numeric(answer), numeric(expected)
    if a is None or e is None:
        return False
    return within(a, e, tolerance)


def within(a: complex, e: complex, tolerance: Tolerance) -> bool:
    error = abs(a - e)
    if error <= tolerance.absolute:
        return True
    if tolerance.mode is ToleranceMode.RELATIVE:
        return error <= tolerance.value * abs(e)
    if tolerance.mode is ToleranceMode.ABSOLUTE:
        return error <= tolerance.value
    if tolerance.mode is ToleranceMode.DECIMALS:
        return error <= 0.5 * 10 ** (-int(tolerance.value)) * (1 + 1e-9)
    # significant figures: a half unit in the last significant place of the expected value
    if e == 0:
        return error <= tolerance.absolute
    place = math.floor(math.log10(abs(e))) - int(tolerance.value) + 1
    return error <= 0.5 * 10**place * (1 + 1e-9)


def equivalent(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> bool:
    """Equal as functions of their symbols: structurally, by expansion, or at every random point."""
    if answer == expected:
        return True
    symbols = sorted(answer.free_symbols | expected.free_symbols, key=str)
    if not symbols:
        return close(answer, expected, tolerance)
    deadline = time.perf_counter() + EQUIVALENCE_BUDGET_SECONDS
    generator = random.Random(20261214)
    agreed = tried = 0
    # Random points first: most wrong answers differ at the first one, and agreement at several
    # random points is what establishes equivalence of the functions that appear here.
    while agreed < RANDOM_POINTS and tried < RANDOM_POINTS * 3 and time.perf_counter() < deadline:
        tried += 1
        point = _random_point(symbols, generator)
        a, e = _at(answer, point), _at(expected, point)
        if a is None or e is None:
            continue  # outside a domain (a log of a negative, a division by zero): try another point
        if not within(a, e, tolerance):
            return False
        agreed += 1
    if agreed == RANDOM_POINTS:
        return True
    # The points were inconclusive (out of budget, or outside the domain): fall back on algebra.
    try:
        return sympy.expand(answer - expected) == 0
    except (TypeError, ValueError, RecursionError):
        return False


def _random_point(symbols: list[sympy.Symbol], generator: random.Random) -> dict[sympy.Symbol, float]:
    # Positive values between 0.5 and 1.5 keep sqrt and log real, and stay away from the special
    # values (0, 1) where wrong formulas often agree with right ones.
    return {symbol: generator.uniform(0.5, 1.5) for symbol in symbols}


_FLOAT_FUNCTIONS = {sympy.sin: cmath.sin, sympy.cos: cmath.cos, sympy.tan: cmath.tan, sympy.asin: cmath.asin,
                    sympy.acos: cmath.acos, sympy.atan: cmath.atan, sympy.exp: cmath.exp, sympy.log: cmath.log,
                    sympy.Abs: abs}


def _at(expression: sympy.Expr, point: dict[sympy.Symbol, float]) -> complex | None:
    """The value at a point in double precision: an order of magnitude cheaper than SymPy's evalf,
    and at random points, away from cancellation, precise far beyond any tolerance."""
    try:
        value = _float_eval(expression, point)
    except (TypeError, ValueError, ZeroDivisionError, OverflowError, KeyError):
        value = None
    if value is None:  # something the float walker does not know: let SymPy evaluate it
        try:
            with mpmath.workdps(_PRECISION):
                return numeric(expression.xreplace({s: sympy.Float(v, _PRECISION) for s, v in point.items()}))
        except (TypeError, ValueError, ZeroDivisionError, OverflowError):
            return None
    return value if cmath.isfinite(value) else None


def _float_eval(expression: sympy.Basic, point: dict[sympy.Symbol, float]) -> complex | None:
    if expression.is_Symbol:
        return complex(point[expression])
    if expression.is_Rational:
        return complex(expression.p / expression.q)
    if expression.is_Number or expression.is_NumberSymbol:
        return complex(expression)
    if expression.is_Add or expression.is_Mul:
        values = [_float_eval(arg, point) for arg in expression.args]
        if None in values:
            return None
        result = values[0]
        for value in values[1:]:
            result = result + value if expression.is_Add else result * value
        return result
    if expression.is_Pow:
        base, exponent = (_float_eval(arg, point) for arg in expression.args)
        if base is None or exponent is None:
            return None
        return base**exponent
    function = _FLOAT_FUNCTIONS.get(expression.func)
    if function is not None and len(expression.args) == 1:
        argument = _float_eval(expression.args[0], point)
        return None if argument is None else complex(function(argument))
    return None


def rounded(value: complex, sigfigs: int) -> float:
    """The real part of value rounded to `sigfigs` significant figures."""
    real = value.real
    if real == 0:
        return 0.0
    return round(real, sigfigs - 1 - math.floor(math.log10(abs(real))))
