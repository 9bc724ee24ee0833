"""Hostile input is refused with work bounded by its size, and the parser never evaluates student text as code.

The bound is counted in function calls, not seconds: bench/bench_hostile.py measures the time."""

import pathlib
import re
import sys

import pytest
import sympy

import cvgrader.parsing
from cvgrader.parsing import FormatFailure, Limits, parse_expression, parse_matrix_expression, parse_value

from budget import OverBudget, call_budget, linear_bound

x = sympy.Symbol("x")


def refused_within_bound(parse, raw, *args, **kwargs) -> FormatFailure:
    """What `parse` returns for `raw`, which must be a FormatFailure reached within linear_bound(raw) calls."""
    try:
        with call_budget(linear_bound(raw)) as calls:
            result = parse(raw, *args, **kwargs)
    except OverBudget as over:
        pytest.fail(f"refusing {short_id(raw)} took {over}")
    assert calls.count <= calls.limit  # also when the code under test caught OverBudget itself
    assert isinstance(result, FormatFailure), result
    return result


HOSTILE_TEXT = [
    ("__import__('os').system('x')", None),
    ("__import__", "__import__"),
    ("().__class__", None),
    ("().__class__.__bases__[0].__subclasses__()", None),
    ("lambda: 1", None),
    ("exec", "exec"),
    ("eval(1)", "eval"),
    ("open('/etc/passwd').read()", None),
    ("<script>alert(1)</script>", None),
    ("9**9**9**9", "too large"),
    ("10^10^10", "too large"),
    ("2^(10^10 x)", "too large"),
    ("2^(pi^10)", "too large"),
    ("(((2^64)^64)^64)^64", "digits"),
    ("((10^30)^33)^2", "digits"),
    ("x^60^2", "too large"),
    ("(x^60)^60", "too large"),
    ("1e999999", "power of ten"),
    ("1e-999999", "power of ten"),
    ("99999999999999999999999999999999999999999", "41 digits"),
    ("1" * 100_000, "100000 characters"),
    ("(" * 10_000 + "1" + ")" * 10_000, "characters"),
    ("(" * 200 + "1" + ")" * 200, "nested too deeply"),
    ("(" * 900 + "1" + ")" * 900, "too many parts"),
    ("-" * 300 + "1", "nested too deeply"),
    ("sqrt(" * 100 + "2" + ")" * 100, "nested too deeply"),
    ("√" * 300 + "2", "nested too deeply"),
    ("2^" * 200 + "2", "nested too deeply"),
    ("x" + "²" * 300, "too large"),
    ("1+" * 999 + "1", "too many parts"),
    ("x²" * 400, "too many parts"),
    ("2" + "²" * 1000, "too large"),
    ("k" * 1999, "You wrote 'kkkk"),
    ("sqrt((10^30)^32+1)", "too large to handle exactly"),
    ("sqrt((10^45+3)*(10^45+9))", "too large to handle exactly"),  # SymPy's factoring can raise on this
    ("*".join(f"sqrt({10**29 + 2 * i + 1})" for i in range(40)), "too large to handle exactly"),
    ("*".join(["((10^30)^32+1)"] * 40), "more than 1000 digits"),
    ("*".join(["9" * 30] * 60), "more than 1000 digits"),
    ("1\x00", "U+0000"),
]


def short_id(value) -> str:
    if isinstance(value, list):
        return f"list-{len(value)}"
    shown = repr(value)
    return shown if len(shown) <= 30 else f"{shown[:24]}...({len(shown)})"


@pytest.mark.parametrize(("text", "fragment"), HOSTILE_TEXT, ids=short_id)
def test_hostile_text_is_refused_within_a_work_bound(text, fragment):
    failure = refused_within_bound(parse_expression, text, symbols={"x": x})
    if fragment is not None:
        assert fragment in failure.message
    failure.caret()  # must not fail on any of these


def test_deep_parentheses_refused_by_depth_when_length_allows():
    deep = "(" * 10_000 + "1" + ")" * 10_000
    failure = refused_within_bound(parse_expression, deep, limits=Limits(max_length=100_000, max_nodes=100_000))
    assert "nested too deeply" in failure.message and failure.offset == 16


def test_deep_nesting_at_maximum_depth_limit_does_not_reach_recursion_limit():
    limits = Limits(max_length=100_000, max_nodes=100_000, max_depth=100)
    for text in ["(" * 99 + "1" + ")" * 99, "-" * 99 + "1", "1^" * 99 + "2", "abs(" * 49 + "4" + ")" * 49]:
        assert not isinstance(parse_expression(text, limits=limits), FormatFailure), text


@pytest.mark.parametrize("text", ["<script>alert(1)</script>", "<b>&amp;</b>", "\"'><img src=x>"])
def test_markup_is_refused_and_kept_verbatim_for_the_report_to_escape(text):
    failure = refused_within_bound(parse_expression, text)
    assert failure.text == text


def deep_list(depth: int) -> list:
    nested: list = [1]
    for _ in range(depth):
        nested = [nested]
    return nested


HOSTILE_VALUES = [
    (deep_list(10_000), "nested too deeply"),
    (10**1000, "more than 30 digits"),
    (-(10**1000), "more than 30 digits"),
    (True, "yes/no"),
    (None, "empty"),
    (float("nan"), "not a number"),
    (list(range(1_000_000)), "limit is 64"),
    ([["1"] * 1000] * 1000, "limit is 64"),
    (["9**9**9**9"], "too large"),
    ("[" * 5000 + "]" * 5000, "characters"),
]


@pytest.mark.parametrize(("raw", "fragment"), HOSTILE_VALUES, ids=short_id)
def test_hostile_yaml_values_are_refused_within_a_work_bound(raw, fragment):
    failure = refused_within_bound(parse_value, raw)
    assert fragment in failure.message
    if not isinstance(raw, str):
        assert len(failure.text) <= 200  # never echoes a giant YAML value back


HOSTILE_MATRIX_TEXT = ["R^" * 400 + "2", "R" * 1999, "inv(" * 100 + "R" + ")" * 100, "R^(10^10)", "__import__('os')"]


@pytest.mark.parametrize("text", HOSTILE_MATRIX_TEXT, ids=short_id)
def test_hostile_matrix_text_is_refused_within_a_work_bound(text):
    refused_within_bound(parse_matrix_expression, text, matrices={"R": sympy.MatrixSymbol("R", 3, 3)})


def test_the_work_bound_stops_work_that_outgrows_its_input():
    text = "(x+1)^40*(x-1)^40"
    profiler = sys.getprofile()
    # What evaluating that text without the parser's limits would set off: 17 characters, 800,000 calls.
    with pytest.raises(OverBudget), call_budget(linear_bound(text)):
        sympy.expand((x + 1) ** 40 * (x - 1) ** 40)
    assert sys.getprofile() is profiler


# Whole words only: the public parse_expression must not count as parse_expr, nor DIGITS( as S(.
FORBIDDEN = {
    "eval(": r"\beval\(", "exec(": r"\bexec\(", "sympify": r"\bsympify\b", "parse_expr": r"\bparse_expr\b",
    "S(": r"(?<![\w.])S\(", "compile(": r"\bcompile\(", "__import__": r"__import__", "literal_eval": r"literal_eval",
}


def test_sources_never_evaluate_text():
    package = pathlib.Path(cvgrader.parsing.__file__).parent
    sources = sorted(package.glob("*.py"))
    assert len(sources) >= 6
    for source in sources:
        code = source.read_text(encoding="utf-8")
        for forbidden, pattern in FORBIDDEN.items():
            assert not re.search(pattern, code), f"{source.name} contains {forbidden!r}"


def test_forbidden_patterns_do_catch_the_calls():
    for forbidden, pattern in FORBIDDEN.items():
        assert re.search(pattern, f"x = sympy.{forbidden}'1')") or re.search(pattern, f"x = {forbidden}'1')")
