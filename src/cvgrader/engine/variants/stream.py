"""The random stream a student's numbers are drawn from: HMAC-SHA256 of (course secret, student, exercise).

A stream is a pure function of its seed, so the same student gets the same numbers on every
machine and run, and another student's sheet reveals nothing of it without the secret.
"""

from __future__ import annotations

import hashlib
import hmac

from cvgrader.core.errors import CvgraderError


class VariantError(CvgraderError, ValueError):
    """A spec whose variants cannot be drawn (constraints never met, a range that is empty)."""


class Stream:
    """Uniform integers from HMAC-SHA256(secret, student | exercise | attempt) in counter mode."""

    def __init__(self, secret: str, student: str, exercise_id: str, attempt: int = 0):
        message = "\x1f".join((student, exercise_id, str(attempt))).encode()
        self._key = hmac.new(secret.encode(), message, hashlib.sha256).digest()
        self._counter = 0

    def _block(self) -> int:
        self._counter += 1
        return int.from_bytes(hashlib.sha256(self._key + self._counter.to_bytes(8, "big")).digest(), "big")

    def below(self, n: int) -> int:
        """A uniform integer in [0, n), without modulo bias. Raises VariantError for n <= 0."""
        if n <= 0:
            raise VariantError("an empty range")
        if n > 1 << 64:  # rejection sampling from 256 bits needs n far below 2^256 to stop
            raise VariantError(f"cannot draw uniformly from {n} values")
        limit = (1 << 256) - (1 << 256) % n
        while True:
            value = self._block()
            if value < limit:
                return value % n
