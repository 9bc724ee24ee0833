"""The results as Gradescope's results.json (its autograder specification): a test per exercise.

The course config chooses the tests' visibility (visible, after_due_date, after_published,
hidden); Gradescope hides a student's total while any test is hidden from them.
"""

from __future__ import annotations

import json
import re
from typing import Any, TextIO

from cvgrader.io.course import VISIBILITIES
from cvgrader.core.formatting import points
from cvgrader.core.results import GradedSubmission, ItemResult, Status
from cvgrader.outputs.writers.base import OutputOptions, writer
from cvgrader.outputs.writers.feedback import WAITING, feedback_lines, markdown_text, score_text


# How results.json starts, as this writer and the autograder's failure results write it (the score first).
_RESULTS = re.compile(r'\{\n  "score": -?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?,\n  "(?:execution_time|output)": ')


@writer("gradescope", recognises=lambda head: _RESULTS.match(head) is not None, noun="Gradescope results file")
def write_gradescope(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """Gradescope's results.json: the score, a test per exercise with its points and feedback."""
    out.write(json.dumps(gradescope_results(graded, options), indent=2, ensure_ascii=False, allow_nan=False) + "\n")


def gradescope_results(graded: GradedSubmission, options: OutputOptions) -> dict[str, Any]:
    """The results.json object; options.extra["gradescope"] may set `visibility` and a `notes` list."""
    settings = options.extra.get("gradescope", {})
    visibility = settings.get("visibility", "visible")
    if visibility not in VISIBILITIES:
        raise ValueError(f"Gradescope visibility must be one of {', '.join(VISIBILITIES)}, not {visibility!r}")
    timings = options.extra.get("timings", {})
    lines = [f"**{_md(graded.display_title)}**: {points(graded.score)} / {points(graded.max_score)} points."]
    waiting = [item.exercise.id for item in graded.items if item.status in WAITING]
    if waiting:
        lines.append(f"Your teacher grades {', '.join(_md(i) for i in waiting)}; those points come later.")
    lines += [f"- {_md(note)}" for note in (*settings.get("notes", ()), *graded.warnings)]
    return {
        "score": round(graded.score, 4),
        "execution_time": round(sum(timings.values()), 3),
        "output": "\n\n".join(lines),
        "output_format": "md",
        "visibility": visibility,
        "tests": [_test(index, item, visibility) for index, item in enumerate(graded.items, start=1)],
    }


def _test(number: int, item: ItemResult, visibility: str) -> dict[str, Any]:
    if item.status is Status.CORRECT:
        body = "Right."
    else:
        body = "\n".join(f"- {_md(line.strip())}" if not line.startswith("  ") else
                         f"  - {_md(line.strip())}" for line in feedback_lines(item))
    return {
        "name": f"{item.exercise.id} {item.exercise.title}".strip(),
        "name_format": "text",
        "number": item.exercise.id,
        "score": round(item.score, 4),
        "max_score": item.max_score,
        "status": "passed" if item.status is Status.CORRECT else "failed",
        "output": f"{body}\n\n{score_text(item)} ({item.status.value}).",
        "output_format": "md",
        "visibility": visibility,
    }



def _md(text: object) -> str:
    return markdown_text(text, commonmark=False)  # Gradescope's Markdown renderer is not documented as CommonMark
