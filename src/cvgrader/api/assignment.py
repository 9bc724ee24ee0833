"""An assignment loaded once, for Python callers: grade an answers dict, a student's key, a student's sheet."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cvgrader.core.errors import CvgraderError
from cvgrader.core import formatting
from cvgrader.core.model import Exercise
from cvgrader.core.results import GradedSubmission, ItemResult
from cvgrader.engine.variants import Variant
from cvgrader.engine.variants.options import shuffle_options
from cvgrader.grading.copies import note_other_variants
from cvgrader.grading.submission import error_item, grade_submission
from cvgrader.io.course import Course, load_course
from cvgrader.io.paths import assignment_title
from cvgrader.spec.bank import Bank, load_bank

# An answers dict a caller builds (a server's form, a notebook) is held to what an answers file may
# hold: plain values, and no more of them than read_answers accepts.
MAX_ANSWER_VALUES = 50_000
MAX_ANSWER_DEPTH = 32


class AnswersError(CvgraderError, ValueError):
    """An answers mapping that cannot be graded: not plain data, too large or too deep."""


@dataclass(frozen=True, slots=True)
class KeyEntry:
    exercise: Exercise
    expected: Any  # exact value, or part name -> exact value
    drawn: dict[str, Any] = dataclasses.field(default_factory=dict)  # a student's drawn parameters, as written

    def as_dict(self) -> dict[str, Any]:
        entry = {
            "id": self.exercise.id,
            "title": self.exercise.title,
            "kind": self.exercise.kind.name,
            "points": self.exercise.points,
            "answer": _single_or_parts(formatting.describe_solution(self.exercise, self.expected)),
        }
        if self.drawn:
            entry["params"] = _json_ready(self.drawn)
        return entry


def _json_ready(value: Any) -> Any:
    """Drawn parameters for JSON: exact fractions as text ("3/10"), lists and mappings kept."""
    if isinstance(value, dict):
        return {name: _json_ready(entry) for name, entry in value.items()}
    if isinstance(value, list):
        return [_json_ready(entry) for entry in value]
    return value if isinstance(value, (int, float, str)) else str(value)


def _single_or_parts(described: dict[str | None, Any]) -> dict[str, Any]:
    return described[None] if None in described else {"parts": described}


@dataclass(frozen=True, slots=True)
class Sheet:
    text: str  # the personal assignment, in the format asked for
    answers_template: str  # an answers.yaml with every id and part name


class Assignment:
    """One assignment's bank and course, loaded once; each method answers for one student.

    >>> assignment = Assignment.load()                       # the bundled Assignment 1
    >>> graded = assignment.grade({"1a": [-30, -20]}, student="jdoe")
    """

    def __init__(self, bank: Bank, course: Course, *, name: str | None = None):
        self.bank = bank
        self.course = course
        self.name = name or bank.folder.name

    @classmethod
    def load(cls, *, exercises: Path | None = None, config: Path | None = None, course: Course | None = None,
             templates: Path | None = None) -> Assignment:
        """The assignment in `exercises` (default: the bundled Assignment 1) under the course config.
        Raises SpecError, CourseConfigError or ExtensionError when one of them is unusable."""
        course = course if course is not None else load_course(config)
        return cls(load_bank(exercises, course, templates=templates), course)

    @property
    def id(self) -> str:
        """The assignment's id: its folder's name (assignment-1)."""
        return self.name

    @property
    def title(self) -> str:
        return assignment_title(self.name)

    @property
    def folder(self) -> Path:
        return self.bank.folder

    @property
    def exercises(self) -> tuple[Exercise, ...]:
        return self.bank.exercises

    def exercise(self, exercise_id: str) -> Exercise | None:
        return self.bank.by_id(exercise_id)

    @property
    def secret(self) -> str | None:
        return self.course.secret if self.course.variants else None

    def variant(self, exercise: Exercise, student: str | None) -> Variant:
        """One exercise as `student` gets it: their own numbers where the course turns variants on,
        and choice options in their own order."""
        mine = self.bank.variant(exercise, student, self.secret)
        return dataclasses.replace(mine, exercise=shuffle_options(mine.exercise, student, self.course.secret))

    def variants(self, student: str | None) -> list[Variant]:
        """Every exercise as `student` gets it. Raises VariantError when a spec leaves them no variant."""
        return [self.variant(exercise, student) for exercise in self.bank]

    def grade(self, answers: Mapping[str, Any], *, student: str | None = None, assignment: str | None = None,
              timings: dict[str, float] | None = None) -> GradedSubmission:
        """Grade an answers mapping (exercise id -> answer, as an answers file's `answers:` holds them).

        Never raises for a wrong or unreadable answer; an exercise no variant can be drawn for is
        that item's error. Raises AnswersError for a mapping that is not plain data or too large.
        """
        check_answers(answers)
        answers = {str(key): value for key, value in answers.items()}
        mine: list[Variant] = []
        undrawn: dict[str, ItemResult] = {}
        for exercise in self.bank:
            try:
                mine.append(self.variant(exercise, student))
            except Exception as error:  # noqa: BLE001 - no variant for this student: that item only is an error
                undrawn[exercise.id] = error_item(exercise, answers.get(exercise.id), error)
        graded = grade_submission([v.exercise for v in mine], answers, student=student,
                                  assignment=assignment or self.name,
                                  solutions={v.exercise.id: v.solution for v in mine}, timings=timings, bank=self.bank)
        if undrawn:
            by_id = {item.exercise.id: item for item in graded.items} | undrawn
            graded = dataclasses.replace(graded, items=tuple(by_id[exercise.id] for exercise in self.bank))
        graded = dataclasses.replace(graded, title=assignment_title(assignment or self.name))
        if self.course.variants and self.course.roster and student is not None:
            assert self.course.secret is not None
            graded = note_other_variants(graded, answers, self.bank, roster=self.course.roster,
                                         secret=self.course.secret)
            if student not in self.course.roster:
                # A mistyped id draws someone else's numbers: every answer would look wrong.
                graded = dataclasses.replace(graded, warnings=(*graded.warnings, (
                    f"The student id {student!r} is not on the class roster, so these numbers may not "
                    "be the ones on your sheet; check the student: line of your answers file.")))
        return graded

    def key(self, student: str | None = None) -> list[KeyEntry]:
        """Each exercise's exact expected answer; with `student`, for that student's own numbers."""
        if student is None:
            return [KeyEntry(exercise, self.bank.solution(exercise).expected) for exercise in self.bank]
        return [KeyEntry(v.exercise, v.solution.expected, v.drawn) for v in self.variants(student)]

    def sheet(self, student: str, *, format: str = "md") -> Sheet:
        """A student's personal assignment (their numbers in every prompt) and their answers.yaml template."""
        from cvgrader.outputs.sheets import answers_template, sheet_document  # lazy for start-up: Markdown and MathML

        mine = [v.exercise for v in self.variants(student)]
        return Sheet(sheet_document(mine, student=student, assignment=self.name, fmt=format),
                     answers_template(mine, student=student))


def check_answers(answers: Any) -> None:
    """Refuse an answers mapping that is not what an answers file could hold (AnswersError)."""
    if not isinstance(answers, Mapping):
        raise AnswersError("answers must be a mapping from exercise id to answer, e.g. {'1a': [30, 20]}")
    count = 0
    stack: list[tuple[Any, int]] = [(answers, 0)]
    while stack:
        value, depth = stack.pop()
        count += 1
        if count > MAX_ANSWER_VALUES:
            raise AnswersError(f"the answers hold more than {MAX_ANSWER_VALUES:,} values")
        if depth > MAX_ANSWER_DEPTH:
            raise AnswersError(f"the answers are nested more than {MAX_ANSWER_DEPTH} deep")
        if isinstance(value, Mapping):
            for key, inner in value.items():
                if not isinstance(key, (str, int, float, bool)) or key is None:
                    raise AnswersError(f"an answer's key must be text, not {type(key).__name__}")
                stack.append((inner, depth + 1))
        elif isinstance(value, (list, tuple)):
            stack.extend((inner, depth + 1) for inner in value)
        elif value is not None and not isinstance(value, (str, int, float, bool)):
            raise AnswersError(f"an answer must be text, a number, a list or a mapping, not {type(value).__name__}")
