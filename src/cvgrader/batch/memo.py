"""Grading what repeats across a class once: an item's result, remembered by exercise, variant and raw answer.

An item's result is a pure function of the exercise (the spec and a student's drawn numbers) and
the raw answer, and results are frozen, so students who wrote the same answer to the same numbers
share one result (and its report's rendered math). Most of a class writes the right answer in a
few notations and the same few mistakes.
"""

from __future__ import annotations

import json
from collections import OrderedDict
from typing import Any

from ..grading import grade_isolated
from ..results import ItemResult
from ..variants import Variant


def canonical(raw: Any) -> str | None:
    """The raw answer as text that tells apart every answer YAML can hold (1, 1.0, "1", true), or None
    for one that cannot be written so (then it is graded afresh)."""
    try:
        return json.dumps(raw, sort_keys=True, ensure_ascii=False, default=repr)
    except (TypeError, ValueError):
        return None


class ItemMemo:
    """Item results by (exercise id, drawn numbers, raw answer), the least recently used dropped first."""

    def __init__(self, size: int = 8192):
        self.size = size
        self._results: OrderedDict[tuple[str, str, str], ItemResult] = OrderedDict()
        self.hits = self.misses = 0

    def grade(self, variant: Variant, raw: Any) -> ItemResult:
        """The item graded (see grading.grade_isolated), from memory when it was graded before."""
        text = canonical(raw)
        drawn = canonical(variant.drawn) if variant.drawn else ""
        if text is None or drawn is None:
            self.misses += 1
            return grade_isolated(variant.exercise, raw, variant.solution)
        key = (variant.exercise.id, drawn, text)
        found = self._results.get(key)
        if found is not None:
            self.hits += 1
            self._results.move_to_end(key)
            return found
        self.misses += 1
        found = self._results[key] = grade_isolated(variant.exercise, raw, variant.solution)
        if len(self._results) > self.size:
            self._results.popitem(last=False)
        return found
