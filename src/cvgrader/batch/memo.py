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

from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import is_memoisable
from cvgrader.grading.submission import grade_isolated
from cvgrader.spec.bank import Bank
from cvgrader.core.registry import Registry
from cvgrader.core.results import ItemResult
from cvgrader.engine.variants import Variant


def canonical(raw: Any) -> str | None:
    """The raw answer as text that tells apart every answer YAML can hold (1, 1.0, "1", true), or None
    for one that cannot be written so (then it is graded afresh)."""
    try:
        return json.dumps(raw, sort_keys=True, ensure_ascii=False, default=repr)
    except (TypeError, ValueError):
        return None


class ItemMemo:
    """Item results by (exercise id, drawn numbers, raw answer), the least recently used dropped first."""

    def __init__(self, size: int = 4096, answer_types: Registry[AnswerType] = ANSWER_TYPES, bank: Bank | None = None):
        self.size = size
        self.answer_types = answer_types
        self.bank = bank
        self._results: OrderedDict[tuple[str, str, str], ItemResult] = OrderedDict()
        self.hits = self.misses = 0

    def grade(self, variant: Variant, raw: Any) -> ItemResult:
        """The item graded (see grading.grade_isolated), from memory when it was graded before."""
        text = canonical(raw)
        drawn = canonical(variant.drawn) if variant.drawn else ""
        if text is None or drawn is None:
            self.misses += 1
            return grade_isolated(variant.exercise, raw, variant.solution, self.answer_types, bank=self.bank)
        key = (variant.exercise.id, drawn, text)
        found = self._results.get(key)
        if found is not None:
            self.hits += 1
            self._results.move_to_end(key)
            return found
        self.misses += 1
        found = self._results[key] = grade_isolated(variant.exercise, raw, variant.solution, self.answer_types, bank=self.bank)
        if len(self._results) > self.size:
            self._results.popitem(last=False)
        return found


_MISSING = object()


def remembering_reads(registry: Registry[AnswerType], size: int = 16384) -> Registry[AnswerType]:
    """`registry` with its memoisable types (AnswerType.memoisable) remembering what they read, by (exercise id,
    part, raw answer): with variants on, each student's items differ, but the class writes the same
    answers, and a copy check reads one answer against many classmates' numbers."""
    reads: OrderedDict[tuple[str, str | None, str, str], Any] = OrderedDict()
    made: Registry[AnswerType] = Registry(registry.what)
    for name, answer_type in registry.items():
        made.add(name, _remembering(answer_type, reads, size) if is_memoisable(answer_type) else answer_type)
    return made


def _remembering(answer_type: AnswerType, reads: OrderedDict, size: int) -> AnswerType:
    base = type(answer_type)

    def read(self: AnswerType, raw: Any, context: Context) -> Any:
        text = canonical(raw)
        if text is None:
            return base.read(self, raw, context)
        key = (context.exercise.id, context.part, base.name, text)
        found = reads.get(key, _MISSING)
        if found is _MISSING:
            found = reads[key] = base.read(self, raw, context)
            if len(reads) > size:
                reads.popitem(last=False)
        return found

    remembering = type(base.__name__, (base,), {"read": read, "__module__": __name__, "__doc__": base.__doc__})
    twin = object.__new__(remembering)
    twin.__dict__.update(getattr(answer_type, "__dict__", {}))
    return twin
