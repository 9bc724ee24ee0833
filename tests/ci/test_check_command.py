"""`cvgrade check`: a sound exercise repository passes; each kind of fault an author makes is found
and located as file:line, as a GitHub annotation and as GitLab Code Quality; exit 1 on any."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from ci_helpers import EXAMPLES, cvgrade, parse_command

COURSE = EXAMPLES / "course-repo"


@pytest.fixture
def course(tmp_path: Path) -> Path:
    copy = tmp_path / "course"
    shutil.copytree(COURSE, copy)
    return copy


def spec(course: Path, name: str) -> Path:
    return course / "exercises" / "week-1" / f"{name}.yaml"


def replace(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, (path, old)
    path.write_text(text.replace(old, new), encoding="utf-8")


def line_of(path: Path, text: str) -> int:
    return next(number for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if text in line)


@pytest.mark.slow
def test_the_example_course_passes_and_says_what_it_checked(course):
    result = cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json"], cwd=course)
    assert result.returncode == 0, result.stderr
    checked = [line for line in result.stdout.splitlines() if line.startswith("checked: ")]
    assert len(checked) == 6
    assert any("students' variants drawn (200 for each of" in line for line in checked), checked
    assert "solutions files graded (5 answers)" in result.stdout
    assert "kinds have no examples of their own" in result.stdout
    assert "3 single-answer choice questions" in result.stdout
    assert json.loads((course / "cq.json").read_text()) == []


def _check(course: Path, **environ: str):
    result = cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json"], cwd=course, **environ)
    assert result.returncode == 1, result.stdout + result.stderr
    return result, json.loads((course / "cq.json").read_text())


@pytest.mark.slow
def test_a_key_that_does_not_score_full_marks_is_found_at_its_line(course):
    key = course / "solutions" / "week-1.yaml"
    replace(key, "w1b: [4, 1]", "w1b: [4, 2]")
    result, issues = _check(course)
    assert f"solutions/week-1.yaml:{line_of(key, 'w1b:')}: w1b: the solution scores 0/1 (incorrect)" in result.stderr
    assert issues[0]["check_name"] == "cvgrade-solution" and issues[0]["location"]["lines"]["begin"] == line_of(key, "w1b:")


@pytest.mark.slow
def test_a_mistake_that_equals_the_right_answer_is_found_at_the_mistake(course):
    path = spec(course, "w1a")
    replace(path, 'formula: ["X/Z", "Y/Z"]', 'formula: ["f*X/Z", "f*Y/Z"]')
    result, issues = _check(course)
    line = line_of(path, "- name: focal_length_forgotten")
    # Right for the printed numbers too: validation refuses it before any variant is drawn.
    assert f"week-1/w1a.yaml:{line}: mistakes.1: gives the right answer for the printed numbers" in result.stderr
    assert "cvgrade-spec" in {issue["check_name"] for issue in issues}


@pytest.mark.slow
def test_latex_that_does_not_render_is_found_at_the_prompt(course):
    path = spec(course, "w1b")
    replace(path, "Translate the point ${{point}}$", r"Translate the point $\left( {{point}}$")
    result, _ = _check(course)
    assert f"week-1/w1b.yaml:{line_of(path, 'prompt:')}: w1b: prompt: the LaTeX" in result.stderr
    assert "does not convert to MathML" in result.stderr


@pytest.mark.slow
def test_the_right_option_always_first_is_a_position_bias(course):
    for name in ("w1c", "w1e"):
        path = spec(course, name)
        text = path.read_text(encoding="utf-8")
        head, options = text.split("  options:\n", 1)
        blocks = ["    - id:" + block for block in options.split("    - id:")[1:]]
        right = next(block for block in blocks if "correct: true" in block)
        path.write_text(head + "  options:\n" + right + "".join(b for b in blocks if b is not right), encoding="utf-8")
    result, issues = _check(course)
    assert "the right option is option 1 in all 3 single-answer choice questions" in result.stderr
    assert [issue["check_name"] for issue in issues] == ["cvgrade-choice-position"]


@pytest.mark.slow
def test_a_broken_spec_and_a_missing_key_are_found(course):
    path = spec(course, "w1b")
    replace(path, "t: [3, -1]", "t: [3, abc]")
    (course / "solutions" / "week-1.yaml").unlink()
    result, issues = _check(course)
    assert f"week-1/w1b.yaml:{line_of(path, 't: [3, abc]')}: params.t" in result.stderr
    assert "no solutions file" in result.stderr
    assert len({issue["fingerprint"] for issue in issues}) == len(issues) >= 2
    for issue in issues:
        assert set(issue) == {"description", "check_name", "fingerprint", "severity", "location"}
        assert issue["severity"] in {"info", "minor", "major", "critical", "blocker"}
        assert set(issue["location"]) == {"path", "lines"} and issue["location"]["lines"]["begin"] >= 1


@pytest.mark.slow
def test_under_github_actions_each_problem_is_an_annotation(course):
    replace(course / "solutions" / "week-1.yaml", "w1d: rotation", "w1d: translation")
    result, _ = _check(course, GITHUB_ACTIONS="true")
    annotations = [parse_command(line) for line in result.stdout.splitlines() if line.startswith("::")]
    assert len(annotations) == 1
    kind, properties, message = annotations[0]
    assert kind == "error" and properties["file"].endswith("solutions/week-1.yaml")
    assert properties["line"] == str(line_of(course / "solutions" / "week-1.yaml", "w1d:"))
    assert message.startswith("w1d: the solution scores 0/1")


@pytest.mark.slow
def test_the_bundled_bank_passes_every_check(tmp_path):
    result = cvgrade(["check", str(Path(__file__).resolve().parents[2] / "exercises"), "--samples", "5", "--draws", "20"],
                     cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "3 solutions files graded (67 answers)" in result.stdout
