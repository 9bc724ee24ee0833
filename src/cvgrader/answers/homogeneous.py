"""Homogeneous points and directions: right when they are any nonzero multiple of the expected one."""

from __future__ import annotations

from typing import Any

from ..results import Status, Verdict
from .base import AnswerType, Context, Match, answer_type
from .numeric import read_shaped, same, scale_between


class _UpToScale(AnswerType):
    what = ""

    def read(self, raw: Any, context: Context) -> Any:
        return read_shaped(raw, context, "vector", f"a {self.what}", self.example)

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(isinstance(target, tuple) and scale_between(answer, target, context.tolerance) is not None)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        expected = context.expected
        if len(answer) != len(expected):
            return f"Your {self.what} has {len(answer)} entries; {len(expected)} are expected."
        if all(entry == 0 for entry in answer):  # exactly: a tiny multiple is still a multiple
            return f"The zero vector is not a {self.what}: at least one entry must be nonzero."
        return f"Your {self.what} is not a multiple of the expected one: the ratios of its entries differ."


@answer_type
class HomogeneousAnswer(_UpToScale):
    name = "homogeneous"
    what = "homogeneous point"
    example = "Write the point as [x, y, w], e.g. [2, 4, 2]."

    def graded(self, answer: Any, context: Context) -> Verdict:
        verdict = super().graded(answer, context)
        other = context.sibling(context.spec.distinct_from) if context.spec.distinct_from and context.sibling else None
        if verdict.credit == 1 and isinstance(other, tuple) and len(other) == len(answer) \
                and all(same(a, b, context.tolerance) for a, b in zip(answer, other)):
            return Verdict(Status.INCORRECT, 0.0, "That is the same triple as your previous answer. Another "
                           "homogeneous form of the same point is any nonzero multiple other than 1, e.g. twice it.",
                           "same_representative")
        return verdict


@answer_type
class DirectionAnswer(_UpToScale):
    name = "direction"
    what = "direction"
    example = "Write the direction as [x, y], e.g. [-3, 1]; any nonzero multiple is accepted."
