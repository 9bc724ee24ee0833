"""Numeric closeness under a tolerance, and equivalence of expressions, decided by counts of work, never time."""

from __future__ import annotations

import functools
import math
import random

import mpmath
import sympy

from cvgrader.core.model import Tolerance, ToleranceMode
from cvgrader.parsing import evaluate
from cvgrader.parsing.evaluate import is_real
from cvgrader.answers.bounds import Undecided

# Expressions with free symbols are compared at seeded random points: a fixed number that must
# agree, out of a fixed number tried, so a verdict is the same on every machine however loaded.
RANDOM_POINTS = 6
MAX_POINTS = 18
MAX_EXPANDED_TERMS = 400  # the algebraic fallback expands only what stays this small
SEED = 20261214

__all__ = ["MAX_POINTS", "RANDOM_POINTS", "SEED", "Undecided", "answer_number", "close", "equivalent", "is_real",
           "numeric", "rounded", "within"]


@functools.lru_cache(maxsize=4096)
def numeric(value: sympy.Expr):
    """The value of a trusted constant (a key, a mistake) as an mpf or mpc, or None if it has free
    symbols or cannot be computed.

    Memoised: one grading asks for the same expected entries again for every detector it tries.
    """
    if value.free_symbols:
        return None
    try:
        return evaluate.settle(value)
    except (evaluate.Unsupported, evaluate.Imprecise):
        return _trusted_evalf(value)  # a key is trusted with SymPy's adaptive precision
    except evaluate.NotComputable:
        return None


@functools.lru_cache(maxsize=4096)
def answer_number(value: sympy.Expr):
    """The value of a constant built from a student's answer, as an mpf or mpc; None if it has free symbols.

    Raises Undecided if it cannot be computed within the evaluator's bounds (parsing refuses most
    such answers; a value derived from one, such as a ratio of two entries, may still be out of bounds).
    """
    if value.free_symbols:
        return None
    try:
        return evaluate.settle(value)
    except evaluate.NotComputable as problem:
        raise Undecided(_reason(problem)) from None


def _trusted_evalf(value: sympy.Expr, point: dict | None = None):
    """SymPy's own evaluation, for keys with functions the evaluator does not know; never for answers."""
    try:
        number = sympy.N(value.xreplace(point) if point else value, evaluate.HIGH_DPS)
        return mpmath.mpmathify(complex(number)) if not number.is_real else mpmath.mpf(float(number))
    except (TypeError, ValueError, ArithmeticError):
        return None


def close(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> bool:
    """Whether a constant answer is within tolerance of a constant expected value; raises Undecided."""
    if answer == expected:
        return True
    a, e = answer_number(answer), numeric(expected)
    if e is None and not expected.free_symbols:
        raise Undecided("the expected value could not be computed")
    if a is None or e is None:
        return False
    return within(a, e, tolerance)


def within(a, e, tolerance: Tolerance) -> bool:
    """Whether a is within tolerance of e; a value that is not real is never within tolerance of a real one."""
    if not is_real(a) or not is_real(e):
        return False  # moduli of complex numbers are never compared: 30 + 1e-9i is not 30
    a, e = a.real, e.real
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
    place = int(mpmath.floor(mpmath.log10(abs(e)))) - int(tolerance.value) + 1
    return error <= 0.5 * mpmath.mpf(10) ** place * (1 + 1e-9)


def equivalent(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> bool:
    """Whether two expressions are equal as functions of their symbols.

    True when they agree at RANDOM_POINTS seeded random points (or, where too few points are in
    both domains, when a bounded expansion of their difference is zero); False as soon as they
    differ at a point. Raises Undecided when neither decides: an answer is never wrong for want
    of a proof.
    """
    if answer == expected:
        return True
    symbols = sorted(answer.free_symbols | expected.free_symbols, key=str)
    if not symbols:
        return close(answer, expected, tolerance)
    generator = random.Random(SEED)
    agreed = 0
    # Random points first: most wrong answers differ at the first one, and agreement at several
    # random points is what establishes equivalence of the functions that appear here.
    for _ in range(MAX_POINTS):
        point = _random_point(symbols, generator)
        e = _expected_at(expected, point)
        if e is None:
            continue  # outside the expected value's domain (a log of a negative): try another point
        a = _answer_at(answer, point)
        if a is None:
            continue  # the answer cannot be computed here (a division by zero at this very point)
        if not within(a, e, tolerance):
            return False
        agreed += 1
        if agreed == RANDOM_POINTS:
            return True
    if _expands_to_zero(answer - expected):
        return True
    raise Undecided("your expression could not be compared with the expected one at enough points")


def _random_point(symbols: list[sympy.Symbol], generator: random.Random) -> dict[sympy.Symbol, float]:
    # Positive values between 0.5 and 1.5 keep sqrt and log real, and stay away from the special
    # values (0, 1) where wrong formulas often agree with right ones.
    return {symbol: generator.uniform(0.5, 1.5) for symbol in symbols}


def _expected_at(expected: sympy.Expr, point: dict[sympy.Symbol, float]):
    try:
        value = evaluate.settle(expected, point)
    except (evaluate.Unsupported, evaluate.Imprecise):
        value = _trusted_evalf(expected, {symbol: sympy.Float(v, evaluate.HIGH_DPS) for symbol, v in point.items()})
    except evaluate.NotComputable:
        return None
    return value if value is not None and is_real(value) else None


def _answer_at(answer: sympy.Expr, point: dict[sympy.Symbol, float]):
    try:
        return evaluate.settle(answer, point)
    except evaluate.NotComputable:
        return None


def _expands_to_zero(difference: sympy.Expr) -> bool:
    """Whether expand() makes the difference 0, tried only where the expansion stays small."""
    if _expanded_terms(difference, MAX_EXPANDED_TERMS) > MAX_EXPANDED_TERMS:
        return False
    try:
        return sympy.expand(difference) == 0
    except Exception:  # noqa: BLE001 - whatever SymPy raises, the expansion decided nothing
        return False


def _expanded_terms(expr: sympy.Basic, limit: int) -> int:
    """An upper estimate of the terms expand() gives, stopping once it passes limit.

    Products multiply term counts and integer powers give multinomial counts, so (a + b + c)^64 is
    known to be too large before it is expanded.
    """
    if expr.is_Add:
        total = 0
        for arg in expr.args:
            total += _expanded_terms(arg, limit)
            if total > limit:
                return limit + 1
        return total
    if expr.is_Mul:
        total = 1
        for arg in expr.args:
            total *= _expanded_terms(arg, limit)
            if total > limit:
                return limit + 1
        return total
    if expr.is_Pow:
        base = _expanded_terms(expr.base, limit)
        exponent = expr.exp
        if exponent.is_Integer and base > 1:
            n = abs(int(exponent))
            terms = math.comb(base + n - 1, n) if n <= limit else limit + 1
            return terms if terms <= limit else limit + 1
        return 1 if _expanded_terms(exponent, limit) <= limit and base <= limit else limit + 1
    for arg in expr.args:  # a function's argument is expanded too, but stays one term outside it
        if _expanded_terms(arg, limit) > limit:
            return limit + 1
    return 1


def _reason(problem: evaluate.NotComputable) -> str:
    if isinstance(problem, evaluate.Imprecise):
        return "part of your answer could not be computed reliably, because large terms in it cancel"
    if isinstance(problem, evaluate.Undefined):
        return "part of your answer is undefined"
    return "part of your answer is too large to compute"


def rounded(value, sigfigs: int) -> float:
    """The real part of value rounded to `sigfigs` significant figures."""
    real = float(value.real)
    if real == 0:
        return 0.0
    return round(real, sigfigs - 1 - math.floor(math.log10(abs(real))))
