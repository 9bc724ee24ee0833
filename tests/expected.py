"""What grading a fixture answers file must give, kept as data in the `*.expected.yaml` beside it."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from cvgrader.core.results import GradedSubmission, Status

FIELDS = {"status", "diagnosis", "parts"}


def expected_for(answers: Path) -> dict[str, dict[str, Any]]:
    """The `expected:` mapping beside `answers` (a.yaml -> a.expected.yaml): exercise id -> its
    status, diagnosis and, for an answer in parts, {part: diagnosis} of the parts that have one.

    Raises OSError if the file is missing, and AssertionError if it is not of that shape.
    """
    data = yaml.safe_load(answers.with_suffix(".expected.yaml").read_text(encoding="utf-8"))
    assert set(data) == {"expected"}, set(data)
    expected = data["expected"]
    for exercise_id, entry in expected.items():
        assert {"status", "diagnosis"} <= set(entry) <= FIELDS, (exercise_id, entry)
        Status(entry["status"])
    return expected


def differences(graded: GradedSubmission, expected: Mapping[str, Mapping[str, Any]]) -> list[tuple]:
    """Each (exercise id, what was expected, what grading gave) that disagree; [] when all agree.

    An exercise that `expected` does not name must be graded missing.
    """
    found = []
    for item in graded.items:
        want = expected.get(item.exercise.id, {"status": "missing", "diagnosis": None})
        got: dict[str, Any] = {"status": item.status.value, "diagnosis": item.diagnosis}
        if "parts" in want:
            got["parts"] = {part.name: part.verdict.diagnosis for part in item.parts if part.verdict.diagnosis}
        if got != dict(want):
            found.append((item.exercise.id, dict(want), got))
    unknown = set(expected) - {item.exercise.id for item in graded.items}
    return found + [(exercise_id, dict(expected[exercise_id]), None) for exercise_id in sorted(unknown)]
