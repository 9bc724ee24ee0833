"""Copy checks that scale: each varying exercise's right answers for the whole class, indexed by a numeric fingerprint.

A right answer is fingerprinted by its entries (normalised to unit length where any multiple is
right), each put in a cell of a geometric grid. A wrong answer is looked up in every cell its
entries could fall in within a window wider than any tolerance, so the index never misses a
classmate whose numbers it fits; each candidate it finds is then checked exactly (copies.right_for).
Answers that have no numbers (choices, products, formulas) leave their part unfiltered.
"""

from __future__ import annotations

import itertools
import math
from collections import defaultdict
from collections.abc import Iterable, Iterator, Mapping
from typing import Any

import sympy

from cvgrader.answers import ANSWER_TYPES
from cvgrader.answers.tolerance import numeric
from cvgrader.core.model import AnswerSettings, Exercise, Tolerance, ToleranceMode

ZERO = 1e-6  # entries closer to zero than this share one cell
_STEP = math.log1p(0.1)  # cells 10 % wide, five times a default tolerance's window: most answers fall in one
UNIT_CELL = 0.1  # cells of a unit vector's entries (answers right up to scale)
UNIT_WINDOW = 0.02  # how far a right answer's unit entry may be from the key's
MAX_CELLS = 256  # lookups for one answer; beyond it the part is left unfiltered
Point = tuple[int, ...]
Ranges = tuple[tuple[int, int], ...]


def unit_cell(x: float) -> int:
    return math.floor(x / UNIT_CELL)


def cell(x: float) -> int:
    """The grid cell of `x`: monotone in x, 0 near zero, ± for the sign."""
    if abs(x) < ZERO:
        return 0
    index = 1 + math.floor(math.log(abs(x) / ZERO) / _STEP)
    return index if x > 0 else -index


def _entries(value: Any) -> list[float] | None:
    """The real entries of a number, vector or matrix; None if any is not a real number."""
    if isinstance(value, sympy.MatrixBase):
        flat = list(value)
    elif isinstance(value, tuple):
        flat = list(value)
    elif isinstance(value, sympy.Expr):
        flat = [value]
    else:
        return None
    found = []
    for entry in flat:
        number = numeric(entry) if isinstance(entry, sympy.Expr) else None
        if number is None or abs(number.imag) > ZERO:
            return None
        found.append(number.real)
    return found


def _numeric(settings: AnswerSettings) -> bool:
    """Whether the part's answer type reads numbers to fingerprint (AnswerType.numeric)."""
    answer_type = ANSWER_TYPES.get(settings.type)
    return answer_type is not None and answer_type.numeric


def _scale_free(settings: AnswerSettings) -> bool:
    answer_type = ANSWER_TYPES.get(settings.type)
    return (answer_type is not None and answer_type.scale_free) or settings.up_to_scale


def _unit(entries: list[float]) -> list[float] | None:
    norm = math.sqrt(sum(x * x for x in entries))
    return [x / norm for x in entries] if norm > ZERO else None


def points(value: Any, settings: AnswerSettings) -> list[Point]:
    """The fingerprints of a right answer (both signs of its direction where any multiple is right)."""
    if not _numeric(settings):
        return []
    entries = _entries(value)
    if entries is None:
        return []
    if _scale_free(settings):
        unit = _unit(entries)
        return [] if unit is None else [tuple(unit_cell(x) for x in unit), tuple(unit_cell(-x) for x in unit)]
    return [tuple(cell(x) for x in entries)]


def _window(x: float, tolerance: Tolerance) -> float:
    """Twice what the tolerance allows around x."""
    if tolerance.mode is ToleranceMode.RELATIVE:
        allowed = tolerance.value * abs(x)
    elif tolerance.mode is ToleranceMode.ABSOLUTE:
        allowed = tolerance.value
    elif tolerance.mode is ToleranceMode.DECIMALS:
        allowed = 10 ** (-int(tolerance.value))
    else:
        allowed = 10 ** (math.floor(math.log10(abs(x))) - int(tolerance.value) + 2) if x else ZERO
    return 2 * (allowed + tolerance.absolute)


def ranges(value: Any, settings: AnswerSettings, tolerance: Tolerance) -> Ranges | None:
    """For an answer as read: per entry, the cells a classmate's right entry could be in; None when
    the part cannot be fingerprinted."""
    if not _numeric(settings):
        return None
    entries = _entries(value)
    if entries is None:
        return None
    if _scale_free(settings):
        entries = _unit(entries)
        if entries is None:
            return None
        return tuple((unit_cell(x - UNIT_WINDOW), unit_cell(x + UNIT_WINDOW)) for x in entries)
    return tuple((cell(x - _window(x, tolerance)), cell(x + _window(x, tolerance))) for x in entries)


def lookups(found: Ranges) -> Iterator[Point] | None:
    """Every point an answer with these ranges could match, or None when there are too many."""
    spans = [range(low, high + 1) for low, high in found]
    if math.prod(len(span) for span in spans) > MAX_CELLS:
        return None
    return itertools.product(*spans)


class ClassIndex:
    """Which students an answer (a part's ranges) could be right for: part → point → students."""

    def __init__(self) -> None:
        self._points: dict[tuple[str, str], dict[Point, set[str]]] = defaultdict(lambda: defaultdict(set))
        self.students: set[str] = set()

    def add(self, student: str, exercise: str, part: str, fingerprint: Iterable[Point]) -> None:
        self.students.add(student)
        for point in fingerprint:
            self._points[(exercise, part)][tuple(point)].add(student)

    def candidates(self, exercise: str, found: Mapping[str, Ranges | None]) -> set[str] | None:
        """The classmates an answer's parts (part → ranges, None for a part without numbers) could be
        right for; None when no part has numbers to look up (the index cannot tell)."""
        result: set[str] | None = None
        for part, part_ranges in found.items():
            if part_ranges is None:
                continue
            points_of = self._points.get((exercise, part))
            if points_of is None:
                continue
            combos = lookups(part_ranges)
            if combos is None:
                continue
            here = set().union(*(points_of.get(point, ()) for point in combos))
            result = here if result is None else result & here
            if not result:
                return set()
        return result


def fingerprints(exercise: Exercise, expected: Any) -> list[tuple[str, list[Point]]]:
    """(part, its points) for each numeric part of a student's own right answer."""
    found = []
    for name, settings in exercise.answer_settings().items():
        part = expected if name is None else expected[name]
        made = points(part, settings)
        if made:
            found.append((name or "", made))
    return found
