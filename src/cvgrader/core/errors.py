"""The one base of the errors cvgrader raises for bad input or conditions: each carries its exit code and its file:line."""

from __future__ import annotations

from enum import IntEnum
from typing import ClassVar


class ExitCode(IntEnum):
    """What `cvgrade`'s exit status means; each code means one thing in every command (docs/exit-codes.md)."""

    OK = 0  # done: graded, valid, no problems found
    FAILED = 1  # the command ran, and what it checked failed: invalid specs, problems found, below --fail-under
    UNUSABLE = 2  # the command could not run on what it was given: bad input, a refused output, a broken config
    FAULT = 3  # cvgrader's own fault: an answer it failed to grade, or a bug (its traceback is saved)
    BUSY = 4  # another cvgrade run holds the gradebook; wait for it, then run again


class CvgraderError(Exception):
    """Bad input or a condition cvgrader refuses, said so a person can act on it.

    `exit_code` (a class attribute) is the command's exit status; `path` and `line` locate the
    fault where there is a file to point at. Anything that is not a CvgraderError and reaches the
    command line is cvgrader's own fault (exit 3), never the user's.
    """

    exit_code: ClassVar[ExitCode] = ExitCode.UNUSABLE

    def __init__(self, message: str = "", *, path: str | None = None, line: int | None = None):
        super().__init__(message)
        self.message = message
        self.path = path
        self.line = line

    @property
    def location(self) -> str | None:
        """`file:line` (or the file alone), when the error has a file."""
        if self.path is None:
            return None
        return f"{self.path}:{self.line}" if self.line else self.path

    def lines(self) -> list[str]:
        """What the command line prints for this error, one line each."""
        return [f"error: {self}"]
