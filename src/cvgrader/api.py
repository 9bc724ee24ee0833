"""The operations cvgrader offers, as keyword-only functions; the CLI is a thin layer over these."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import formatting, paths
from .engine import solve
from .model import Exercise
from .spec import Problem, SpecError, load_exercises

__all__ = ["KeyEntry", "SpecError", "ValidationResult", "exercise_sets", "key", "load_assignment", "schema", "validate"]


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
    found, problems = load_exercises(folder)
    if problems:
        raise SpecError(problems)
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


def schema() -> str:
    """The JSON Schema of exercise spec files."""
    from .schema import schema_json

    return schema_json()
