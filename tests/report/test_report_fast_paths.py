"""The report's shortcuts for matrices and tuples give exactly what the whole conversions give.

A class's reports show matrices and points whose entries repeat from student to student; they
are printed (SymPy) and converted to MathML (latex2mathml) entry by entry, each entry once. These
tests hold the shortcut to the slow path's very bytes, over the bank's own keys and a corpus of
entries of every kind the course shows (integers, fractions, roots, floats of two precisions,
symbols, trigonometry, powers), in every shape up to the 2×12 of a DLT row pair.
"""

from __future__ import annotations

import random
from typing import Any

import pytest
import sympy

from cvgrader.core import formatting
from cvgrader.api import key
from cvgrader.outputs.report import mathml

x, theta = sympy.symbols("x theta")
ENTRIES: list[Any] = [
    0, 1, -3, 10**12, sympy.Rational(7, 3), sympy.Rational(-1239, 50), sympy.sqrt(2) / 2, -sympy.sqrt(3) / 2,
    sympy.Float(0.25), sympy.Float(-157.38), sympy.Float("1.5", 30), x, 2 * x + 1, x**2, sympy.cos(theta),
    sympy.pi / 4, sympy.I, sympy.atan2(x, theta), sympy.Abs(x), sympy.exp(x), sympy.oo,
]
SHAPES = [(1, 1), (3, 1), (1, 3), (3, 3), (4, 4), (3, 4), (1, 10), (1, 11), (2, 12)]


def _matrices() -> list[sympy.ImmutableMatrix]:
    chosen = random.Random(20261215)
    made = [sympy.ImmutableMatrix(*shape, lambda i, j: chosen.choice(ENTRIES)) for shape in SHAPES for _ in range(25)]
    return made + [entry.expected for entry in key() if isinstance(entry.expected, sympy.MatrixBase)]


def _tuples() -> list[tuple[Any, ...]]:
    chosen = random.Random(1214)
    made = [tuple(chosen.choice(ENTRIES) for _ in range(length)) for length in (1, 2, 3, 4, 6) for _ in range(40)]
    return made + [entry.expected for entry in key() if isinstance(entry.expected, tuple)]


@pytest.mark.parametrize("display", [False, True])
def test_matrix_mathml_is_the_whole_conversion(display: bool) -> None:
    shortcut_taken = 0
    for matrix in _matrices():
        latex = sympy.latex(matrix)
        fast = mathml._matrix_to_mathml(latex, display)
        shortcut_taken += fast is not None
        assert mathml.latex_to_mathml(latex, display=display) == mathml._convert(latex, display), latex
    assert shortcut_taken > len(SHAPES) * 20  # the shortcut is taken, not only fallen back from


@pytest.mark.parametrize("display", [False, True])
def test_tuple_mathml_is_the_whole_conversion(display: bool) -> None:
    shortcut_taken = 0
    for value in _tuples():
        latex = formatting.latex(value)
        shortcut_taken += mathml._tuple_to_mathml(latex, display) is not None
        assert mathml.latex_to_mathml(latex, display=display) == mathml._convert(latex, display), latex
    assert shortcut_taken > 100


def test_matrix_printing_is_sympys() -> None:
    for matrix in _matrices():
        assert formatting.latex(matrix) == sympy.latex(matrix)
        rows = ", ".join("[" + ", ".join(sympy.sstr(entry) for entry in matrix.row(i)) + "]" for i in range(matrix.rows))
        assert formatting.plain(matrix) == f"[{rows}]"


def test_floats_of_another_precision_are_not_taken_from_memory() -> None:
    # Equal as SymPy values, but printed with their own digits.
    short, long = sympy.Float("1.5", 15), sympy.Float("1.5", 40)
    assert formatting.latex(sympy.ImmutableMatrix([[short]])) == sympy.latex(sympy.ImmutableMatrix([[short]]))
    assert formatting.latex(sympy.ImmutableMatrix([[long]])) == sympy.latex(sympy.ImmutableMatrix([[long]]))
    assert formatting.plain((long,)) == f"[{sympy.sstr(long)}]"


@pytest.mark.parametrize("latex", [
    r"\left[\begin{matrix}\text{a & b}\end{matrix}\right]",
    r"\left[\begin{matrix}\begin{matrix}1\end{matrix}\end{matrix}\right]",
    r"\left[\begin{array}{cc}1 & 2 & 3\end{array}\right]",
    r"\left(\left(1, 2\right), 3\right)",
    r"\left(f{\left(1, 2\right)}\right)",
    r"\left(\text{<script>}, 1\right)",
])
def test_what_the_shortcut_cannot_split_goes_the_whole_way(latex: str) -> None:
    assert mathml.latex_to_mathml(latex) == mathml._convert(latex, False)
