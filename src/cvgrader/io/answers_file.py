"""Reading an answers.yaml: refused with `file:line: message` when it cannot be used, never a traceback."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date, datetime, time, timezone
from pathlib import Path
from typing import Any

from cvgrader.core.errors import CvgraderError
from cvgrader.core.safetext import normal_id
from cvgrader.io.paths import display_path
from cvgrader.io.yamlio import YamlError, load_file

MAX_BYTES = 1_000_000  # a whole class's worth of answers is a few kB; more is a mistake or an attack
MAX_VALUES = 50_000  # a full answer set holds a few hundred values; aliases count as copies
MAX_ID_LENGTH = 200
TOP_LEVEL = ("student", "assignment", "answers", "explanations", "submitted")


class AnswersFileError(CvgraderError):
    """An answers file that cannot be graded at all; str() is `file:line: message`."""

    def __init__(self, file: str, line: int | None, message: str):
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}", path=file, line=line)
        self.file, self.message = file, message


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
    """The answers file at `path`; raises AnswersFileError, with the line, when it cannot be graded."""
    file = display_path(path)
    try:
        # Ids are text: 0123 is not the number 83, nor yes the value true.
        located = load_file(path, max_bytes=MAX_BYTES, max_nodes=MAX_VALUES,
                            as_text=(("student",), ("assignment",)))
    except YamlError as error:
        raise AnswersFileError(file, error.line, error.message) from None
    data = located.data
    if data is None:
        raise AnswersFileError(file, located.line_of(()) or 1, "the file holds no answers; write them as e.g.\n"
                               "  student: jdoe\n  answers:\n    1a: [30, 20]")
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
    problem = _id_problem(student)
    if problem:
        raise AnswersFileError(file, located.line_of(("student",)), problem)
    explanations = data.get("explanations") or {}
    if not isinstance(explanations, dict):
        raise AnswersFileError(file, located.line_of(("explanations",)), "'explanations' must be a mapping")
    submitted = _submitted(data.get("submitted"), file, located.line_of(("submitted",)))
    return AnswersFile(
        path=path, student=normal_id(student) if student is not None else None,
        answers={str(key): value for key, value in answers.items()},
        assignment=str(data["assignment"]) if data.get("assignment") is not None else None,
        explanations={str(key): str(value) for key, value in explanations.items()},
        lines={str(key): located.line_of(("answers", key)) or 0 for key in answers},
        submitted=submitted,
    )


def _id_problem(student: object) -> str | None:
    """What is wrong with a `student:` value as an id, or None for an id or no id at all."""
    if student is None:
        return None
    if not isinstance(student, str):
        return "'student' must be your id as one line of text, e.g. student: jdoe"
    if not student.strip():
        return "'student' is empty; write your id, e.g. student: jdoe, or remove the line"
    if len(student) > MAX_ID_LENGTH:
        return f"'student' is {len(student):,} characters long; write your id (at most {MAX_ID_LENGTH} characters)"
    if student != student.strip():
        return "'student' starts or ends with a space; write your id without it"
    bad = next((character for character in student if not character.isprintable()), None)
    if bad is not None:
        what = "a line break" if bad in "\r\n\x85\u2028\u2029" else f"the character U+{ord(bad):04X}"
        return f"'student' holds {what}; write your id as one line of printable text"
    return None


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
