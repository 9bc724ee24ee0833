"""Hostile answers files, specs and configs: `submit` exits 2 and `validate` 1, each with `file:line: message`, never a traceback."""

from __future__ import annotations

import random
import re
import subprocess
import sys

import pytest
import yaml
from click.testing import CliRunner

from cvgrader.io import paths
from cvgrader.io import yamlio
from cvgrader.cli import main
from cvgrader.io.answers_file import MAX_ID_LENGTH, AnswersFileError, read_answers

PARSERS = [pytest.param(yaml.SafeLoader, id="python")]
if hasattr(yaml, "CSafeLoader"):
    PARSERS.append(pytest.param(yaml.CSafeLoader, id="libyaml"))
KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.fixture(params=PARSERS)
def parser(request, monkeypatch):
    monkeypatch.setattr(yamlio, "_Loader", request.param)
    return request.param


def _laughs() -> bytes:
    lines = ["answers:", "  x0: &l0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]"]
    lines += [f"  x{n}: &l{n} [{', '.join([f'*l{n - 1}'] * 10)}]" for n in range(1, 9)]
    return ("\n".join(lines) + "\n").encode()


# (content, the line `submit` names): every case once ended in a traceback, was silently misread,
# or is a file a student could plausibly hand in.
HOSTILE = {
    "tag on a scalar": (b"student: x\nanswers:\n  1a: !foo 30\n", 3),
    "tag on a key": (b"answers:\n  !foo 1a: 30\n", 2),
    "python tag on a sequence": (b"answers:\n  1a: !!python/tuple [30, 20]\n", 2),
    "python object tag": (b"answers:\n  1a: !!python/object/apply:os.system [echo hi]\n", 2),
    "set": (b"answers: !!set {1a, 1b}\n", 1),
    "set as a key": (b"answers:\n  ? !!set {a}\n  : 1\n", 2),
    "binary": (b"answers:\n  1a: !!binary aGVsbG8=\n", 2),
    "recursive value": (b"answers: &a\n  1a: *a\n", 2),
    "recursive key": (b"answers: &a\n  *a : 1\n", 2),
    "4301-digit integer": (b"answers:\n  1a: " + b"9" * 4301 + b"\n", 2),
    "100,000-digit integer": (b"answers:\n  1a: [1, " + b"9" * 100_000 + b"]\n", 2),
    "alias bomb": (_laughs(), None),
    "deep nesting": (b"answers:\n  1a: " + b"[" * 10_000 + b"]" * 10_000 + b"\n", 2),
    "merge key": (b"answers:\n  <<: {1a: 1}\n", 2),
    "duplicate key": (b"answers:\n  1a: 1\n  1a: 2\n", 3),
    "bool key": (b"answers:\n  yes: 1\n", 2),
    "null key": (b"answers:\n  ~: 1\n", 2),
    "float key": (b"answers:\n  1.5: 1\n", 2),
    "int key at the top": (b"1: x\nanswers: {}\n", 1),
    "empty file": (b"", 1),
    "only a comment": (b"# my answers\n", 1),
    "top-level list": (b"- 1a\n- 1b\n", 1),
    "answers as a list": (b"answers:\n  - 30\n  - 20\n", 1),
    "NUL byte in a string": (b"answers:\n  1a: \"3\x000\"\n", 2),
    "control character": (b"answers:\n  1a: 3\x07\n", 2),
    "tab indentation": (b"answers:\n\t1a: [30, 20]\n", 2),
    "two documents": (b"answers: {}\n---\nanswers: {}\n", 2),
    "UTF-16 without a BOM": ("answers:\n  1a: 1\n".encode("utf-16-le"), 1),
    "invalid UTF-8": (b"answers:\n  1a: caf\xe9\n", 2),
    "binary data": (random.Random(12).randbytes(4096), None),
    "larger than the cap": (b"answers: {}\n" + b"#" * 1_000_000, 1),
    "student as a list": (b"student: [jdoe]\nanswers: {}\n", 1),
    "student on two lines": (b"student: \"jdoe\\nasmith\"\nanswers: {}\n", 1),
}


@pytest.mark.parametrize("case", HOSTILE)
def test_submit_refuses_hostile_answers_files_with_exit_2_and_file_line(tmp_path, parser, case):
    content, line = HOSTILE[case]
    path = tmp_path / "answers.yaml"
    path.write_bytes(content)
    result = CliRunner().invoke(main, ["submit", str(path), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 2, result.output
    assert isinstance(result.exception, SystemExit) and "Traceback" not in result.output
    assert re.match(r"error: \S*answers\.yaml:\d+: \S", result.output), result.output
    if line:
        assert f"answers.yaml:{line}: " in result.output, result.output
    assert not (tmp_path / "r.html").exists()


# The YAML-level cases, as a spec file instead: the same refusal, as a problem of `validate`.
SPEC_CASES = [case for case in HOSTILE if not case.startswith(("student", "int key", "answers as", "top-level"))]


@pytest.mark.parametrize("case", SPEC_CASES)
def test_validate_reports_hostile_spec_files_as_problems_with_file_line(tmp_path, parser, case):
    content, line = HOSTILE[case]
    (tmp_path / "1a.yaml").write_bytes(content)
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1, result.output
    assert isinstance(result.exception, SystemExit) and "Traceback" not in result.output
    assert re.search(r"1a\.yaml:\d+: \S", result.output), result.output
    if line and not case.endswith(("file", "comment")):  # an empty spec is refused by the spec layer
        assert f"1a.yaml:{line}: " in result.output, result.output


def test_a_hostile_course_config_is_refused_with_its_line(tmp_path, parser):
    config = tmp_path / "cvgrade.yaml"
    config.write_text("variants:\n  enabled: !!python/name:os.system\n", encoding="utf-8")
    result = CliRunner().invoke(main, ["submit", str(KEY), "--config", str(config), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 2
    assert "cvgrade.yaml:2: the tag !!python/name:os.system is not allowed here" in result.output
    assert "Traceback" not in result.output


def test_a_real_process_prints_no_traceback(tmp_path):
    path = tmp_path / "answers.yaml"
    path.write_bytes(b"answers:\n  1a: !foo 30\n  1b: " + b"9" * 5000 + b"\n")
    process = subprocess.run([sys.executable, "-m", "cvgrader", "submit", str(path), "--report", str(tmp_path / "r.html")],
                             capture_output=True, text=True, cwd=tmp_path)
    assert process.returncode == 2
    assert "answers.yaml:2: the tag !foo is not allowed here" in process.stderr
    assert "Traceback" not in process.stderr + process.stdout


def write(tmp_path, text: str):
    path = tmp_path / "answers.yaml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize(("written", "read"), [
    ("0123", "0123"), ("yes", "yes"), ("1e3", "1e3"), ("1.50", "1.50"), ("007", "007"), ("1_000", "1_000"),
    ("2001-12-14", "2001-12-14"), ("'0123'", "0123"), ('"jdoe"', "jdoe"), ("jdoe😀", "jdoe😀"),
    ("Zoë Müller", "Zoë Müller"), ("!!str 12", "12"), ("~", None), ("", None),
])
def test_student_ids_are_text_as_written(tmp_path, parser, written, read):
    answers = read_answers(write(tmp_path, f"student: {written}\nassignment: 01\nanswers:\n  1a: [30, 20]\n"))
    assert answers.student == read
    assert answers.assignment == "01"
    assert answers.answers == {"1a": [30, 20]}


@pytest.mark.parametrize(("written", "message"), [
    ("[jdoe]", "'student' must be your id as one line of text"),
    ("{name: jdoe}", "'student' must be your id as one line of text"),
    ('"jdoe\\nasmith"', "'student' holds a line break"),
    ('"jdoe\\tx"', "'student' holds the character U+0009"),
    ('"\\u202Eeod j"', "'student' holds the character U+202E"),
    ('"\\a"', "'student' holds the character U+0007"),
    ('""', "'student' is empty"),
    ('" jdoe"', "'student' starts or ends with a space"),
    ("x" * (MAX_ID_LENGTH + 1), f"'student' is {MAX_ID_LENGTH + 1} characters long"),
])
def test_ids_that_are_not_one_line_of_printable_text_are_refused(tmp_path, parser, written, message):
    with pytest.raises(AnswersFileError) as caught:
        read_answers(write(tmp_path, f"answers:\n  1a: [30, 20]\nstudent: {written}\n"))
    assert caught.value.line == 3 and caught.value.message.startswith(message)
    assert str(caught.value).startswith(f"{caught.value.file}:3: ")


def test_an_id_of_the_longest_length_is_read(tmp_path):
    assert read_answers(write(tmp_path, f"student: {'x' * MAX_ID_LENGTH}\nanswers: {{}}\n")).student == "x" * MAX_ID_LENGTH


def test_a_numeric_looking_id_is_graded_under_its_spelling(tmp_path):
    path = write(tmp_path, "student: 0123\nanswers:\n  1a: [30, 20]\n")
    result = CliRunner().invoke(main, ["submit", str(path), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 0, result.output
    assert "for 0123" in result.output and "for 83" not in result.output


def test_yaml_1_1_spellings_reach_the_grader_as_the_text_typed(tmp_path, parser):
    # 0123 is not octal 83, 2001-12-14 not a date object, = and << not a crash: the answer parser
    # reads each text as it reads any other answer.
    answers = read_answers(write(tmp_path, "answers:\n  1a: [0123, 2001-12-14]\n  1b: =\n  1c: <<\n  1d: 1:30\n"))
    assert answers.answers == {"1a": ["0123", "2001-12-14"], "1b": "=", "1c": "<<", "1d": "1:30"}
    assert answers.lines == {"1a": 2, "1b": 3, "1c": 4, "1d": 5}


def test_utf16_answers_files_with_a_bom_are_graded(tmp_path, parser):
    path = tmp_path / "answers.yaml"
    path.write_bytes(KEY.read_text(encoding="utf-8").encode("utf-16"))
    assert read_answers(path).answers == read_answers(KEY).answers
