"""Numeric values of parsed answers at two fixed precisions, bounded in magnitude and in work."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import mpmath
import sympy

from cvgrader.parsing.held import Held

# Two fixed precisions: a value is trusted only where both agree, so a cancellation that a fixed
# precision gets wrong is noticed instead of being graded (SymPy's evalf would raise its precision
# without bound instead).
LOW_DPS, HIGH_DPS = 30, 50
AGREEMENT = mpmath.mpf("1e-22")  # relative (absolute below 1) difference the two may show
REAL_NOISE = mpmath.mpf("1e-40")  # an imaginary part this small (relative) is rounding, not a value
MAX_BITS = 1000  # every value, intermediate ones included, stays below 2^1000 (about 10^301)
MAX_TRIG_ARGUMENT = 10**6  # trigonometry of larger arguments needs working precision that grows with them
MIN_EXP_ARGUMENT = -(10**6)
WORK_LIMIT = 200_000  # evaluation steps (nodes, matrix multiply-adds) for one value at one precision

_LOW = mpmath.MPContext()
_LOW.dps = LOW_DPS
_HIGH = mpmath.MPContext()
_HIGH.dps = HIGH_DPS


class NotComputable(Exception):
    """A value this evaluator will not give; subclasses say why."""


class TooLarge(NotComputable):
    """A value, or an argument of a function, beyond the bounds above."""


class Undefined(NotComputable):
    """A division by zero, a log of zero, an inverse of a singular matrix."""


class Unsupported(NotComputable):
    """A node the evaluator does not know, or a symbol with no value."""


class Imprecise(NotComputable):
    """The two precisions disagree: the value depends on rounding."""


class TooMuchWork(NotComputable):
    """The evaluation took more than WORK_LIMIT steps."""


@dataclass(slots=True)
class Work:
    """Counts evaluation steps and stops at a limit."""

    limit: int = WORK_LIMIT
    spent: int = 0

    def spend(self, steps: int = 1) -> None:
        self.spent += steps
        if self.spent > self.limit:
            raise TooMuchWork(f"more than {self.limit} steps")


@dataclass(slots=True)
class Memo:
    """Values already computed, per precision, for one point and one set of matrix values (parsing
    reuses subtrees, so each is evaluated once)."""

    low: dict = field(default_factory=dict)
    high: dict = field(default_factory=dict)


def settle(expr: sympy.Basic, point: Mapping[sympy.Symbol, float] | None = None, *,
           matrices: Mapping[sympy.Basic, sympy.Basic] | None = None, memo: Memo | None = None):
    """The value of expr at point, as a HIGH-precision mpf, mpc or matrix, trusted to about 20 digits.

    matrices gives values to matrix symbols. Raises TooLarge, Undefined, Unsupported, Imprecise or
    TooMuchWork (all NotComputable).
    """
    memo = memo if memo is not None else Memo()
    low = _Evaluator(_LOW, point or {}, matrices or {}, memo.low).value(expr)
    high = _Evaluator(_HIGH, point or {}, matrices or {}, memo.high).value(expr)
    if isinstance(high, _HIGH.matrix):
        for a, b in zip(_entries(low), _entries(high)):
            _agree(a, b)
        return _HIGH.matrix([[_clean(high[i, j]) for j in range(high.cols)] for i in range(high.rows)])
    _agree(low, high)
    return _clean(high)


def is_real(value) -> bool:
    """Whether a settled scalar is real (an mpf, or an mpc whose imaginary part is rounding)."""
    return not _is_complex(value) or value.imag == 0


def _is_complex(value) -> bool:
    # Each mpmath context has its own number classes; complex ones carry _mpc_.
    return hasattr(value, "_mpc_") or isinstance(value, complex)


def _entries(matrix) -> list:
    return [matrix[i, j] for i in range(matrix.rows) for j in range(matrix.cols)]


def _agree(low, high) -> None:
    if abs(_HIGH.convert(low) - high) > AGREEMENT * max(1, abs(high)):
        raise Imprecise("the value depends on rounding")


def _clean(value):
    if _is_complex(value) and abs(value.imag) <= REAL_NOISE * max(1, abs(value)):
        return value.real
    return value


_UNDEFINED = frozenset({sympy.nan, sympy.zoo, sympy.oo, -sympy.oo})
_TRIG = {sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.cot: "cot", sympy.sec: "sec",
         sympy.csc: "csc"}
_INVERSE = {sympy.asin: "asin", sympy.acos: "acos", sympy.atan: "atan", sympy.acot: "acot",
            sympy.asinh: "asinh", sympy.acosh: "acosh", sympy.atanh: "atanh"}
_EXPONENTIAL = {sympy.exp: "exp", sympy.sinh: "sinh", sympy.cosh: "cosh", sympy.tanh: "tanh"}


class _Evaluator:
    def __init__(self, ctx: mpmath.MPContext, point: Mapping, matrices: Mapping, memo: dict) -> None:
        self.ctx = ctx
        self.point = point
        self.matrices = matrices
        self.memo = memo
        self.work = Work()

    def value(self, expr: sympy.Basic):
        found = self.memo.get(expr)
        if found is not None:
            return found
        self.work.spend()
        try:
            result = self.matrix(expr) if getattr(expr, "is_Matrix", False) else self.scalar(expr)
        except ZeroDivisionError:
            raise Undefined("division by zero") from None
        except OverflowError:
            raise TooLarge("a value overflows") from None
        except ValueError:
            raise Undefined("outside the domain of a function") from None
        except RecursionError:
            raise TooMuchWork("nested too deeply") from None
        if isinstance(result, self.ctx.matrix):
            for entry in _entries(result):
                self.check(entry)
        else:
            self.check(result)
        self.memo[expr] = result
        return result

    def check(self, value) -> None:
        ctx = self.ctx
        if ctx.isnan(value) or ctx.isinf(value):
            raise Undefined("not a finite number")
        if value != 0 and ctx.mag(value) > MAX_BITS:
            raise TooLarge("a value is too large")

    # -- scalars -------------------------------------------------------------------------
    def scalar(self, expr: sympy.Basic):
        ctx = self.ctx
        if expr.is_Rational:
            if abs(expr.p).bit_length() - expr.q.bit_length() > MAX_BITS + 1:
                raise TooLarge("a number is too large")
            return ctx.mpf(expr.p) / expr.q if expr.q != 1 else ctx.mpf(expr.p)
        if expr.is_Float:
            return +ctx.make_mpf(expr._mpf_)
        if expr in _UNDEFINED:
            raise Undefined("not a finite number")
        if expr is sympy.pi:
            return +ctx.pi
        if expr is sympy.E:
            return +ctx.e
        if expr is sympy.I:
            return ctx.mpc(0, 1)
        if expr.is_Symbol:
            if expr not in self.point:
                raise Unsupported(f"no value for {expr}")
            return ctx.convert(self.point[expr])
        if expr.is_Add:
            return ctx.fsum(self.value(arg) for arg in expr.args)
        if expr.is_Mul:
            result = ctx.mpf(1)
            for arg in expr.args:
                result = result * self.value(arg)
                self.check(result)
            return result
        if expr.is_Pow:
            return self.power(expr)
        return self.function(expr)

    def power(self, expr: sympy.Pow):
        ctx = self.ctx
        base, exponent = expr.args
        b = self.value(base)
        if exponent.is_Integer:
            n = int(exponent)
            if b == 0:
                if n < 0:
                    raise Undefined("division by zero")
                return ctx.mpf(0) if n > 0 else ctx.mpf(1)
            # mag over-estimates log2|b| by at most one bit, hence the slack of |n|.
            if n * ctx.mag(b) > MAX_BITS + abs(n):
                raise TooLarge("a power is too large")
            return b**n
        e = self.value(exponent)
        if b == 0:
            if ctx.re(e) > 0:
                return ctx.mpf(0)
            raise Undefined("zero to a power that is not positive")
        # The size of the result, from its logarithm, before the result is computed.
        logarithm = e * ctx.log(b)
        if ctx.re(logarithm) > MAX_BITS or abs(ctx.im(logarithm)) > MAX_TRIG_ARGUMENT:
            raise TooLarge("a power is too large")
        return ctx.power(b, e)

    def function(self, expr: sympy.Basic):
        ctx = self.ctx
        func = expr.func
        if func is sympy.atan2:
            y, x = (self.value(arg) for arg in expr.args)
            return ctx.atan2(y, x)
        if len(expr.args) != 1:
            raise Unsupported(f"cannot evaluate {func}")
        z = self.value(expr.args[0])
        if func in _TRIG:
            if abs(z) > MAX_TRIG_ARGUMENT:
                raise TooLarge("the argument of a trigonometric function is too large")
            return getattr(ctx, _TRIG[func])(z)
        if func in _EXPONENTIAL:
            if not MIN_EXP_ARGUMENT <= ctx.re(z) <= MAX_BITS * 0.69 or abs(ctx.im(z)) > MAX_TRIG_ARGUMENT:
                raise TooLarge("the argument of an exponential is too large")
            return getattr(ctx, _EXPONENTIAL[func])(z)
        if func in _INVERSE:
            return getattr(ctx, _INVERSE[func])(z)
        if func is sympy.log:
            if z == 0:
                raise Undefined("log of zero")
            return ctx.log(z)
        if func is sympy.Abs:
            return abs(z)
        if func is sympy.sign:
            return z / abs(z) if z != 0 else ctx.mpf(0)
        if func is sympy.re:
            return ctx.re(z)
        if func is sympy.im:
            return ctx.im(z)
        raise Unsupported(f"cannot evaluate {func}")

    # -- matrices ------------------------------------------------------------------------
    def matrix(self, expr: sympy.Basic):
        ctx = self.ctx
        if isinstance(expr, Held):
            return self.held(expr)
        if isinstance(expr, sympy.MatrixBase):
            self.work.spend(expr.rows * expr.cols)
            return ctx.matrix([[self.value(expr[i, j]) for j in range(expr.cols)] for i in range(expr.rows)])
        if isinstance(expr, sympy.MatrixSymbol):
            if expr not in self.matrices:
                raise Unsupported(f"no value for {expr}")
            return self.value(self.matrices[expr])
        if isinstance(expr, sympy.Identity):
            return ctx.eye(int(expr.rows))
        if isinstance(expr, sympy.ZeroMatrix):
            return ctx.zeros(int(expr.rows), int(expr.cols))
        if isinstance(expr, sympy.MatMul):
            result = None
            scale = ctx.mpf(1)
            for arg in expr.args:
                if getattr(arg, "is_Matrix", False):
                    value = self.value(arg)
                    result = value if result is None else self.product(result, value)
                else:
                    scale = scale * self.value(arg)
            if result is None:
                raise Unsupported("a product without a matrix")
            return result * scale if scale != 1 else result
        if isinstance(expr, sympy.MatAdd):
            result = None
            for arg in expr.args:
                value = self.value(arg)
                self.work.spend(value.rows * value.cols)
                result = value if result is None else result + value
            return result
        if isinstance(expr, sympy.MatPow):
            base, exponent = expr.args
            if not exponent.is_Integer:
                raise Unsupported("a matrix power that is not a whole number")
            return self.matrix_power(self.value(base), int(exponent))
        if isinstance(expr, sympy.Inverse):
            return self.inverse(self.value(expr.args[0]))
        if isinstance(expr, sympy.Transpose):
            return self.value(expr.args[0]).T
        raise Unsupported(f"cannot evaluate {type(expr).__name__}")

    def held(self, node: Held):
        if node.op == "mul":
            result = None
            for arg in node.args:
                value = self.value(arg)
                result = value if result is None else self.product(result, value)
            return result
        if node.op == "add":
            result = None
            for arg in node.args:
                value = self.value(arg)
                self.work.spend(value.rows * value.cols)
                result = value if result is None else result + value
            return result
        if node.op == "scale":
            return self.value(node.args[1]) * self.value(node.args[0])
        if node.op == "pow":
            return self.matrix_power(self.value(node.args[0]), node.args[1])
        if node.op == "inverse":
            return self.inverse(self.value(node.args[0]))
        return self.value(node.args[0]).T

    def product(self, a, b):
        if a.cols != b.rows:
            raise Unsupported("matrix shapes do not fit")
        self.work.spend(a.rows * a.cols * b.cols)
        result = a * b
        for entry in _entries(result):
            self.check(entry)
        return result

    def matrix_power(self, base, n: int):
        if base.rows != base.cols:
            raise Unsupported("a power of a matrix that is not square")
        if n < 0:
            base, n = self.inverse(base), -n
        result = self.ctx.eye(base.rows)
        while n:  # by squaring: a power of 64 costs six products, not sixty-three
            if n & 1:
                result = self.product(result, base)
            n >>= 1
            if n:
                base = self.product(base, base)
        return result

    def inverse(self, matrix):
        """Gauss-Jordan elimination with partial pivoting (mpmath's own raises odd errors on singular input)."""
        n = matrix.rows
        if n != matrix.cols:
            raise Unsupported("an inverse of a matrix that is not square")
        self.work.spend(2 * n**3)
        ctx = self.ctx
        rows = [[matrix[i, j] for j in range(n)] + [ctx.mpf(i == j) for j in range(n)] for i in range(n)]
        for column in range(n):
            pivot = max(range(column, n), key=lambda i: abs(rows[i][column]))
            if rows[pivot][column] == 0:
                raise Undefined("the matrix has no inverse")
            rows[column], rows[pivot] = rows[pivot], rows[column]
            top = rows[column]
            scale = top[column]
            top[:] = [entry / scale for entry in top]
            for i in range(n):
                if i != column and rows[i][column] != 0:
                    factor = rows[i][column]
                    rows[i] = [a - factor * b for a, b in zip(rows[i], top)]
        return ctx.matrix([row[n:] for row in rows])
