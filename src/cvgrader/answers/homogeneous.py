"""Homogeneous points and directions: right when they are any nonzero multiple of the expected one."""

from __future__ import annotations

from collections.abc import Collection
from typing import Any

from cvgrader.core.results import Status, Verdict
from cvgrader.answers.base import AnswerType, Context, Match, answer_type, noted
from cvgrader.core.model import AnswerSettings
from cvgrader.answers.numeric import (ANGLES_SETTING, VECTOR_SCHEMA, conform_vector, example_numbers, parallel_to_given,
                      read_with_notes, same, scale_between)


class _UpToScale(AnswerType):
    generic = ("given_back",)
    what = ""
    names = ("x", "y", "w")  # what the example calls the entries
    after = ""  # what the example says after its numbers

    def form_example(self, context: Context) -> str:
        """How to write one, with numbers that are no multiple of the key."""
        n = len(context.expected) if isinstance(context.expected, tuple) else len(self.names)
        names = self.names if n == len(self.names) else tuple(f"v{i + 1}" for i in range(n))
        numbers = example_numbers(context, n, up_to_scale=True)
        return f"Write the {self.what} as [{', '.join(names)}], e.g. [{', '.join(map(str, numbers))}]{self.after}."

    def conform(self, value: Any, context: Context) -> Any:
        return conform_vector(value)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return VECTOR_SCHEMA

    def read(self, raw: Any, context: Context) -> Any:
        return noted(*read_with_notes(raw, context, "vector", f"a {self.what}", lambda: self.form_example(context)))

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(isinstance(target, tuple) and scale_between(answer, target, context.tolerance) is not None)

    def same_as_given(self, answer: Any, value: Any, context: Context) -> bool:
        # Entry by entry: a multiple of a given vector is something done to it, not the vector written back.
        given = conform_vector(value)
        return len(given) == len(answer) and all(same(a, g, context.tolerance) for a, g in zip(answer, given))

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        expected = context.expected
        if len(answer) != len(expected):
            entries = "1 entry" if len(answer) == 1 else f"{len(answer)} entries"
            return f"Your {self.what} has {entries}; {len(expected)} are expected."
        if all(entry == 0 for entry in answer):  # exactly: a tiny multiple is still a multiple
            return f"The zero vector is not a {self.what}: at least one entry must be nonzero."
        return f"Your {self.what} is not a multiple of the expected one: the ratios of its entries differ."


@answer_type
class HomogeneousAnswer(_UpToScale):
    name = "homogeneous"
    memoisable = True
    numeric = True
    scale_free = True
    what = "homogeneous point"
    example = "Write the point as [x, y, w], e.g. [2, 4, 2]."
    hint = "homogeneous coordinates, e.g. [2, 4, 2]"
    grades = frozenset({"homogeneous", "vector"})
    settings_schema = {"distinct_from": {"type": "string",
                                         "description": "the part this one must be another representative of"},
                       **ANGLES_SETTING}

    def check_settings(self, settings: AnswerSettings, *, computed: bool, parts: Collection[str] = ()):
        if settings.distinct_from is not None and settings.distinct_from not in parts:
            yield ("distinct_from",), f"no part named {settings.distinct_from!r}"

    def graded(self, answer: Any, context: Context, match: Match | None = None) -> Verdict:
        verdict = super().graded(answer, context, match)
        other = context.sibling(context.settings.distinct_from) if context.settings.distinct_from and context.sibling else None
        if verdict.credit == 1 and isinstance(other, tuple) and len(other) == len(answer) \
                and all(same(a, b, context.tolerance) for a, b in zip(answer, other)):
            return Verdict(Status.INCORRECT, 0.0, "That is the same triple as your previous answer. Another "
                           "homogeneous form of the same point is any nonzero multiple other than 1, e.g. twice it.",
                           "same_representative")
        return verdict


@answer_type
class DirectionAnswer(_UpToScale):
    name = "direction"
    memoisable = True
    numeric = True
    scale_free = True
    what = "direction"
    names = ("x", "y")
    generic = ("given_back", "parallel_not_perpendicular")
    after = "; any nonzero multiple is accepted"
    example = "Write the direction as [x, y], e.g. [-3, 1]; any nonzero multiple is accepted."
    hint = "a direction, e.g. [-3, 1]"
    grades = frozenset({"direction", "vector"})
    settings_schema = {"oriented": {"type": "boolean", "description": "which way it points is asked: only positive "
                                                                      "multiples are right, the opposite is not"},
                       **ANGLES_SETTING}

    def template_hint(self, settings: AnswerSettings) -> str:
        return "a direction pointing the way asked, e.g. [-3, 1]" if settings.extra.get("oriented") else self.hint

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        if not context.settings.extra.get("oriented"):
            return super().match(answer, target, context)
        k = scale_between(answer, target, context.tolerance) if isinstance(target, tuple) else None
        return Match(k is not None and bool(k > 0))

    def detectors(self, answer: Any, context: Context):
        yield from parallel_to_given(answer, context)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        expected = context.expected
        if context.settings.extra.get("oriented") and isinstance(expected, tuple):
            k = scale_between(answer, expected, context.tolerance)
            if k is not None and bool(k < 0):
                return ("Your direction points the opposite way: the question asks which way it points, "
                        "not only its line.")
        return super().mismatch_feedback(answer, match, context)
