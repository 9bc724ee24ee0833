"""The value returned (never raised) when a student answer cannot be read."""

from __future__ import annotations

from dataclasses import dataclass

_CARET_WIDTH = 80


@dataclass(frozen=True, slots=True)
class FormatFailure:
    """A student answer that cannot be read; returned, never raised."""

    message: str
    text: str
    offset: int | None
    example: str | None = None

    def caret(self) -> str:
        """Return the text (clipped to 80 characters around the fault) and a line with '^' under it.

        With no offset there is nothing to point at, so only the text line is returned.
        """
        # Non-printable characters (tabs, newlines) would break the caret's alignment.
        shown = "".join(ch if ch.isprintable() else " " for ch in self.text)
        offset = self.offset
        if offset is None:
            return shown if len(shown) <= _CARET_WIDTH else shown[: _CARET_WIDTH - 1] + "…"
        offset = max(0, min(offset, len(shown)))
        if len(shown) < _CARET_WIDTH:
            return f"{shown}\n{' ' * offset}^"
        start = max(0, min(offset - _CARET_WIDTH // 2, len(shown) - _CARET_WIDTH + 1))
        window = list(shown[start : start + _CARET_WIDTH])
        if start > 0:
            window[0] = "…"
        if start + _CARET_WIDTH < len(shown):
            window[-1] = "…"
        return f"{''.join(window)}\n{' ' * (offset - start)}^"


class Refused(Exception):
    """Carries a FormatFailure out of deep parsing code; caught at the public API boundary."""

    def __init__(self, failure: FormatFailure) -> None:
        super().__init__(failure.message)
        self.failure = failure
