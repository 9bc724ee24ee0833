"""Accepted notations and refused input of parse_expression and parse_value."""

import pytest
import sympy

from cvgrader.parsing import FormatFailure, Limits, parse_expression, parse_value

ku, kv, alpha, L, d, f, x = sympy.symbols("k_u k_v alpha L d f x")
SYMBOLS = {"k_u": ku, "ku": ku, "k_v": kv, "kv": kv, "alpha": alpha, "α": alpha, "L": L, "d": d, "f": f, "x": x}
pi, sqrt, Rational = sympy.pi, sympy.sqrt, sympy.Rational


def same(actual, expected) -> bool:
    return actual == expected or sympy.simplify(actual - expected) == 0


ACCEPTED = [
    ("3", 3),
    ("-7", -7),
    ("1.17", Rational(117, 100)),
    (".5", Rational(1, 2)),
    ("5.", 5),
    ("1e-3", Rational(1, 1000)),
    ("2.5E4", 25000),
    ("1e−3", Rational(1, 1000)),
    ("2.5×10^4", 25000),
    ("2.5*10^4", 25000),
    ("2.5·10⁴", 25000),
    ("3/4", Rational(3, 4)),
    ("1 ÷ 4", Rational(1, 4)),
    ("2 - sqrt(2)", 2 - sqrt(2)),
    ("sqrt(2)", sqrt(2)),
    ("√2", sqrt(2)),
    ("√(2)", sqrt(2)),
    ("√2/2", sqrt(2) / 2),
    ("2√2", 2 * sqrt(2)),
    ("sqrt2", sqrt(2)),
    ("2sqrt(2)", 2 * sqrt(2)),
    ("pi", pi),
    ("π/4", pi / 4),
    ("2 pi", 2 * pi),
    ("2π", 2 * pi),
    ("2pi", 2 * pi),
    ("exp(1)", sympy.E),
    ("ln(exp(2))", 2),
    ("log(1)", 0),
    ("abs(-3)", 3),
    ("2^3", 8),
    ("2**3", 8),
    ("2^3^2", 512),
    ("-2^2", -4),
    ("2^-1", Rational(1, 2)),
    ("4^(1/2)", 2),
    ("x²", x**2),
    ("x³", x**3),
    ("x⁻¹", 1 / x),
    ("2*3", 6),
    ("2·3", 6),
    ("2×3", 6),
    ("2⋅3", 6),
    ("−3", -3),
    ("5 – 2", 3),
    ("+3", 3),
    ("- -3", 3),
    ("(1+2)(3+4)", 21),
    ("2(3)", 6),
    ("3k_u", 3 * ku),
    ("k_u k_v", ku * kv),
    ("ku*kv", ku * kv),
    ("kukv", ku * kv),
    ("45°", pi / 4),
    ("45 deg", pi / 4),
    ("90degrees", pi / 2),
    ("cos(45°)", sqrt(2) / 2),
    ("sin(30°)", Rational(1, 2)),
    ("sin 30°", Rational(1, 2)),
    ("cos(a)^4".replace("a", "α"), sympy.cos(alpha) ** 4),
    ("cos^4(α)", sympy.cos(alpha) ** 4),
    ("cos²(alpha)", sympy.cos(alpha) ** 2),
    ("arctan(1)", pi / 4),
    ("atan(1)", pi / 4),
    ("asin(1)", pi / 2),
    ("arccos(0)", pi / 2),
    ("tan(pi/4)", 1),
    ("L*pi/4*(d/f)^2*cos(α)^4", L * pi / 4 * (d / f) ** 2 * sympy.cos(alpha) ** 4),
    ("1/2 x", x / 2),
    ("\u00a01 +\t2\n", 3),
    ("0^0", 1),
    ("1^(10^10)", 1),
]


@pytest.mark.parametrize(("text", "expected"), ACCEPTED)
def test_accepted_notation_has_exact_value(text, expected):
    value = parse_expression(text, symbols=SYMBOLS)
    assert not isinstance(value, FormatFailure), value
    assert same(value, sympy.sympify(expected) if isinstance(expected, int) else expected)


def test_decimal_is_exact_rational_not_float():
    value = parse_expression("1.17")
    assert isinstance(value, sympy.Rational) and value == Rational(117, 100)
    assert not parse_expression("0.1 + 0.2").has(sympy.Float)


REFUSED = [
    # (text, part of the message, offset)
    ("2 3", "two numbers side by side", 2),
    ("2 + * 3", "'*' where a number or name was expected", 4),
    ("2 +", "ends too early", 3),
    ("(1 + 2", "never closed", 0),
    ("1 + 2)", "without a matching '('", 5),
    ("(1]", "closed it with ']'", 2),
    ("()", "empty brackets", 0),
    ("foo + 1", "You wrote 'foo', which this question does not use", 0),
    ("2 * bar", "Names you can use here: L, alpha", 4),
    ("x1", "You wrote 'x1'", 0),
    ("2e", "Euler", 1),
    ("sin", "without an argument", 0),
    ("sin + 1", "without an argument", 0),
    ("sqrt 2 x", "unclear how much", 7),
    ("cos^-1(x)", "negative power", 3),
    ("sin^2 x", "argument in parentheses", 6),
    ("1/0", "divided by zero", 1),
    ("log(0)", "undefined", None),
    ("sin(1, 2)", "takes one argument", 0),
    ("1,5", "a list of values where a single value is expected", 1),
    ("(1, 2)", "a list of values", 2),
    ("sqrt((1, 2))", "list", 5),
    ("1.2.3", "two decimal points", 3),
    ("x = 3", "character '='", 2),
    ("|x|", "character '|'", 0),
    ("", "empty", 0),
    ("   ", "empty", 0),
    ("deg", "without an angle", 0),
    ("(1,)", "comma with no entry", 3),
    ("x^T", "You wrote 'T'", 2),
]


@pytest.mark.parametrize(("text", "fragment", "offset"), REFUSED)
def test_refused_input_reports_what_and_where(text, fragment, offset):
    failure = parse_expression(text, symbols=SYMBOLS)
    assert isinstance(failure, FormatFailure), failure
    assert fragment in failure.message
    if offset is not None:
        assert failure.offset == offset
    assert failure.text == text


def test_transpose_in_scalar_grammar_is_refused():
    assert isinstance(parse_expression("xᵀ", symbols=SYMBOLS), FormatFailure)


def test_messages_are_second_person():
    for text in ["2 3", "foo", "(1", "2 + * 3", "1/0"]:
        assert parse_expression(text).message.startswith(("You", "Your"))


def test_structural_failures_give_an_example():
    for text in ["2 3", "(1 + 2", "(1]", "()", "sin", "sqrt 2 x", "2e", "1,5"]:
        assert parse_expression(text, symbols=SYMBOLS).example, text


def test_unknown_name_without_symbols_says_no_names():
    failure = parse_expression("k")
    assert "uses no names" in failure.message


def test_declared_symbol_e_is_allowed():
    e = sympy.Symbol("e")
    assert parse_expression("2e", symbols={"e": e}) == 2 * e
    assert parse_expression("2e3", symbols={"e": e}) == 2000  # scientific notation still wins


VALUES = [
    (3, sympy.Integer(3)),
    (-12, sympy.Integer(-12)),
    (0.1, Rational(1, 10)),
    (1.17, Rational(117, 100)),
    (-0.5, Rational(-1, 2)),
    (1e-5, Rational(1, 100000)),
    ("sqrt(2)/2", sqrt(2) / 2),
    ("(1/2, 1/2)", (Rational(1, 2), Rational(1, 2))),
    ("1/2, 1/2", (Rational(1, 2), Rational(1, 2))),
    ("[1, 2, 3]", (1, 2, 3)),
    ("[3]", (3,)),
    ("[[1, 0], [0, 1]]", ((1, 0), (0, 1))),
    ("((1, 2), (3, 4))", ((1, 2), (3, 4))),
    ([1, "sqrt(2)", 0.5], (1, sqrt(2), Rational(1, 2))),
    (["1/2", "1/2"], (Rational(1, 2), Rational(1, 2))),
    ([["k_u", 0, 512], [0, "kv", 512], [0, 0, 1]], ((ku, 0, 512), (0, kv, 512), (0, 0, 1))),
    (["(1, 2)", "(3, 4)"], ((1, 2), (3, 4))),
    ((1, 2), (1, 2)),
]


@pytest.mark.parametrize(("raw", "expected"), VALUES)
def test_parse_value_shapes(raw, expected):
    value = parse_value(raw, symbols=SYMBOLS)
    assert value == expected
    assert type(value) is type(expected) or isinstance(value, sympy.Expr)


VALUE_REFUSALS = [
    (True, "yes/no value true"),
    (False, "yes/no value false"),
    (None, "You left this answer empty."),
    (float("nan"), "infinity or 'not a number'"),
    (float("inf"), "infinity"),
    (float("-inf"), "infinity"),
    ({"a": 1}, "named parts"),
    ([], "list is empty"),
    ([[1, 2, 3], [4, 5]], "Your matrix has rows of different lengths: row 1 has 3 entries, row 2 has 2."),
    ("[[1, 2, 3], [4, 5]]", "row 1 has 3 entries, row 2 has 2"),
    ([1, [2]], "mixes single values and lists"),
    ("[1, [2]]", "mixes single values and lists"),
    ([[[1]]], "nested too deeply"),
    ("[[[1]]]", "nested too deeply"),
    ([[1, 2], [3, "foo"]], "In row 2, entry 2: You wrote 'foo'"),
    (["1", "2 3"], "In entry 2: You wrote two numbers"),
    (list(range(65)), "limit is 64"),
    ([[1] * 9] * 9, "81 entries"),
    (10**40, "more than 30 digits"),
    (1.5e300, "too large"),
    (object(), "not as a number"),
]


@pytest.mark.parametrize(("raw", "fragment"), VALUE_REFUSALS)
def test_parse_value_refusals(raw, fragment):
    failure = parse_value(raw, symbols=SYMBOLS)
    assert isinstance(failure, FormatFailure), failure
    assert fragment in failure.message


def test_entry_failure_points_into_the_entry_text():
    failure = parse_value(["1", "2 + * 3"])
    assert failure.text == "2 + * 3" and failure.offset == 4


def test_custom_limits_apply():
    assert isinstance(parse_expression("1+2+3", limits=Limits(max_nodes=3)), FormatFailure)
    assert isinstance(parse_value([1, 2, 3], limits=Limits(max_elements=2)), FormatFailure)
    assert isinstance(parse_expression("((1))", limits=Limits(max_depth=1)), FormatFailure)
    assert parse_expression("((1))", limits=Limits(max_depth=2)) == 1
    with pytest.raises(ValueError):
        Limits(max_depth=0)
