"""Under GitHub Actions: the step summary, annotations at the answers file's lines (escaped, within
GitHub's limit), and the Classroom result the reporter decodes, with real partial scores."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from markdown_it import MarkdownIt

from cvgrader import api
from cvgrader.core.results import GradedSubmission, Status
from cvgrader.core.safetext import terminal_text
from cvgrader.outputs.writers import OutputOptions
from cvgrader.outputs.writers.github import (MAX_ANNOTATIONS, annotations, classroom_result, command, escape_data,
                                     escape_property, summary_markdown)

from ci_helpers import FIXTURES, HOSTILE, cvgrade, github_outputs, parse_command, reporter_decode

WRONG = FIXTURES / "wrong-answers.yaml"


def actions_environment(tmp_path: Path, *, repository: str = "course/assignment-1-wrong-on-purpose",
                        actor: str = "wrong-on-purpose") -> dict[str, str]:
    (tmp_path / "output").write_text("earlier=kept\n", encoding="utf-8")
    (tmp_path / "summary.md").write_text("# An earlier step\n", encoding="utf-8")
    return {"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": repository, "GITHUB_ACTOR": actor,
            "GITHUB_OUTPUT": str(tmp_path / "output"), "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
            "GITHUB_WORKSPACE": str(tmp_path)}


@pytest.mark.parametrize("text, data, prop", [
    ("50%", "50%25", "50%25"),
    ("%0A literally", "%250A literally", "%250A literally"),  # % first, or this would decode to a newline
    ("a\r\nb", "a%0D%0Ab", "a%0D%0Ab"),
    ("1a: x, y", "1a: x, y", "1a%3A x%2C y"),
    ("::error::", "::error::", "%3A%3Aerror%3A%3A"),
])
def test_workflow_command_escaping(text, data, prop):
    assert escape_data(text) == data
    assert escape_property(text) == prop


def test_an_annotation_round_trips_through_the_runners_decoding():
    line = command("error", f"line one\n{HOSTILE}", {"file": "a,b:c.yaml", "line": 3, "title": "1a: 0/2, wrong"})
    assert "\n" not in line and "\r" not in line
    kind, properties, message = parse_command(line)
    # The lines are kept; in each, a control character or a `::` arrives as its escape, shown, not acted on.
    assert (kind, properties, message) == ("error", {"file": "a,b:c.yaml", "line": "3", "title": "1a: 0/2, wrong"},
                                           f"line one\n{terminal_text(HOSTILE)}")
    assert "\\x01" in message and ":\\x3aerror" in message


@pytest.mark.slow
def test_a_run_under_github_actions_writes_summary_annotations_and_the_classroom_result(tmp_path):
    (tmp_path / "answers.yaml").write_bytes(WRONG.read_bytes())
    result = cvgrade(["submit", "answers.yaml", "--classroom", "--report", "none"], cwd=tmp_path,
                     **actions_environment(tmp_path))
    assert result.returncode == 0, result.stderr
    graded = api.submit(answers=WRONG)
    lines = api.read_answers(WRONG).lines

    commands = [parse_command(line) for line in result.stdout.splitlines() if line.startswith("::")]
    by_kind: dict[str, list] = {}
    for kind, properties, message in commands:
        by_kind.setdefault(kind, []).append((properties, message))
    assert all(len(found) <= MAX_ANNOTATIONS for found in by_kind.values())
    not_right = [item for item in graded.items if item.status is not Status.CORRECT]
    errors = [item for item in not_right if item.status is not Status.PARTIAL]
    assert len(errors) > MAX_ANNOTATIONS  # so the summary annotation is exercised
    named = by_kind["error"][-1]
    assert named[1].startswith(f"{len(errors) - MAX_ANNOTATIONS + 1} more answers are not right")
    partial = next(item for item in not_right if item.status is Status.PARTIAL and item.exercise.id in lines)
    properties, message = next(found for found in by_kind["warning"]
                               if found[0]["title"].startswith(f"{partial.exercise.id}:"))
    assert properties["file"] == "answers.yaml" and properties["line"] == str(lines[partial.exercise.id])
    assert " ".join(partial.parts[0].verdict.feedback.split())[:40] in message or partial.parts[0].name

    summary = (tmp_path / "summary.md").read_text(encoding="utf-8")
    assert summary.startswith("# An earlier step\n")  # appended, never replaced
    assert f"{graded.score:g} / {graded.max_score:g} points" in summary
    assert summary.count("\n| ") == len(graded.items) + 2  # the header, its rule, and a row per exercise

    outputs = github_outputs(tmp_path / "output")
    assert outputs["earlier"] == "kept"
    decoded = reporter_decode(outputs["result"])
    assert decoded["version"] == 1 and decoded["status"] == "fail"
    # The reporter's NotifyClassroom records the sum of the tests' scores against max_score.
    assert sum(test["score"] for test in decoded["tests"]) == pytest.approx(graded.score)
    assert decoded["max_score"] == graded.max_score
    first = decoded["tests"][0]
    assert {"name", "status", "score", "message", "line_no"} <= set(first)
    assert (first["status"], first["score"]) == ("fail", 1.0)  # 1a earns half of its 2 points
    assert first["line_no"] == lines["1a"]


@pytest.mark.slow
def test_the_classroom_result_goes_to_standard_output_outside_github_actions(tmp_path):
    result = cvgrade(["submit", str(api.paths.bundled("solutions") / "assignment-1.yaml"), "--classroom",
                      "--report", "none"], cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    name, encoded = result.stdout.strip().split("=", 1)
    decoded = reporter_decode(encoded)
    assert name == "result" and decoded["status"] == "pass"
    assert all(test["status"] == "pass" for test in decoded["tests"]) and "Total: 60 / 60" in result.stderr


def test_an_unusable_answers_file_still_reports_to_classroom_and_annotates(tmp_path):
    (tmp_path / "answers.yaml").write_text("answers:\n  1a: [1, 2\n", encoding="utf-8")
    result = cvgrade(["submit", "answers.yaml", "--classroom"], cwd=tmp_path, **actions_environment(tmp_path))
    assert result.returncode == 2
    with pytest.raises(api.AnswersFileError) as refused:
        api.read_answers(tmp_path / "answers.yaml")
    kind, properties, message = parse_command(result.stdout.splitlines()[0])
    assert kind == "error" and properties["file"] == "answers.yaml"
    assert (properties["line"], message) == (str(refused.value.line), refused.value.message)
    decoded = reporter_decode(github_outputs(tmp_path / "output")["result"])
    assert decoded["status"] == "error" and "YAML" in decoded["tests"][0]["message"]


def test_student_text_in_the_summary_stays_text(hostile_answers):
    graded = api.submit(answers=hostile_answers)
    html = MarkdownIt("commonmark").enable("table").render(summary_markdown(graded))
    assert "<script" not in html and "<a " not in html
    rows = [row for row in html.split("<tr>")[1:]]
    assert len(rows) == len(graded.items) + 1
    assert all(row.count("<td") == 4 or row.count("<th") == 4 for row in rows)  # no | broke a row


def test_the_summary_stays_under_githubs_limit():
    graded = api.submit(answers=WRONG)
    item = next(item for item in graded.items if item.status is Status.PARTIAL)
    many = tuple(dataclasses.replace(item, exercise=dataclasses.replace(item.exercise, id=f"x{i}", title="t" * 300))
                 for i in range(5000))
    text = summary_markdown(dataclasses.replace(graded, items=many))
    assert len(text.encode()) <= 1_000_000
    assert "more exercises are in the report" in text


def test_annotations_keep_to_ten_a_type_and_name_the_rest():
    graded = api.submit(answers=WRONG)
    wrong = next(item for item in graded.items if item.status is Status.INCORRECT)
    many = tuple(dataclasses.replace(wrong, exercise=dataclasses.replace(wrong.exercise, id=f"q{i}"))
                 for i in range(25))
    lines = annotations(GradedSubmission("s", "a", many), OutputOptions(lines={"q3": 7}))
    assert len(lines) == MAX_ANNOTATIONS
    assert parse_command(lines[3])[1]["line"] == "7"
    kind, _, message = parse_command(lines[-1])
    assert kind == "error" and message.startswith("16 more answers are not right: q9, q10")


def test_classroom_result_of_a_partly_right_submission_has_partial_scores():
    graded = api.submit(answers=WRONG)
    result = classroom_result(graded)
    partial = [test for test, item in zip(result["tests"], graded.items) if item.status is Status.PARTIAL]
    assert partial and all(0 < test["score"] for test in partial)
