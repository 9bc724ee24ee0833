"""Per-student variants: parameters drawn from a spec's ranges, deterministically from a course secret.

A variant is a pure function of (course secret, student id, exercise id): an HMAC of the three
seeds a counter-mode stream of SHA-256 blocks, so the draw is the same on every machine and every
run, differs between students, and cannot be predicted from another student's sheet without the
secret. Each exercise is solved once with its drawn parameters as symbols; a student's answer is
that template with their numbers substituted, which keeps a class's worth of keys fast.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import hmac
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy

from . import exact
from .engine import Solution, evaluate_formula, solve, solve_with
from .kinds.base import ParamType
from .model import Exercise
from .values import Dimensions, Factor, Product

MAX_ATTEMPTS = 200  # draws tried before a spec's constraints are declared unsatisfiable
READABLE_ANGLES = (30, 45, 60, 120, 135, 150)  # exact sines and cosines a student can write by hand


class VariantError(ValueError):
    """A spec whose variants cannot be drawn (constraints never met, a range that is empty)."""


@dataclass(frozen=True, slots=True)
class VariantRules:
    """What a spec says about variants: which parameters are drawn, how, and under what constraints."""

    fixed: bool = False  # the numbers are the question's point: every student gets the printed ones
    draw: Mapping[str, Any] = field(default_factory=dict)  # parameter -> distribution, as written
    constraints: tuple[Mapping[str, Any], ...] = ()

    @property
    def varies(self) -> bool:
        return not self.fixed and bool(self.draw)


class Stream:
    """Uniform integers from HMAC-SHA256(secret, student | exercise) in counter mode."""

    def __init__(self, secret: str, student: str, exercise_id: str, attempt: int = 0):
        message = "\x1f".join((student, exercise_id, str(attempt))).encode()
        self._key = hmac.new(secret.encode(), message, hashlib.sha256).digest()
        self._counter = 0

    def _block(self) -> int:
        self._counter += 1
        return int.from_bytes(hashlib.sha256(self._key + self._counter.to_bytes(8, "big")).digest(), "big")

    def below(self, n: int) -> int:
        """A uniform integer in [0, n), without modulo bias."""
        if n <= 0:
            raise VariantError("an empty range")
        limit = (1 << 256) - (1 << 256) % n
        while True:
            value = self._block()
            if value < limit:
                return value % n


def draw_value(distribution: Any, stream: Stream) -> Any:
    """One raw value (as a spec would write it) from a distribution."""
    if isinstance(distribution, list):
        return [draw_value(entry, stream) for entry in distribution]  # a row of a drawn matrix
    if not isinstance(distribution, Mapping):
        return distribution  # a literal entry, e.g. the zeros of a drawn scaling matrix
    if "choices" in distribution:
        choices = distribution["choices"]
        return choices[stream.below(len(choices))]
    if "family" in distribution:
        return READABLE_ANGLES[stream.below(len(READABLE_ANGLES))]
    if "range" in distribution:
        low, step, count, excluded = _grid(tuple(map(str, distribution["range"])), str(distribution.get("step", 1)),
                                           tuple(map(str, distribution.get("exclude", []))))
        for _ in range(64 * count):  # excluded values are redrawn; the grid is checked to keep some
            value = low + stream.below(count) * step
            if value not in excluded:
                return int(value) if value.denominator == 1 else sympy.Rational(value.numerator, value.denominator)
        raise VariantError(f"the range {distribution['range']} has no values")
    if "entries" in distribution:
        return [draw_value(entry, stream) for entry in distribution["entries"]]
    if "each" in distribution:
        return [draw_value(distribution["each"], stream) for _ in range(int(distribution["length"]))]
    if "rows" in distribution:
        return [draw_value(row, stream) for row in distribution["rows"]]
    if "format" in distribution:
        fields = {name: draw_value(value, stream) for name, value in distribution["with"].items()}
        return distribution["format"].format(**fields)
    raise VariantError(f"unknown distribution {dict(distribution)}")


@functools.lru_cache(maxsize=1024)
def _grid(bounds: tuple[str, str], step_text: str, exclude: tuple[str, ...]) -> tuple[Fraction, Fraction, int, frozenset]:
    """A range's first value, step, number of values and excluded values, read once per spelling."""
    low, high = (Fraction(bound) for bound in bounds)
    step = Fraction(step_text)
    if step <= 0 or high < low:
        raise VariantError(f"the range {list(bounds)} with step {step_text} has no values")
    count = int((high - low) / step) + 1
    excluded = frozenset(Fraction(value) for value in exclude)
    if count <= len(excluded) and all(low + i * step in excluded for i in range(count)):
        raise VariantError(f"the range {list(bounds)} has no values once {list(exclude)} are excluded")
    return low, step, count, excluded


# --- one student's variant ---------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class Variant:
    """An exercise as one student sees it: their parameters, and the exact answers for them."""

    exercise: Exercise  # the spec with this student's parameters in place of the printed ones
    solution: Solution
    drawn: Mapping[str, Any]  # the raw values drawn for this student (empty: the printed numbers)


def default_variant(exercise: Exercise) -> Variant:
    return Variant(exercise, solve(exercise), {})


@dataclass(slots=True)
class Template:
    """An exercise solved once with its drawn parameters as symbols, ready for substitution."""

    exercise: Exercise
    symbols: dict[str, Any]  # parameter -> its symbolic stand-in (a Symbol, tuple or matrix of them)
    solution: Solution | None  # None where the kind branches on values: then each variant is solved


def template_for(exercise: Exercise) -> Template:
    rules = exercise.variants
    assert rules is not None
    stand_ins: dict[str, Any] = {}
    for name, distribution in rules.draw.items():
        param = exercise.kind.param(name)
        assert param is not None
        stand_ins[name] = _stand_in(name, param.type, distribution, exercise.params[name])
    if not exercise.kind.symbolic or any(value is None for value in stand_ins.values()):
        return Template(exercise, stand_ins, None)
    symbolic = dataclasses.replace(exercise, params={**exercise.params, **stand_ins})
    return Template(exercise, stand_ins, solve_with(symbolic))


def _stand_in(name: str, kind: ParamType, distribution: Any, default: Any) -> Any:
    """Symbols in the shape of a parameter, where its distribution draws (literal entries stay)."""
    if kind is ParamType.NUMBER:
        return sympy.Symbol(f"variant_{name}")
    if kind is ParamType.VECTOR:
        entries = _entries(distribution)
        if entries is None:
            return None
        return tuple(sympy.Symbol(f"variant_{name}_{i}") if isinstance(entry, Mapping) else exact.scalar(entry, {})
                     for i, entry in enumerate(entries))
    if kind is ParamType.MATRIX and isinstance(distribution, Mapping) and "rows" in distribution:
        rows = []
        for i, row in enumerate(distribution["rows"]):
            entries = _entries(row)
            if entries is None:
                return None
            rows.append([sympy.Symbol(f"variant_{name}_{i}_{j}") if isinstance(entry, Mapping) else exact.scalar(entry, {})
                         for j, entry in enumerate(entries)])
        return sympy.ImmutableMatrix(rows)
    return None  # words, products, whole-vector choices: solved per variant


def _entries(distribution: Any) -> list[Any] | None:
    """The per-entry distributions of a drawn vector, or None when it is drawn whole (choices)."""
    if isinstance(distribution, list):
        return distribution
    if isinstance(distribution, Mapping) and "entries" in distribution:
        return list(distribution["entries"])
    if isinstance(distribution, Mapping) and "each" in distribution:
        return [distribution["each"]] * int(distribution["length"])
    return None


_TEMPLATES: dict[int, tuple[Exercise, Template]] = {}


def cached_template(exercise: Exercise) -> Template:
    """The exercise's template, made once per loaded exercise (keyed by identity, like engine.solve)."""
    found = _TEMPLATES.get(id(exercise))
    if found is None or found[0] is not exercise:
        found = (exercise, template_for(exercise))
        _TEMPLATES[id(exercise)] = found
    return found[1]


def remember_template(exercise: Exercise, template: Template) -> None:
    """Record a template read back from the bank cache for this loaded exercise."""
    template.exercise = exercise
    _TEMPLATES[id(exercise)] = (exercise, template)


def for_student(exercise: Exercise, student: str | None, secret: str | None) -> Variant:
    """The variant a student gets: their own numbers when a secret is given and the spec varies."""
    if student is None or secret is None or exercise.variants is None or not exercise.variants.varies:
        return default_variant(exercise)
    return variant(exercise, student=student, secret=secret, template=cached_template(exercise))


def variant(exercise: Exercise, *, student: str, secret: str, template: Template | None = None) -> Variant:
    """The student's variant of an exercise; raises VariantError if no draw meets the constraints."""
    rules = exercise.variants
    if rules is None or not rules.varies:
        return default_variant(exercise)
    from .spec import convert_params  # spec builds exercises; this module only re-parameterises them

    refused = "the spec's constraints"
    for attempt in range(MAX_ATTEMPTS):
        stream = Stream(secret, student, exercise.id, attempt)
        drawn = {name: draw_value(distribution, stream) for name, distribution in rules.draw.items()}
        try:
            params = convert_params(exercise.kind, {**exercise.raw_params, **drawn}, exercise.symbols)
        except exact.ValueProblem as problem:
            refused = str(problem)  # the kind's own check refused this draw (a zero depth, a singular matrix)
            continue
        assert params is not None
        mine = dataclasses.replace(exercise, params=params, raw_params={**exercise.raw_params, **drawn})
        if not satisfies(mine, rules):
            refused = "the spec's constraints"
            continue
        return Variant(mine, _solution(mine, params, template), drawn)
    raise VariantError(f"{exercise.id}: no draw in {MAX_ATTEMPTS} met the constraints (last refusal: {refused})")


def _solution(mine: Exercise, params: Mapping[str, Any], template: Template | None) -> Solution:
    if template is None or template.solution is None:
        return solve_with(mine)
    substitution: dict[sympy.Symbol, Any] = {}
    for name, stand_in in template.symbols.items():
        value = params[name]
        if isinstance(stand_in, sympy.Symbol):
            substitution[stand_in] = value
        else:
            for symbol, entry in zip(list(stand_in), list(value)):
                if isinstance(symbol, sympy.Symbol):
                    substitution[symbol] = entry
    return Solution(substitute(template.solution.expected, substitution),
                    _LazyMistakes(template.solution.mistakes, substitution))


class _LazyMistakes(Mapping):
    """A variant's mistake values, substituted only when a wrong answer is checked against them."""

    def __init__(self, templates: Mapping[str, Any], substitution: dict[sympy.Symbol, Any]):
        self._templates, self._substitution, self._done = templates, substitution, {}

    def __getitem__(self, name: str) -> Any:
        if name not in self._done:
            self._done[name] = substitute(self._templates[name], self._substitution)
        return self._done[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._templates)

    def __len__(self) -> int:
        return len(self._templates)


def substitute(value: Any, substitution: Mapping[sympy.Symbol, Any]) -> Any:
    """Put concrete values for symbols into any expected-answer value."""
    if not substitution:
        return value
    if isinstance(value, Mapping):
        return {name: substitute(part, substitution) for name, part in value.items()}
    if isinstance(value, tuple):
        return tuple(substitute(entry, substitution) for entry in value)
    if isinstance(value, Product):
        return Product(tuple(Factor(f.name, substitute(f.args, substitution), f.inverse, f.transpose)
                             for f in value.factors))
    if isinstance(value, (str, frozenset, Dimensions)) or value is None:
        return value
    if isinstance(value, sympy.Basic):
        return value.xreplace(substitution)
    return value


def satisfies(exercise: Exercise, rules: VariantRules) -> bool:
    """Whether a set of parameters meets the spec's own constraints (the kind's are checked on conversion)."""
    return all(_constraint_holds(exercise, constraint) for constraint in rules.constraints)


def _constraint_holds(exercise: Exercise, constraint: Mapping[str, Any]) -> bool:
    (kind, argument), = constraint.items()
    if kind == "nonzero":
        return evaluate_formula(exercise, argument) != 0
    if kind == "positive":
        return bool(evaluate_formula(exercise, argument) > 0)
    if kind == "distinct":
        # Drawn values are numbers, which SymPy keeps in one canonical form: equal means identical.
        values = [evaluate_formula(exercise, item) for item in argument]
        return len(set(values)) == len(values)
    if kind == "not_collinear":
        points = [exercise.params[name] for name in argument]
        (ax, ay, *_), (bx, by, *_), (cx, cy, *_) = points[:3]
        return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) != 0
    raise VariantError(f"unknown constraint {kind!r}")


# --- checking that a spec's variants are sound -------------------------------------------------

def check_spec(exercise: Exercise, *, samples: int, secret: str) -> Any:
    """Draw variants and report every way one fails: unsolvable, a constraint broken, a mistake
    that cannot be told from the right answer."""
    from .api import VariantCheck

    rules = exercise.variants
    count = samples if rules is not None and rules.varies else 1
    problems: list[str] = []
    for index in range(count):
        student = f"sample-{index:05d}"
        try:
            problems += [f"{student}: {problem}" for problem in _problems_of(for_student(exercise, student, secret), rules)]
        except (VariantError, ArithmeticError, ValueError, TypeError) as error:
            problems.append(f"{student}: cannot draw or solve a variant: {error}")
        if len(problems) >= 10:
            problems.append("… (stopped after 10 problems)")
            break
    return VariantCheck(exercise.id, count, tuple(problems))


def _problems_of(mine: Variant, rules: VariantRules | None) -> list[str]:
    problems = []
    if rules is not None and not satisfies(mine.exercise, rules):
        problems.append(f"the drawn parameters break a constraint: {dict(mine.drawn)}")
    broken = mine.exercise.kind.check(mine.exercise.params)
    if broken:
        problems.append(f"{broken[0][0]}: {broken[0][1]} ({dict(mine.drawn)})")
    return problems + _indistinguishable(mine)


def _indistinguishable(mine: Variant) -> list[str]:
    from .answers import ANSWER_TYPES, Context
    from .engine import LiteralAnswer
    from .parsing import FormatFailure

    exercise, solution = mine.exercise, mine.solution
    found = []
    for mistake in exercise.mistakes:
        spec = exercise.answer_specs()[mistake.part]
        answer_type = ANSWER_TYPES[spec.type]
        expected = solution.part(mistake.part)
        context = Context.for_part(exercise, mistake.part, expected)
        value = solution.mistakes[mistake.name]
        if isinstance(value, LiteralAnswer):
            value = answer_type.read(value.raw, context)
            if isinstance(value, FormatFailure):
                found.append(f"mistake {mistake.name}: its answer cannot be read: {value.message}")
                continue
        try:
            same = answer_type.match(value, expected, context).equal
        except (TypeError, ValueError, AttributeError):
            same = False  # a value of another shape than the answer can never be mistaken for it
        if same:
            shown = dict(mine.drawn) or "the printed parameters"
            found.append(f"mistake {mistake.name} gives the right answer for {shown}")
    return found
