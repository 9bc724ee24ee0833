"""Answers echoed as written: the terminal table, the CI lines and the report show what was typed
(0.154, not 77/500), with the reading only where its form differs; the table shows every part."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.cli import main
from cvgrader.outputs.writers.feedback import feedback_lines

from browser import look_at

# Every part of 3d and 3f wrong, decimals that read as fractions, and an expression whose reading is news.
ANSWERS = """\
student: echo-test
answers:
  1i: [0.154, -41.7]
  2c: ["2 cos(45°)", -41.7]
  2k: ["34/29", 2.9]
  3d: {R_star: camera_rotation, T_star: camera_position}
  3f: {intrinsic: [R], extrinsic: [K]}
  4g: {use: luminance, Y: 0.154}
"""


def _submitted(tmp_path: Path) -> Path:
    answers = tmp_path / "answers.yaml"
    answers.write_text(ANSWERS, encoding="utf-8")
    return answers


def _table(tmp_path: Path) -> str:
    result = CliRunner().invoke(main, ["submit", str(_submitted(tmp_path)), "--report", "none"],
                                env={"COLUMNS": "160"})
    return result.output


def _row(output: str, exercise_id: str) -> str:
    """The cell text of one exercise's row, its continuation lines joined."""
    lines = output.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"│ {exercise_id} "))
    end = next((i for i, line in enumerate(lines[start + 1:], start + 1) if not line.startswith("│    ")), len(lines))
    return " ".join(line.split("│")[4].strip() for line in lines[start:end])


def test_the_table_shows_the_feedback_of_every_wrong_part(tmp_path):
    output = _table(tmp_path)
    three_d, three_f = _row(output, "3d"), _row(output, "3f")
    assert "R_star: " in three_d and "T_star: " in three_d, three_d
    assert "intrinsic: " in three_f and "extrinsic: " in three_f, three_f


@pytest.mark.parametrize("exercise_id, typed, not_shown", [
    ("1i", "you wrote: [0.154, -41.7]", "77/500"),
    ("4g", "you wrote: 0.154", "77/500"),
    ("2k", "you wrote: [34/29, 2.9]", "29/10"),
])
def test_the_table_echoes_numbers_as_typed(tmp_path, exercise_id, typed, not_shown):
    row = _row(_table(tmp_path), exercise_id)
    assert typed in row and not_shown not in row and "read as" not in row, row


def test_the_reading_is_shown_where_its_form_differs(tmp_path):
    row = _row(_table(tmp_path), "2c")
    assert "you wrote: [2 cos(45°), -41.7]" in row and "read as: [sqrt(2), -41.7]" in row, row


def test_ci_lines_echo_as_typed(tmp_path):
    graded = api.submit(answers=_submitted(tmp_path), outputs={})
    lines = {item.exercise.id: feedback_lines(item) for item in graded.items}
    assert "  you wrote: [0.154, -41.7]" in lines["1i"]
    assert "  you wrote: 0.154" in lines["4g"] and not any("77/500" in line for line in lines["4g"])


@pytest.mark.browser
@pytest.mark.slow
def test_the_report_shows_what_was_typed_in_chromium(chromium, tmp_path):
    report = tmp_path / "report.html"
    api.submit(answers=_submitted(tmp_path), outputs={"html": report})
    seen = look_at(chromium, report, tmp_path / "echo.png")
    assert seen["errors"] == []
    text = seen["text"]
    assert "You wrote: [0.154, -41.7]" in text and "You wrote: 0.154" in text
    assert "77/500" not in text and "417/10" not in text
    assert "You wrote: [2 cos(45°), -41.7]" in text and "Read as:" in text
