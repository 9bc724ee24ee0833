"""Verdicts bounded by counts, never by a clock: the same on a frozen, a slow and a normal clock.

Also: equivalence decided by a fixed number of seeded points, with a bounded expansion as the
only fallback and undecided where neither decides; scale tests relative to the answer's size;
values that are not real never within tolerance of real ones.
"""

from __future__ import annotations

import itertools
import time

import pytest
import sympy

from cvgrader.answers import tolerance as tol
from cvgrader.answers.bounds import Undecided
from cvgrader.answers.numeric import scale_between
from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.core.model import Tolerance
from cvgrader.core.results import Status

BANK = {exercise.id: exercise for exercise in load_assignment()}
SOLUTIONS = {exercise_id: solve(exercise) for exercise_id, exercise in BANK.items()}
DEFAULT = Tolerance()
x, y = sympy.symbols("x y")

# Answers whose checking takes the most points, algebra or numeric work: a right answer only the
# points prove, a wrong one, undecided ones, a huge transform product, a symbolic matrix.
ANSWERS = [
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^4"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^4*(sin(d)^2 + cos(d)^2)"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^2"),
    ("4b", "L*pi/4*(d/f)^2*cos(alpha)^4 + 10^40*(sin(L)^2 + cos(L)^2 - 1)"),
    ("4b", "(L + d + f + alpha)^64"),
    ("2i", " ".join(["R(1)^64"] * 8)),
    ("2i", "R(1)^64 R(1)^-64 T(-1, -2) R(-45)"),
    ("3b", "R^T (P - T)"),
    ("3e", [["ku", 0, 512], [0, "kv", 512], [0, 0, 1]]),
    ("3e", [["2 ku", 0, 1024], [0, "2 kv", 1024], [0, 0, 2]]),
    ("3e", [["ku + 10^40*(sin(ku)^2 + cos(ku)^2 - 1)", 0, 512], [0, "kv", 512], [0, 0, 1]]),
    ("2c", ["cos(45 rad) - sin(45 rad)", "sin(45 rad) + cos(45 rad)"]),
    ("1d", {"homogeneous": [1, 1, 1], "another": [1e-11, 1e-11, 1e-11]}),
]


def verdicts() -> list[tuple]:
    # Memoised values would let a second run skip the work whose clock-independence is tested.
    tol.numeric.cache_clear()
    tol.answer_number.cache_clear()
    results = [grade_exercise(BANK[exercise_id], raw, SOLUTIONS[exercise_id]) for exercise_id, raw in ANSWERS]
    return [(result.status, result.score, tuple(part.verdict.feedback for part in result.parts)) for result in results]


def _patch_clocks(monkeypatch, clock) -> None:
    for name in ("perf_counter", "monotonic", "time", "process_time"):
        monkeypatch.setattr(time, name, clock)
    for name in ("perf_counter_ns", "monotonic_ns", "time_ns"):
        monkeypatch.setattr(time, name, lambda: int(clock() * 1e9))


def test_verdicts_are_the_same_with_a_frozen_and_a_slow_clock(monkeypatch):
    normal = verdicts()
    assert {status for status, _, _ in normal} >= {Status.CORRECT, Status.INCORRECT, Status.PARTIAL, Status.UNDECIDED}

    _patch_clocks(monkeypatch, lambda: 1_000_000.0)  # time stands still
    frozen = verdicts()

    ticks = itertools.count()
    _patch_clocks(monkeypatch, lambda: next(ticks) * 3600.0)  # every reading an hour later: a loaded machine
    slow = verdicts()

    assert frozen == normal and slow == normal


def test_equivalence_modules_read_no_clock():
    import inspect

    from cvgrader.answers import numeric, transform_product
    from cvgrader.parsing import evaluate

    for module in (tol, numeric, transform_product, evaluate):
        source = inspect.getsource(module)
        assert "import time" not in source and "perf_counter" not in source and "monotonic" not in source, module


@pytest.mark.parametrize(("answer", "expected"), [
    (sympy.sin(x) ** 2 + sympy.cos(x) ** 2, sympy.Integer(1) + 0 * x),
    (sympy.log(x * y), sympy.log(x) + sympy.log(y)),
    ((x + y) ** 10, sympy.expand((x + y) ** 10)),
    (sympy.atan(sympy.tan(x)), x),  # x in (0.5, 1.5) is inside (-pi/2, pi/2)
])
def test_identities_are_proved_by_the_points(answer, expected):
    assert tol.equivalent(answer, expected, DEFAULT) is True


def test_a_difference_at_one_point_is_enough_to_be_wrong():
    assert tol.equivalent(x**2 + 1e-3 * x, x**2, Tolerance(value=1e-6)) is False


def test_an_answer_not_real_where_the_right_one_is_real_is_wrong():
    assert tol.equivalent(x + sympy.sqrt(-x) / 10**12, x, DEFAULT) is False


# log(x - 29/20) is real only for x > 1.45: at most a few of the points in (0.5, 1.5) are in its domain.
NARROW = sympy.log(x - sympy.Rational(29, 20))


def test_where_the_points_cannot_decide_a_small_expansion_can():
    answer = NARROW + (x + 1) ** 2 - x**2 - 2 * x - 1
    assert answer != NARROW
    assert tol.equivalent(answer, NARROW, DEFAULT) is True


def test_where_neither_points_nor_a_bounded_expansion_decide_the_answer_is_undecided_not_wrong():
    # Equal in truth, but the difference only expands to zero through 2,145 terms: too many to try.
    answer = NARROW + (x + y + 1) ** 64 - ((x + y) ** 2 + 2 * (x + y) + 1) ** 32
    with pytest.raises(Undecided):
        tol.equivalent(answer, NARROW, DEFAULT)


def test_expansion_is_estimated_before_it_is_done():
    assert tol._expanded_terms((x + y + 1) ** 64, tol.MAX_EXPANDED_TERMS) > tol.MAX_EXPANDED_TERMS
    assert tol._expanded_terms((x + y) ** 2 * (x - y), tol.MAX_EXPANDED_TERMS) == 6
    assert tol._expanded_terms(sympy.sin((x + y + 1) ** 64), tol.MAX_EXPANDED_TERMS) > tol.MAX_EXPANDED_TERMS


def test_a_value_dominated_by_rounding_is_undecided_not_wrong():
    answer = x + 10**40 * (sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1)
    with pytest.raises(Undecided):
        tol.equivalent(answer, x, DEFAULT)


@pytest.mark.parametrize("imaginary", [1e-9, 1e-15, 1e-30])
def test_a_value_with_an_imaginary_part_is_never_within_tolerance(imaginary):
    assert not tol.within(complex(30, imaginary), complex(30, 0), DEFAULT)
    assert tol.within(complex(30, 0), complex(30, 0), DEFAULT)


Q = sympy.Rational


@pytest.mark.parametrize("factor", [Q(1, 10**11), Q(1, 10**60), Q(-3, 10**40), Q(10**20), sympy.sqrt(2) / 10**30])
def test_any_nonzero_multiple_is_a_multiple_however_small_or_large(factor):
    expected = (Q(1), Q(2), Q(3))
    assert scale_between(tuple(factor * e for e in expected), expected, DEFAULT) is not None


def test_the_scale_test_is_relative_to_the_answer():
    expected = (Q(1), Q(2), Q(3))
    tiny = Q(1, 10**11)
    # Off by 1 % in the second entry: wrong at any scale, however small the absolute error.
    assert scale_between((tiny, tiny * Q(202, 100), 3 * tiny), expected, DEFAULT) is None
    assert scale_between((Q(0), Q(0), Q(0)), expected, DEFAULT) is None


def test_an_imaginary_multiple_is_not_a_multiple():
    expected = (Q(1), Q(2), Q(3))
    assert scale_between(tuple(sympy.I * e for e in expected), expected, DEFAULT) is None


def test_a_symbolic_multiple_is_found_without_cancel():
    expected = (x, y, Q(1))
    assert scale_between((2 * x, 2 * y, Q(2)), expected, DEFAULT) == 2
    assert scale_between((x * x, x * y, x), expected, DEFAULT) is None  # a factor that varies is no rescaling
    big = (x + y + 1) ** 64
    assert scale_between((big * x, big * y, big), expected, DEFAULT) is None
