"""What a student is shown of a graded item: the one place the server decides whether expected answers appear.

Every page, preview and remote submission the server gives a student passes through
`visible_result`. Today it hides the expected answer while the student may still use it to
score: before the course's deadline, and while the item has checks left. (The spec's own
`reveal` is applied by the grader already, and can only hide more.) The course reveal policy of
the key issue (`[reveal] expected = always | after_deadline | never`, `after_attempts = N`) is
meant to be decided here, in `reveals_expected`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from datetime import datetime

from cvgrader.io.course import Course
from cvgrader.core.results import ItemResult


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
    """Whether `student` may see the expected answers of an item now. Past the course's deadline, or
    once the item's checks are used up, nothing is left to win by reading them; a course with no
    deadline and unlimited checks never shows them (the server is where the key is kept)."""
    if course.deadline is not None and now >= course.deadline.due:
        return True
    return attempts.exhausted


def visible_result(result: ItemResult, *, course: Course, student: str | None, attempts: Attempts,
                   now: datetime) -> ItemResult:
    """`result` as `student` may see it now: the expected answers left out unless reveals_expected."""
    if reveals_expected(course, student=student, attempts=attempts, now=now):
        return result
    return dataclasses.replace(result, parts=tuple(dataclasses.replace(part, expected=None) for part in result.parts))
