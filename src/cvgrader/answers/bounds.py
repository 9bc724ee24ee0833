"""Undecided: what a comparator raises when its bounded work cannot decide an answer."""

from __future__ import annotations

UNDECIDED_FEEDBACK = ("The grader could not decide this answer within its limits, so a person will check it; "
                      "you do not need to do anything.")


class Undecided(Exception):
    """Raised by a comparator that cannot tell right from wrong within its bounds.

    reason says why, for the person who checks the answer (e.g. "too few points where both are
    defined"); the student is told only that a person will check it.
    """

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason
