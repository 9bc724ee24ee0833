"""Reading an answers.yaml: refused with `file:line: message` when it cannot be used, never a traceback."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date, datetime, time, timezone
from pathlib import Path
from typing import Any

from .paths import display_path
from .yamlio import YamlError, load_file

MAX_BYTES = 1_000_000  # a whole class's worth of answers is a few kB; more is a mistake or an attack
TOP_LEVEL = ("student", "assignment", "answers", "explanations", "submitted")


class AnswersFileError(Exception):
    """An answers file that cannot be graded at all; str() is `file:line: message`."""

    def __init__(self, file: str, line: int | None, message: str):
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")
        self.file, self.line, self.message = file, line, message


@dataclass(frozen=True, slots=True)
class AnswersFile:
    path: Path
    student: str | None
    answers: dict[str, Any]
    assignment: str | None = None
    explanations: dict[str, str] = field(default_factory=dict)
    lines: dict[str, int] = field(default_factory=dict)  # exercise id -> line of its answer
    submitted: datetime | None = None  # when the student handed it in, if the file says (with its time zone)


def read_answers(path: Path) -> AnswersFile:
    file = display_path(path)
    try:
        located = load_file(path, max_bytes=MAX_BYTES)
    except YamlError as error:
        raise AnswersFileError(file, error.line, error.message) from None
    data = located.data
    if not isinstance(data, dict):
        raise AnswersFileError(file, located.line_of(()), "expected a mapping with an 'answers:' key, e.g.\n"
                               "  student: jdoe\n  answers:\n    1a: [30, 20]")
    unknown = [key for key in data if key not in TOP_LEVEL]
    if unknown:
        raise AnswersFileError(file, located.line_of((unknown[0],)),
                               f"unknown top-level key {unknown[0]!r}; expected: {', '.join(TOP_LEVEL)}")
    answers = data.get("answers")
    if not isinstance(answers, dict):
        line = located.line_of(("answers",)) if "answers" in data else None
        raise AnswersFileError(file, line, "'answers' must be a mapping from exercise id to answer, e.g. 1a: [30, 20]"
                               if "answers" in data else "no 'answers:' key")
    student = data.get("student")
    if student is not None and not isinstance(student, (str, int)):
        raise AnswersFileError(file, located.line_of(("student",)), "'student' must be a name or id")
    explanations = data.get("explanations") or {}
    if not isinstance(explanations, dict):
        raise AnswersFileError(file, located.line_of(("explanations",)), "'explanations' must be a mapping")
    submitted = _submitted(data.get("submitted"), file, located.line_of(("submitted",)))
    return AnswersFile(
        path=path, student=None if student is None else str(student)[:200],
        answers={str(key): value for key, value in answers.items()},
        assignment=str(data["assignment"]) if data.get("assignment") is not None else None,
        explanations={str(key): str(value) for key, value in explanations.items()},
        lines={str(key): located.line_of(("answers", key)) or 0 for key in answers},
        submitted=submitted,
    )


def _submitted(value: object, file: str, line: int | None) -> datetime | None:
    """The `submitted:` time as an aware datetime; a date alone means its first moment, in UTC."""
    if value is None:
        return None
    if isinstance(value, str):
        try:
            value = datetime.fromisoformat(value.strip())
        except ValueError:
            value = None
    elif isinstance(value, date) and not isinstance(value, datetime):
        value = datetime.combine(value, time(), timezone.utc)
    if not isinstance(value, datetime) or value.tzinfo is None:
        raise AnswersFileError(file, line, "'submitted' must be a date and time with its time zone, "
                               "e.g. submitted: 2026-03-01T23:59:00+01:00")
    return value
