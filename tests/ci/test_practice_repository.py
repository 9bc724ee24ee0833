"""The practice repository (setup (a) of docs/trust.md: the student's own install holds the bank): its Classroom
and GitLab workflows grade, report to Classroom and write JUnit, as shipped."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml
from lxml import etree

from ci_helpers import EXAMPLES, FIXTURES, cvgrade, cvgrade_commands, github_outputs, reporter_decode, steps, workflow

STUDENT = EXAMPLES / "practice-repo"
KEY = Path(__file__).resolve().parents[2] / "solutions" / "assignment-1.yaml"


def _expand(words: list[str], environ: dict[str, str]) -> list[str]:
    """Each $NAME word replaced by its value in `environ`, as the job's shell would."""
    return [environ.get(word[1:], word) if word.startswith("$") else word for word in words]


@pytest.fixture
def student_repo(tmp_path: Path) -> Path:
    copy = tmp_path / "assignment-1-jdoe"
    shutil.copytree(STUDENT, copy)
    return copy


def test_the_practice_workflow_grades_reports_to_classroom_and_keeps_going_after_a_failed_gate():
    data = workflow(STUDENT / ".github" / "workflows" / "grade.yml")
    by_id = {step.get("id"): step for step in steps(data)}
    grade = by_id["cvgrade"]
    assert grade["run"].startswith("cvgrade submit answers.yaml")
    for option in ("--classroom", "--junit", "--fail-under"):
        assert option in grade["run"]
    reporter = next(step for step in steps(data) if step.get("uses", "").startswith(
        "classroom-resources/autograding-grading-reporter@"))
    runner = reporter["with"]["runners"]
    # The reporter reads <RUNNER>_RESULTS: it must be the grade step's `result` output.
    assert reporter["env"][f"{runner.upper()}_RESULTS"] == "${{ steps.cvgrade.outputs.result }}"
    assert runner == "cvgrade" and reporter["if"] == "always()"
    junit = next(step for step in steps(data) if "junit" in step.get("uses", ""))
    assert junit["with"]["report_paths"] == "junit.xml" and junit["if"] == "always()"
    assert data["permissions"]["checks"] == "write"


def run_grade_step(repo: Path, tmp_path: Path) -> tuple[int, dict]:
    data = workflow(repo / ".github" / "workflows" / "grade.yml")
    (command,) = cvgrade_commands([next(step for step in steps(data) if step.get("id") == "cvgrade")["run"]])
    (tmp_path / "output").touch()
    result = cvgrade(command, cwd=repo, GITHUB_ACTIONS="true", GITHUB_REPOSITORY=f"course/{repo.name}",
                     GITHUB_ACTOR="jdoe", GITHUB_OUTPUT=str(tmp_path / "output"),
                     GITHUB_STEP_SUMMARY=str(tmp_path / "summary.md"), GITHUB_WORKSPACE=str(repo))
    schema = etree.XMLSchema(etree.parse(str(FIXTURES / "junit.xsd")))
    schema.assertValid(etree.parse(str(repo / "junit.xml")))
    assert (repo / "report.html").stat().st_size > 1000
    return result.returncode, reporter_decode(github_outputs(tmp_path / "output")["result"])


@pytest.mark.slow  # cvgrade as a process
def test_the_template_as_shipped_grades_to_zero_and_fails_the_gate(student_repo, tmp_path):
    code, decoded = run_grade_step(student_repo, tmp_path)
    assert code == 1  # below --fail-under: the gate, not a crash
    assert decoded["status"] == "fail" and sum(test["score"] for test in decoded["tests"]) == 0
    assert decoded["max_score"] == 60 and len(decoded["tests"]) == 37
    assert "jdoe: 0 / 60 points" in (tmp_path / "summary.md").read_text(encoding="utf-8")


@pytest.mark.slow  # cvgrade as a process
def test_the_filled_in_answers_pass_the_gate_and_classroom_records_every_point(student_repo, tmp_path):
    key = KEY.read_text(encoding="utf-8").replace("student:", "# student:")
    (student_repo / "answers.yaml").write_text(key, encoding="utf-8")
    code, decoded = run_grade_step(student_repo, tmp_path)
    assert code == 0
    assert decoded["status"] == "pass" and sum(test["score"] for test in decoded["tests"]) == 60


@pytest.mark.slow  # cvgrade as a process
def test_the_practice_gitlab_job_writes_the_junit_report_it_declares(student_repo):
    data = yaml.safe_load((student_repo / ".gitlab-ci.yml").read_text(encoding="utf-8"))
    job = data["grade"]
    assert job["artifacts"]["reports"]["junit"] == "junit.xml" and job["artifacts"]["when"] == "always"
    (command,) = cvgrade_commands(job["script"])
    command = _expand(command, {"GITLAB_USER_LOGIN": "jdoe"})
    (student_repo / "answers.yaml").write_text(KEY.read_text(encoding="utf-8").replace("student:", "# student:"),
                                               encoding="utf-8")
    result = cvgrade(command, cwd=student_repo)
    assert result.returncode == 0, result.stderr
    tree = etree.parse(str(student_repo / "junit.xml"))
    assert tree.find("testsuite/properties/property[@name='student']").get("value") == "jdoe"
