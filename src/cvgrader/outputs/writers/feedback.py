"""What the CI writers say of one exercise: its points, and the feedback of each part not fully right."""

from __future__ import annotations

from cvgrader.core.formatting import points
from cvgrader.core.results import ItemResult, Status

# Statuses whose points wait for a person; CI formats show them as neither passed nor failed.
WAITING = frozenset({Status.MANUAL, Status.UNDECIDED})
MAX_SHOWN = 300  # characters of a student's answer quoted back in a CI log


def score_text(item: ItemResult) -> str:
    """"1.5/2 points"."""
    return f"{points(item.score)}/{points(item.max_score)} points"


def feedback_lines(item: ItemResult, *, with_answers: bool = True, with_expected: bool = True) -> list[str]:
    """Each part not fully right as "part: feedback", then what was written (as typed, with its
    reading where the form differs) and, where the spec reveals it, what was expected; the item's
    own line when no part says more."""
    lines = []
    for part in item.parts:
        if part.verdict.status is Status.CORRECT:
            continue
        label = f"{part.name}: " if part.name is not None else ""
        lines.append(f"{label}{' '.join((part.verdict.feedback or item.status.value).split())}")
        if with_answers and part.raw is not None:
            lines.append(f"  you wrote: {clip(str(part.written))}")
            if part.reading is not None and part.verdict.failure is None:
                lines.append(f"  read as: {clip(str(part.reading_text))}")
        if with_answers and with_expected and part.expected is not None and part.verdict.status is not Status.ERROR:
            lines.append(f"  expected: {clip(part.expected.text)}")
    return lines or [" ".join(item.feedback.split())]


def clip(text: str, limit: int = MAX_SHOWN) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


# Original Markdown lets only these be backslash-escaped; a renderer of that lineage shows "\," as
# typed, so text for an unknown renderer escapes these and writes <, > and & as entities.
_CLASSIC_ESCAPES = frozenset("\\`*_{}[]()#+-.!")
_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}


def markdown_text(text: object, *, commonmark: bool = True) -> str:
    """Text shown literally in Markdown, on one line: no student text becomes a link, an image,
    emphasis, raw HTML, a list or a table border.

    CommonMark (GitHub) lets every ASCII punctuation mark be backslash-escaped; for other
    renderers (`commonmark=False`, Gradescope's) only the classic set is, and <, >, & become entities.
    """
    flat = " ".join(str(text).split())
    if commonmark:
        return "".join(f"\\{char}" if char.isascii() and not char.isalnum() and not char.isspace() else char
                       for char in flat)
    return "".join(_ENTITIES.get(char) or (f"\\{char}" if char in _CLASSIC_ESCAPES else char) for char in flat)
