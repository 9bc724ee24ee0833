"""Angle readings: a bare number under sin, cos and tan in degrees, and answers that are angles in a unit."""

import pytest
import sympy

from cvgrader.parsing import (RADIANS_READING, AngleReading, AngleUnit, FormatFailure, parse_matrix_expression,
                              parse_product, parse_value, parse_with_angles)
from cvgrader.core.transforms import ELEMENTARY

DEG, RAD = AngleUnit.DEGREES, AngleUnit.RADIANS
TRIG_IN_DEGREES = AngleReading(trig=DEG)  # an exercise whose angles are in degrees
DEGREES_PART = AngleReading(trig=DEG, answer=DEG)  # a part that asks for an angle in degrees
DEGREES_ONLY_ANSWER = AngleReading(trig=RAD, answer=DEG)  # the same, with `angles: radians`
pi, sqrt, Rational = sympy.pi, sympy.sqrt, sympy.Rational
alpha = sympy.Symbol("alpha")

# (raw, reading, value, the bare arguments read in degrees)
READ = [
    ("cos 45", RADIANS_READING, sympy.cos(45), ()),
    ("cos 45", TRIG_IN_DEGREES, sqrt(2) / 2, ("45",)),
    ("cos(45) - sin(45)", TRIG_IN_DEGREES, 0, ("45", "45")),
    ("sin(-30)", TRIG_IN_DEGREES, Rational(-1, 2), ("-30",)),
    ("tan(2*22.5)", TRIG_IN_DEGREES, 1, ("2*22.5",)),
    ("sqrt(2) cos 45", TRIG_IN_DEGREES, 1, ("45",)),
    ("cos 0", TRIG_IN_DEGREES, 1, ()),
    ("cos(45°)", TRIG_IN_DEGREES, sqrt(2) / 2, ()),
    ("cos(45deg)", TRIG_IN_DEGREES, sqrt(2) / 2, ()),
    ("cos(pi/3)", TRIG_IN_DEGREES, Rational(1, 2), ()),
    ("sin(0.5 rad)", TRIG_IN_DEGREES, sympy.sin(Rational(1, 2)), ()),
    ("sin(0.5 radians)", TRIG_IN_DEGREES, sympy.sin(Rational(1, 2)), ()),
    ("cos(sqrt(2))", TRIG_IN_DEGREES, sympy.cos(sqrt(2)), ()),
    ("sin(asin(1/2))", TRIG_IN_DEGREES, Rational(1, 2), ()),
    ("cos(pi/4) + sin 45", TRIG_IN_DEGREES, sqrt(2), ("45",)),
    ("cos(alpha)", TRIG_IN_DEGREES, sympy.cos(alpha), ()),
    (["cos 60", "sin 30"], TRIG_IN_DEGREES, (Rational(1, 2), Rational(1, 2)), ("60", "30")),
    ([["cos 60", 0], [0, "cos(60°)"]], TRIG_IN_DEGREES, ((Rational(1, 2), 0), (0, Rational(1, 2))), ("60",)),
    ("-157.38°", DEGREES_PART, Rational(-7869, 50), ()),
    ("−157.38°", DEGREES_PART, Rational(-7869, 50), ()),
    ("-157.38 deg", DEGREES_PART, Rational(-7869, 50), ()),
    ("-157.38", DEGREES_PART, Rational(-7869, 50), ()),
    ("pi rad", DEGREES_PART, 180, ()),
    ("-2.7468 rad", DEGREES_PART, Rational(-27468, 10000) * 180 / pi, ()),
    ("asin(1/2)", DEGREES_PART, 30, ()),
    ("sin(30°)", DEGREES_ONLY_ANSWER, Rational(1, 2), ()),
    ("sin(asin(1/2))", DEGREES_ONLY_ANSWER, Rational(1, 2), ()),
    ("sin 30", DEGREES_ONLY_ANSWER, sympy.sin(30), ()),
    ("90°", RADIANS_READING, pi / 2, ()),
    ("1.5 rad", RADIANS_READING, Rational(3, 2), ()),
    ("asin(1/2)", RADIANS_READING, pi / 6, ()),
]


@pytest.mark.parametrize(("raw", "reading", "value", "in_degrees"), READ,
                         ids=[f"{row[0]}-{index}" for index, row in enumerate(READ)])
def test_angles_are_read_in_the_unit_the_reading_says(raw, reading, value, in_degrees):
    found, noted = parse_with_angles(raw, angles=reading, symbols={"alpha": alpha})
    assert not isinstance(found, FormatFailure), found
    entries = found if isinstance(found, tuple) else (found,)
    wanted = value if isinstance(value, tuple) else (value,)
    flat = [e for entry in entries for e in (entry if isinstance(entry, tuple) else (entry,))]
    flat_wanted = [e for entry in wanted for e in (entry if isinstance(entry, tuple) else (entry,))]
    assert all(sympy.simplify(a - b) == 0 for a, b in zip(flat, flat_wanted, strict=True)), found
    assert noted == in_degrees


def test_parse_value_reads_as_it_always_has():
    assert parse_value("cos 45") == sympy.cos(45)
    assert parse_value("45°") == pi / 4
    assert parse_value("1 rad") == 1


def test_a_unit_word_without_an_angle_is_refused_with_an_example():
    failure = parse_value("rad")
    assert isinstance(failure, FormatFailure) and "without an angle" in failure.message
    assert failure.example == "0.785 rad"


def test_a_declared_symbol_named_rad_stays_a_symbol():
    rad = sympy.Symbol("rad")
    assert parse_value("2 rad", symbols={"rad": rad}) == 2 * rad


@pytest.mark.parametrize("read", [
    lambda: parse_matrix_expression("R(0.785 rad)", matrices={}, functions={"R": ELEMENTARY["R"]}),
    lambda: parse_product("R(0.785 rad) T(1, 2)", arity={"R": 1, "T": 2}),
], ids=["transform product", "spec product"])
def test_radians_are_refused_where_angles_are_degrees(read):
    failure = read()
    assert isinstance(failure, FormatFailure) and "angles" in failure.message and "degrees" in failure.message
