"""No answer hangs, crashes or fools the grader: a table of hostile answers, and properties over random ones.

Every answer is graded through cvgrader.grading.submission.grade_exercise on the real bundled exercises, so
reading, comparing and every detector run. Work is bounded by counts (the evaluator's steps), and
nothing here reads a clock; bench/bench_hostile_answers.py times the table by hand.
"""

from __future__ import annotations

import string
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cvgrader.answers import ANSWER_TYPES as REGISTERED
from cvgrader.api import load_assignment
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.parsing import FormatFailure, evaluate, parse_expression, parse_matrix_expression, parse_value
from cvgrader.parsing.expression import FUNCTIONS
from cvgrader.core.results import Status
from cvgrader.spec import load_exercise

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = {exercise.id: exercise for exercise in (
    *load_assignment(), *load_assignment(exercises=ROOT / "exercises" / "lecture-12"))}
FREE_TEXT = load_exercise(ROOT / "tests" / "fixtures" / "free-text" / "1b.yaml")  # the bundled sets have no text part
SOLUTIONS: dict[int, object] = {}


def solution(exercise):
    key = id(exercise)
    if key not in SOLUTIONS:
        SOLUTIONS[key] = solve(exercise)
    return SOLUTIONS[key]


# A bound on the evaluator's steps for grading one answer, however hostile: reading, the right
# answer, every mistake and detector, at every point and precision. Each single evaluation is
# bounded by evaluate.WORK_LIMIT; this says that the number of evaluations is bounded too.
STEPS_PER_ANSWER = 3_000_000


@contextmanager
def counted_steps() -> Iterator[list[int]]:
    """Counts every step the evaluator takes inside the block (into the list's only element)."""
    tally = [0]
    original = evaluate.Work.spend

    def spend(self, steps: int = 1) -> None:
        tally[0] += steps
        original(self, steps)

    evaluate.Work.spend = spend
    try:
        yield tally
    finally:
        evaluate.Work.spend = original


C, P, I, V, U = Status.CORRECT, Status.PARTIAL, Status.INCORRECT, Status.INVALID, Status.UNDECIDED
EIGHT_ROTATIONS = " ".join(["R(1)^64"] * 8)

# (class of problem, exercise, raw answer, part whose status is asserted (None: the item's), status)
HOSTILE = [
    # A 60-character answer hung the grader for minutes: products and powers of concrete transforms
    # were multiplied out exactly. They are now held and evaluated numerically.
    ("transform powers", "2i", EIGHT_ROTATIONS, None, I),
    ("transform powers", "2i", " ".join(["R(1)^64"] * 16), None, I),
    ("transform powers", "2i", "(R(1)^64)^64", None, I),
    ("transform powers", "2i", "inv(R(7^64))^63", None, I),
    # The right transform, found in bounded work; 2i asks for elementary factors, so a power is not
    # in form: the form is checked only once the value is right, so I here means the value was.
    ("transform powers", "2i", "R(1)^64 R(1)^-64 T(-1, -2) R(-45)", None, I),
    ("transform powers", "2i", "T(-1, -2) R(-1)^45", None, I),
    ("transform powers", "2e", "(T R)^64 (T R)^-63", None, C),
    ("transform powers", "2i", "S(10^30, 1)^64 S(10^30, 1)^64 T(-1, -2) R(-45)", None, V),
    # Trigonometry of a huge argument: SymPy's evalf raises its precision with the argument.
    ("huge trig argument", "1a", ["sin(10^30)", 20], None, V),
    ("huge trig argument", "1a", ["30", "20 cos(64^64)"], None, V),
    ("huge trig argument", "1a", ["tan(1e60)", 20], None, V),
    ("huge trig argument", "4b", "L*sin(10^30 alpha)", None, V),
    ("huge trig argument", "1a", ["30", "20 + atan(tan(10^5 + sqrt(2))) - atan(tan(10^5 + sqrt(2)))"], None, C),
    # Fractional powers whose base SymPy factors: its exact roots cost grows with the root's order.
    ("fractional powers", "1a", ["80^(17.6441/45.7409030055081822850)", 20], None, V),
    ("fractional powers", "1a", ["30 + 2^(1/997)*2^(1/991)*2^(1/983)", 20], None, V),
    ("fractional powers", "1a", ["(pi*77.6809606060090944188)^11.46377620780331", 20], None, V),
    ("fractional powers", "4b", "L^(1/10^30)", None, V),
    ("fractional powers", "1a", ["15*8^0.333", 20], None, C),
    # The up_to_scale detector called cancel() on an expanded multinomial power.
    ("scale of a multinomial power", "3e", [["(k_u + k_v + 1)^64", 0, 512], [0, "(k_u + k_v + 1)^64", 512],
                                            [0, 0, 1]], None, I),
    ("scale of a multinomial power", "3e", [["(ku+kv)^64 ku", 0, 512], [0, "(ku+kv)^64 kv", 512],
                                            [0, 0, "(ku+kv)^64"]], None, I),
    ("scale of a multinomial power", "4b", "(L + d + f + alpha)^64", None, I),
    ("scale of a multinomial power", "3e", [["2 ku", 0, 1024], [0, "2 kv", 1024], [0, 0, 2]], None, P),
    # Overflow (OverflowError from SymPy's evalf ended the whole submission).
    ("overflow", "1a", ["exp(exp(exp(exp(10))))", 20], None, V),
    ("overflow", "1a", ["exp(1000)", 20], None, V),
    ("overflow", "1a", [30, "20 + exp(-10^7)"], None, V),
    ("overflow", "4b", "exp(exp(exp(exp(L))))", None, V),
    # NaN comparisons and other undefined values.
    ("undefined", "1a", ["2^-1^0^-1", 20], None, V),
    ("undefined", "1a", ["(-1)^(0^-1)", 20], None, V),
    ("undefined", "1a", ["0^-1", 20], None, V),
    ("undefined", "1a", ["log(0)", 20], None, V),
    ("undefined", "1a", ["30/(1-1)", 20], None, V),
    # Exceptions from inside SymPy's automatic evaluation.
    ("exception inside SymPy", "1a", ["atan(tan(64^64))", 20], None, V),
    ("exception inside SymPy", "1a", ["acos(cos(10^30))", 20], None, V),
    ("exception inside SymPy", "1a", ["asin(sin(exp(20)))", 20], None, V),
    ("exception inside SymPy", "2e", "0------+(T 0)^-64", None, V),  # found by fuzz/fuzz_answers.py
    ("exception inside SymPy", "2e", "(T - T)^-1", None, V),
    ("exception inside SymPy", "2e", "inv(0 R)", None, V),
    # Towers of powers over a symbol (a MemoryError).
    ("tower over a symbol", "4b", "L^64^64", None, V),
    ("tower over a symbol", "4b", "((L^64)^64)^64", None, V),
    ("tower over a symbol", "4b", "L^2^2^2^2^2^2^2", None, V),
    ("tower over a symbol", "4b", "L^(L^(L^(L^L)))", None, I),
    # Non-real values were compared by modulus, so 30 + 1e-9 i passed for 30.
    ("not real", "1a", ["30 + sqrt(-1)/10^9", 20], None, V),
    ("not real", "1a", ["log(-1)", 20], None, V),
    ("not real", "1a", ["(-8)^(1/3)", 20], None, V),
    ("not real", "1a", ["asin(2)", 20], None, V),
    ("not real", "2j", ["-3 sqrt(-1)", "sqrt(-1)"], None, V),
    ("not real", "1d", {"homogeneous": ["sqrt(-1)", "sqrt(-1)", "sqrt(-1)"], "another": [2, 2, 2]}, "homogeneous", V),
    ("not real", "4b", "L*pi/4*(d/f)^2*cos(alpha)^4 + 10^-12*sqrt(-L)", None, I),
    # A tiny nonzero multiple was called the zero vector: scale tests are relative.
    ("tiny multiple", "1d", {"homogeneous": [1, 1, 1], "another": [1e-11, 1e-11, 1e-11]}, None, C),
    ("tiny multiple", "2j", [-3e-11, 1e-11], None, C),
    ("tiny multiple", "2j", ["-3e-64*1e-64*1e-64", "1e-64*1e-64*1e-64"], None, C),
    ("tiny multiple", "2j", [1e-11, 1e-11], None, I),
    ("tiny multiple", "2j", [0, 0], None, I),
    # Points that cannot decide (rounding swamps the value) give undecided, never incorrect.
    ("undecided", "4b", "L*pi/4*(d/f)^2*cos(alpha)^4 + 10^40*(sin(L)^2 + cos(L)^2 - 1)", None, U),
    ("undecided", "3e", [["ku + 10^40*(sin(ku)^2 + cos(ku)^2 - 1)", 0, 512], [0, "kv", 512], [0, 0, 1]], None, U),
    ("undecided", "4b", "L*pi/4*(d/f)^2*cos(alpha)^4*(sin(d)^2 + cos(d)^2)", None, C),
    ("undecided", "1a", ["30 + 10^40*(sin(1)^2 + cos(1)^2 - 1)", 20], None, V),
]


def row_id(row) -> str:
    shown = repr(row[2])
    return f"{row[0]}-{row[1]}-{shown if len(shown) <= 40 else shown[:37] + '...'}"


@pytest.mark.parametrize(("problem", "exercise_id", "raw", "part", "status"), HOSTILE, ids=[row_id(r) for r in HOSTILE])
def test_hostile_answer_ends_as_its_status(problem, exercise_id, raw, part, status):
    exercise = EXERCISES[exercise_id]
    with counted_steps() as steps:
        result = grade_exercise(exercise, raw, solution(exercise))
    graded = result.status if part is None else next(p.verdict.status for p in result.parts if p.name == part)
    assert graded is status, [(p.name, p.verdict.status, p.verdict.feedback) for p in result.parts]
    assert steps[0] <= STEPS_PER_ANSWER
    for part_result in result.parts:
        verdict = part_result.verdict
        assert verdict.feedback, "every verdict says something"
        if verdict.status is Status.INVALID:
            assert verdict.failure is not None and verdict.failure.message
        if part_result.answer is not None:  # what the report prints
            assert part_result.answer.text is not None and part_result.answer.latex is not None


def test_every_class_of_problem_has_several_rows():
    classes = [row[0] for row in HOSTILE]
    assert all(classes.count(name) >= 3 for name in set(classes))


def test_too_large_messages_tell_the_student_to_simplify():
    for exercise_id, raw in [("1a", ["exp(1000)", 20]), ("2i", "S(10^30, 1)^64 S(10^30, 1)^64"),
                             ("4b", "exp(exp(exp(exp(L))))")]:
        [part] = grade_exercise(EXERCISES[exercise_id], raw, solution(EXERCISES[exercise_id])).parts
        assert "too large to check: simplify it" in part.verdict.feedback


def test_an_undecided_answer_tells_the_student_a_person_will_check_it():
    row = next(row for row in HOSTILE if row[4] is U)
    [part] = grade_exercise(EXERCISES[row[1]], row[2], solution(EXERCISES[row[1]])).parts
    assert part.verdict.status is U and part.verdict.credit == 0
    assert "a person will check it" in part.verdict.feedback


def test_a_non_real_value_is_refused_with_a_message_that_names_it():
    [part] = grade_exercise(EXERCISES["1a"], ["(-8)^(1/3)", 20], solution(EXERCISES["1a"])).parts
    assert "not a real number" in part.verdict.feedback and "-8^(1/3)" in part.verdict.feedback


def _deep_list(depth: int) -> list:
    nested: list = [1]
    for _ in range(depth):
        nested = [nested]
    return nested


# YAML reads 0x... without Python's 4,300-digit limit on int(str), and a nested list's repr recurses
# as deep as the list: neither may end in a traceback where an answer's text is quoted back.
HUGE = int("f" * 5000, 16)
YAML_VALUES = [HUGE, [HUGE, 1], [[HUGE]], _deep_list(5000), {"a": HUGE}, b"\x00\xff", float("nan"), float("-inf")]


@pytest.mark.parametrize("raw", YAML_VALUES, ids=["huge-int", "huge-entry", "huge-cell", "deep-list", "mapping",
                                                   "bytes", "nan", "-inf"])
def test_huge_and_deep_yaml_values_are_refused_by_every_answer_type(raw):
    for exercise in [*EXERCISES.values(), FREE_TEXT]:
        for answer in (raw, {name: raw for name in exercise.answer_settings()}):
            result = grade_exercise(exercise, answer, solution(exercise))
            for part in result.parts:
                assert part.verdict.status in (Status.INVALID, Status.MANUAL, Status.MISSING), (exercise.id, part)
                if part.verdict.failure is not None:
                    assert len(part.verdict.failure.text) <= 200


# -- properties over random and adversarial answers -------------------------------------------

PYTHON = ["__import__('os').system('x')", "().__class__.__bases__[0].__subclasses__()", "lambda: 1", "exec",
          "eval('1')", "open('/etc/passwd')", "1 if 2 else 3", "a.b", "x[0]", "{'a': 1}", "f'{x}'", "b'x'",
          "import os", "__builtins__", "__class__", "__dict__", "x := 1", "`ls`", "$(ls)", "1;2", "#", "...",
          "{{ ''.__class__.__mro__ }}", "<script>alert(1)</script>", "${7*7}", "%s%s%s", "\\u0000"]
WORDS = ["pi", "π", "e", "E", "I", "j", "oo", "nan", "zoo", "inf", "deg", "degrees", "x", "T", "R", "S", "P",
         "inv", "transpose", "arcsin", "sqrtsqrt", "sinsin", "kukv", "TR", "RT", "Rᵀ", "θ", "α", "µ"]
FUNCTION_NAMES = sorted(FUNCTIONS) + ["inv", "transpose", "T", "R", "S"]
OPERATORS = ["+", "-", "*", "/", "^", "**", "@", "×", "·", "÷", "−", "–", ",", " ", "", "⋅", "∙"]
POSTFIX = ["²", "³", "⁻¹", "⁻²", "ᵀ", "⊤", "°", "º", "^T", "^-1", " deg", "!", "'", "⁰", "⁺¹"]


def _numbers() -> st.SearchStrategy[str]:
    return st.one_of(
        st.integers(-1000, 1000).map(str),
        st.integers(0, 10**45).map(str),
        st.from_regex(r"[0-9]{0,35}\.[0-9]{1,35}", fullmatch=True),
        st.builds(lambda m, sign, e: f"{m}e{sign}{e}", st.integers(0, 99), st.sampled_from(["", "-", "+", "−"]),
                  st.integers(0, 120)),
        st.sampled_from(["0", "1", "-1", "64", "65", "63", "64^64", "10^30", ".5", "1/3", "7^64", "0.333",
                         "1e-300", "2^-1^0^-1", "0^0", "0^-1", "(-1)^(1/3)", "(-8)^(1/3)", "360"]),
    )


def _expressions(vocabulary: list[str]) -> st.SearchStrategy[str]:
    atoms = st.one_of(_numbers(), st.sampled_from(vocabulary + WORDS))
    products = st.lists(
        st.builds(lambda name, args, power: f"{name}({', '.join(args)}){power}",
                  st.sampled_from(["T", "R", "S", "inv", "transpose"]), st.lists(_numbers(), min_size=1, max_size=3),
                  st.sampled_from(["", "^64", "^-64", "^-1", "^63", "^0", "ᵀ", "⁻¹", "^65", "^2"])),
        min_size=1, max_size=9).map(" ".join)

    def extend(children: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
        return st.one_of(
            st.builds(lambda f, x: f"{f}({x})", st.sampled_from(FUNCTION_NAMES), children),
            st.builds(lambda a, op, b: f"{a}{op}{b}", children, st.sampled_from(OPERATORS), children),
            st.builds(lambda a, b: f"({a})^({b})", children, children),
            st.builds(lambda a, b, c: f"{a}^{b}^{c}", children, children, children),
            st.builds(lambda a, p: f"{a}{p}", children, st.sampled_from(POSTFIX)),
            st.lists(children, min_size=1, max_size=4).map(lambda xs: "[" + ", ".join(xs) + "]"),
            st.builds(lambda x: f"({x})", children),
            products,
        )

    return st.recursive(atoms, extend, max_leaves=10)


def _texts(vocabulary: list[str]) -> st.SearchStrategy[str]:
    """Answer text: expressions, Python and template syntax, Unicode and control characters, deep
    nesting, long digit strings, towers, and mixtures of these."""
    expressions = _expressions(vocabulary)
    return st.one_of(
        expressions,
        expressions,
        st.sampled_from(PYTHON),
        st.text(max_size=40),
        st.text(alphabet=st.characters(categories=["Cc", "Cf", "Zs", "Zl", "Zp", "Sm", "No", "Lm"]), max_size=20),
        st.builds(lambda a, noise, b: a + noise + b, expressions, st.text(max_size=3), expressions),
        st.builds(lambda n, inner: "(" * n + inner + ")" * n, st.integers(1, 120), expressions),
        st.builds(lambda f, n: f"{f}(" * n + "2" + ")" * n, st.sampled_from(FUNCTION_NAMES), st.integers(1, 60)),
        st.integers(1, 3000).map(lambda n: "9" * n),
        st.builds(lambda base, n: "^".join([base] * n), st.sampled_from(["9", "x", "L", "2", "R", "T(1, 2)", "pi"]),
                  st.integers(2, 40)),
        st.builds(lambda s, n: s * n, st.sampled_from(["-", "√", "²", "ᵀ", "⁻¹", "°", "((", "[", "R", "sin "]),
                  st.integers(1, 500)),
        st.text(alphabet=string.printable, max_size=60),
    )


def _raw(vocabulary: list[str]) -> st.SearchStrategy[object]:
    """What a YAML loader may hand over for one answer or part."""
    texts = _texts(vocabulary)
    scalars = st.one_of(texts, texts, texts, st.integers(), st.integers(min_value=10**40, max_value=10**4000),
                        st.floats(), st.booleans(), st.none(), st.binary(max_size=8))
    return st.recursive(scalars, lambda children: st.one_of(
        st.lists(children, max_size=4), st.dictionaries(st.text(max_size=4), children, max_size=3)), max_leaves=9)


def _vocabulary(exercise, answer_type: str) -> list[str]:
    names = list(exercise.symbols) + ["pi", "π"]
    if answer_type == "transform_product":
        names += ["T", "R", "S", "P", "T", "R"]
    if answer_type == "choice":
        names += [option.id for spec in exercise.answer_settings().values() for option in spec.options]
    return names


def _answers(exercise, answer_type: str) -> st.SearchStrategy[object]:
    specs = exercise.answer_settings()
    parts = {name: _raw(_vocabulary(exercise, spec.type)) for name, spec in specs.items()}
    if None in parts:
        return parts[None]
    return st.one_of(st.fixed_dictionaries(parts), st.fixed_dictionaries({}, optional=parts),
                     _raw(_vocabulary(exercise, answer_type)))


ANSWER_TYPES = sorted(REGISTERED)  # every answer type, a course's new one too
ALLOWED = {Status.CORRECT, Status.PARTIAL, Status.INCORRECT, Status.MISSING, Status.INVALID, Status.MANUAL,
           Status.UNDECIDED}


def _exercises_with(answer_type: str) -> list:
    pool = [*EXERCISES.values(), FREE_TEXT]
    return [exercise for exercise in pool if any(spec.type == answer_type for spec in exercise.answer_settings().values())]


def test_every_answer_type_has_exercises_to_attack():
    assert all(_exercises_with(answer_type) for answer_type in ANSWER_TYPES)


@pytest.mark.slow
@pytest.mark.parametrize("answer_type", ANSWER_TYPES)
@settings(max_examples=25, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_any_answer_ends_as_a_verdict_within_a_work_bound(answer_type, data):
    exercise = data.draw(st.sampled_from(_exercises_with(answer_type)), label="exercise")
    raw = data.draw(_answers(exercise, answer_type), label="answer")
    with counted_steps() as steps:
        result = grade_exercise(exercise, raw, solution(exercise))
    assert steps[0] <= STEPS_PER_ANSWER
    assert result.status in ALLOWED and 0 <= result.score <= result.max_score
    for part in result.parts:
        assert part.verdict.status in ALLOWED and part.verdict.feedback
        if part.verdict.status is Status.INVALID:
            assert part.verdict.failure is not None
            part.verdict.failure.caret()
        if part.answer is not None:
            assert isinstance(part.answer.text, str) and isinstance(part.answer.latex, str)


def _key() -> dict[str, object]:
    import yaml

    answers: dict[str, object] = {}
    for name in ("assignment-1.yaml", "lecture-12.yaml"):
        answers.update(yaml.safe_load((ROOT / "solutions" / name).read_text(encoding="utf-8"))["answers"])
    return {str(exercise_id): raw for exercise_id, raw in answers.items()}


KEY = _key()
REWRITTEN_TYPES = {"number", "vector", "matrix", "homogeneous", "direction", "expression"}


def _identities(hostile: st.SearchStrategy[str]) -> st.SearchStrategy:
    """Functions rewriting one entry of a right answer into one that is equal in truth."""
    return st.one_of(
        st.builds(lambda h: lambda v: f"({v}) + ({h}) - ({h})", hostile),
        st.builds(lambda h: lambda v: f"({v})*({h})/({h})", hostile),
        st.builds(lambda h: lambda v: f"({v}) + sin({h})^2 + cos({h})^2 - 1", hostile),
        st.builds(lambda h: lambda v: f"({v})*(sin({h})^2 + cos({h})^2)", hostile),
        st.builds(lambda h: lambda v: f"({v}) + 0*({h})", hostile),
        # An odd root of an odd power: a negative value's root is complex as read, so refused, not wrong.
        st.builds(lambda n: lambda v: f"(({v})^{2 * n + 1})^(1/{2 * n + 1})", st.integers(0, 31)),
        st.just(lambda v: f"exp(log({v}))"),
        st.just(lambda v: f"--({v})"),
    )


def _product_identities(hostile: st.SearchStrategy[str]) -> st.SearchStrategy:
    transforms = st.builds(lambda name, a, b: f"{name}({a}, {b})" if name != "R" else f"R({a})",
                           st.sampled_from(["T", "S", "R"]), hostile, hostile)
    return st.one_of(
        st.builds(lambda t, n: lambda v: f"{v} {t}^{n} {t}^-{n}", transforms, st.integers(1, 64)),
        st.builds(lambda t: lambda v: f"{t} inv({t}) {v}", transforms),
        st.builds(lambda n: lambda v: f"({v})^{n} ({v})^-{n - 1}", st.integers(1, 64)),
        st.just(lambda v: f"inv(inv({v}))"),
        st.just(lambda v: f"transpose(transpose({v}))"),
    )


@st.composite
def _rewritten_key(draw, exercise_id: str):
    """The key's answer to an exercise with some entries rewritten by identities."""
    exercise = EXERCISES[exercise_id]
    hostile = st.one_of(_numbers(), _expressions(["pi"]))
    identities = _identities(hostile)

    def rewrite(raw: object, answer_type: str) -> object:
        if isinstance(raw, list):
            return [rewrite(item, answer_type) for item in raw]
        text = str(raw)
        if answer_type == "transform_product":
            return draw(_product_identities(hostile))(text) if draw(st.booleans()) else text
        if answer_type not in REWRITTEN_TYPES or ("," in text and text.lstrip()[:1] in "[("):
            return raw  # a choice, or a whole vector in one string: left as the key has it
        return draw(identities)(text) if draw(st.booleans()) else raw

    raw, specs = KEY[exercise_id], exercise.answer_settings()
    if None in specs:
        return rewrite(raw, specs[None].type)
    return {name: rewrite(value, specs[name].type) if name in specs else value for name, value in raw.items()}


# An identity may make an answer too large to check (invalid) or undecidable (undecided), but a
# right answer is never marked wrong for want of a proof or for rounding.
NEVER_WRONG = {Status.CORRECT, Status.INVALID, Status.UNDECIDED, Status.MANUAL}
REWRITABLE = sorted(exercise_id for exercise_id in KEY if exercise_id in EXERCISES and any(
    spec.type in REWRITTEN_TYPES | {"transform_product"} for spec in EXERCISES[exercise_id].answer_settings().values()))


def test_the_key_grades_full_marks_before_it_is_rewritten():
    for exercise_id in REWRITABLE:
        exercise = EXERCISES[exercise_id]
        assert grade_exercise(exercise, KEY[exercise_id], solution(exercise)).status is Status.CORRECT, exercise_id


@pytest.mark.slow
@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_a_right_answer_rewritten_by_identities_is_never_marked_wrong(data):
    exercise_id = data.draw(st.sampled_from(REWRITABLE), label="exercise")
    raw = data.draw(_rewritten_key(exercise_id), label="answer")
    exercise = EXERCISES[exercise_id]
    with counted_steps() as steps:
        result = grade_exercise(exercise, raw, solution(exercise))
    assert steps[0] <= STEPS_PER_ANSWER
    for part in result.parts:
        assert part.verdict.status in NEVER_WRONG, (part.name, part.verdict.status, part.verdict.feedback)


@pytest.mark.slow
@settings(max_examples=150, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(text=_texts(["x", "y", "pi"]))
def test_any_text_parses_to_a_value_or_a_failure(text):
    import sympy

    x, y = sympy.symbols("x y")
    with counted_steps() as steps:
        scalar = parse_expression(text, symbols={"x": x, "y": y})
        value = parse_value(text, symbols={"x": x})
        matrix = parse_matrix_expression(text, matrices={"R": sympy.MatrixSymbol("R", 3, 3)},
                                         functions={"T": lambda a, b: sympy.ImmutableMatrix([[1, 0, a], [0, 1, b],
                                                                                             [0, 0, 1]])})
    assert steps[0] <= STEPS_PER_ANSWER
    assert isinstance(scalar, (FormatFailure, sympy.Expr))
    assert isinstance(value, (FormatFailure, sympy.Expr, tuple))
    assert isinstance(matrix, FormatFailure) or getattr(matrix, "is_Matrix", False)
