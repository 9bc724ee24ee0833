"""GitHub Actions outputs: the step summary (Markdown), annotations (workflow commands), and the
GitHub Classroom grader-step result that `autograding-grading-reporter` decodes.

Student text is escaped for each: Markdown punctuation backslash-escaped in the summary; `%`,
CR and LF percent-encoded in a command's message, and `:` and `,` too in its properties.
"""

from __future__ import annotations

import base64
import json
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TextIO

from cvgrader.core.formatting import points
from cvgrader.core.results import GradedSubmission, ItemResult, Status
from cvgrader.core.safetext import terminal_text
from cvgrader.outputs.writers.base import OutputOptions, writer
from cvgrader.outputs.writers.feedback import WAITING, clip, feedback_lines, markdown_text

SUMMARY_LIMIT = 1_000_000  # bytes; GitHub refuses a step summary over 1 MiB, so stay well under it
MAX_ANNOTATIONS = 10  # GitHub shows at most 10 annotations of each type per step
CLASSROOM_VERSION = 1
MAX_CELL = 400  # characters of feedback in one summary cell


# --- the step summary -------------------------------------------------------------------------

_SUMMARY_HEADER = "\n| exercise | status | score | feedback |\n| --- | --- | ---: | --- |\n"  # summary_markdown's
_COMMAND = re.compile(r"::(?:error|warning|notice)[ :]")
_OUTPUT_LINE = re.compile(r"result=[A-Za-z0-9+/=]*")


@writer("summary", append=True, recognises=lambda head: _SUMMARY_HEADER in head, noun="step summary")
def write_summary(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """A Markdown table of the results added to a GitHub step summary (kept under its 1 MiB limit)."""
    out.write(summary_markdown(graded))


def summary_markdown(graded: GradedSubmission, limit: int = SUMMARY_LIMIT) -> str:
    """The summary's Markdown, at most `limit` bytes: rows past the limit are counted, not shown."""
    who = f" for {markdown_text(graded.student)}" if graded.student else ""
    head = [f"### {markdown_text(graded.display_title)}{who}: {points(graded.score)} / {points(graded.max_score)} points",
            "", "| exercise | status | score | feedback |", "| --- | --- | ---: | --- |"]
    tail = [f"> {markdown_text(warning)}" for warning in graded.warnings]
    ending = "\n" + "\n".join(tail) + "\n" if tail else ""
    rows = ["\n".join(head) + "\n"]
    size = len(rows[0].encode())
    budget = limit - len(ending.encode()) - 200  # room for the "more rows" line
    for shown, item in enumerate(graded.items):
        row = _row(item) + "\n"
        size += len(row.encode())
        if size > budget:
            rows.append(f"\n{len(graded.items) - shown} more exercises are in the report and the other outputs.\n")
            break
        rows.append(row)
    return "".join(rows) + ending


def _row(item: ItemResult) -> str:
    feedback = "" if item.status is Status.CORRECT else clip(" ".join(
        line.strip() for line in feedback_lines(item, with_answers=False)), MAX_CELL)
    title = f"{item.exercise.id} {item.exercise.title}".strip()
    return (f"| {markdown_text(title)} | {item.status.value} | {points(item.score)}/{points(item.max_score)} "
            f"| {markdown_text(feedback)} |")


# --- annotations ------------------------------------------------------------------------------

def escape_data(text: str) -> str:
    """A workflow command's message: `%`, CR and LF percent-encoded (in that order)."""
    return str(text).replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def escape_property(text: str) -> str:
    """A workflow command's property value: as a message, and `:` and `,` encoded too."""
    return escape_data(text).replace(":", "%3A").replace(",", "%2C")


def command(kind: str, message: str, properties: Mapping[str, Any] | None = None) -> str:
    """One workflow command line, `::kind key=value,...::message`, every part escaped: first made safe
    for a log (no control character shows as anything but its escape), then percent-encoded."""
    props = ",".join(f"{key}={escape_property(terminal_text(value))}" for key, value in (properties or {}).items()
                     if value is not None and value != "")
    return f"::{kind}{' ' + props if props else ''}::{escape_data(terminal_text(message, keep_newlines=True))}"


def annotation_kind(item: ItemResult) -> str | None:
    """error for an answer that earned nothing, warning for partial credit, notice for a person to grade."""
    if item.status is Status.CORRECT:
        return None
    if item.status in WAITING:
        return "notice"
    return "warning" if item.status is Status.PARTIAL else "error"


@writer("annotations", recognises=lambda head: all(_COMMAND.match(line) for line in head.splitlines()),
        noun="annotations file")
def write_annotations(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """GitHub annotations at the answers file's lines for each answer not right (10 a type at most)."""
    for line in annotations(graded, options):
        out.write(line + "\n")


def annotations(graded: GradedSubmission, options: OutputOptions) -> list[str]:
    """Workflow commands for the answers not right, at their lines, within GitHub's limit per type."""
    file = options.extra.get("annotation_path") or (str(options.answers_path) if options.answers_path else None)
    entries = []
    for item in graded.items:
        kind = annotation_kind(item)
        if kind is not None:
            title = f"{item.exercise.id}: {item.status.value}, {points(item.score)}/{points(item.max_score)} points"
            entries.append((kind, item.exercise.id, "\n".join(feedback_lines(item)),
                            {"file": file, "line": options.lines.get(item.exercise.id) or None, "title": title}))
    return capped(entries, lambda kind, names: command(kind, (
        f"{len(names)} more answers are not right: {', '.join(names)}. See the step summary or the report."),
        {"file": file, "title": f"{len(names)} more"}))


Entry = tuple[str, str, str, Mapping[str, Any]]  # (kind, short name, message, properties)


def capped(entries: list[Entry], rest: Callable[[str, list[str]], str]) -> list[str]:
    """Workflow commands for `entries`, at most MAX_ANNOTATIONS of each kind: past that, the first
    MAX_ANNOTATIONS - 1 and one more, made by `rest(kind, the other names)`."""
    lines = []
    for kind in ("error", "warning", "notice"):
        mine = [entry for entry in entries if entry[0] == kind]
        shown = mine if len(mine) <= MAX_ANNOTATIONS else mine[: MAX_ANNOTATIONS - 1]
        lines += [command(kind, message, properties) for _, _, message, properties in shown]
        if len(mine) > len(shown):
            lines.append(rest(kind, [name for _, name, _, _ in mine[len(shown):]]))
    return lines


# --- GitHub Classroom -------------------------------------------------------------------------

def classroom_result(graded: GradedSubmission, options: OutputOptions | None = None) -> dict[str, Any]:
    """The grader-step result the Classroom reporter reads: a test per exercise, with its real partial score.

    The reporter records the sum of the tests' `score` against `max_score`; its console table
    counts passed tests instead, so partial credit shows in the recorded points, not in that table.
    """
    timings = options.extra.get("timings", {}) if options is not None else {}
    result: dict[str, Any]
    # An answer a person grades (free text) has not failed: the run passes when every other answer is right.
    all_right = all(item.status is Status.CORRECT or item.status in WAITING for item in graded.items)
    result = {
        "version": CLASSROOM_VERSION,
        "status": "error" if any(item.status is Status.ERROR for item in graded.items)
        else "pass" if all_right else "fail",
        "max_score": graded.max_score,
        "tests": [{
            "name": f"{item.exercise.id} {item.exercise.title}".strip(),
            "status": _test_status(item),
            "score": round(item.score, 4),
            "message": None if item.status is Status.CORRECT else
            "Your teacher grades this answer; its points come later." if item.status in WAITING else
            "\n".join(feedback_lines(item)),
            "test_code": f"{item.exercise.id}: {points(item.score)}/{points(item.max_score)} points ({item.status.value})",
            "filename": options.extra.get("annotation_path", "") if options is not None else "",
            "line_no": (options.lines.get(item.exercise.id) or 0) if options is not None else 0,
            "duration": round(timings.get(item.exercise.id, 0.0) * 1000),
        } for item in graded.items],
    }
    if graded.unreadable is not None:  # nothing was read: the run errs, and its first test says why
        name = options.extra.get("annotation_path") if options is not None else None
        result["status"] = "error"
        result["tests"].insert(0, classroom_failure(graded.unreadable, Path(name or "answers.yaml").name)["tests"][0])
    return result


def _test_status(item: ItemResult) -> str:
    if item.status is Status.ERROR:
        return "error"
    return "pass" if item.status is Status.CORRECT or item.status in WAITING else "fail"


def classroom_failure(message: str, name: str = "answers.yaml") -> dict[str, Any]:
    """A Classroom result of one errored test saying why nothing could be graded (out of 0 points: the
    reporter then records nothing, so `classroom_result` of an unusable submission uses its test only)."""
    return {"version": CLASSROOM_VERSION, "status": "error", "max_score": 0, "tests": [
        {"name": name, "status": "error", "score": 0, "message": message, "test_code": "", "filename": name,
         "line_no": 0, "duration": 0}]}


def output_line(name: str, result: Mapping[str, Any]) -> str:
    """`name=<base64 of the JSON>`: a step output line for $GITHUB_OUTPUT (base64 has no newline to escape)."""
    encoded = base64.b64encode(json.dumps(result, ensure_ascii=False, allow_nan=False).encode("utf-8")).decode("ascii")
    return f"{name}={encoded}\n"


@writer("classroom", append=True, recognises=lambda head: all(_OUTPUT_LINE.fullmatch(line) for line in head.splitlines()),
        noun="step output file")
def write_classroom(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The GitHub Classroom grader output, `result=<base64 JSON>`, a line added to $GITHUB_OUTPUT."""
    out.write(output_line("result", classroom_result(graded, options)))
