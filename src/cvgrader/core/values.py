"""Exact expected-answer values that are not plain SymPy objects: dimensions and transform products."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

# A vector is a tuple of exact SymPy expressions; a matrix is a sympy.ImmutableMatrix; a choice is
# a frozenset of option ids; free text is a str. Multi-part answers are dicts of part name -> value.


@dataclass(frozen=True, slots=True)
class Dimensions:
    """The shape of a matrix, as a student writes it: 3x4."""

    rows: int
    cols: int

    def __str__(self) -> str:
        return f"{self.rows}x{self.cols}"

    def latex(self) -> str:
        return rf"{self.rows} \times {self.cols}"


@dataclass(frozen=True, slots=True)
class Factor:
    """One elementary transform in a product: T(1, 2), R(45) (degrees), S(3, 2), or a bare symbol R."""

    name: str
    args: tuple[sympy.Expr, ...] = ()
    inverse: bool = False
    transpose: bool = False

    def __str__(self) -> str:
        text = self.name
        if self.args:
            text += "(" + ", ".join(sympy.sstr(arg) for arg in self.args) + ")"
        if self.transpose:
            text += "^T"
        if self.inverse:
            text += "^-1"
        return text

    def latex(self) -> str:
        text = self.name
        if self.args:
            unit = "^\\circ" if self.name == "R" else ""
            text += r"\left(" + ", ".join(sympy.latex(arg) + unit for arg in self.args) + r"\right)"
        if self.transpose:
            text = "{" + text + "}^{T}"
        if self.inverse:
            text = "{" + text + "}^{-1}"
        return text


@dataclass(frozen=True, slots=True)
class Product:
    """A product of transforms written left to right, applied to a point right to left."""

    factors: tuple[Factor, ...]

    def __str__(self) -> str:
        return " ".join(str(factor) for factor in self.factors)

    def latex(self) -> str:
        return r"\,".join(factor.latex() for factor in self.factors)
