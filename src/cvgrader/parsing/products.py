"""Read products of 2D transforms and matrix expressions such as T(-1, -2) R(-45) or R^T (P - T)."""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Mapping
from types import MappingProxyType

import sympy

from cvgrader.parsing import evaluate
from cvgrader.parsing.expression import CONSTANTS, FUNCTIONS, NO_SYMBOLS, ScalarAlgebra, check_defined, sympy_call
from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.held import Held, held
from cvgrader.parsing.limits import DEFAULT_LIMITS, Limits
from cvgrader.parsing.parser import Expecting, NameRole, Operand, parse

MatrixFunction = Callable[..., sympy.ImmutableMatrix]
_NO_FUNCTIONS: Mapping[str, MatrixFunction] = MappingProxyType({})
_MATRIX_BUILTINS = ("inv", "transpose")
_EXACT_INVERSE_MAX_SIZE = 4  # larger concrete inverses stay unevaluated: their entries can explode
_CHEAP_NODES = 40  # the largest entry (in expression nodes) an exact product of concrete matrices may have
_DIGITS_PER_BIT = math.log10(2)


def degrees_argument(angle: sympy.Expr | int) -> sympy.Expr:
    """Return an angle argument in degrees, for constructors such as R(angle) that take degrees.

    Arguments arrive as parsed expressions, and 45° parses to pi/4. So an angle that is pi times
    something free of pi (pi/4, -pi/4, x*pi/180) is taken as radians and converted (to 45, -45, x);
    anything else (45, x, 30.5) is taken to be in degrees already and returned unchanged.
    """
    angle = sympy.Integer(angle) if isinstance(angle, int) else angle
    # Plain division only: SymPy cancels pi from products itself, and simplify() could be slow.
    ratio = angle / sympy.pi
    return ratio * 180 if angle.has(sympy.pi) and not ratio.has(sympy.pi) else angle


def _is_matrix(value: object) -> bool:
    return bool(getattr(value, "is_Matrix", False))


def _explicit(value: object) -> bool:
    return isinstance(value, sympy.MatrixBase)


def _holds_explicit(value: object) -> bool:
    """Whether a SymPy matrix expression has a concrete matrix inside it (T(1, 2) R, but not T R)."""
    stack = [value]
    while stack:
        node = stack.pop()
        if _explicit(node):
            return True
        stack.extend(arg for arg in node.args if _is_matrix(arg))
    return False


def _lazy(value: object) -> bool:
    """Whether a matrix value may only be combined by Held nodes.

    A Held node, or a SymPy expression other than a concrete matrix that holds one (R(45) P): on
    those, SymPy's operators call doit(), which multiplies adjacent concrete matrices out, and a
    chain of such merges grows entries without bound.
    """
    return isinstance(value, Held) or not _explicit(value) and _holds_explicit(value)


def _nodes(entry: sympy.Basic, limit: int) -> int:
    """The number of nodes of an expression, counting no further than limit + 1."""
    count = 0
    for _ in sympy.preorder_traversal(entry):
        count += 1
        if count > limit:
            break
    return count


def _rational_digits(matrix: sympy.MatrixBase) -> float | None:
    """The most digits of an entry's numerator or denominator, or None if some entry is not a Rational."""
    if not all(entry.is_Rational for entry in matrix):
        return None
    return max(max(abs(entry.p).bit_length(), entry.q.bit_length()) for entry in matrix) * _DIGITS_PER_BIT


def _cheap_product(a: sympy.MatrixBase, b: sympy.MatrixBase, limits: Limits) -> bool:
    """Whether the exact product's entries stay small: few digits, or few nodes."""
    a_digits, b_digits = _rational_digits(a), _rational_digits(b)
    if a_digits is not None and b_digits is not None:
        return 2 * (a_digits + b_digits) + 2 <= limits.max_power_digits  # the sum of products has a common denominator
    a_sizes = [[_nodes(a[i, k], _CHEAP_NODES) for k in range(a.cols)] for i in range(a.rows)]
    b_sizes = [[_nodes(b[k, j], _CHEAP_NODES) for j in range(b.cols)] for k in range(b.rows)]
    for i in range(a.rows):
        for j in range(b.cols):
            size = sum(a_sizes[i][k] + b_sizes[k][j] + 1 for k in range(a.cols) if a[i, k] != 0 and b[k, j] != 0)
            if size > _CHEAP_NODES:
                return False
    return True


def _cheap_inverse(matrix: sympy.MatrixBase, limits: Limits) -> bool:
    """Whether an exact inverse is cheap: rational entries with few digits.

    SymPy inverts other matrices by row reduction with simplification at every step, which takes
    seconds even for one rotation R(61): those stay Inverse(...) and are evaluated numerically.
    """
    digits = _rational_digits(matrix)
    return digits is not None and 2 * matrix.rows * digits <= limits.max_power_digits


def _multiply(a: object, b: object, limits: Limits) -> object:
    """The product a·b of two matrices: exact where that stays cheap, otherwise held."""
    if _explicit(a) and _explicit(b):
        return a * b if _cheap_product(a, b, limits) else held("mul", a, b)
    if _lazy(a) or _lazy(b):
        return held("mul", a, b)
    return a * b


def _explicit_power(matrix: sympy.MatrixBase, n: int, limits: Limits) -> object:
    """matrix^n (n ≥ 2) by squaring, exact while each product stays cheap, otherwise held."""
    result, square, k = None, matrix, n
    while k:
        if k & 1:
            if result is not None and not _cheap_product(result, square, limits):
                return held("pow", matrix, n)
            result = square if result is None else result * square
        k >>= 1
        if k:
            if not _cheap_product(square, square, limits):
                return held("pow", matrix, n)
            square = square * square
    return result


def _shape(value: sympy.MatrixExpr) -> str:
    rows, cols = value.shape
    return f"{rows}×{cols}"


class MatrixAlgebra(ScalarAlgebra):
    """Builds matrix expressions; scalars are allowed as factors and as function arguments."""

    transpose_by_caret = True

    def __init__(self, text: str, matrices: Mapping[str, sympy.MatrixSymbol],
                 functions: Mapping[str, MatrixFunction], symbols: Mapping[str, sympy.Symbol],
                 limits: Limits) -> None:
        super().__init__(text, symbols, limits)
        self.matrices = matrices
        self.functions = functions

    def role(self, name: str) -> NameRole | None:
        if name in self.matrices:
            return NameRole.BOTH if name in self.functions else NameRole.VALUE
        if name in self.functions:
            return NameRole.FUNCTION
        if name in self.symbols or name in CONSTANTS:
            return NameRole.VALUE
        return NameRole.FUNCTION if name in _MATRIX_BUILTINS or name in FUNCTIONS else None

    def known_names(self) -> list[str]:
        return sorted({*self.matrices, *self.functions, *self.symbols})

    def arguments(self, name: str) -> int | None:
        if name in self.functions:
            return len(inspect.signature(self.functions[name]).parameters)
        return 1 if name in _MATRIX_BUILTINS else super().arguments(name)

    def name(self, name: str) -> object:
        return self.matrices[name] if name in self.matrices else super().name(name)

    def describe(self, operand: Operand) -> str:
        return f"{self.quote(operand)} ({_shape(operand.value)})"

    def scalar(self, operand: Operand, doing: str) -> sympy.Expr:
        if _is_matrix(operand.value):
            raise self.fail(f"You cannot {doing} the matrix {self.describe(operand)}.", operand.start)
        return super().scalar(operand, doing)

    def call(self, name: str, spelling: str, args: list[Operand], start: int, end: int) -> object:
        if name in self.functions:
            return self.construct(name, spelling, args, start)
        if name in _MATRIX_BUILTINS:
            if len(args) != 1 or not _is_matrix(args[0].value):
                raise self.fail(f"'{spelling}' takes one matrix.", start, f"{spelling}(R)")
            return self.inverse(args[0]) if name == "inv" else self.transpose(args[0])
        return super().call(name, spelling, args, start, end)

    def construct(self, name: str, spelling: str, args: list[Operand], start: int) -> sympy.ImmutableMatrix:
        constructor = self.functions[name]
        for arg in args:
            if _is_matrix(arg.value):
                raise self.fail(
                    f"{spelling}(...) takes numbers, but you gave it the matrix {self.describe(arg)}.",
                    arg.start, f"To multiply, write {spelling}*({self.quote(arg)}).")
        values = [arg.value for arg in args]
        try:
            inspect.signature(constructor).bind(*values)
        except TypeError:
            wanted = len(inspect.signature(constructor).parameters)
            raise self.fail(f"{spelling}(...) takes {wanted} values, but you gave {len(values)}.", start,
                            f"{spelling}({', '.join(['1'] * wanted)})") from None
        return sympy.ImmutableMatrix(constructor(*values))

    def inverse(self, operand: Operand) -> sympy.MatrixExpr:
        value = operand.value
        rows, cols = value.shape
        if rows != cols:
            raise self.fail(f"Only square matrices have an inverse, but {self.describe(operand)} is not square.",
                            operand.start)
        if not _explicit(value):
            if _lazy(value):
                return held("inverse", value)
            try:
                return value.I
            except Exception:  # noqa: BLE001 - SymPy knows some have no inverse: 0*T, T - T
                raise self.fail(f"The matrix {self.quote(operand)} has no inverse.", operand.start) from None
        self.check_invertible(operand)
        if rows <= _EXACT_INVERSE_MAX_SIZE and _cheap_inverse(value, self.limits):
            return value.inv()
        return held("inverse", value)

    def check_invertible(self, operand: Operand) -> None:
        """Refuse a concrete matrix that has no inverse: decided exactly, or numerically at two precisions."""
        value = operand.value
        no_inverse = f"The matrix {self.quote(operand)} has no inverse (its determinant is 0)."
        if all(entry.is_Rational for entry in value):
            if value.det() == 0:
                raise self.fail(no_inverse, operand.start)
            return
        if value.free_symbols:
            return  # a matrix singular only for some values of a symbol is tried at random points
        try:
            evaluate.settle(held("inverse", value))
        except evaluate.Undefined:
            raise self.fail(no_inverse, operand.start) from None
        except evaluate.NotComputable:
            raise self.fail(f"The inverse of {self.quote(operand)} is too large to check: simplify it.",
                            operand.start) from None

    def negate(self, operand: Operand) -> object:
        value = operand.value
        if not _is_matrix(value):
            return super().negate(operand)
        return held("scale", sympy.Integer(-1), value) if _lazy(value) else sympy_call(self, lambda m: -m, value)

    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object:
        a, b = left.value, right.value
        if not _is_matrix(a) and not _is_matrix(b):
            return super().binary(op, left, right, op_offset)
        if op in "+-":
            if not (_is_matrix(a) and _is_matrix(b)):
                matrix, number = (left, right) if _is_matrix(a) else (right, left)
                raise self.fail(f"You cannot add or subtract the number {self.quote(number)} and the matrix "
                                f"{self.describe(matrix)}.", op_offset)
            if a.shape != b.shape:
                raise self.fail(f"You cannot add or subtract {self.describe(left)} and {self.describe(right)}: "
                                "their shapes differ.", op_offset)
            if _lazy(a) or _lazy(b):
                return held("add", a, b if op == "+" else held("scale", sympy.Integer(-1), b))
            return sympy_call(self, (lambda p, q: p + q) if op == "+" else (lambda p, q: p - q), a, b)
        if op == "/":
            if _is_matrix(b):
                raise self.fail(f"You cannot divide by the matrix {self.quote(right)}.", op_offset,
                                f"Multiply by its inverse: inv({self.quote(right)}) or {self.quote(right)}^-1.")
            if self.is_zero(b, right):
                raise self.fail("You divided by zero.", op_offset)
            return held("scale", 1 / b, a) if _lazy(a) else sympy_call(self, lambda p, q: p / q, a, b)
        if _is_matrix(a) and _is_matrix(b) and a.shape[1] != b.shape[0]:
            raise self.fail(
                f"You multiplied {self.describe(left)} by {self.describe(right)}; these shapes do not fit, "
                "because the first needs as many columns as the second has rows.", op_offset,
                "Check the order of the factors.")
        if not _is_matrix(a) or not _is_matrix(b):
            number, matrix = (a, b) if _is_matrix(b) else (b, a)
            return held("scale", number, matrix) if _lazy(matrix) else sympy_call(self, lambda p, q: p * q, a, b)
        return sympy_call(self, lambda p, q: _multiply(p, q, self.limits), a, b)

    def power(self, base: Operand, exponent: Operand) -> object:
        if _is_matrix(exponent.value):
            raise self.fail("You cannot use a matrix as a power.", exponent.start)
        if not _is_matrix(base.value):
            return super().power(base, exponent)
        value, power = base.value, exponent.value
        if not power.is_Integer:
            raise self.fail(f"A matrix can only be raised to a whole-number power, not {self.quote(exponent)}.",
                            exponent.start, f"inv({self.quote(base)}) or {self.quote(base)}^-1 for the inverse")
        if abs(power) > self.limits.max_exponent:
            raise self.fail(f"The power {self.quote(exponent)} is too large; powers can be at most "
                            f"{self.limits.max_exponent}.", exponent.start)
        rows, cols = value.shape
        if rows != cols:
            raise self.fail(f"Only square matrices have powers, but {self.describe(base)} is not square.",
                            base.start)
        if power < 0:
            value = self.inverse(base)
        if abs(power) == 1:
            return value
        if power == 0:
            return sympy.Identity(rows)
        if _explicit(value):
            return _explicit_power(value, int(abs(power)), self.limits)
        if _lazy(value):
            return held("pow", value, int(abs(power)))
        # Symbolic entries could grow exponentially: the power stays a power.
        return sympy_call(self, lambda m: sympy.MatPow(m, abs(power)), value)

    def transpose(self, operand: Operand) -> object:
        if not _is_matrix(operand.value):
            return super().transpose(operand)
        if _lazy(operand.value):
            return held("transpose", operand.value)
        return sympy_call(self, lambda m: m.T, operand.value)

    def degrees(self, operand: Operand) -> object:
        if _is_matrix(operand.value):
            raise self.fail(f"You put a degree sign after the matrix {self.quote(operand)}.", operand.end)
        return super().degrees(operand)

    def radians(self, operand: Operand) -> object:
        # Transforms and formulas take their angles in degrees (R(45), sin(θ)), so radians would be misread.
        raise self.fail("You wrote an angle in radians, but angles here are in degrees.", operand.end,
                        "Write the angle in degrees, e.g. R(45) or R(45°).")

    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object:
        if bracket == "(" and len(items) == 1:
            return items[0].value
        for item in items:
            if _is_matrix(item.value):
                raise self.fail(
                    f"You put the matrix {self.quote(item)} in a list; lists here are column vectors of numbers.",
                    item.start, "Multiply matrices without commas, e.g. T*R.")
        return sympy.ImmutableMatrix([[item.value] for item in items])


def parse_matrix_expression(
    text: str, *, matrices: Mapping[str, sympy.MatrixSymbol],
    functions: Mapping[str, MatrixFunction] = _NO_FUNCTIONS,
    symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS, limits: Limits = DEFAULT_LIMITS,
    expecting: Expecting | None = None,
) -> sympy.MatrixExpr | sympy.ImmutableMatrix | FormatFailure:
    """Read a product, sum, inverse or transpose of named matrices and constructed transforms.

    A name that is both in matrices and functions is the symbol when alone (T) and a call when
    followed by '(' (T(1, 2)); to multiply a matrix by a bracket write T*(P - T).
    Function arguments are parsed as scalars and passed as SymPy expressions (45° arrives as pi/4:
    use degrees_argument in constructors that take degrees). With `expecting` (a student's
    answer), R' is R's transpose. Returns a FormatFailure (never raises) for text it cannot read.
    """
    algebra = MatrixAlgebra(text, matrices, functions, symbols, limits)
    try:
        value = parse(text, algebra, limits, expecting).value
        if not _is_matrix(value):
            raise algebra.fail("Your answer is a single number, but a matrix expression is expected.", None,
                               "A product of transforms, e.g. T(1, 2)*R(45).")
        check_defined(algebra, value)
    except Refused as refused:
        return refused.failure
    return value
