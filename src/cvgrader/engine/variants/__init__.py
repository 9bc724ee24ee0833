"""Per-student variants: parameters drawn from a spec's distributions, deterministically from a course secret.

A variant is a pure function of (course secret, student id, exercise id): see `stream`. The
modules: `stream` (the HMAC stream), `distributions` (drawing one value), `constraints` (the
spec's conditions on a draw), `templates` (solving once, substituting per student).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from cvgrader.core.safetext import normal_id
from cvgrader.engine import exact
from cvgrader.engine.solve import Solution, solve
from cvgrader.core.model import Exercise, VariantRules
from cvgrader.engine.parameters import convert_params
from cvgrader.engine.variants.constraints import satisfies
from cvgrader.engine.variants.distinct import mistake_at_key
from cvgrader.engine.variants.distributions import READABLE_ANGLES, draw_value
from cvgrader.engine.variants.stream import Stream, VariantError
from cvgrader.engine.variants.templates import Template, solution_for, substitute, template_for

__all__ = ["MAX_ATTEMPTS", "MIN_ACCEPTANCE", "READABLE_ANGLES", "Stream", "Template", "Variant", "VariantError", "VariantRules",
           "acceptance", "default_variant", "draw_value", "for_student", "satisfies",
           "solution_for", "substitute", "template_for", "variant"]

MAX_ATTEMPTS = 200  # draws tried before a spec's constraints are declared unsatisfiable
# A spec must accept at least this share of draws, so that MAX_ATTEMPTS fail for one student in
# about a million: (1 - 0.07)^200 ≈ 5e-7.
MIN_ACCEPTANCE = 0.07


@dataclass(frozen=True, slots=True)
class Variant:
    """An exercise as one student sees it: their parameters, and the exact answers for them."""

    exercise: Exercise  # the spec with this student's parameters in place of the printed ones
    solution: Solution
    drawn: Mapping[str, Any]  # the raw values drawn for this student (empty: the printed numbers)


def default_variant(exercise: Exercise, solution: Solution | None = None) -> Variant:
    """The exercise with its printed numbers, as every student gets it when nothing varies
    (`solution`: the printed exercise's, where the caller's bank holds it)."""
    return Variant(exercise, solution if solution is not None else solve(exercise), {})


def for_student(exercise: Exercise, student: str | None, secret: str | None, *,
                solution: Solution | None = None, template: Template | None = None) -> Variant:
    """The variant a student gets: their own numbers when a secret is given and the spec varies.

    `solution` and `template` are the printed exercise's, where the caller's bank holds them;
    without them the exercise is solved here.
    """
    if student is None or secret is None or exercise.variants is None or not exercise.variants.varies:
        return default_variant(exercise, solution)
    return variant(exercise, student=student, secret=secret,
                   template=template if template is not None else template_for(exercise))


def variant(exercise: Exercise, *, student: str, secret: str, template: Template | None = None,
            memo: dict[str, Variant | str] | None = None) -> Variant:
    """The student's variant of an exercise; raises VariantError if no draw meets the constraints.

    `memo` (drawn values -> the variant or why it was refused) lets a check of many students
    decide each distinct draw once; it changes no outcome.
    """
    rules = exercise.variants
    if rules is None or not rules.varies:
        return default_variant(exercise)
    refused = "the spec's constraints"
    for attempt in range(MAX_ATTEMPTS):
        stream = Stream(secret, normal_id(student), exercise.id, attempt)  # one form per person, NFC
        drawn = {name: draw_value(distribution, stream) for name, distribution in rules.draw.items()}
        key = repr(sorted(drawn.items())) if memo is not None else ""
        outcome = memo.get(key) if memo is not None else None
        if outcome is None:
            outcome = _attempt(exercise, rules, drawn, template)
            if memo is not None:
                memo[key] = outcome
        if isinstance(outcome, Variant):
            return outcome
        refused = outcome
    raise VariantError(f"{exercise.id}: no draw in {MAX_ATTEMPTS} met the constraints (last refusal: {refused})")


def _attempt(exercise: Exercise, rules: VariantRules, drawn: dict[str, Any], template: Template | None) -> Variant | str:
    """The variant of one draw, or why it is refused."""
    try:
        params = convert_params(exercise.kind, {**exercise.raw_params, **drawn}, exercise.symbols)
    except exact.ValueProblem as problem:
        return str(problem)  # the kind's own check refused this draw (a zero depth, a singular matrix)
    assert params is not None
    mine = dataclasses.replace(exercise, params=params, raw_params={**exercise.raw_params, **drawn})
    if not satisfies(mine, rules):
        return "the spec's constraints"
    solution = solution_for(mine, params, template)
    # A draw on which a declared mistake is right cannot test the skill it names: drawn again,
    # from the student's next attempt, so the same student always gets the same numbers.
    hit = mistake_at_key(mine, solution)
    if hit is not None:
        return f"mistake {hit} would be within tolerance of the right answer"
    return Variant(mine, solution, drawn)


def acceptance(exercise: Exercise, *, attempts: int = 60, secret: str = "acceptance-check") -> float:
    """The share of raw draws that meet the kind's checks and the spec's constraints (1.0 if nothing is drawn)."""
    rules = exercise.variants
    if rules is None or not rules.varies:
        return 1.0
    accepted = 0
    for attempt in range(attempts):
        stream = Stream(secret, "acceptance", exercise.id, attempt)
        drawn = {name: draw_value(distribution, stream) for name, distribution in rules.draw.items()}
        try:
            params = convert_params(exercise.kind, {**exercise.raw_params, **drawn}, exercise.symbols)
        except exact.ValueProblem:
            continue
        assert params is not None
        mine = dataclasses.replace(exercise, params=params, raw_params={**exercise.raw_params, **drawn})
        accepted += satisfies(mine, rules)
    return accepted / attempts
