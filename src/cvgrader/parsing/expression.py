"""Read scalar expressions, vectors and matrices typed by students as exact SymPy values."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import TypeAlias

import mpmath
import sympy

from cvgrader.parsing import evaluate
from cvgrader.core.angles import RADIANS_READING, AngleReading, AngleUnit, convert
from cvgrader.parsing.evaluate import MAX_TRIG_ARGUMENT
from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.held import Held
from cvgrader.parsing.limits import DEFAULT_LIMITS, Limits
from cvgrader.parsing.parser import Expecting, NameRole, Operand, decimal_comma, parse

Value: TypeAlias = sympy.Expr | tuple
"""A scalar Expr, a vector (tuple of Expr) or a matrix (tuple of equally long row tuples of Expr)."""

NO_SYMBOLS: Mapping[str, sympy.Symbol] = MappingProxyType({})

FUNCTIONS = MappingProxyType({
    "sqrt": sympy.sqrt, "exp": sympy.exp, "log": sympy.log, "ln": sympy.log, "abs": sympy.Abs,
    "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan,
    "asin": sympy.asin, "acos": sympy.acos, "atan": sympy.atan,
    "arcsin": sympy.asin, "arccos": sympy.acos, "arctan": sympy.atan,
})
CONSTANTS = MappingProxyType({"pi": sympy.pi, "π": sympy.pi})
_UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)
_TRIGONOMETRY = frozenset({"sin", "cos", "tan"})
_INVERSE_TRIGONOMETRY = frozenset({"asin", "acos", "atan", "arcsin", "arccos", "arctan"})
MAX_ROOT_ORDER = 1000  # the largest q of a fractional power p/q, so SymPy's exact roots stay cheap
_NOT_REAL_EXAMPLE = ("A square root or log of a negative number, or a fractional power of one such as "
                     "(-8)^(1/3) (read as the principal, complex root), is not real. For the real cube root "
                     "of -8 write -8^(1/3).")
_DIGITS_PER_BIT = math.log10(2)
_MATRIX_EXAMPLE = "Write a vector as [1, 2] and a matrix as [[1, 0], [0, 1]]."
_ROWS_EXAMPLE = "Write a matrix as [1 2; 3 4], or as [[1, 2], [3, 4]]."


class ScalarAlgebra:
    """Builds exact SymPy scalars (and tuples for lists) while the parser reads the text."""

    transpose_by_caret = False

    def __init__(self, text: str, symbols: Mapping[str, sympy.Symbol], limits: Limits,
                 angles: AngleReading = RADIANS_READING) -> None:
        self.text = text
        self.symbols = symbols
        self.limits = limits
        self.angles = angles
        self.memo = evaluate.Memo()  # constants checked so far, so each subtree is evaluated once
        # Where the latest angle with a unit (45°, 0.8 rad, asin(x)) starts. Operands are built
        # innermost first, so one inside a function's argument starts at or after the argument.
        self.latest_angle_start = -1
        self.bare_in_degrees: list[str] = []  # arguments of sin, cos and tan read in degrees, as written

    def fail(self, message: str, offset: int | None, example: str | None = None) -> Refused:
        return Refused(FormatFailure(message, self.text, offset, example))

    def quote(self, operand: Operand) -> str:
        return self.text[operand.start : operand.end].strip()

    def role(self, name: str) -> NameRole | None:
        if name in self.symbols or name in CONSTANTS:
            return NameRole.VALUE
        return NameRole.FUNCTION if name in FUNCTIONS else None

    def known_names(self) -> list[str]:
        return sorted(self.symbols)

    def unknown_name(self, name: str, start: int) -> FormatFailure:
        if name in ("e", "E"):
            return FormatFailure("You wrote 'e'; it is not read as Euler's number here.", self.text, start,
                                 "Write exp(1) for e, or exp(x) for e to the power x.")
        names = self.known_names()
        allowed = f" Names you can use here: {', '.join(names)}." if names else " This answer uses no names."
        return FormatFailure(f"You wrote '{name}', which this question does not use.{allowed}", self.text, start)

    def number(self, value: sympy.Rational) -> sympy.Expr:
        return value

    def name(self, name: str) -> sympy.Expr:
        return self.symbols[name] if name in self.symbols else CONSTANTS[name]

    def scalar(self, operand: Operand, doing: str) -> sympy.Expr:
        if isinstance(operand.value, tuple):
            raise self.fail(f"You cannot {doing} a list such as {self.quote(operand)}.", operand.start)
        return operand.value

    def call(self, name: str, spelling: str, args: list[Operand], start: int, end: int) -> object:
        if len(args) != 1:
            raise self.fail(f"'{spelling}' takes one argument, but you gave {len(args)}.", start, f"{spelling}(x)")
        argument = self.scalar(args[0], f"take {spelling} of")
        if name == "sqrt":
            self.check_root_base(argument, args[0])
        if name in _TRIGONOMETRY and argument.is_number:
            # SymPy's own evaluation of trigonometry raises its precision with the argument's size.
            size = self.settled(argument, args[0])
            if abs(size) > MAX_TRIG_ARGUMENT:
                raise self.fail(f"The angle {self.quote(args[0])} is too large to check: simplify it to "
                                f"one between -{MAX_TRIG_ARGUMENT:,} and {MAX_TRIG_ARGUMENT:,}.", args[0].start)
        if name in _TRIGONOMETRY:
            argument = self.in_radians(argument, args[0])
        value = self.checked(sympy_call(self, FUNCTIONS[name], argument), start, end)
        if name in _INVERSE_TRIGONOMETRY:
            value = convert(value, AngleUnit.RADIANS, self.angles.answer)
            self.latest_angle_start = start
        return value

    def in_radians(self, argument: sympy.Expr, where: Operand) -> sympy.Expr:
        """A trigonometric function's argument in radians: with a unit, in the answer's angle unit;
        a bare rational number, in the reading's trig unit; anything else (pi/4, a symbol) as written."""
        if self.latest_angle_start >= where.start:
            return convert(argument, self.angles.answer, AngleUnit.RADIANS)
        if argument.is_Rational and self.angles.trig is AngleUnit.DEGREES:
            if argument != 0:  # 0 is the same angle in every unit
                self.bare_in_degrees.append(self.quote(where))
            return convert(argument, AngleUnit.DEGREES, AngleUnit.RADIANS)
        return argument

    def negate(self, operand: Operand) -> object:
        return -self.scalar(operand, "negate")

    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object:
        doing = {"+": "add", "-": "subtract", "*": "multiply", "/": "divide"}[op]
        a, b = self.scalar(left, doing), self.scalar(right, doing)
        if op == "/" and self.is_zero(b, right):
            raise self.fail("You divided by zero.", op_offset)
        build = {"+": lambda p, q: p + q, "-": lambda p, q: p - q, "*": lambda p, q: p * q,
                 "/": lambda p, q: p / q}[op]
        result = sympy_call(self, build, a, b)
        if op in "*/":
            # SymPy merges sqrt(a)*sqrt(b) into sqrt(a*b) and factors it, so radicands must stay small.
            for factor in sympy.Mul.make_args(result):
                if isinstance(factor, sympy.Pow) and not factor.exp.is_Integer:
                    self.check_root_base(factor.base, right)
        return self.checked(result, left.start, right.end)

    def power(self, base: Operand, exponent: Operand) -> object:
        value = checked_power(self, base, self.scalar(base, "raise to a power"),
                              exponent, self.scalar(exponent, "use as a power"))
        return self.checked(value, base.start, exponent.end)

    def is_zero(self, value: sympy.Expr, where: Operand) -> bool:
        """Whether a divisor is zero: exactly, or (a constant) numerically at both precisions."""
        if value == 0 or not value.is_number or value.is_Rational:
            return value == 0
        return self.settled(value, where) == 0

    def settled(self, value: sympy.Expr, where: Operand):
        """The number a constant stands for; raises Refused if it cannot be computed or is not real."""
        return self.checked_number(value, where.start, where.end)

    def checked(self, value: sympy.Expr, start: int, end: int) -> sympy.Expr:
        """Value itself, once a constant has been shown real, defined and small enough to check."""
        for factor in sympy.Mul.make_args(value):
            # SymPy merges powers of a number in a product (2^(1/997)·2^(1/991) is 2^(1988/988027)) and
            # its exact roots cost grows with the order: each step stays cheap only from small orders.
            if factor.is_Pow and factor.base.is_number and _root_order(factor.exp) > MAX_ROOT_ORDER:
                raise self.fail(f"Part of your answer ({self.text[start:end].strip()[:40]}) combines into a "
                                f"root of order {factor.exp.q}, which is too large to check: simplify it.", start,
                                f"Roots and fractional powers may be of order at most {MAX_ROOT_ORDER}, e.g. 2^(1/3).")
        if value.is_number and not value.is_Rational:
            self.checked_number(value, start, end)
        return value

    def checked_number(self, value: sympy.Expr, start: int, end: int):
        quoted = self.text[start:end].strip()
        if len(quoted) > 40:
            quoted = quoted[:39] + "…"
        try:
            number = evaluate.settle(value, memo=self.memo)
        except evaluate.NotComputable as problem:
            message, example = _not_computable(problem, quoted)
            raise self.fail(message, start, example) from None
        if not evaluate.is_real(number):
            raise self.fail(f"The value of {quoted} is not a real number (it is {_complex_text(number)}); "
                            "answers here are real numbers.", start, _NOT_REAL_EXAMPLE)
        return number

    def check_root_base(self, base: sympy.Expr, where: Operand) -> None:
        """Refuse roots of big exact numbers: SymPy factors them, which is slow (and can fail)."""
        limit = 2 * self.limits.max_digits
        if any(_digits(r) > limit for r in base.atoms(sympy.Rational)):
            raise self.fail(f"The number under a root or fractional power near {self.quote(where)} is too "
                            f"large to handle exactly; it may have at most {limit} digits.", where.start)

    def arguments(self, name: str) -> int | None:
        return 1 if name in FUNCTIONS else None

    def transpose(self, operand: Operand) -> object:
        """A list's transpose, as MATLAB's [1 2 3]': a row (a plain list) and a column swap."""
        value = operand.value
        if not isinstance(value, tuple):
            raise self.fail("You wrote a transpose, which only makes sense for matrices.", operand.end)
        if not isinstance(value[0], tuple):
            return tuple((entry,) for entry in value)
        if len(value[0]) == 1:
            return tuple(row[0] for row in value)
        return tuple(zip(*value))

    def degrees(self, operand: Operand) -> object:
        value = convert(self.scalar(operand, "convert to degrees"), AngleUnit.DEGREES, self.angles.answer)
        self.latest_angle_start = operand.start
        return value

    def radians(self, operand: Operand) -> object:
        value = convert(self.scalar(operand, "put a unit after"), AngleUnit.RADIANS, self.angles.answer)
        self.latest_angle_start = operand.start
        return value

    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object:
        if bracket == "(" and len(items) == 1:
            return items[0].value
        try:
            return assemble([item.value for item in items], self.limits)
        except ValueError as error:
            raise self.fail(str(error), start, _MATRIX_EXAMPLE) from None

    def rows(self, rows: list[list[Operand]], start: int, end: int) -> object:
        """MATLAB's [1 2 3] (a list) or [1 2; 3 4] (a matrix, row by row); each entry one value."""
        for row in rows:
            for item in row:
                if isinstance(item.value, tuple):
                    raise self.fail(f"You put the list {self.quote(item)} inside a matrix written with spaces "
                                    "or ';'; there each entry is one value.", item.start, _ROWS_EXAMPLE)
        try:
            if len(rows) == 1:
                return assemble([item.value for item in rows[0]], self.limits)
            return assemble([tuple(item.value for item in row) for row in rows], self.limits)
        except ValueError as error:
            raise self.fail(str(error), start, _ROWS_EXAMPLE) from None


def checked_power(algebra: ScalarAlgebra, base_operand: Operand, base: sympy.Expr,
                  exponent_operand: Operand, exponent: sympy.Expr) -> sympy.Expr:
    """Raise base to exponent only after checking that the result stays small."""
    limits = algebra.limits
    too_big = (f"You raised {algebra.quote(base_operand)} to the power {algebra.quote(exponent_operand)}, "
               f"which is too large; powers can be at most {limits.max_exponent}.")
    if base.has(*_UNDEFINED) or exponent.has(*_UNDEFINED):
        raise algebra.fail("Your answer is undefined: it divides by zero or takes the log of zero.",
                           exponent_operand.start)
    trivial_base = base in (sympy.S.Zero, sympy.S.One, sympy.S.NegativeOne)
    # A symbolic exponent such as 10^10 x becomes huge as soon as x is given a value.
    if not trivial_base and any(abs(r) > limits.max_exponent for r in exponent.atoms(sympy.Rational)):
        raise algebra.fail(too_big, exponent_operand.start)
    if not trivial_base and exponent.is_number:
        size = abs(exponent) if exponent.is_Rational else abs(algebra.settled(exponent, exponent_operand))
        if size > limits.max_exponent:
            raise algebra.fail(too_big, exponent_operand.start)
        if exponent.is_Rational:
            # Exact numbers inside the base get multiplied out, e.g. (10^30 x)^64 has a 1920-digit factor.
            bits = sum(abs(r.p).bit_length() + r.q.bit_length() for r in base.atoms(sympy.Rational))
            digits = math.ceil(size) * bits * _DIGITS_PER_BIT
            if digits > limits.max_power_digits:
                raise algebra.fail(f"You raised {algebra.quote(base_operand)} to the power "
                                   f"{algebra.quote(exponent_operand)}, which gives a number with about "
                                   f"{int(digits)} digits; the limit is {limits.max_power_digits}.",
                                   exponent_operand.start)
    if exponent.is_number and not exponent.is_Integer:
        algebra.check_root_base(base, base_operand)
    if _root_order(exponent) > MAX_ROOT_ORDER:
        raise algebra.fail(f"You raised {algebra.quote(base_operand)} to the power {algebra.quote(exponent_operand)}, "
                           f"a root of order {exponent.q}; the limit is {MAX_ROOT_ORDER}.", exponent_operand.start,
                           "Write a fractional power as a simple fraction, e.g. x^(1/3) rather than x^0.3333.")
    result = sympy_call(algebra, lambda b, e: b**e, base, exponent)
    # SymPy merges (x^60)^60 into x^3600, which would be slow to evaluate once x is known.
    if (isinstance(result, sympy.Pow) and result.exp.is_Number and abs(result.exp) > limits.max_exponent
            and result.base not in (sympy.S.Zero, sympy.S.One, sympy.S.NegativeOne)):
        raise algebra.fail(too_big, exponent_operand.start)
    return result


def sympy_call(algebra: ScalarAlgebra, build, *args: sympy.Expr) -> sympy.Expr:
    """Build a SymPy value, turning any error SymPy raises on odd numbers into a refusal."""
    try:
        return build(*args)
    # SymPy's automatic evaluation raises many kinds of error on odd inputs (its factor cache on some
    # big radicands, a failed comparison inside atan(tan(x))); whatever it is, the answer is refused.
    except Exception as error:  # noqa: BLE001
        raise algebra.fail("Your answer could not be computed exactly; try writing it more simply.",
                           None) from error


def _root_order(exponent: sympy.Expr) -> int:
    """The q of an exponent p/q (1 for anything that is not a fraction)."""
    return exponent.q if exponent.is_Rational else 1


def _not_computable(problem: evaluate.NotComputable, quoted: str) -> tuple[str, str | None]:
    """A message and an example for a constant that the evaluator would not compute."""
    if isinstance(problem, evaluate.Undefined):
        return (f"Your answer is undefined at {quoted}: it divides by zero, takes the log of zero or inverts "
                "something that has no inverse.", None)
    if isinstance(problem, evaluate.Imprecise):
        return (f"The value of {quoted} cannot be computed reliably, because large terms in it cancel: "
                "simplify it.", None)
    return (f"The value of {quoted} is too large to check: simplify it.",
            "Numbers, and arguments of exp, sin, cos and tan, must stay moderate, e.g. below 10^300.")


def _complex_text(number) -> str:
    real, imag = (mpmath.nstr(part, 4, strip_zeros=True).removesuffix(".0") for part in (number.real, number.imag))
    if real == "0":
        return f"{imag}i"
    return f"{real} + {imag}i" if not imag.startswith("-") else f"{real} - {imag[1:]}i"


def _digits(number: sympy.Rational) -> float:
    return max(abs(number.p).bit_length(), number.q.bit_length()) * _DIGITS_PER_BIT


def assemble(entries: Sequence[Value], limits: Limits) -> tuple:
    """Shape entries into a vector or matrix; raise ValueError with a student-facing message."""
    if all(not isinstance(entry, tuple) for entry in entries):
        if len(entries) > limits.max_elements:
            raise ValueError(f"Your list has {len(entries)} entries; the limit is {limits.max_elements}.")
        return tuple(entries)
    if not all(isinstance(entry, tuple) for entry in entries):
        raise ValueError("Your list mixes single values and lists.")
    if any(isinstance(cell, tuple) for row in entries for cell in row):
        raise ValueError("Your lists are nested too deeply; a matrix is a list of rows.")
    for number, row in enumerate(entries[1:], start=2):
        if len(row) != len(entries[0]):
            raise ValueError(f"Your matrix has rows of different lengths: row 1 has {len(entries[0])} "
                             f"entries, row {number} has {len(row)}.")
    total = len(entries) * len(entries[0])
    if total > limits.max_elements:
        raise ValueError(f"Your matrix has {total} entries; the limit is {limits.max_elements}.")
    return tuple(entries)


def check_defined(algebra: ScalarAlgebra, value: object) -> None:
    """Refuse a finished value that is undefined, has a huge exact number, or cannot be computed."""
    values = value if isinstance(value, tuple) else (value,)
    for entry in values:
        if isinstance(entry, tuple):
            check_defined(algebra, entry)
        elif isinstance(entry, Held):
            check_defined(algebra, tuple(entry.leaves()))
        elif entry.has(*_UNDEFINED):
            raise algebra.fail("Your answer is undefined: it divides by zero or takes the log of zero.", None)
        elif any(_digits(r) > algebra.limits.max_power_digits for r in entry.atoms(sympy.Rational)):
            raise algebra.fail(f"Your answer contains a number with more than "
                               f"{algebra.limits.max_power_digits} digits.", None)
        elif getattr(entry, "is_Matrix", False):
            continue  # matrix expressions are evaluated where their symbols get values
        elif entry.is_number:
            algebra.checked_number(entry, 0, len(algebra.text))
        else:
            check_computable(algebra, entry)


# Where a symbolic answer is tried once while it is read; any value would do, one that is no
# special point of the usual functions is best.
_PROBE = 0.7548776662466927


def check_computable(algebra: ScalarAlgebra, entry: sympy.Expr) -> None:
    """Refuse a symbolic value with a node the evaluator does not know, or beyond its bounds at a probe point.

    A value undefined or imprecise at the probe (1/(x - 0.75...)) is left to be graded: at other
    points it is defined.
    """
    point = {symbol: _PROBE for symbol in entry.free_symbols}
    try:
        evaluate.settle(entry, point)
    except (evaluate.TooLarge, evaluate.TooMuchWork):
        raise algebra.fail("Your answer is too large to check: simplify it.", None,
                           "Numbers, powers and arguments of exp, sin, cos and tan must stay moderate.") from None
    except evaluate.Unsupported:
        raise algebra.fail("Your answer could not be computed; try writing it more simply.", None) from None
    except evaluate.NotComputable:
        pass


def _parse_text(text: str, symbols: Mapping[str, sympy.Symbol], limits: Limits,
                angles: AngleReading = RADIANS_READING, noted: list[str] | None = None,
                expecting: Expecting | None = None) -> Value:
    algebra = ScalarAlgebra(text, symbols, limits, angles)
    value = parse(text, algebra, limits, expecting).value
    check_defined(algebra, value)
    if noted is not None:
        noted.extend(algebra.bare_in_degrees)
    if isinstance(value, tuple) and expecting is not None and expecting.shape == "scalar" and decimal_comma(text):
        raise Refused(_decimal_comma(text))
    return value


def _decimal_comma(text: str) -> FormatFailure:
    written = text.strip()
    return FormatFailure(f"You wrote {written}: a list of values where a single value is expected. Did you use a "
                         "comma as a decimal point?", text, text.find(","),
                         f"Write decimals with a point: {written.replace(',', '.')}.")


def parse_expression(text: str, *, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                     limits: Limits = DEFAULT_LIMITS) -> sympy.Expr | FormatFailure:
    """Read one scalar expression; symbols maps every accepted spelling to its Symbol."""
    try:
        value = _parse_text(text, symbols, limits)
    except Refused as refused:
        return refused.failure
    if isinstance(value, tuple):
        if decimal_comma(text):
            return _decimal_comma(text)
        comma = text.find(",")
        return FormatFailure("You wrote a list of values where a single value is expected.", text,
                             comma if comma >= 0 else None,
                             "Write one value. For a decimal use a point, e.g. 1.5 rather than 1,5.")
    return value


def parse_value(raw: object, *, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                limits: Limits = DEFAULT_LIMITS, expecting: Expecting | None = None) -> Value | FormatFailure:
    """Read what a YAML loader produced for an answer: a scalar, a vector or a matrix.

    `expecting` is what the question asks for (see parsing.Expecting): given, text is read in the
    notations that fit it, such as MATLAB's [1 0; 0 1] for a matrix. Returns the value, or a
    FormatFailure saying why it cannot be read (never raises).
    """
    try:
        return _from_yaml(raw, symbols, limits, depth=0, expecting=expecting)
    except Refused as refused:
        return refused.failure


def parse_with_angles(raw: object, *, angles: AngleReading, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                      limits: Limits = DEFAULT_LIMITS,
                      expecting: Expecting | None = None) -> tuple[Value | FormatFailure, tuple[str, ...]]:
    """Read an answer as parse_value does, its angles as `angles` says.

    Returns the value (or why it cannot be read) and the arguments of sin, cos and tan that were
    bare numbers read in degrees, as the student wrote them (none where the value is a failure).
    """
    noted: list[str] = []
    try:
        return _from_yaml(raw, symbols, limits, depth=0, angles=angles, noted=noted, expecting=expecting), tuple(noted)
    except Refused as refused:
        return refused.failure, ()


def _from_yaml(raw: object, symbols: Mapping[str, sympy.Symbol], limits: Limits, depth: int,
               angles: AngleReading = RADIANS_READING, noted: list[str] | None = None,
               expecting: Expecting | None = None) -> Value:
    shown = describe_raw(raw)
    if isinstance(raw, bool):  # before int: bool is a subclass of int
        raise Refused(FormatFailure(
            f"Your answer was read as the yes/no value {str(raw).lower()}, not as a number.", shown, None,
            "If you meant the word, put it in quotes, e.g. \"yes\"."))
    if raw is None:
        raise Refused(FormatFailure("You left this answer empty.", "", None, "Write a value, e.g. 3/4."))
    if isinstance(raw, int):
        if abs(raw) >= 10**limits.max_digits:
            raise Refused(FormatFailure(f"You wrote a number with more than {limits.max_digits} digits.",
                                        shown, None, "Write large numbers in scientific notation, e.g. 1.5e12."))
        return sympy.Integer(raw)
    if isinstance(raw, float):
        if not math.isfinite(raw):
            raise Refused(FormatFailure("Your answer was read as infinity or 'not a number'.", shown, None,
                                        "Write a finite value, e.g. 3/4."))
        return _parse_text(repr(raw), symbols, limits, expecting=expecting)  # the shortest repr is exactly what was typed
    if isinstance(raw, str):
        return _parse_text(raw, symbols, limits, angles, noted, expecting)
    if isinstance(raw, (list, tuple)):
        return _from_yaml_list(raw, symbols, limits, depth, angles, noted, expecting)
    if isinstance(raw, dict):
        raise Refused(FormatFailure("Your answer has named parts where a single value was expected.",
                                    shown, None, "Write just the value, e.g. 3/4."))
    raise Refused(FormatFailure(f"Your answer was read as {type(raw).__name__}, not as a number.",
                                shown, None, "Put the answer in quotes, e.g. \"3/4\"."))


def _from_yaml_list(raw: list | tuple, symbols: Mapping[str, sympy.Symbol], limits: Limits,
                    depth: int, angles: AngleReading = RADIANS_READING, noted: list[str] | None = None,
                    expecting: Expecting | None = None) -> tuple:
    shown = describe_raw(raw)
    if depth >= 2:  # checked before looking inside, so a 10,000-deep list costs nothing
        raise Refused(FormatFailure("Your lists are nested too deeply; a matrix is a list of rows.",
                                    shown, None, _MATRIX_EXAMPLE))
    if not raw:
        raise Refused(FormatFailure("Your list is empty.", shown, None, _MATRIX_EXAMPLE))
    # Counted before any entry is parsed, and only from the lengths of at most max_elements rows, so
    # a huge list costs nothing.
    if len(raw) > limits.max_elements:
        raise Refused(FormatFailure(f"Your answer has more than {limits.max_elements} entries; the limit is "
                                    f"{limits.max_elements}.", shown, None))
    count = sum(len(item) if isinstance(item, (list, tuple)) else 1 for item in raw)
    if count > limits.max_elements:
        raise Refused(FormatFailure(f"Your answer has {count} entries; the limit is {limits.max_elements}.",
                                    shown, None))
    entries = []
    for number, item in enumerate(raw, start=1):
        try:
            entries.append(_from_yaml(item, symbols, limits, depth + 1, angles, noted,
                                      expecting.entry() if expecting is not None else None))
        except Refused as refused:
            inner = refused.failure
            place = "row" if depth == 0 and isinstance(item, (list, tuple)) else "entry"
            # Nested places read "In row 2, entry 3: ..." rather than repeating "In".
            message = inner.message.replace("In entry", f"In {place} {number}, entry", 1) \
                if inner.message.startswith("In entry") else f"In {place} {number}: {inner.message}"
            raise Refused(FormatFailure(message, inner.text, inner.offset, inner.example)) from None
    try:
        return assemble(entries, limits)
    except ValueError as error:
        raise Refused(FormatFailure(str(error), shown, None, _MATRIX_EXAMPLE)) from None


def _count_entries(value: Value) -> int:
    return sum(_count_entries(v) for v in value) if isinstance(value, tuple) else 1


def describe_raw(raw: object) -> str:
    """A short printable rendering of a YAML value for FormatFailure.text: never huge, and never the
    repr of a nested list (which recurses as deep as the list does)."""
    if isinstance(raw, (list, tuple, dict)):
        return f"<a {type(raw).__name__} with {len(raw)} {'entry' if len(raw) == 1 else 'entries'}>"
    if isinstance(raw, int) and not isinstance(raw, bool) and abs(raw) >= 10**50:
        return f"<a {raw.bit_length()}-bit integer>"
    try:
        return str(raw)[:200]
    except Exception:  # noqa: BLE001 - an object whose str() fails is described by its type alone
        return f"<a {type(raw).__name__}>"
