"""A single number, exact or decimal, compared within tolerance."""

from __future__ import annotations

import math
from typing import Any

import sympy

from cvgrader.answers import tolerance as tol
from cvgrader.answers.base import GENERIC, AnswerType, Context, Diagnosis, Match, answer_type, noted
from cvgrader.core.model import AnswerSettings
from cvgrader.parsing import AngleUnit, FormatFailure, parse_expression
from cvgrader.core.angles import convert
from cvgrader.answers.bounds import Undecided
from cvgrader.answers.numeric import (ANGLES_SETTING, SCALAR_SCHEMA, UNIT_SETTING, common_detectors, conform_scalar, read_with_notes,
                      same)

# Examples of a number's form, tried in turn: the first that is not the key is shown.
_NUMBER_EXAMPLES = (("0.177", "34/29"), ("0.25", "5/7"), ("0.6", "3/8"))


@answer_type
class NumberAnswer(AnswerType):
    name = "number"
    memoisable = True
    numeric = True
    example = "Write a number, e.g. 0.177 or 34/29."
    hint = "a number, e.g. 0.177 or 34/29"
    generic = ("given_back", "angle_wrapped", "sign_flip", "rounded_too_coarsely", "degrees_as_radians")
    settings_schema = {**ANGLES_SETTING, **UNIT_SETTING}
    wanted = "one number"

    def conform(self, value: Any, context: Context) -> Any:
        return conform_scalar(value, self.wanted)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return SCALAR_SCHEMA

    def template_hint(self, settings: AnswerSettings) -> str:
        if settings.unit is AngleUnit.DEGREES:
            return "an angle in degrees, e.g. 35.5 or 35.5°"
        if settings.unit is AngleUnit.RADIANS:
            return "an angle in radians, e.g. 0.62 or pi/5"
        return self.hint

    def read(self, raw: Any, context: Context) -> Any:
        return noted(*read_with_notes(raw, context, "scalar", self.wanted, lambda: self.form_example(context)))

    def form_example(self, context: Context) -> str:
        """How to write one, with values that are not the key."""
        for decimal, fraction in _NUMBER_EXAMPLES:
            if not (shows_key(decimal, context) or shows_key(fraction, context)):
                return f"Write a number, e.g. {decimal} or {fraction}."
        return "Write a number, e.g. 0.6 or 3/8."

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        # tolerance.equivalent compares constants within tolerance and expressions at random points
        return Match(same(answer, target, context.tolerance))

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        unit = context.settings.unit
        if unit is not None and answer.is_number:
            other = AngleUnit.RADIANS if unit is AngleUnit.DEGREES else AngleUnit.DEGREES
            if same(convert(answer, other, unit), context.expected, context.tolerance):
                example = "0.62 rad" if other is AngleUnit.RADIANS else "45°"
                return (f"Your number is the angle in {other.value}, but this question asks for {unit.value}: "
                        f"convert it, or write its unit after it (e.g. {example}).")
        return super().mismatch_feedback(answer, match, context)

    def detectors(self, answer: Any, context: Context):
        if _wrapped(answer, context):
            found = GENERIC["angle_wrapped"].found()
            if context.settings.unit is AngleUnit.RADIANS:
                found = Diagnosis(found.name, found.feedback.replace("(360°)", "(2π rad)"), found.credit)
            yield found
        yield from common_detectors((answer,), (context.expected,), context)


_MAX_TURNS = 4  # more full turns than this is another mistake, not a range written differently


def _wrapped(answer: Any, context: Context) -> bool:
    """Whether an angle is the key plus a whole number of full turns (−202.62° for 157.38°)."""
    unit = context.settings.unit
    if unit is None or not getattr(answer, "is_number", False) or not getattr(context.expected, "is_number", False):
        return False
    turn = sympy.Integer(360) if unit is AngleUnit.DEGREES else 2 * sympy.pi
    try:
        a, e = tol.answer_number(answer), tol.numeric(context.expected)
    except Undecided:
        return False
    if a is None or e is None or not tol.is_real(a) or not tol.is_real(e):
        return False
    k = round(float((a.real - e.real) / (360 if unit is AngleUnit.DEGREES else 2 * math.pi)))
    return 0 < abs(k) <= _MAX_TURNS and same(answer, context.expected + k * turn, context.tolerance)


def shows_key(text: str, context: Context) -> bool:
    """Whether an example, as text, would be graded right: an example must never tell the answer."""
    value = parse_expression(text, symbols=context.exercise.symbols)
    if isinstance(value, FormatFailure) or context.expected is None:
        return False
    try:
        return same(value, context.expected, context.tolerance)
    except Undecided:
        return True
