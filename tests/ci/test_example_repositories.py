"""The example student and course repositories: their workflow files are valid YAML with the steps
they need, and the cvgrade commands those steps run work on the folders as shipped."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from ci_helpers import EXAMPLES, cvgrade, cvgrade_commands, steps, workflow

STUDENT = EXAMPLES / "student-repo"
COURSE = EXAMPLES / "course-repo"
KEY = Path(__file__).resolve().parents[2] / "solutions" / "assignment-1.yaml"


@pytest.fixture
def student_repo(tmp_path: Path) -> Path:
    copy = tmp_path / "assignment-1-jdoe"
    shutil.copytree(STUDENT, copy)
    return copy


def test_the_student_workflow_checks_answers_against_the_kits_bank_and_holds_no_key():
    data = workflow(STUDENT / ".github" / "workflows" / "grade.yml")
    (command,) = cvgrade_commands([step["run"] for step in steps(data) if "run" in step and "cvgrade" in step["run"]])
    assert command == ["submit", "answers.yaml", "--exercises", "kit/exercises"]
    assert data["permissions"] == {"contents": "read"}
    # The repository holds the kit's bank only: no spec, no solution, no course config or secret.
    held = {path.relative_to(STUDENT).as_posix() for path in STUDENT.rglob("*") if path.is_file()}
    assert held == {".github/workflows/grade.yml", ".gitlab-ci.yml", "answers.yaml", "kit/exercises/kit.json"}


@pytest.mark.slow  # cvgrade as a process
def test_the_kits_bank_as_shipped_is_what_cvgrade_release_writes(tmp_path):
    roster = tmp_path / "roster.txt"
    roster.write_text("jdoe\n", encoding="utf-8")
    result = cvgrade(["release", "--roster", str(roster), "--out", str(tmp_path / "kit")], cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    shipped = STUDENT / "kit" / "exercises" / "kit.json"
    assert shipped.read_text(encoding="utf-8") == (tmp_path / "kit" / "exercises" / "kit.json").read_text(
        encoding="utf-8"), "regenerate with: cvgrade release --roster ROSTER --out KIT; copy KIT/exercises/kit.json"


def run_check_step(repo: Path, **environ: str):
    data = workflow(repo / ".github" / "workflows" / "grade.yml")
    (command,) = cvgrade_commands([next(step for step in steps(data) if step.get("id") == "cvgrade")["run"]])
    return cvgrade(command, cwd=repo, GITHUB_ACTIONS="true", GITHUB_REPOSITORY=f"course/{repo.name}",
                   GITHUB_ACTOR="jdoe", GITHUB_WORKSPACE=str(repo), **environ)


@pytest.mark.slow  # cvgrade as a process
def test_the_template_as_shipped_is_readable_and_not_graded(student_repo, tmp_path):
    result = run_check_step(student_repo, GITHUB_STEP_SUMMARY=str(tmp_path / "summary.md"))
    assert result.returncode == 0, result.stdout + result.stderr
    assert "answers.yaml is readable: it holds no answer yet" in result.stdout
    assert not (student_repo / "report.html").exists() and not (tmp_path / "summary.md").exists()


@pytest.mark.slow  # cvgrade as a process
def test_the_check_says_the_same_of_the_key_and_of_wrong_answers(student_repo, tmp_path):
    key = yaml.safe_load(KEY.read_text(encoding="utf-8"))["answers"]
    wrong = {**key, "1a": [1, 1], "2d": "[7, 7]", "3b": "R (P - T)", "1e": "(1, 1)"}
    runs = []
    for answers in (key, wrong):
        (student_repo / "answers.yaml").write_text(yaml.safe_dump({"answers": answers}, allow_unicode=True),
                                                   encoding="utf-8")
        runs.append(run_check_step(student_repo))
    assert runs[0].returncode == runs[1].returncode == 0
    assert (runs[0].stdout, runs[0].stderr) == (runs[1].stdout, runs[1].stderr)
    assert "will be graded when you hand it in" in runs[0].stdout


@pytest.mark.slow  # cvgrade as a process
def test_an_unreadable_answer_fails_the_check_with_an_annotation_at_its_line(student_repo):
    (student_repo / "answers.yaml").write_text("answers:\n  1a: [30, 20, 10]\n  2d: \"(9/5 23/5)\"\n",
                                               encoding="utf-8")
    result = run_check_step(student_repo)
    assert result.returncode == 1
    assert "answers.yaml:3: 2d: You wrote 9/5 and 23/5 side by side." in result.stdout
    assert any(line.startswith("::error file=answers.yaml,line=3,") for line in result.stdout.splitlines())
    assert "answers.yaml:2: 1a: Your vector has 3 entries; 2 are expected." in result.stdout


@pytest.mark.slow  # cvgrade as a process
def test_the_student_gitlab_job_runs_the_same_check(student_repo):
    data = yaml.safe_load((student_repo / ".gitlab-ci.yml").read_text(encoding="utf-8"))
    (command,) = cvgrade_commands(data["check"]["script"])
    assert command == ["submit", "answers.yaml", "--exercises", "kit/exercises"]
    result = cvgrade(command, cwd=student_repo)
    assert result.returncode == 0 and "readable" in result.stdout, result.stderr


@pytest.mark.slow
def test_the_course_workflows_run_cvgrade_check_and_it_passes(tmp_path):
    repo = tmp_path / "course"
    shutil.copytree(COURSE, repo)
    data = workflow(repo / ".github" / "workflows" / "check.yml")
    commands = cvgrade_commands([step["run"] for step in steps(data) if "run" in step])
    gitlab = yaml.safe_load((repo / ".gitlab-ci.yml").read_text(encoding="utf-8"))["check"]
    assert gitlab["artifacts"]["reports"]["codequality"] == "gl-code-quality-report.json"
    commands += cvgrade_commands(gitlab["script"])
    assert [command[0] for command in commands] == ["check", "check"]
    for command in commands:
        result = cvgrade(command, cwd=repo)
        assert result.returncode == 0, result.stdout + result.stderr
    assert (repo / "gl-code-quality-report.json").read_text(encoding="utf-8").strip() == "[]"


def test_the_answers_template_lists_every_exercise_and_no_student():
    text = (STUDENT / "answers.yaml").read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    assert "student" not in data and len(data["answers"]) == 37
    assert all(value is None or isinstance(value, dict) for value in data["answers"].values())
