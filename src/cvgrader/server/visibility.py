"""What a student is shown of a graded item: the one place the server decides whether expected answers appear.

Every page and preview the server gives a student passes through `visible_result`, which
applies the course's reveal policy (`[reveal] expected = always | after_deadline | never`,
`after_attempts = N`) to one item with the server's count of its checks; a remote submission is
shown as a local run shows it (cvgrader.grading.reveal.apply_reveal). The spec's own `reveal` is
applied by the grader already, and can only hide more.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

from cvgrader.core.results import ItemResult
from cvgrader.grading.reveal import conceal_item
from cvgrader.io.course import Course


@dataclass(frozen=True, slots=True)
class Attempts:
    """A student's checks of one item: how many were used, and how many the course allows (None: no limit)."""

    used: int
    allowed: int | None

    @property
    def left(self) -> int | None:
        return None if self.allowed is None else max(0, self.allowed - self.used)

    @property
    def exhausted(self) -> bool:
        return self.allowed is not None and self.used >= self.allowed


def reveals_expected(course: Course, *, student: str | None, attempts: Attempts, now: datetime) -> bool:
    """Whether `student` may see the expected answers of an item now.

    The course's reveal policy decides (cvgrader.grading.reveal, as for every output), with this
    server's count of the item's checks as the attempts used. A policy that waits for the deadline
    also shows an item's key once its checks are used up: nothing is left to win by reading it.
    """
    policy = course.reveal
    if policy.shows_key(now=now, attempts_used=attempts.used):
        return True
    return policy.expected == "after_deadline" and attempts.exhausted


def visible_result(result: ItemResult, *, course: Course, student: str | None, attempts: Attempts,
                   now: datetime) -> ItemResult:
    """`result` as `student` may see it now: the expected answers, and the feedback that spells them
    out, left out unless reveals_expected."""
    if reveals_expected(course, student=student, attempts=attempts, now=now):
        return result
    return conceal_item(result)
