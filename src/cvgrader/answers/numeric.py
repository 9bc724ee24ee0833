"""Shared reading and matching of exact numbers, vectors and matrices."""

from __future__ import annotations

import dataclasses
import random
import re
from collections.abc import Callable
from typing import Any

import mpmath
import sympy

from cvgrader.core.model import Tolerance
from cvgrader.parsing import DEFAULT_LIMITS, AngleUnit, Expecting, FormatFailure, describe_raw, evaluate, parse_with_angles
from cvgrader.core.results import EntryVerdict
from cvgrader.answers import tolerance as tol
from cvgrader.answers.base import GENERIC, Context, Diagnosis, ShapeError, Undecided, given_parameters


# What an editor can check of an answer before cvgrader reads it: the YAML shapes parse_value takes.
TEXT_SCHEMA: dict[str, Any] = {"type": "string", "maxLength": DEFAULT_LIMITS.max_length}
SCALAR_SCHEMA: dict[str, Any] = {"type": ["number", "string"], "maxLength": DEFAULT_LIMITS.max_length}
VECTOR_SCHEMA: dict[str, Any] = {"anyOf": [
    {"type": "array", "minItems": 1, "maxItems": DEFAULT_LIMITS.max_elements, "items": SCALAR_SCHEMA}, TEXT_SCHEMA]}
MATRIX_SCHEMA: dict[str, Any] = {"anyOf": [
    {"type": "array", "minItems": 1, "maxItems": DEFAULT_LIMITS.max_elements,
     "items": {"type": "array", "minItems": 1, "maxItems": DEFAULT_LIMITS.max_elements, "items": SCALAR_SCHEMA}},
    TEXT_SCHEMA]}


def conform_scalar(value: Any, what: str) -> sympy.Expr:
    """An exact scalar, or ShapeError: the shape of a number (or expression) answer's key and mistakes."""
    if isinstance(value, int) and not isinstance(value, bool):
        return sympy.Integer(value)
    if isinstance(value, sympy.Expr) and not isinstance(value, sympy.MatrixBase) and not value.is_Matrix:
        return value
    raise ShapeError(f"expected {what}, got {shape_of(value) if isinstance(value, tuple) else type(value).__name__}")


def conform_vector(value: Any) -> tuple:
    """An exact vector (tuple of scalars), or ShapeError; a one-column or one-row matrix counts."""
    if isinstance(value, sympy.MatrixBase) and 1 in value.shape:
        value = tuple(value)
    if isinstance(value, tuple) and value and all(not isinstance(entry, tuple) for entry in value):
        return tuple(conform_scalar(entry, "a number in each entry") for entry in value)
    raise ShapeError(f"expected a vector (a list of numbers), got {_shape_name(value)}")


def _shape_name(value: Any) -> str:
    if isinstance(value, sympy.MatrixBase):
        return f"a {value.rows}x{value.cols} matrix"
    if isinstance(value, tuple):
        return "a matrix" if shape_of(value) == "matrix" else "a list"
    return "a single value" if isinstance(value, (sympy.Expr, int)) else type(value).__name__


# The settings of numeric answers (and parts) about angles, as JSON Schema properties.
_UNITS = [unit.value for unit in AngleUnit]
ANGLES_SETTING: dict[str, Any] = {"angles": {
    "enum": _UNITS, "description": "the unit of a bare number under sin, cos and tan in an answer: cos 45 is cos 45° "
    "in degrees (the default where the exercise's angles are in degrees), cos 45 rad in radians"}}
UNIT_SETTING: dict[str, Any] = {"unit": {
    "enum": _UNITS, "description": "the unit the answer is in, where it is an angle: 90° is then 90 (degrees) or "
    "pi/2 (radians), and 1.5708 rad is 90 (degrees)"}}


# How to write an answer of the asked form: text, or a function making it when a reading fails.
Example = str | Callable[[], str]


def _made(example: Example) -> str:
    return example() if callable(example) else example


def read_value(raw: Any, context: Context, expecting: Expecting | None = None) -> Any:
    """The raw answer read as the context's angles say, or a FormatFailure."""
    return parse_with_angles(raw, angles=context.angles, symbols=context.exercise.symbols, expecting=expecting)[0]


def read_shaped(raw: Any, context: Context, shape: str, wanted: str, example: Example) -> Any:
    """A parsed value of the given shape (scalar, vector or matrix), or a failure naming what was expected."""
    return read_with_notes(raw, context, shape, wanted, example)[0]


def read_with_notes(raw: Any, context: Context, shape: str, wanted: str,
                    example: Example) -> tuple[Any, tuple[str, ...]]:
    """read_shaped's value or failure, and sentences telling the student how it was read (base.noted wraps them).

    The parser is told the shape, so it reads MATLAB's [1 0; 0 1] where a matrix or vector is
    asked and suggests the fix that gives this shape; a vector may be written as a column
    ([30; 20], [30 20]'). A failure without an example of its own gets `example` (made only then,
    when it is a function: making one that is not the key costs comparisons with the key).
    """
    length = len(context.expected) if shape == "vector" and isinstance(context.expected, tuple) else None
    value, in_degrees = parse_with_angles(raw, angles=context.angles, symbols=context.exercise.symbols,
                                          expecting=Expecting(shape, length))  # type: ignore[arg-type]
    if isinstance(value, FormatFailure):
        return (value if value.example else dataclasses.replace(value, example=_made(example))), ()
    if shape == "vector" and shape_of(value) == "matrix" and all(len(row) == 1 for row in value):
        value = tuple(row[0] for row in value)
    if shape_of(value) != shape:
        return FormatFailure(f"You wrote a {shape_of(value)}, but {wanted} is expected.", describe_raw(raw), None,
                             _made(example)), ()
    return value, (degrees_note(in_degrees),) if in_degrees else ()


_PLAIN_NUMBER = re.compile(r"[-+−]?\d+(\.\d*)?")


def degrees_note(arguments: tuple[str, ...]) -> str:
    """What a student is told whose bare angles (arguments of sin, cos and tan, as written) were read in degrees."""
    distinct = list(dict.fromkeys(arguments))
    shown = " and ".join(distinct[:3]) if len(distinct) <= 3 else ", ".join(distinct[:3]) + " and others"
    first = distinct[0] if _PLAIN_NUMBER.fullmatch(distinct[0]) else f"({distinct[0]})"
    what, read = ("the angle", "it was") if len(distinct) == 1 else ("the angles", "they were")
    return (f"You wrote {what} {shown} without a unit, so {read} read in degrees, as this question's angles are: "
            f"write {first}° (or {first}deg) to be unambiguous.")


def example_numbers(context: Context, count: int, *, up_to_scale: bool = False) -> tuple[int, ...]:
    """`count` small integers for an example of an answer's form that are not the key's entries.

    Where any multiple is right (`up_to_scale`), they are not a multiple of the key either, so
    an example never tells a student the answer.
    """
    expected = context.expected
    keys = flat(expected) if isinstance(expected, (tuple, sympy.MatrixBase)) else (expected,)
    candidates = (tuple(k % 5 + 2 for k in range(count)), tuple((-1) ** k * (k % 4 + 1) for k in range(count)),
                  tuple(7 - k % 6 for k in range(count)))
    for candidate in candidates:
        numbers = tuple(sympy.Integer(n) for n in candidate)
        if len(keys) != count:
            return candidate
        try:
            if up_to_scale:
                if scale_between(numbers, keys, context.tolerance) is None:
                    return candidate
            elif not all(same(n, key, context.tolerance) for n, key in zip(numbers, keys)):
                return candidate
        except Undecided:
            return candidate
    return candidates[-1]


def shape_of(value: Any) -> str:
    if isinstance(value, tuple) and value and isinstance(value[0], tuple):
        return "matrix"
    return "vector" if isinstance(value, tuple) else "scalar"


def same(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> bool:
    return tol.equivalent(answer, expected, tolerance)


def entrywise(answer: tuple, expected: tuple, tolerance: Tolerance) -> tuple[EntryVerdict, ...]:
    return tuple(EntryVerdict((i,), same(a, e, tolerance)) for i, (a, e) in enumerate(zip(answer, expected)))


def scale_between(answer: tuple, expected: tuple, tolerance: Tolerance) -> sympy.Expr | None:
    """The nonzero real k with answer = k·expected (entry by entry, within tolerance), or None.

    The test is relative to the answer's own size: answer/k is compared with expected under the
    tolerance, so [1e-11, 1e-11, 1e-11] is a multiple of (1, 1, 1) like [1, 1, 1] is. Only an answer
    whose entries are all exactly zero is the zero vector. Raises Undecided if an entry cannot be computed.
    """
    if len(answer) != len(expected) or all(a == 0 for a in answer):
        return None
    if any(a.free_symbols for a in answer) or any(e.free_symbols for e in expected):
        return _symbolic_scale(answer, expected, tolerance)
    values = [(tol.answer_number(a), tol.numeric(e)) for a, e in zip(answer, expected)]
    if any(e is None or not tol.is_real(a) for a, e in values):
        return None  # an imaginary multiple of a point is not the point
    pivot = max(range(len(values)), key=lambda i: abs(values[i][1]))
    a_pivot, e_pivot = values[pivot]
    if e_pivot == 0 or a_pivot == 0:
        return None
    k = a_pivot / e_pivot
    if all(tol.within(a / k, e, tolerance) for a, e in values):
        return answer[pivot] / expected[pivot]
    return None


def _symbolic_scale(answer: tuple, expected: tuple, tolerance: Tolerance) -> sympy.Expr | None:
    """The constant k with answer = k·expected where entries have symbols, tried at random points.

    No cancel() or simplify(): on an answer such as (x + y + 1)^64 either expands without bound.
    """
    pivot = next((i for i, e in enumerate(expected) if e != 0), None)
    if pivot is None or answer[pivot] == 0:
        return None
    k = answer[pivot] / expected[pivot]
    if k.free_symbols:
        value = _value_somewhere(k)
        if value is None:
            return None
        # A factor that varies with the symbols is a different formula, not a rescaling.
        if not same(k, sympy.Float(mpmath.nstr(value, evaluate.LOW_DPS), evaluate.LOW_DPS), tolerance):
            return None
    if all(same(a, k * e, tolerance) for a, e in zip(answer, expected)):
        return k
    return None


def _value_somewhere(k: sympy.Expr):
    """k at the first random point where it is real and nonzero (the points equivalence tries), or None."""
    generator = random.Random(tol.SEED)
    symbols = sorted(k.free_symbols, key=str)
    for _ in range(tol.MAX_POINTS):
        point = {symbol: generator.uniform(0.5, 1.5) for symbol in symbols}
        try:
            value = evaluate.settle(k, point)
        except evaluate.NotComputable:
            continue
        if tol.is_real(value) and value != 0:
            return value.real
    return None


def flat(value: Any) -> tuple:
    if isinstance(value, sympy.MatrixBase):
        return tuple(value)
    if value and isinstance(value[0], tuple):
        return tuple(entry for row in value for entry in row)
    return tuple(value)


def common_detectors(answer: tuple, expected: tuple, context: Context):
    """Detectors shared by vectors and matrices (entries flattened)."""
    tolerance = context.tolerance
    if len(answer) == len(expected) and any(tol.numeric(e) not in (None, 0) or e.free_symbols for e in expected):
        if all(same(a, -e, tolerance) for a, e in zip(answer, expected)) and any(e != 0 for e in expected):
            yield GENERIC["sign_flip"].found()
        if _rounded_too_coarsely(answer, expected, tolerance):
            yield GENERIC["rounded_too_coarsely"].found()
        # A lone number is a multiple of any other: rescaling only says something about several entries.
        k = scale_between(answer, expected, tolerance) if len(expected) > 1 else None
        if k is not None and not same(k, sympy.Integer(1), tolerance) and not same(k, sympy.Integer(-1), tolerance):
            yield GENERIC["up_to_scale"].found()
    yield from degrees_as_radians(answer, context)


def _rounded_too_coarsely(answer: tuple, expected: tuple, tolerance: Tolerance) -> bool:
    loose = Tolerance(tolerance.mode, 0.05, tolerance.absolute)
    pairs = [(tol.answer_number(a), tol.numeric(e)) for a, e in zip(answer, expected)]
    if any(a is None or e is None or not tol.is_real(a) for a, e in pairs):
        return False
    if not all(tol.within(a, e, loose) for a, e in pairs):
        return False
    # Each entry is e rounded to 1 or 2 significant figures (or is right anyway).
    return all(tol.within(a, e, tolerance) or any(abs(a.real - tol.rounded(e, n)) < 1e-12 for n in (1, 2))
               for a, e in pairs)


def parallel_to_given(answer: tuple, context: Context):
    """parallel_not_perpendicular: the answer is a multiple of a given vector the key is perpendicular to."""
    expected = context.expected
    if not isinstance(expected, tuple):
        return
    for param in given_parameters(context.exercise):
        given = context.exercise.params.get(param.name)
        if not isinstance(given, tuple) or len(given) != len(answer) or len(given) != len(expected):
            continue
        try:
            if sum(e * g for e, g in zip(expected, given)) == 0 and scale_between(answer, given, context.tolerance):
                yield GENERIC["parallel_not_perpendicular"].found()
                return
        except (TypeError, Undecided):
            continue


def degrees_as_radians(answer: Any, context: Context):
    """Re-solve with every angle in degrees taken as radians, and see whether that is the answer."""
    angles = [param.name for param in context.exercise.kind.params if param.unit == "degrees"]
    if not angles or context.resolve is None:
        return
    replaced = {name: context.exercise.params[name] * 180 / sympy.pi for name in angles}
    try:
        target = context.resolve(replaced)
    except (ValueError, ArithmeticError):
        return
    if isinstance(target, sympy.MatrixBase):
        target = flat(target)  # a matrix part (rotation_3d, euler_angles) is compared entry by entry
    elif not isinstance(target, tuple):
        target = (target,)
    if isinstance(answer, tuple) and len(target) == len(answer):
        if all(same(a, e, context.tolerance) for a, e in zip(answer, target)):
            yield degrees_as_radians_found(context.exercise.params[angles[0]])


def degrees_as_radians_found(angle: Any) -> Diagnosis:
    """degrees_as_radians, said of the student's own angle: 150 means 150° = 5π/6 rad."""
    found = GENERIC["degrees_as_radians"].found()
    if not isinstance(angle, sympy.Expr) or not angle.is_number:
        return found
    radians = sympy.nsimplify(angle * sympy.pi / 180)
    shown = sympy.sstr(radians).replace("pi", "π").replace("*", "")
    own = f"{sympy.sstr(angle)} means {sympy.sstr(angle)}° = {shown} rad"
    return Diagnosis(found.name, found.feedback.replace("45 means 45° = π/4 rad", own), found.credit)
