"""Graded results: a verdict per answer or part, a result per exercise, and the whole submission."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

import sympy

from cvgrader.core import echo
from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.core.failure import FormatFailure


class Status(Enum):
    CORRECT = "correct"
    PARTIAL = "partial"
    INCORRECT = "incorrect"
    MISSING = "missing"
    INVALID = "invalid"  # the answer could not be read; FormatFailure says why and where
    MANUAL = "manual"  # free text, recorded for a person to grade
    UNDECIDED = "undecided"  # the checker could not decide within its bounds: a person looks
    ERROR = "error"  # cvgrader's own fault while grading this item, reported to the instructor


@dataclass(frozen=True, slots=True)
class EntryVerdict:
    """Whether one entry of a vector or matrix is right; index is (row, col) or (i,)."""

    index: tuple[int, ...]
    correct: bool


@dataclass(frozen=True, slots=True)
class Verdict:
    """A graded answer (or part): credit is the fraction of its points earned, 0..1."""

    status: Status
    credit: float
    feedback: str
    diagnosis: str | None = None  # the name of the mistake recognised, e.g. image_plane_behind
    entries: tuple[EntryVerdict, ...] = ()
    failure: FormatFailure | None = None
    # The feedback to show while the course hides the key, where `feedback` spells out the answer
    # (a mistake marked reveals_key, the options a select-all answer left out); None: it does not.
    concealed: str | None = None


@dataclass(frozen=True, slots=True)
class Shown:
    """A value as a report shows it. Its text and LaTeX are made on first use: printing SymPy
    values costs more than grading them, and a batch run or a JSON export never shows them."""

    value: Any
    forms: Callable[[Any], tuple[str, str]]  # value -> (plain text, LaTeX)
    choices: tuple[str, ...] = ()  # a choice answer: the option ids chosen, in order
    _made: dict[str, str] = field(default_factory=dict, compare=False, repr=False)

    @property
    def text(self) -> str:
        return self._form()[0]

    @property
    def latex(self) -> str:
        return self._form()[1]

    @property
    def entries(self) -> tuple[tuple[str, ...], ...] | None:
        """A vector's or matrix's entries as text, one tuple per row (a vector is one row)."""
        value = self.value
        if hasattr(value, "tolist") and hasattr(value, "rows"):
            value = tuple(tuple(row) for row in value.tolist())
        if not isinstance(value, tuple) or not value:
            return None
        rows = value if isinstance(value[0], tuple) else (value,)
        return tuple(tuple(sympy.sstr(entry) for entry in row) for row in rows)

    def _form(self) -> tuple[str, str]:
        if not self._made:
            self._made["text"], self._made["latex"] = self.forms(self.value)
        return self._made["text"], self._made["latex"]


# Answer types whose reading adds nothing to what was typed, or says less.
_NO_READING = frozenset({"choice", "text", "dimensions", "transform_product"})


@dataclass(frozen=True, slots=True)
class PartResult:
    name: str | None  # None for a single-part exercise
    settings: AnswerSettings
    raw: Any  # exactly what the answers file held (None when missing)
    answer: Shown | None  # the student's answer as read, when it could be read
    expected: Shown | None  # None where the spec's reveal setting hides it
    verdict: Verdict
    score: float
    max_score: float

    @property
    def written(self) -> str | None:
        """The answer as the student typed it (0.154 stays 0.154), or None when none was given."""
        return None if self.raw is None else echo.written(self.raw)

    @property
    def reading(self) -> Shown | None:
        """The answer as read, where its form differs from what was typed (2 cos(45°) read as √2);
        None where it would only repeat the typed numbers in other digits (0.154 as 77/500)."""
        return self.answer if self.reading_text is not None else None

    @property
    def reading_text(self) -> str | None:
        """The reading as text, its plain-number entries as typed ([2 cos(45°), -41.7] reads as
        [sqrt(2), -41.7]); None where that is what was typed."""
        if self.answer is None or self.raw is None or echo.plain_numbers(self.raw):
            return None
        if self.settings.type in _NO_READING:
            return None  # an option id reads as itself; a product multiplied out is a matrix the student never wrote
        text = self.answer.text
        typed, read = echo.entry_texts(self.raw), self.answer.entries
        if typed is not None and read is not None and [len(row) for row in typed] == [len(row) for row in read]:
            rows = [[mine if echo.plain_numbers(mine) else theirs for mine, theirs in zip(typed_row, read_row)]
                    for typed_row, read_row in zip(typed, read)]
            text = ("[" + ", ".join(rows[0]) + "]" if not isinstance(self.raw[0], (list, tuple)) else
                    "[" + ", ".join("[" + ", ".join(row) + "]" for row in rows) + "]")
        return None if "".join(text.split()) == "".join(str(self.written).split()) else text


@dataclass(frozen=True, slots=True)
class ItemResult:
    exercise: Exercise
    status: Status
    score: float
    max_score: float
    feedback: str  # one line for the terminal table
    diagnosis: str | None
    parts: tuple[PartResult, ...]
    # Other students whose variant this (wrong) answer is right for: for the instructor, never in
    # an output a student sees.
    matches_variant_of: tuple[str, ...] = ()
    error: str | None = None  # what went wrong inside cvgrader (status error): for the instructor only

    def as_dict(self, *, instructor: bool = False) -> dict[str, Any]:
        """The item as JSON data; classmates' ids (copy checks) only with `instructor`."""
        return {
            "id": self.exercise.id,
            "status": self.status.value,
            "score": round(self.score, 4),
            "max_score": self.max_score,
            "feedback": self.feedback,
            "diagnosis": self.diagnosis,
            "parts": [
                {"name": part.name, "status": part.verdict.status.value, "score": round(part.score, 4),
                 "max_score": part.max_score, "feedback": part.verdict.feedback, "diagnosis": part.verdict.diagnosis}
                for part in self.parts if part.name is not None
            ],
            **({"matches_variant_of": list(self.matches_variant_of)} if instructor and self.matches_variant_of
               else {}),
            **({"error": self.error} if self.error else {}),
        }


# Parts whose points wait for a person: not counted as lost while nobody has graded them.
WAITING = frozenset({Status.MANUAL, Status.UNDECIDED, Status.ERROR})


@dataclass(frozen=True, slots=True)
class GradedSubmission:
    student: str | None
    assignment: str  # the assignment's id (its folder's name, or what the answers file says)
    items: tuple[ItemResult, ...]
    warnings: tuple[str, ...] = field(default=())
    title: str | None = None  # the assignment as people name it, e.g. "Assignment 1"
    late_days: int = 0  # days after a deadline it was handed in, by a source of times the instructor named
    penalty: float = 0.0  # the fraction of the score taken off for that, 0..1
    unreadable: str | None = None  # why the answers file could not be read at all (nothing was graded)

    @property
    def score(self) -> float:
        """The points the answers earn, before any late penalty."""
        return sum(item.score for item in self.items)

    @property
    def final_score(self) -> float:
        """The score that counts (and goes to an LMS): after any late penalty. The headline of every report."""
        return self.score * (1 - self.penalty)

    @property
    def max_score(self) -> float:
        return sum(item.max_score for item in self.items)

    @property
    def pending_max_score(self) -> float:
        """The points of parts waiting for a person (free text, undecided, grader faults)."""
        return sum(part.max_score for item in self.items for part in item.parts if part.verdict.status in WAITING)

    @property
    def graded_max_score(self) -> float:
        """The points the checker has decided: what `score` is out of until a person grades the rest."""
        return self.max_score - self.pending_max_score

    @property
    def display_title(self) -> str:
        return self.title or self.assignment

    def as_dict(self, *, instructor: bool = False) -> dict[str, Any]:
        """The submission as JSON data; classmates' ids (copy checks) only with `instructor`."""
        return {
            "student": self.student,
            "assignment": self.assignment,
            "title": self.display_title,
            "score": round(self.final_score, 4),  # what counts; before any penalty below
            **({"score_before_penalty": round(self.score, 4), "late_days": self.late_days,
                "late_penalty": self.penalty} if self.penalty or self.late_days else {}),
            "max_score": self.max_score,
            "graded_max_score": self.graded_max_score,
            "pending_max_score": self.pending_max_score,
            "items": [item.as_dict(instructor=instructor) for item in self.items],
            "warnings": list(self.warnings),
        }
