"""Read scalar expressions, vectors and matrices typed by students as exact SymPy values."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import TypeAlias

import sympy

from .failure import FormatFailure, Refused
from .limits import DEFAULT_LIMITS, Limits
from .parser import NameKind, Operand, parse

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
_DIGITS_PER_BIT = math.log10(2)
_MATRIX_EXAMPLE = "Write a vector as [1, 2] and a matrix as [[1, 0], [0, 1]]."


class ScalarAlgebra:
    """Builds exact SymPy scalars (and tuples for lists) while the parser reads the text."""

    transpose_by_caret = False

    def __init__(self, text: str, symbols: Mapping[str, sympy.Symbol], limits: Limits) -> None:
        self.text = text
        self.symbols = symbols
        self.limits = limits

    def fail(self, message: str, offset: int | None, example: str | None = None) -> Refused:
        return Refused(FormatFailure(message, self.text, offset, example))

    def quote(self, operand: Operand) -> str:
        return self.text[operand.start : operand.end].strip()

    def kind(self, name: str) -> NameKind | None:
        if name in self.symbols or name in CONSTANTS:
            return NameKind.VALUE
        return NameKind.FUNCTION if name in FUNCTIONS else None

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
        return sympy_call(self, FUNCTIONS[name], argument)

    def negate(self, operand: Operand) -> object:
        return -self.scalar(operand, "negate")

    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object:
        doing = {"+": "add", "-": "subtract", "*": "multiply", "/": "divide"}[op]
        a, b = self.scalar(left, doing), self.scalar(right, doing)
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "/" and b.is_zero:
            raise self.fail("You divided by zero.", op_offset)
        result = sympy_call(self, (lambda p, q: p * q) if op == "*" else (lambda p, q: p / q), a, b)
        # SymPy merges sqrt(a)*sqrt(b) into sqrt(a*b) and factors it, so radicands must stay small.
        for factor in sympy.Mul.make_args(result):
            if isinstance(factor, sympy.Pow) and not factor.exp.is_Integer:
                self.check_root_base(factor.base, right)
        return result

    def power(self, base: Operand, exponent: Operand) -> object:
        return checked_power(self, base, self.scalar(base, "raise to a power"),
                             exponent, self.scalar(exponent, "use as a power"))

    def check_root_base(self, base: sympy.Expr, where: Operand) -> None:
        """Refuse roots of big exact numbers: SymPy factors them, which is slow (and can fail)."""
        limit = 2 * self.limits.max_digits
        if any(_digits(r) > limit for r in base.atoms(sympy.Rational)):
            raise self.fail(f"The number under a root or fractional power near {self.quote(where)} is too "
                            f"large to handle exactly; it may have at most {limit} digits.", where.start)

    def transpose(self, operand: Operand) -> object:
        raise self.fail("You wrote a transpose, which only makes sense for matrices.", operand.end)

    def degrees(self, operand: Operand) -> object:
        return self.scalar(operand, "convert to degrees") * sympy.pi / 180

    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object:
        if bracket == "(" and len(items) == 1:
            return items[0].value
        try:
            return assemble([item.value for item in items], self.limits)
        except ValueError as error:
            raise self.fail(str(error), start, _MATRIX_EXAMPLE) from None


def checked_power(algebra: ScalarAlgebra, base_operand: Operand, base: sympy.Expr,
                  exponent_operand: Operand, exponent: sympy.Expr) -> sympy.Expr:
    """Raise base to exponent only after checking that the result stays small."""
    limits = algebra.limits
    too_big = (f"You raised {algebra.quote(base_operand)} to the power {algebra.quote(exponent_operand)}, "
               f"which is too large; powers can be at most {limits.max_exponent}.")
    trivial_base = base in (sympy.S.Zero, sympy.S.One, sympy.S.NegativeOne)
    # A symbolic exponent such as 10^10 x becomes huge as soon as x is given a value.
    if not trivial_base and any(abs(r) > limits.max_exponent for r in exponent.atoms(sympy.Rational)):
        raise algebra.fail(too_big, exponent_operand.start)
    if not trivial_base and exponent.is_number:
        size = abs(exponent) if exponent.is_Rational else abs(exponent.evalf(15))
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
    result = sympy_call(algebra, lambda b, e: b**e, base, exponent)
    # SymPy merges (x^60)^60 into x^3600, which would be slow to evaluate once x is known.
    if (isinstance(result, sympy.Pow) and result.exp.is_Number and abs(result.exp) > limits.max_exponent
            and result.base not in (sympy.S.Zero, sympy.S.One, sympy.S.NegativeOne)):
        raise algebra.fail(too_big, exponent_operand.start)
    return result


def sympy_call(algebra: ScalarAlgebra, build, *args: sympy.Expr) -> sympy.Expr:
    """Build a SymPy value, turning SymPy's own arithmetic errors on odd numbers into a refusal."""
    try:
        return build(*args)
    except (ValueError, ArithmeticError) as error:  # e.g. SymPy's factor cache on some big radicands
        raise algebra.fail("Your answer could not be computed exactly; try writing it more simply.",
                           None) from error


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
    values = value if isinstance(value, tuple) else (value,)
    for entry in values:
        if isinstance(entry, tuple):
            check_defined(algebra, entry)
        elif entry.has(*_UNDEFINED):
            raise algebra.fail("Your answer is undefined: it divides by zero or takes the log of zero.", None)
        elif any(_digits(r) > algebra.limits.max_power_digits for r in entry.atoms(sympy.Rational)):
            raise algebra.fail(f"Your answer contains a number with more than "
                               f"{algebra.limits.max_power_digits} digits.", None)


def _parse_text(text: str, symbols: Mapping[str, sympy.Symbol], limits: Limits) -> Value:
    algebra = ScalarAlgebra(text, symbols, limits)
    value = parse(text, algebra, limits).value
    check_defined(algebra, value)
    return value


def parse_expression(text: str, *, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                     limits: Limits = DEFAULT_LIMITS) -> sympy.Expr | FormatFailure:
    """Read one scalar expression; symbols maps every accepted spelling to its Symbol."""
    try:
        value = _parse_text(text, symbols, limits)
    except Refused as refused:
        return refused.failure
    if isinstance(value, tuple):
        comma = text.find(",")
        return FormatFailure("You wrote a list of values where a single value is expected.", text,
                             comma if comma >= 0 else None,
                             "Write one value. For a decimal use a point, e.g. 1.5 rather than 1,5.")
    return value


def parse_value(raw: object, *, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                limits: Limits = DEFAULT_LIMITS) -> Value | FormatFailure:
    """Read what a YAML loader produced for an answer: a scalar, a vector or a matrix."""
    try:
        return _from_yaml(raw, symbols, limits, depth=0)
    except Refused as refused:
        return refused.failure


def _from_yaml(raw: object, symbols: Mapping[str, sympy.Symbol], limits: Limits, depth: int) -> Value:
    shown = _describe(raw)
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
        return _parse_text(repr(raw), symbols, limits)  # the shortest repr is exactly what was typed
    if isinstance(raw, str):
        return _parse_text(raw, symbols, limits)
    if isinstance(raw, (list, tuple)):
        return _from_yaml_list(raw, symbols, limits, depth)
    if isinstance(raw, dict):
        raise Refused(FormatFailure("Your answer has named parts where a single value was expected.",
                                    shown, None, "Write just the value, e.g. 3/4."))
    raise Refused(FormatFailure(f"Your answer was read as {type(raw).__name__}, not as a number.",
                                shown, None, "Put the answer in quotes, e.g. \"3/4\"."))


def _from_yaml_list(raw: list | tuple, symbols: Mapping[str, sympy.Symbol], limits: Limits,
                    depth: int) -> tuple:
    shown = _describe(raw)
    if depth >= 2:  # checked before looking inside, so a 10,000-deep list costs nothing
        raise Refused(FormatFailure("Your lists are nested too deeply; a matrix is a list of rows.",
                                    shown, None, _MATRIX_EXAMPLE))
    if not raw:
        raise Refused(FormatFailure("Your list is empty.", shown, None, _MATRIX_EXAMPLE))
    # Counted before any entry is parsed, so a huge list costs nothing.
    count = sum(len(item) if isinstance(item, (list, tuple)) else 1 for item in raw)
    if count > limits.max_elements:
        raise Refused(FormatFailure(f"Your answer has {count} entries; the limit is {limits.max_elements}.",
                                    shown, None))
    entries = []
    for number, item in enumerate(raw, start=1):
        try:
            entries.append(_from_yaml(item, symbols, limits, depth + 1))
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


def _describe(raw: object) -> str:
    """A short printable rendering of a YAML value for FormatFailure.text (never huge)."""
    if isinstance(raw, (list, tuple, dict)):
        return f"<a {type(raw).__name__} with {len(raw)} {'entry' if len(raw) == 1 else 'entries'}>"
    if isinstance(raw, int) and not isinstance(raw, bool) and abs(raw) >= 10**50:
        return f"<a {raw.bit_length()}-bit integer>"
    return str(raw)[:200]
