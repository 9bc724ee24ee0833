"""The places the core is extended: a new answer type, a new writer, a course's own kind, and
isolation of an item that fails. Each extension here lives in this one test file."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from itertools import permutations
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import Match, answer_type
from cvgrader.answers.numeric import conform_vector, read_shaped, same
from cvgrader.cli import main
from cvgrader.io.course import Course
from cvgrader.grading.submission import grade_submission
from cvgrader.core.registry import Registry
from cvgrader.outputs.report.html import render_html
from cvgrader.core.results import Status
from cvgrader.outputs.sheets import answers_template
from cvgrader.spec import exercise_schema, load_exercise
from cvgrader.outputs.writers import OutputOptions, Writer, writer

KEY = paths.bundled("solutions") / "assignment-1.yaml"


# --- a new answer type: one class and its registration ----------------------------------------

def _fresh_answer_types() -> Registry[AnswerType]:
    registry: Registry[AnswerType] = Registry("answer type")
    for name, existing in ANSWER_TYPES.items():
        registry.add(name, existing)

    @answer_type(registry=registry)
    class UnorderedAnswer(AnswerType):
        """The entries of a vector in any order: a set of values, such as the roots of an equation."""

        name = "unordered"
        example = "Write the values as a list, in any order, e.g. [3, 1]."
        hint = "the values in any order, e.g. [3, 1]"
        grades = frozenset({"vector"})
        display = "text"
        settings_schema = {"at_least": {"type": "integer", "minimum": 1, "description": "values needed"}}

        def conform(self, value: Any, context: Context) -> Any:
            return conform_vector(value)

        def read(self, raw: Any, context: Context) -> Any:
            return read_shaped(raw, context, "vector", "a list of values", self.example)

        def match(self, answer: Any, target: Any, context: Context) -> Match:
            return Match(len(answer) == len(target) and any(
                all(same(a, e, context.tolerance) for a, e in zip(order, target)) for order in permutations(answer)))

    return registry


def _spec_with_type(tmp_path: Path, type_name: str, extra: str = "") -> Path:
    source = (paths.assignment_dir() / "1a.yaml").read_text(encoding="utf-8")
    path = tmp_path / "1a.yaml"
    path.write_text(source.replace("answer:\n  type: vector\n", f"answer:\n  type: {type_name}\n{extra}"),
                    encoding="utf-8")
    return path


def test_a_new_answer_type_is_seen_by_the_schema_loader_grader_sheet_and_report(tmp_path: Path) -> None:
    types = _fresh_answer_types()
    schema = exercise_schema(answer_types=types)
    assert "unordered" in schema["$defs"]["answer"]["properties"]["type"]["enum"]
    assert schema["$defs"]["part"]["properties"]["at_least"]["minimum"] == 1

    exercise = load_exercise(_spec_with_type(tmp_path, "unordered", "  at_least: 2\n"), answer_types=types)
    assert exercise.answer is not None and exercise.answer.extra == {"at_least": 2}
    graded = grade_submission([exercise], {"1a": [20, 30]}, student="s", assignment="toy", answer_types=types)
    assert graded.items[0].status is Status.CORRECT  # [30, 20] in the other order

    assert '"1a":   # the values in any order, e.g. [3, 1]' in answers_template([exercise], student="s",
                                                                            answer_types=types)
    page = render_html(graded, answer_types=types)
    assert '<blockquote class="free-text">[20, 30]</blockquote>' in page  # shown as its type says: text


def test_the_built_in_registry_does_not_know_the_new_type(tmp_path: Path) -> None:
    with pytest.raises(api.SpecError, match="answer.type"):
        load_exercise(_spec_with_type(tmp_path, "unordered"))


def test_a_type_setting_on_the_wrong_type_is_refused(tmp_path: Path) -> None:
    with pytest.raises(api.SpecError, match="only a choice answer has options, not a vector"):
        load_exercise(_spec_with_type(tmp_path, "vector", "  options: [{id: a, text: A}, {id: b, text: B}]\n"))


# --- a new writer: a function and its registration ----------------------------------------------

def test_a_new_writer_takes_a_few_lines(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    writers: Registry[Writer] = Registry("output format")

    @writer("tally", registry=writers)
    def tally(graded, out, options: OutputOptions) -> None:
        """One line: how many exercises are right."""
        right = sum(item.status is Status.CORRECT for item in graded.items)
        out.write(f"{right} of {len(graded.items)} right\n")

    api.submit(answers=KEY, outputs={"tally": tmp_path / "tally.txt"}, writers=writers)
    assert (tmp_path / "tally.txt").read_text() == "37 of 37 right\n"
    api.submit(answers=KEY, outputs={"tally": "-"}, writers=writers)
    assert capsys.readouterr().out == "37 of 37 right\n"


def test_report_to_standard_output_or_none(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(main, ["submit", str(KEY), "--report", "-"])
    assert result.exit_code == 0
    assert result.stdout.startswith("<!DOCTYPE html>") and "Total: 60 / 60" in result.stderr
    result = CliRunner().invoke(main, ["submit", str(KEY), "--report", "none"])
    assert result.exit_code == 0 and "Total: 60 / 60" in result.stdout
    assert list(tmp_path.iterdir()) == []  # neither run wrote a report.html


def test_two_outputs_cannot_share_standard_output(tmp_path: Path) -> None:
    result = CliRunner().invoke(main, ["submit", str(KEY), "--report", "-", "--json", "-"])
    assert result.exit_code == 2 and "only one output can go to standard output" in result.stderr


def test_the_report_never_overwrites_the_answers_being_graded(tmp_path: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text(KEY.read_text(encoding="utf-8"), encoding="utf-8")
    result = CliRunner().invoke(main, ["submit", str(answers), "--report", str(answers)])
    assert result.exit_code == 2 and "is the answers file being graded" in result.stderr
    assert answers.read_text(encoding="utf-8") == KEY.read_text(encoding="utf-8")


def test_a_report_symlink_is_not_written_through(tmp_path: Path) -> None:
    target = tmp_path / "precious.txt"
    target.write_text("keep me")
    (tmp_path / "report.html").symlink_to(target)
    result = CliRunner().invoke(main, ["submit", str(KEY), "--report", str(tmp_path / "report.html")])
    assert result.exit_code == 2 and "symbolic link" in result.stderr
    assert target.read_text() == "keep me"


# --- isolation: one item failing inside cvgrader ------------------------------------------------

def test_an_item_that_fails_inside_cvgrader_is_an_error_and_the_rest_is_graded(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    vector = ANSWER_TYPES["vector"]

    def broken(answer: Any, target: Any, context: Context) -> Match:
        if context.exercise.id == "1a":
            raise ZeroDivisionError("planted fault")
        return type(vector).match(vector, answer, target, context)

    monkeypatch.setattr(vector, "match", broken)
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(main, ["submit", str(KEY), "--json", "out.json"])
    assert result.exit_code == 3
    assert "Traceback" not in result.output and "planted fault" not in result.stdout
    items = {item["id"]: item for item in json.loads((tmp_path / "out.json").read_text())["items"]}
    assert items["1a"]["status"] == "error" and items["1a"]["error"] == "ZeroDivisionError: planted fault"
    assert all(item["status"] == "correct" for name, item in items.items() if name != "1a")
    assert "planted fault" not in (tmp_path / "report.html").read_text()  # the student sees the generic sentence


# --- a mistake of the wrong shape is the spec's fault, found by validate ------------------------

def test_a_mistake_of_the_wrong_shape_is_refused_when_the_spec_loads(tmp_path: Path) -> None:
    source = (paths.assignment_dir() / "1a.yaml").read_text(encoding="utf-8")
    path = tmp_path / "1a.yaml"
    path.write_text(source.replace('formula: ["X/Z", "Y/Z"]', 'formula: "X/Z"'), encoding="utf-8")
    with pytest.raises(api.SpecError) as raised:
        load_exercise(path)
    assert "mistakes.1.formula: gives a value a vector answer cannot be compared with" in str(raised.value)


# --- a course's own kind, from its own folder ---------------------------------------------------

COURSE_KINDS = '''
"""A course's own kind: the midpoint of two image points."""
from cvgrader.engine.kinds.base import Param, ParamType, kind


@kind(params=(Param("a", ParamType.VECTOR, "one point", length=2), Param("b", ParamType.VECTOR, "the other", length=2)),
      answer="vector")
def midpoint(params):
    """The point halfway between a and b."""
    return tuple((x + y) / 2 for x, y in zip(params["a"], params["b"]))
'''

MIDPOINT_SPEC = '''
id: m1
title: A midpoint
topic: image geometry
points: 1
kind: midpoint
prompt: Find the midpoint of ${{a}}$ and ${{b}}$.
params: {a: [0, 0], b: [3, 1]}
answer: {type: vector}
mistakes:
  - {name: summed, formula: ["a1 + b1", "a2 + b2"], feedback: You added the points; halve the sum.}
'''


@pytest.mark.slow
def test_a_course_adds_its_own_kind_from_its_folder(tmp_path: Path) -> None:
    (tmp_path / "course_kinds.py").write_text(COURSE_KINDS, encoding="utf-8")
    (tmp_path / "cvgrade.toml").write_text('extensions = ["course_kinds"]\n', encoding="utf-8")
    (tmp_path / "set").mkdir()
    (tmp_path / "set" / "m1.yaml").write_text(MIDPOINT_SPEC, encoding="utf-8")
    (tmp_path / "answers.yaml").write_text("answers:\n  m1: [3, 1]\n", encoding="utf-8")

    def cvgrade(*args: str) -> subprocess.CompletedProcess[str]:
        # A new process each time: registering a kind is global, and this one belongs to the course.
        return subprocess.run([sys.executable, "-m", "cvgrader", *args], cwd=tmp_path, capture_output=True, text=True)

    assert cvgrade("validate", "set").returncode == 0
    graded = cvgrade("submit", "answers.yaml", "--exercises", "set", "--json", "-", "--report", "none")
    assert graded.returncode == 0, graded.stderr
    assert json.loads(graded.stdout)["items"][0]["diagnosis"] == "summed"
    (tmp_path / "cvgrade.toml").write_text('extensions = ["missing_module"]\n', encoding="utf-8")
    refused = cvgrade("validate", "set")
    assert refused.returncode == 2 and "extension 'missing_module'" in refused.stderr and "Traceback" not in refused.stderr


def test_installed_packages_register_kinds_through_an_entry_point(monkeypatch: pytest.MonkeyPatch,
                                                                   tmp_path: Path) -> None:
    from cvgrader.spec import extensions

    module = tmp_path / "plugin_kinds.py"
    module.write_text(textwrap.dedent('''
        LOADED = True
    '''), encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))

    class EntryPoint:
        name, value, module = "plugin", "plugin_kinds", "plugin_kinds"

        def load(self) -> object:
            import importlib

            return importlib.import_module(self.value)

    monkeypatch.setattr(extensions.importlib.metadata, "entry_points",
                        lambda group: [EntryPoint()] if group == "cvgrader.kinds" else [])
    sources = extensions.load_extensions(Course())
    assert sys.modules["plugin_kinds"].LOADED
    # The installed extension's code is part of the bank's fingerprint, as a course's own is.
    assert module in sources
