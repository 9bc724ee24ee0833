"""No printed line can start a GitHub workflow command or act on a terminal: answer keys, ids, spec
keys and file names are quoted through one function (safetext.terminal_text) in every message."""

from __future__ import annotations

import json
import re
import unicodedata
from pathlib import Path

import pytest

from cvgrader.io import paths
from cvgrader.core.safetext import terminal_text

from ci_helpers import cvgrade

KEY = paths.bundled("solutions") / "assignment-1.yaml"
# Where a log viewer or GitHub's runner may start a new line.
_LINE_BREAKS = re.compile("\r\n|[\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029]")
# The only workflow commands cvgrader prints itself: annotations, every part escaped by their writer.
_OURS = re.compile(r"::(?:error|warning|notice)(?: [^:\n]*)?::")

HOSTILE_TEXTS = [
    "x\n::stop-commands::tok",
    "x\r::add-mask::secret",
    "  ::set-output name=result::forged",
    "::error::forged",
    "a\u2028::group::x",
    "a\x85::endgroup::",
    "##[set-env name=PATH;]/tmp",
    "bold \x1b[1m\x1b]0;title\x07 reset",
    "right\u202eto-left",
    "tab\there",
    ":::",
    "a: :b",
    "zero\u200bwidth\ufeffbom",
    "\x00nul\x7fdel\x9bcsi",
]


def command_lines(text: str) -> list[str]:
    """Every line a runner could read as a workflow command."""
    return [line for line in _LINE_BREAKS.split(text) if line.lstrip().startswith("::") or "##[" in line]


def assert_no_forged_command(text: str) -> None:
    forged = [line for line in command_lines(text) if not _OURS.match(line)]
    assert not forged, forged
    assert "\x1b" not in text and "\u202e" not in text and "\u2028" not in text


@pytest.mark.parametrize("text", HOSTILE_TEXTS)
def test_terminal_text_leaves_no_control_character_and_no_command(text):
    safe = terminal_text(text)
    assert not [char for char in safe if unicodedata.category(char) in ("Cc", "Cf", "Zl", "Zp")]
    assert "::" not in safe and "##[" not in safe
    # Whatever blank a line wraps at, no piece starts a command.
    assert not any(piece.startswith("::") for piece in re.split(r"\s", safe))


@pytest.mark.parametrize("text, shown", [
    ("jdoe", "jdoe"), ("zoë", "zoë"), ("a\nb", "a\\nb"), ("x::y", "x:\\x3ay"), ("\x1b[31m", "\\x1b[31m"),
    ("\u202e", "\\u202e"), ("##[x]", "#\\x23[x]"), ("C:\\path", "C:\\path"), ("50 %", "50 %"),
])
def test_terminal_text_shows_each_character_it_escapes(text, shown):
    assert terminal_text(text) == shown


def test_a_message_of_several_lines_keeps_them_each_made_safe():
    assert terminal_text("first\n::error::second", keep_newlines=True) == "first\n:\\x3aerror:\\x3asecond"


def _actions(tmp_path: Path) -> dict[str, str]:
    summary, output = tmp_path / "summary.md", tmp_path / "output.txt"
    return {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(summary), "GITHUB_OUTPUT": str(output),
            "GITHUB_REPOSITORY": "course/a1-mallory", "GITHUB_ACTOR": "mallory", "GITHUB_WORKSPACE": str(tmp_path),
            "COLUMNS": "60"}


@pytest.mark.slow
@pytest.mark.parametrize("text", HOSTILE_TEXTS[:8])
def test_submit_under_actions_prints_no_forged_command(tmp_path, text):
    answers = tmp_path / "answers.yaml"
    body = KEY.read_text().replace("student: answer-key", "student: mallory")
    # A wrong answer (quoted in feedback), unknown keys (quoted in the warning), one in a line that wraps.
    body = body.replace("  1a: [30, 20]", f"  1a: {json.dumps(text)}")
    body += f"  {json.dumps(text)}: 1\n  {json.dumps('w ' * 30 + text)}: 2\n"
    answers.write_text(body, encoding="utf-8")
    done = cvgrade(["submit", str(answers), "--report", "none", "--classroom"], cwd=tmp_path, **_actions(tmp_path))
    assert done.returncode in (0, 2), done.stderr
    assert_no_forged_command(done.stdout)
    assert_no_forged_command(done.stderr)


@pytest.mark.slow
@pytest.mark.parametrize("text", ["x\n::stop-commands::tok", "##[set-env name=A;]b", "e\x1b[2Jclear"])
def test_check_of_a_pull_requests_specs_prints_no_forged_command(tmp_path, text):
    folder = tmp_path / "exercises" / "assignment-1"
    folder.mkdir(parents=True)
    spec = (paths.bundled("exercises") / "assignment-1" / "1a.yaml").read_text(encoding="utf-8")
    (folder / "1a.yaml").write_text(spec + f"{json.dumps(text)}: 1\n", encoding="utf-8")
    solutions = tmp_path / "solutions"
    solutions.mkdir()
    (solutions / "assignment-1.yaml").write_text(f"answers:\n  {json.dumps(text)}: 1\n", encoding="utf-8")
    done = cvgrade(["check", str(folder), "--solutions", str(solutions), "--samples", "1"], cwd=tmp_path,
                   **_actions(tmp_path))
    assert done.returncode == 1
    assert_no_forged_command(done.stdout)
    assert_no_forged_command(done.stderr)
    assert "stop-commands" in done.stderr or "set-env" in done.stderr or "clear" in done.stderr  # quoted, not lost


@pytest.mark.slow
def test_grade_quotes_hostile_file_names_safely(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "kim.yaml").write_text(KEY.read_text().replace("answer-key", "kim"), encoding="utf-8")
    (folder / "x\n::stop-commands::tok.yaml").write_text("answers: [", encoding="utf-8")
    (folder / "y\x1b[31m.yaml").write_text(KEY.read_text().replace("answer-key", "::error::z"), encoding="utf-8")
    done = cvgrade(["grade", str(folder), "--out", str(tmp_path / "out"), "--quiet"], cwd=tmp_path,
                   **_actions(tmp_path))
    assert done.returncode == 0, done.stderr
    assert_no_forged_command(done.stdout)
    assert_no_forged_command(done.stderr)
    assert "stop-commands" in done.stderr
