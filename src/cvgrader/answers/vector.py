"""A vector or point, compared entry by entry within tolerance."""

from __future__ import annotations

from typing import Any

from cvgrader.core.model import AnswerSettings
from cvgrader.answers.base import GENERIC, AnswerType, Context, Match, answer_type, noted
from cvgrader.answers.hints import entries_feedback
from cvgrader.answers.numeric import (ANGLES_SETTING, UNIT_SETTING, VECTOR_SCHEMA, common_detectors, conform_vector, entrywise,
                      example_numbers, parallel_to_given, read_with_notes, same, scale_between)


@answer_type
class VectorAnswer(AnswerType):
    name = "vector"
    memoisable = True
    numeric = True
    example = "Write the point as [x, y], e.g. [3, 4]."
    hint = "a vector, e.g. [3, 4]"
    display = "entries"
    settings_schema = {"up_to_scale": {"type": "boolean", "description": "any nonzero multiple is right"},
                       **ANGLES_SETTING, **UNIT_SETTING}
    generic = ("given_back", "parallel_not_perpendicular", "not_dehomogenised", "swapped_coordinates", "sign_flip",
               "rounded_too_coarsely", "up_to_scale", "degrees_as_radians")

    def conform(self, value: Any, context: Context) -> Any:
        return conform_vector(value)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return VECTOR_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        return noted(*read_with_notes(raw, context, "vector", "a vector", lambda: _example(context)))

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        if not isinstance(target, tuple) or len(answer) != len(target):
            return Match(False)
        if context.settings.up_to_scale:
            return Match(scale_between(answer, target, context.tolerance) is not None)
        entries = entrywise(answer, target, context.tolerance)
        return Match(all(entry.correct for entry in entries), entries)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        if len(answer) != len(context.expected):
            hint = (" Did you use a comma as a decimal point? Write decimals with a point, e.g. 2.93."
                    if len(answer) == 2 * len(context.expected) else "")
            entries = "1 entry" if len(answer) == 1 else f"{len(answer)} entries"
            return f"Your vector has {entries}; {len(context.expected)} are expected.{hint}"
        return entries_feedback(match.entries, answer, context.expected, context.tolerance)

    def detectors(self, answer: Any, context: Context):
        expected = context.expected
        if len(answer) == len(expected) + 1 and answer[-1] != 0:
            w = answer[-1]
            if all(same(a / w, e, context.tolerance) for a, e in zip(answer[:-1], expected)):
                yield GENERIC["not_dehomogenised"].found()
        if len(answer) == len(expected) == 2 and expected[0] != expected[1]:
            if same(answer[0], expected[1], context.tolerance) and same(answer[1], expected[0], context.tolerance):
                yield GENERIC["swapped_coordinates"].found()
        yield from parallel_to_given(answer, context)
        yield from common_detectors(answer, expected, context)


def _example(context: Context) -> str:
    n = len(context.expected) if isinstance(context.expected, tuple) else 2
    names = ["x", "y", "z", "w"][:n] if n <= 4 else [f"v{i + 1}" for i in range(n)]
    numbers = example_numbers(context, n, up_to_scale=bool(context.settings.up_to_scale))
    return f"Write it as [{', '.join(names)}], e.g. [{', '.join(map(str, numbers))}]."
