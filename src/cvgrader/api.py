"""The operations cvgrader offers, as keyword-only functions; the CLI is a thin layer over these."""

from __future__ import annotations

import dataclasses
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import bankcache, formatting, paths
from .course import Course, CourseConfigError, load_course
from .engine import solve
from .grading import grade_submission, right_for
from .model import Exercise
from .results import GradedSubmission, Status
from .spec import Problem, SpecError, display_path, load_exercises
from .submission import AnswersFileError, read_answers
from .variants import Variant, for_student

__all__ = ["AnswersFileError", "CourseConfigError", "KeyEntry", "Sheet", "SpecError", "ValidationResult", "VariantCheck",
           "check_variants", "exercise_sets", "key", "load_assignment", "schema", "sheet", "student_variants", "submit",
           "validate", "write_json"]


@dataclass(frozen=True, slots=True)
class ValidationResult:
    exercises: list[Exercise]
    problems: list[Problem]

    @property
    def ok(self) -> bool:
        return not self.problems


def exercise_sets(directory: Path | None = None) -> list[Path]:
    """The exercise folders under `directory`: itself if it holds specs, else each subfolder that does."""
    root = directory if directory is not None else paths.bundled("exercises")
    if any(root.glob("*.yaml")):
        return [root]
    if not root.is_dir():
        return [root]  # load_exercises reports that it holds no specs
    return sorted(folder for folder in root.iterdir() if folder.is_dir() and any(folder.glob("*.yaml")))


def validate(*, exercises: Path | None = None) -> ValidationResult:
    """Load every spec under `exercises` (default: the bundled bank) and collect every problem."""
    loaded: list[Exercise] = []
    problems: list[Problem] = []
    for folder in exercise_sets(exercises):
        found, trouble = load_exercises(folder)
        loaded += found
        problems += trouble
    return ValidationResult(loaded, problems)


def load_assignment(*, exercises: Path | None = None) -> list[Exercise]:
    """The exercises of one assignment folder (default: the bundled Assignment 1); raises SpecError."""
    folder = exercises if exercises is not None else paths.assignment_dir()
    cached = bankcache.load(folder)
    if cached is not None:
        return cached
    found, problems = load_exercises(folder)
    if problems:
        raise SpecError(problems)
    bankcache.store(folder, found)
    return found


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


def key(*, exercises: Path | None = None, student: str | None = None, config: Path | None = None) -> list[KeyEntry]:
    """Each exercise's exact expected answer; with `student`, for that student's own numbers."""
    bank = load_assignment(exercises=exercises)
    if student is None:
        return [KeyEntry(exercise, solve(exercise).expected) for exercise in bank]
    return [KeyEntry(v.exercise, v.solution.expected, v.drawn)
            for v in student_variants(bank, student=student, course=load_course(config))]


@dataclass(frozen=True, slots=True)
class Sheet:
    text: str  # the personal assignment, in the format asked for
    answers_template: str  # an answers.yaml with every id and part name


def sheet(*, student: str, exercises: Path | None = None, config: Path | None = None, format: str = "md") -> Sheet:
    """A student's personal assignment (their numbers in every prompt) and their answers.yaml template."""
    from .sheets import answers_template, sheet_html, sheet_markdown

    folder = exercises if exercises is not None else paths.assignment_dir()
    mine = [v.exercise for v in student_variants(load_assignment(exercises=folder), student=student,
                                                  course=load_course(config))]
    render = sheet_html if format == "html" else sheet_markdown
    return Sheet(render(mine, student=student, assignment=folder.name), answers_template(mine, student=student))


@dataclass(frozen=True, slots=True)
class VariantCheck:
    exercise_id: str
    samples: int  # variants drawn (1 for a spec that does not vary)
    problems: tuple[str, ...]


def check_variants(*, exercises: Path | None = None, samples: int = 100, secret: str = "check-variants") -> list[VariantCheck]:
    """Draw `samples` variants of every spec: each must solve, meet its constraints, and keep every
    mistake distinguishable from the right answer."""
    from .variants import check_spec

    checks = []
    for folder in exercise_sets(exercises):
        found, problems = load_exercises(folder)
        if problems:
            raise SpecError(problems)
        checks += [check_spec(exercise, samples=samples, secret=secret) for exercise in found]
    return checks


def submit(*, answers: Path, exercises: Path | None = None, report: Path | None = None,
           json_path: Path | None = None, templates: Path | None = None, config: Path | None = None) -> GradedSubmission:
    """Grade an answers file against an assignment; write the HTML report and JSON where asked.

    With a course config that turns variants on, each answer is graded against the student's own
    numbers. Raises AnswersFileError for an unusable answers file, SpecError for a broken bank and
    CourseConfigError for a broken course config.
    """
    answers_file = read_answers(answers)
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    if course.variants and not answers_file.student:
        raise AnswersFileError(display_path(answers), None, "this course gives every student their own numbers: "
                               "add your student id to the answers file, e.g. student: jdoe")
    bank = load_assignment(exercises=folder)
    mine = student_variants(bank, student=answers_file.student, course=course)
    graded = grade_submission([v.exercise for v in mine], answers_file.answers, student=answers_file.student,
                              assignment=answers_file.assignment or folder.name,
                              solutions={v.exercise.id: v.solution for v in mine})
    if course.variants and course.roster:
        graded = _note_other_variants(graded, answers_file.answers, bank, course)
        if answers_file.student not in course.roster:
            # A mistyped id draws someone else's numbers: every answer would look wrong.
            graded = dataclasses.replace(graded, warnings=(*graded.warnings, (
                f"The student id {answers_file.student!r} is not on the class roster, so these numbers may not "
                "be the ones on your sheet; check the student: line of your answers file.")))
    if report is not None:
        from .report.html import render_html  # Markdown and MathML rendering load only when a report is asked for

        report.write_text(render_html(graded, templates=templates), encoding="utf-8")
    if json_path is not None:
        write_json(graded, json_path)
    return graded


def student_variants(exercises: list[Exercise], *, student: str | None, course: Course) -> list[Variant]:
    """Each exercise as `student` gets it: their own numbers where the course turns variants on."""
    secret = course.secret if course.variants else None
    return [for_student(exercise, student, secret) for exercise in exercises]


def _note_other_variants(graded: GradedSubmission, answers: dict[str, Any], bank: list[Exercise],
                         course: Course) -> GradedSubmission:
    """Mark wrong answers that are right for another student's numbers (a sign of copying)."""
    specs = {exercise.id: exercise for exercise in bank}
    items = []
    for item in graded.items:
        raw, spec = answers.get(item.exercise.id), specs[item.exercise.id]
        others: tuple[str, ...] = ()
        if item.status is not Status.CORRECT and raw is not None and spec.variants is not None and spec.variants.varies:
            theirs = ((other, for_student(spec, other, course.secret)) for other in course.roster if other != graded.student)
            others = tuple(other for other, variant in theirs if right_for(variant.exercise, raw, variant.solution))
        items.append(dataclasses.replace(item, matches_variant_of=others) if others else item)
    return dataclasses.replace(graded, items=tuple(items))


def write_json(graded: GradedSubmission, path: Path) -> None:
    """The results as JSON; the path "-" means standard output."""
    text = json.dumps(graded.as_dict(), indent=2, ensure_ascii=False) + "\n"
    if str(path) == "-":
        sys.stdout.write(text)
    else:
        path.write_text(text, encoding="utf-8")


def schema() -> str:
    """The JSON Schema of exercise spec files."""
    from .schema import schema_json

    return schema_json()
