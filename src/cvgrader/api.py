"""The operations cvgrader offers, as keyword-only functions; the CLI is a thin layer over these."""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import bankcache, formatting, paths
from .engine import solve
from .grading import grade_submission
from .model import Exercise
from .results import GradedSubmission
from .spec import Problem, SpecError, load_exercises
from .submission import AnswersFileError, read_answers

__all__ = ["AnswersFileError", "KeyEntry", "SpecError", "ValidationResult", "exercise_sets", "key",
           "load_assignment", "schema", "submit", "validate", "write_json"]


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
    return sorted(folder for folder in root.iterdir() if folder.is_dir() and any(folder.glob("*.yaml"))) \
        if root.is_dir() else [root]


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

    def as_dict(self) -> dict[str, Any]:
        return {
            "id": self.exercise.id,
            "title": self.exercise.title,
            "kind": self.exercise.kind.name,
            "points": self.exercise.points,
            "answer": _single_or_parts(formatting.describe_solution(self.exercise, self.expected)),
        }


def _single_or_parts(described: dict[str | None, Any]) -> dict[str, Any]:
    return described[None] if None in described else {"parts": described}


def key(*, exercises: Path | None = None) -> list[KeyEntry]:
    """Each exercise's exact expected answer."""
    return [KeyEntry(exercise, solve(exercise).expected) for exercise in load_assignment(exercises=exercises)]


def submit(*, answers: Path, exercises: Path | None = None, report: Path | None = None,
           json_path: Path | None = None, templates: Path | None = None) -> GradedSubmission:
    """Grade an answers file against an assignment; write the HTML report and JSON where asked.

    Raises AnswersFileError when the answers file cannot be used and SpecError for a broken bank.
    """
    answers_file = read_answers(answers)
    folder = exercises if exercises is not None else paths.assignment_dir()
    graded = grade_submission(load_assignment(exercises=folder), answers_file.answers,
                              student=answers_file.student, assignment=answers_file.assignment or folder.name)
    if report is not None:
        from .report.html import render_html  # Markdown and MathML rendering load only when a report is asked for

        report.write_text(render_html(graded, templates=templates), encoding="utf-8")
    if json_path is not None:
        write_json(graded, json_path)
    return graded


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
