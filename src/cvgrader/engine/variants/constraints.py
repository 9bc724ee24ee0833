"""The constraints a spec puts on drawn numbers (nonzero, positive, distinct, not collinear)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from cvgrader.engine.solve import evaluate_formula
from cvgrader.core.model import Exercise, VariantRules
from cvgrader.engine.variants.stream import VariantError


CONSTRAINTS = ("nonzero", "positive", "distinct", "not_collinear")  # the tests a constraint may name


def satisfies(exercise: Exercise, rules: VariantRules) -> bool:
    """Whether a set of parameters meets the spec's own constraints (the kind's are checked on conversion)."""
    return all(_constraint_holds(exercise, constraint) for constraint in rules.constraints)


def _constraint_holds(exercise: Exercise, constraint: Mapping[str, Any]) -> bool:
    if not isinstance(constraint, Mapping) or len(constraint) != 1:
        raise VariantError(f"a constraint names one test of {', '.join(CONSTRAINTS)}, e.g. nonzero: x")
    (test, argument), = constraint.items()
    if test == "nonzero":
        return evaluate_formula(exercise, argument) != 0
    if test == "positive":
        return bool(evaluate_formula(exercise, argument) > 0)
    if test == "distinct":
        # Drawn values are numbers, which SymPy keeps in one canonical form: equal means identical.
        values = [evaluate_formula(exercise, item) for item in argument]
        return len(set(values)) == len(values)
    if test == "not_collinear":
        points = [exercise.params[name] for name in argument]
        (ax, ay, *_), (bx, by, *_), (cx, cy, *_) = points[:3]
        return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) != 0
    raise VariantError(f"unknown constraint {test!r}")
