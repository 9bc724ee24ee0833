"""Tolerance modes, and equivalence of expressions, as properties and as fixed cases."""

from __future__ import annotations

import dataclasses

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from cvgrader.answers import ANSWER_TYPES, Context
from cvgrader.answers.tolerance import close, equivalent, within
from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.core.model import Tolerance, ToleranceMode

Q = sympy.Rational
DEFAULT = Tolerance()


@pytest.mark.parametrize(("answer", "expected", "tolerance", "ok"), [
    (Q(117, 100), Q(34, 29), DEFAULT, True),
    (Q(12, 10), Q(34, 29), DEFAULT, False),
    (Q(333, 1000), Q(1, 3), DEFAULT, True),
    (Q(33, 100), Q(1, 3), DEFAULT, False),
    (Q(33, 100), Q(1, 3), Tolerance(ToleranceMode.SIGFIGS, 2), True),
    (Q(34, 100), Q(1, 3), Tolerance(ToleranceMode.SIGFIGS, 2), False),
    (Q(586, 1000), 2 - sympy.sqrt(2), Tolerance(ToleranceMode.DECIMALS, 3), True),
    (Q(585, 1000), 2 - sympy.sqrt(2), Tolerance(ToleranceMode.DECIMALS, 3), False),
    (Q(1, 10**12), sympy.Integer(0), DEFAULT, True),  # the absolute floor near zero
    (Q(1, 1000), sympy.Integer(0), DEFAULT, False),
    (Q(5, 10), Q(1, 2), Tolerance(ToleranceMode.ABSOLUTE, 0.01), True),
])
def test_close_by_mode(answer, expected, tolerance, ok):
    assert close(answer, expected, tolerance) is ok


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False).filter(lambda x: abs(x) > 1e-3)


@given(finite, st.floats(min_value=0, max_value=0.0049))
def test_relative_error_below_the_tolerance_is_accepted(value, error):
    assert within(complex(value * (1 + error)), complex(value), DEFAULT)


@given(finite, st.floats(min_value=0.0051, max_value=10))
def test_relative_error_above_the_tolerance_is_refused(value, error):
    assert not within(complex(value * (1 + error)), complex(value), DEFAULT)


@given(finite, st.integers(min_value=1, max_value=8))
def test_a_value_rounded_to_n_sigfigs_passes_n_sigfigs(value, n):
    rounded = float(f"{value:.{n}g}")
    assert within(complex(rounded), complex(value), Tolerance(ToleranceMode.SIGFIGS, n))


x, y = sympy.symbols("x y", positive=True)


@pytest.mark.parametrize(("answer", "expected", "ok"), [
    ((x + y) ** 2, x**2 + 2 * x * y + y**2, True),
    (sympy.sin(x) ** 2 + sympy.cos(x) ** 2, sympy.Integer(1) + 0 * x, True),
    (sympy.sqrt(x**2), x, True),
    (sympy.log(x * y), sympy.log(x) + sympy.log(y), True),
    (x / y, y / x, False),
    (x**2, x**3, False),
    (Q(7854, 10000) * x, sympy.pi / 4 * x, True),  # a decimal coefficient within tolerance
])
def test_expression_equivalence(answer, expected, ok):
    assert equivalent(answer, expected, DEFAULT) is ok


def test_a_matrix_marked_up_to_scale_accepts_any_nonzero_multiple():
    exercise = next(e for e in load_assignment() if e.id == "2h")
    spec = dataclasses.replace(exercise.answer, up_to_scale=True)
    context = Context(exercise, spec, None, solve(exercise).expected, DEFAULT)
    matrix = ANSWER_TYPES["matrix"]
    assert matrix.match(matrix.read([[2, 0, 0], [0, 3, 0], [0, 0, 6]], context), context.expected, context).equal
    assert matrix.match(matrix.read([[-2, 0, 0], [0, -3, 0], [0, 0, -6]], context), context.expected, context).equal
    assert not matrix.match(matrix.read([[0, 0, 0], [0, 0, 0], [0, 0, 0]], context), context.expected, context).equal
    assert not matrix.match(matrix.read([[2, 0, 0], [0, 2, 0], [0, 0, 6]], context), context.expected, context).equal
