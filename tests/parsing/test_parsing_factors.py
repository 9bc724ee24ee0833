"""Spec parameters that hold products of transforms are read by the students' grammar, not a second one."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy

from cvgrader import api
from cvgrader.io import paths
from cvgrader.engine.solve import solve
from cvgrader.parsing import FormatFailure, parse_product
from cvgrader.spec import load_exercise
from cvgrader.core.transforms import ELEMENTARY_ARITY
from cvgrader.core.values import Factor, Product

R45_T12 = Product((Factor("R", (sympy.Integer(45),)), Factor("T", (sympy.Integer(1), sympy.Integer(2)))))


@pytest.mark.parametrize("text, expected, note", [
    ("R(45) T(1, 2)", R45_T12, "the course's way"),
    ("R(45°) T(1, 2)", R45_T12, "a degree sign: 45°, not π/4 degrees"),
    ("R(pi/4) T(1, 2)", R45_T12, "an angle in radians is read back in degrees, as for students"),
    ("R(45)*T(1, 2)", R45_T12, "an explicit product"),
    ("R(45)·T(1,2)", R45_T12, "a typographic dot"),
    ("T(1, 2)^-1", Product((Factor("T", (sympy.Integer(1), sympy.Integer(2)), inverse=True),)), "an inverse"),
    ("R(30)ᵀ", Product((Factor("R", (sympy.Integer(30),), transpose=True),)), "a transpose"),
    ("S(1/2, 3)", Product((Factor("S", (sympy.Rational(1, 2), sympy.Integer(3))),)), "exact fractions"),
])
def test_products_read_as_students_write_them(text: str, expected: Product, note: str) -> None:
    assert parse_product(text, arity=ELEMENTARY_ARITY) == expected, note


@pytest.mark.parametrize("text, message, note", [
    ("R(45, 1)", "R(...) takes 1 value(s), but you gave 2", "arity"),
    ("(R(45) T(1, 2))^-1", "Invert each factor of a product on its own", "an inverse of a product"),
    ("R(45) + T(1, 2)", "only multiplies transforms", "a sum of transforms"),
    ("3", "not a product of transforms", "a bare number"),
    ("R(__import__)", "which this question does not use", "code is a name like any other"),
])
def test_what_is_not_a_product_is_a_failure(text: str, message: str, note: str) -> None:
    failure = parse_product(text, arity=ELEMENTARY_ARITY)
    assert isinstance(failure, FormatFailure) and message in failure.message, note


def test_a_degree_sign_in_a_spec_gives_the_same_key_as_without(tmp_path: Path) -> None:
    source = (paths.assignment_dir() / "2i.yaml").read_text(encoding="utf-8")
    assert "R(45) T(1, 2)" in source
    (tmp_path / "2i.yaml").write_text(source.replace("R(45) T(1, 2)", "R(45°) T(1, 2)"), encoding="utf-8")
    with_sign = solve(load_exercise(tmp_path / "2i.yaml")).expected
    printed = solve(next(e for e in api.load_assignment() if e.id == "2i")).expected
    assert with_sign == printed
