"""Read a product of elementary transforms as written in the course, R(45) T(1, 2)^-1, into its factors.

The same grammar as students' answers (cvgrader.parsing.parser): where a transform_product answer
needs the matrix a product stands for, a spec parameter needs its factors, so this algebra keeps
them as values.Factor records instead of multiplying them out.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from cvgrader.core.values import Factor, Product
from cvgrader.parsing.expression import NO_SYMBOLS, ScalarAlgebra, check_defined
from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.limits import DEFAULT_LIMITS, Limits
from cvgrader.parsing.parser import NameRole, Operand, parse
from cvgrader.parsing.products import degrees_argument

_EXAMPLE = "Write a product of transforms such as R(45) T(1, 2), or T(-1, -2)^-1."


class FactorAlgebra(ScalarAlgebra):
    """Builds Factor and Product values; numbers and symbols appear only as the factors' arguments."""

    transpose_by_caret = True

    def __init__(self, text: str, arity: Mapping[str, int], symbols: Mapping[str, sympy.Symbol],
                 limits: Limits) -> None:
        super().__init__(text, symbols, limits)
        self.arity = arity

    def role(self, name: str) -> NameRole | None:
        if name in self.arity:
            return NameRole.BOTH  # R alone is the rotation as a letter, R(45) a concrete one
        return super().role(name)

    def known_names(self) -> list[str]:
        return sorted({*self.arity, *self.symbols})

    def arguments(self, name: str) -> int | None:
        return self.arity[name] if name in self.arity else super().arguments(name)

    def name(self, name: str) -> object:
        return Factor(name) if name in self.arity else super().name(name)

    def scalar(self, operand: Operand, doing: str) -> sympy.Expr:
        if isinstance(operand.value, (Factor, Product)):
            raise self.fail(f"You cannot {doing} the transform {self.quote(operand)}.", operand.start, _EXAMPLE)
        return super().scalar(operand, doing)

    def call(self, name: str, spelling: str, args: list[Operand], start: int, end: int) -> object:
        if name not in self.arity:
            return super().call(name, spelling, args, start, end)
        values = [self.scalar(arg, f"pass to {spelling}(...)") for arg in args]
        if len(values) != self.arity[name]:
            raise self.fail(f"{spelling}(...) takes {self.arity[name]} value(s), but you gave {len(values)}.", start,
                            _EXAMPLE)
        # R takes degrees with or without the sign: 45° arrives as pi/4 and is read back as 45.
        if name == "R":
            values = [degrees_argument(value) for value in values]
        return Factor(name, tuple(values))

    def radians(self, operand: Operand) -> object:
        # R(...) takes degrees, and 45° is read back as 45; an angle in radians would be misread.
        raise self.fail("You wrote an angle in radians, but the angles of transforms are in degrees.", operand.end,
                        _EXAMPLE)

    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object:
        transforms = (Factor, Product)
        if not isinstance(left.value, transforms) and not isinstance(right.value, transforms):
            return super().binary(op, left, right, op_offset)
        if op != "*" or not (isinstance(left.value, transforms) and isinstance(right.value, transforms)):
            raise self.fail("A product of transforms only multiplies transforms.", op_offset, _EXAMPLE)
        return Product((*_factors(left.value), *_factors(right.value)))

    def power(self, base: Operand, exponent: Operand) -> object:
        if not isinstance(base.value, (Factor, Product)):
            return super().power(base, exponent)
        if exponent.value != -1:
            raise self.fail(f"A transform can be inverted (^-1) or transposed (^T), not raised to "
                            f"{self.quote(exponent)}.", exponent.start, _EXAMPLE)
        factor = _single(base.value)
        if factor is None:
            raise self.fail("Invert each factor of a product on its own.", base.start, _EXAMPLE)
        return Factor(factor.name, factor.args, not factor.inverse, factor.transpose)

    def transpose(self, operand: Operand) -> object:
        factor = _single(operand.value) if isinstance(operand.value, (Factor, Product)) else None
        if factor is None:
            return super().transpose(operand)
        return Factor(factor.name, factor.args, factor.inverse, not factor.transpose)

    def negate(self, operand: Operand) -> object:
        if isinstance(operand.value, (Factor, Product)):
            raise self.fail("A transform cannot be negated.", operand.start, _EXAMPLE)
        return super().negate(operand)

    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object:
        if any(isinstance(item.value, (Factor, Product)) for item in items) and not (bracket == "(" and len(items) == 1):
            raise self.fail("Write the factors side by side, not in a list.", start, _EXAMPLE)
        return super().group(items, bracket, start, end)


def _factors(value: Factor | Product) -> tuple[Factor, ...]:
    return value.factors if isinstance(value, Product) else (value,)


def _single(value: Factor | Product) -> Factor | None:
    factors = _factors(value)
    return factors[0] if len(factors) == 1 else None


def parse_product(text: str, *, arity: Mapping[str, int], symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
                  limits: Limits = DEFAULT_LIMITS) -> Product | FormatFailure:
    """Read "R(45) T(1, 2)" into its factors; `arity` names the transforms and their argument counts.

    Returns a FormatFailure (never raises) for text that is not such a product.
    """
    algebra = FactorAlgebra(text, arity, symbols, limits)
    try:
        value = parse(text, algebra, limits).value
        if not isinstance(value, (Factor, Product)):
            raise algebra.fail("This is not a product of transforms.", None, _EXAMPLE)
        product = value if isinstance(value, Product) else Product((value,))
        for factor in product.factors:
            check_defined(algebra, factor.args)
    except Refused as refused:
        return refused.failure
    return product
