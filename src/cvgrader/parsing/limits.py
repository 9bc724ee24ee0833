"""Bounds that keep parsing of hostile student input fast and small."""

from __future__ import annotations

from dataclasses import dataclass

# Parsing recursion grows with max_depth; beyond this Python's own recursion limit could be reached.
_DEPTH_CEILING = 100


@dataclass(frozen=True, slots=True)
class Limits:
    """Every bound is checked before the work it protects is done.

    max_length: characters in one answer string (checked before tokenising).
    max_depth: nesting of parentheses, brackets, function calls, unary signs and powers
        (at most 100, so parsing can never reach Python's recursion limit).
    max_digits: digits in one number literal, and in a Python int handed over by YAML; exact
        numbers under a root or fractional power may have at most twice this many digits,
        because SymPy factors them.
    max_exponent: largest |exponent| of a power whose base is not 0, 1 or -1; also the largest
        |exponent| in scientific notation such as 1e-3.
    max_nodes: tokens (numbers, names, operators, brackets) in one answer.
    max_elements: entries in one vector or matrix (all rows together).
    max_power_digits: estimated digits of an exact number a power may produce, checked before
        the power is computed (stops (10^30)^64 nested inside further powers); also the most
        digits any exact number in a finished answer may have.
    """

    max_length: int = 2000
    max_depth: int = 16
    max_digits: int = 30
    max_exponent: int = 64
    max_nodes: int = 500
    max_elements: int = 64
    max_power_digits: int = 1000

    def __post_init__(self) -> None:
        for name in self.__slots__:
            if getattr(self, name) < 1:
                raise ValueError(f"Limits.{name} must be positive")
        if self.max_depth > _DEPTH_CEILING:
            raise ValueError(f"Limits.max_depth must be at most {_DEPTH_CEILING}")


DEFAULT_LIMITS = Limits()
