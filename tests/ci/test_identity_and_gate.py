"""Who is graded (--student, GitHub Actions, Gradescope's metadata), and the exit codes of a CI gate."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.grading import identity
from cvgrader.io.course import CourseConfigError, load_course

from ci_helpers import FIXTURES, cvgrade

KEY = api.paths.bundled("solutions") / "assignment-1.yaml"
SECRET = "a course secret of some length"


@pytest.mark.parametrize("environ, prefix, expected", [
    ({"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/assignment-1-j-doe", "GITHUB_ACTOR": "teacher"},
     "assignment-1", "j-doe"),  # the prefix decides, whoever pushed
    ({"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/assignment-1-JDoe", "GITHUB_ACTOR": "jdoe"},
     None, "JDoe"),  # the repository's spelling of the actor
    ({"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/homework", "GITHUB_ACTOR": "jdoe"}, None, "jdoe"),
    ({"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/assignment-1-jdoe", "GITHUB_ACTOR": "teacher"},
     None, "teacher"),  # without a prefix a teacher's push is the teacher's: the README says to set it
    ({"GITHUB_REPOSITORY": "course/assignment-1-jdoe", "GITHUB_ACTOR": "jdoe"}, None, None),  # not in Actions
])
def test_the_github_identity_rule(environ, prefix, expected):
    found = identity.from_github(environ, repository_prefix=prefix)
    assert (found.student if found else None) == expected


@pytest.mark.slow
def test_student_binds_the_id_and_a_disagreeing_file_is_refused(tmp_path):
    result = cvgrade(["submit", str(FIXTURES / "wrong-answers.yaml"), "--student", "mallory", "--report", "none"],
                     cwd=tmp_path)
    assert result.returncode == 2
    assert "says student: wrong-on-purpose, but you are graded as mallory" in result.stderr
    agreeing = cvgrade(["submit", str(FIXTURES / "wrong-answers.yaml"), "--student", "wrong-on-purpose", "--json",
                        "-", "--report", "none"], cwd=tmp_path)
    assert agreeing.returncode == 0 and json.loads(agreeing.stdout)["student"] == "wrong-on-purpose"


def _variant_course(tmp_path: Path) -> Path:
    config = tmp_path / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[github]\nrepository_prefix = "a1"\n',
                      encoding="utf-8")
    return config


def test_under_github_actions_the_repository_chooses_the_numbers_not_the_file(tmp_path):
    config = _variant_course(tmp_path)
    environ = {"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/a1-jdoe", "GITHUB_ACTOR": "jdoe"}
    # jdoe answers 2a with a classmate's numbers, naming the classmate: refused, not graded as asmith.
    theirs = next(entry for entry in api.key(student="asmith", config=config) if entry.exercise.id == "2a")
    answers = tmp_path / "answers.yaml"
    answers.write_text(f"student: asmith\nanswers:\n  2a: {list(map(int, theirs.expected))}\n", encoding="utf-8")
    with pytest.raises(api.AnswersFileError, match="graded as jdoe"):
        api.submit(answers=answers, config=config, environ=environ)
    # Without the line, jdoe is graded with jdoe's own numbers, where asmith's answer is wrong.
    answers.write_text(f"answers:\n  2a: {list(map(int, theirs.expected))}\n", encoding="utf-8")
    graded = api.submit(answers=answers, config=config, environ=environ)
    mine = next(entry for entry in api.key(student="jdoe", config=config) if entry.exercise.id == "2a")
    assert graded.student == "jdoe" and mine.expected != theirs.expected
    assert next(item for item in graded.items if item.exercise.id == "2a").score == 0


def test_gradescope_metadata_names_the_student_and_the_due_date(tmp_path):
    metadata = tmp_path / "submission_metadata.json"
    metadata.write_text(json.dumps({
        "created_at": "2024-07-01T10:00:00-07:00",
        "assignment": {"due_date": "2024-06-30T23:00:00-07:00", "late_due_date": None},
        "users": [{"email": "jdoe@uni.example", "id": 7, "name": "J"}, {"email": "ab@uni.example", "id": 8}]}),
        encoding="utf-8")
    found = identity.read_gradescope_metadata(metadata)
    assert found.student.student == "jdoe@uni.example" and found.group == ("jdoe@uni.example", "ab@uni.example")
    assert found.late
    assert identity.read_gradescope_metadata(metadata, field="id").student.student == "7"
    with pytest.raises(identity.IdentityError, match="no user with a 'sid'"):
        identity.read_gradescope_metadata(metadata, field="sid")
    metadata.write_text("{not json", encoding="utf-8")
    with pytest.raises(identity.IdentityError, match="not JSON"):
        identity.read_gradescope_metadata(metadata)


def test_course_config_platform_sections_are_checked(tmp_path):
    config = tmp_path / "cvgrade.toml"
    config.write_text('[gradescope]\nvisibility = "after_due_date"\nstudent = "sid"\n', encoding="utf-8")
    course = load_course(config)
    assert (course.gradescope.visibility, course.gradescope.student) == ("after_due_date", "sid")
    config.write_text('[gradescope]\nvisibility = "sometimes"\n', encoding="utf-8")
    with pytest.raises(CourseConfigError, match="gradescope.visibility"):
        load_course(config)


@pytest.mark.slow
@pytest.mark.parametrize("answers, gate, code", [(KEY, "100", 0), (FIXTURES / "wrong-answers.yaml", "50", 1),
                                                 (FIXTURES / "wrong-answers.yaml", "20", 0)])
def test_fail_under_is_a_gate(tmp_path, answers, gate, code):
    result = cvgrade(["submit", str(answers), "--report", "none", "--fail-under", gate], cwd=tmp_path)
    assert result.returncode == code, result.stderr
    assert ("Below the pass mark" in result.stderr) == (code == 1)


def test_an_unusable_file_is_exit_2_even_with_a_gate(tmp_path):
    (tmp_path / "answers.yaml").write_text("nothing: here\n", encoding="utf-8")
    assert cvgrade(["submit", "answers.yaml", "--fail-under", "10"], cwd=tmp_path).returncode == 2


def test_submit_help_documents_every_exit_code(tmp_path):
    text = cvgrade(["submit", "--help"], cwd=tmp_path).stdout
    for line in ("0  graded", "1  graded, but the score is below --fail-under", "2  the answers file",
                 "3  cvgrader failed"):
        assert line in text
