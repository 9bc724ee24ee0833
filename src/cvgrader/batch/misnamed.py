"""Answers written under a part name the question does not have (diference, m for M): scored 0, so the instructor is told, with the part meant."""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from cvgrader.batch.gradebook import Attempt, Gradebook
from cvgrader.grading.submission import meant_part

UNKNOWN_EXERCISES = "These answers are for exercises this assignment does not have"  # grading.unknown_answers


@dataclass(frozen=True, slots=True)
class Misnamed:
    """One answer under a part name its question does not have."""

    student: str
    attempt: int
    exercise: str
    written: str  # the name as the student wrote it
    meant: str | None  # the part it most likely is (did you mean), or None
    answer: Any  # what was written under it

    def describe(self) -> str:
        guess = f" (did you mean '{self.meant}'?)" if self.meant else ""
        return f"{self.student} {self.exercise} '{self.written}'{guess}"


def misnamed_in(raw: Any, names: Sequence[str]) -> list[tuple[str, str | None, Any]]:
    """(name written, part meant, answer) for each key of the answer `raw` that is none of the part `names`."""
    if not names or not isinstance(raw, Mapping):
        return []
    return [(str(key), meant_part(str(key), names), value) for key, value in raw.items() if str(key) not in names]


def part_names(book: Gradebook) -> dict[str, list[str]]:
    """Each exercise's part names, as the gradebook's results hold them (exercises with parts only)."""
    names: dict[str, list[str]] = {}
    for exercise, part in book.db.execute("SELECT DISTINCT exercise, part FROM parts WHERE part != '' ORDER BY rowid"):
        names.setdefault(exercise, [])
        if part not in names[exercise]:
            names[exercise].append(part)
    return names


def misnamed(book: Gradebook, attempts: Iterable[Attempt]) -> list[Misnamed]:
    """Every answer under a part name its question does not have, in these (graded) attempts, by student."""
    names = part_names(book)
    wanted = {attempt.id: attempt for attempt in attempts if attempt.status == "graded"}
    found = []
    for attempt_id, exercise, raw in book.db.execute("SELECT attempt, exercise, raw FROM items ORDER BY attempt, position"):
        if attempt_id not in wanted or exercise not in names or not raw.startswith("{"):
            continue
        for written, meant, answer in misnamed_in(json.loads(raw), names[exercise]):
            found.append(Misnamed(wanted[attempt_id].student, attempt_id, exercise, written, meant, answer))
    return sorted(found, key=lambda entry: (entry.student, entry.exercise, entry.written))


def unknown_exercises(attempts: Iterable[Attempt]) -> list[str]:
    """The students whose counted answers name exercises the assignment does not have (their warning)."""
    return sorted(attempt.student for attempt in attempts
                  if any(warning.startswith(UNKNOWN_EXERCISES) for warning in attempt.warnings))
