"""Whether a draw still tests its skill: no declared mistake may fall within tolerance of the key.

mchen's 1i had w = 1, so forgetting to divide by w changed nothing: such a draw grades the slip
right. A variant is redrawn until every declared mistake differs from the key; the comparison is
numeric, with the part's tolerance (and up to scale where the part is homogeneous), bounded by
the evaluator's own limits.
"""

from __future__ import annotations

from typing import Any

import mpmath
import sympy

from cvgrader.engine.solve import Solution
from cvgrader.core.model import Exercise, LiteralAnswer, Tolerance, ToleranceMode
from cvgrader.parsing import evaluate

# Answer types whose right answers are every nonzero multiple of the key.
_UP_TO_SCALE = frozenset({"homogeneous", "direction"})


def mistake_at_key(exercise: Exercise, solution: Solution) -> str | None:
    """The first declared mistake whose value for these numbers is within tolerance of the key, or None."""
    settings_of = exercise.answer_settings()
    memo: dict[Any, Any] = {}
    for mistake in exercise.mistakes:
        settings = settings_of.get(mistake.part)
        if settings is None:
            continue
        value = solution.mistakes.get(mistake.name)
        if value is None or isinstance(value, LiteralAnswer):
            continue  # a literal answer fits the printed numbers only, and is checked where the spec loads
        scaled = settings.up_to_scale or settings.type in _UP_TO_SCALE
        oriented = bool(settings.extra.get("oriented"))  # a direction whose sign is asked: only positive multiples
        if _close(value, solution.part(mistake.part), settings.tolerance or exercise.tolerance, scaled, oriented,
                  memo):
            return mistake.name
    return None


def _entries(value: Any) -> list[Any] | None:
    if isinstance(value, sympy.MatrixBase):
        return list(value)
    if isinstance(value, tuple):
        flat = [entry for item in value for entry in (item if isinstance(item, tuple) else (item,))]
        return flat if all(isinstance(entry, (sympy.Expr, int)) for entry in flat) else None
    if isinstance(value, (sympy.Expr, int)) and not isinstance(value, bool):
        return [value]
    return None  # a product of transforms, a choice, dimensions: compared by their answer types only


def _numbers(entries: list[Any], memo: dict[Any, Any]) -> list[Any] | None:
    """The entries' real values, or None; `memo` keeps values across one draw's comparisons (a
    rotation's keys and mistakes share their cosines, and most entries are 0 and 1)."""
    numbers = []
    for entry in entries:
        if isinstance(entry, int) and not isinstance(entry, bool):
            entry = sympy.Integer(entry)
        if entry not in memo:
            memo[entry] = _number(entry)
        if memo[entry] is None:
            return None
        numbers.append(memo[entry])
    return numbers


def _number(entry: sympy.Expr) -> Any:
    if entry.is_Rational:
        return mpmath.mpf(int(entry.p)) / int(entry.q)
    if entry.free_symbols:
        return None
    try:
        number = evaluate.settle(entry)
    except evaluate.NotComputable:
        return None  # undefined for these numbers (a division by zero): it cannot be this answer
    return number.real if evaluate.is_real(number) else None


def _close(value: Any, key: Any, tolerance: Tolerance, scaled: bool, oriented: bool, memo: dict[Any, Any]) -> bool:
    value_entries, key_entries = _entries(value), _entries(key)
    if value_entries is None or key_entries is None or len(value_entries) != len(key_entries):
        return False
    a, e = _numbers(value_entries, memo), _numbers(key_entries, memo)
    if a is None or e is None:
        return False
    if scaled:
        pivot = max(range(len(e)), key=lambda i: abs(e[i]))
        if e[pivot] == 0 or a[pivot] == 0:
            return False
        k = a[pivot] / e[pivot]
        if oriented and k < 0:
            return False
        a = [x / k for x in a]
    return all(_within(x, y, tolerance) for x, y in zip(a, e))


def _within(a: Any, e: Any, tolerance: Tolerance) -> bool:
    """As a student's answer is judged: relative, absolute, decimals or significant figures."""
    error = abs(a - e)
    if error <= tolerance.absolute:
        return True
    if tolerance.mode is ToleranceMode.RELATIVE:
        return bool(error <= tolerance.value * abs(e))
    if tolerance.mode is ToleranceMode.ABSOLUTE:
        return bool(error <= tolerance.value)
    if tolerance.mode is ToleranceMode.DECIMALS:
        return bool(error <= 0.5 * 10 ** (-int(tolerance.value)) * (1 + 1e-9))
    if e == 0:
        return False
    place = int(mpmath.floor(mpmath.log10(abs(e)))) - int(tolerance.value) + 1
    return bool(error <= 0.5 * mpmath.mpf(10) ** place * (1 + 1e-9))


__all__ = ["mistake_at_key"]
