"""`cvgrade submit` end to end: the key scores full marks, wrong answers earn their diagnoses,
unusable answers files exit 2 with file:line, and the outputs are what a user reads."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.cli import main
from cvgrader.core.results import Status

from expected import differences, expected_for

FIXTURES = Path(__file__).parent / "fixtures"
KEY = paths.bundled("solutions") / "assignment-1.yaml"
# A subprocess with a bare environment still keeps its state in the test's own folders (conftest).
PRIVATE_FOLDERS = ("HOME", "XDG_CACHE_HOME", "CVGRADER_CACHE_DIR", "TMPDIR")


def test_the_answer_key_scores_full_marks(tmp_path):
    graded = api.submit(answers=KEY, outputs={"html": tmp_path / "report.html", "json": tmp_path / "out.json"})
    not_right = [(item.exercise.id, item.status.value, item.feedback) for item in graded.items
                 if item.status is not Status.CORRECT]
    assert not_right == []
    assert graded.score == graded.max_score == 60
    assert (tmp_path / "report.html").stat().st_size > 10_000


def test_the_key_answers_and_explains_every_exercise():
    data = yaml.safe_load(KEY.read_text(encoding="utf-8"))
    ids = {exercise.id for exercise in api.load_assignment()}
    assert set(data["answers"]) == ids
    assert set(data["explanations"]) == ids
    assert all(len(text.strip()) > 40 for text in data["explanations"].values())


def test_a_wrong_answers_file_earns_each_diagnosis_it_should():
    answers = FIXTURES / "wrong-answers.yaml"
    expected = expected_for(answers)
    assert set(expected) == set(yaml.safe_load(answers.read_text(encoding="utf-8"))["answers"])
    assert sum(entry["diagnosis"] is not None for entry in expected.values()) >= 15
    graded = api.submit(answers=answers)
    assert differences(graded, expected) == []
    assert graded.score < graded.max_score / 3


def test_json_output_has_the_documented_shape(tmp_path):
    result = CliRunner().invoke(main, ["submit", str(FIXTURES / "wrong-answers.yaml"), "--report",
                                       str(tmp_path / "r.html"), "--json", "-"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["student"] == "wrong-on-purpose" and data["assignment"] == "assignment-1"
    assert data["max_score"] == 60 and 0 < data["score"] < 60
    item = next(item for item in data["items"] if item["id"] == "1a")
    assert {"id", "status", "score", "max_score", "feedback", "diagnosis"} <= set(item)
    assert item["status"] == "partial" and item["diagnosis"] == "image_plane_behind"
    statuses = {item["status"] for item in data["items"]}
    assert statuses <= {"correct", "partial", "incorrect", "missing", "invalid", "manual"}
    assert "missing" in statuses


@pytest.mark.slow
def test_terminal_table_as_printed(tmp_path):
    process = subprocess.run([sys.executable, "-m", "cvgrader", "submit", str(FIXTURES / "wrong-answers.yaml"),
                              "--report", str(tmp_path / "r.html")], capture_output=True, text=True,
                             env={"COLUMNS": "120", "PATH": "/usr/bin:/bin",
                                  "PYTHONPATH": str(Path(api.__file__).parents[2]),
                                  **{name: os.environ[name] for name in PRIVATE_FOLDERS}})
    assert process.returncode == 0, process.stderr
    out = process.stdout
    assert re.search(r"│ 1a\s+│ partial\s+│\s+1/2 │ You projected onto an image plane behind", out)
    assert re.search(r"Total: \d+(\.\d+)? / 60", out)
    assert "\x1b[" not in out  # no colour codes when not writing to a terminal
    assert (tmp_path / "r.html").exists()


@pytest.mark.parametrize(("content", "message"), [
    (b"answers: [1, 2\n", ":1: not valid YAML: the '[' opened on this line is never closed"),
    (b"- 1\n- 2\n", ":1: expected a mapping with an 'answers:' key"),
    (b"answers:\n  1a: [30, 20]\n  1a: [1, 2]\n", ":3: duplicate key '1a' (YAML would silently keep only the last)"),
    (b"student: x\nanswer:\n  1a: [30, 20]\n", ":2: unknown top-level key 'answer'"),
    (b"answers:\n  1a: [30, 20]\n  \xff\xfe: 1\n", ":3: not UTF-8"),
    (b"answers: 3\n", ":1: 'answers' must be a mapping"),
    (b"student: x\n" + b"# padding\n" * 200_000, "bytes; at most 1,000,000 are accepted"),
])
def test_unusable_answers_files_exit_2_with_file_and_line(tmp_path, content, message):
    path = tmp_path / "answers.yaml"
    path.write_bytes(content)
    result = CliRunner().invoke(main, ["submit", str(path), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 2
    assert message in result.output and "answers.yaml" in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "r.html").exists()


def test_unknown_ids_are_a_warning_that_names_them_and_missing_ones_are_graded_missing(tmp_path):
    path = tmp_path / "answers.yaml"
    path.write_text("answers:\n  1a: [30, 20]\n  9z: 1\n  1aa: 2\n", encoding="utf-8")
    graded = api.submit(answers=path)
    assert graded.warnings == ("These answers are for exercises this assignment does not have: 1aa, 9z",)
    assert sum(item.status is Status.MISSING for item in graded.items) == len(graded.items) - 1
    result = CliRunner().invoke(main, ["submit", str(path), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 0 and "warning: These answers are for exercises" in result.output


def test_free_text_waiting_for_a_person_is_not_points_lost(tmp_path):
    folder = FIXTURES / "free-text"
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  1b: {explanation: The image is upside down behind the COP., physical: behind}\n",
                       encoding="utf-8")
    result = CliRunner().invoke(main, ["submit", str(answers), "--exercises", str(folder), "--json", "-",
                                       "--report", str(tmp_path / "report.html")])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert (data["score"], data["graded_max_score"], data["pending_max_score"]) == (1, 1, 1)
    assert "Total so far: 1 / 1 auto-graded; 1 more point to be graded by a person" in " ".join(result.stderr.split())
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    assert "1 / 1</strong> points auto-graded" in page and "more to be graded by a person" in page


def test_the_table_prints_each_parts_feedback_on_its_own_line_not_an_escaped_newline(tmp_path):
    # A wrong part's feedback is several lines (what to check, what was typed); the table escapes
    # control characters of user text, but its own line breaks must stay line breaks.
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  2c: [1.1, 2]\n  4g: 0.154\n", encoding="utf-8")
    result = CliRunner().invoke(main, ["submit", str(answers), "--report", "none"])
    assert result.exit_code == 0, result.output
    assert "\\n" not in result.output
    assert any(line.strip(" │").startswith("you wrote: [1.1, 2]") for line in result.output.splitlines())
