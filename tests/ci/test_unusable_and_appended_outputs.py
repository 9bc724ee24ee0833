"""CI outputs when the answers file is unusable (each says so, out of the assignment's points), outputs added
to platform files whose last line has no newline, JUnit valid against Jenkins' xunit schema too, free text
in Classroom, the assignment's name, and a Gradescope submission that links out of submission/."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest
from lxml import etree

from cvgrader import api
from cvgrader.outputs import platforms
from cvgrader.outputs import gradescope_package as gradescope
from cvgrader.io import paths
from cvgrader.grading.submission import unusable_submission
from cvgrader.outputs.writers import WRITERS, OutputOptions
from cvgrader.outputs.writers.github import classroom_result, summary_markdown

from ci_helpers import EXAMPLES, FIXTURES, cvgrade, github_outputs, reporter_decode

KEY = paths.bundled("solutions") / "assignment-1.yaml"
SCHEMAS = {name: etree.XMLSchema(etree.parse(str(FIXTURES / name))) for name in ("junit.xsd", "junit-10.xsd")}
POINTS = sum(exercise.points for exercise in api.load_assignment())

UNUSABLE = [  # (the answers file's bytes, a word of the reason)
    pytest.param(b"answers:\n  1a: [1, 2\n", "YAML", id="yaml-error"),
    pytest.param(b"- just\n- a list\n", "mapping", id="not-a-mapping"),
    pytest.param(b"", "answers", id="empty"),
    pytest.param(b"\xff\xfe\x00garbage", "mapping", id="utf16-garbage"),
    pytest.param(b"answers:\n  1a: \"\\x80\"\n\x80", "UTF", id="not-utf8"),
    pytest.param(b"student: someone-else\n" + KEY.read_bytes().split(b"\n", 1)[1], "someone", id="another-student"),
    pytest.param(b"answerz: {}\n", "answerz", id="unknown-key"),
]


def _actions(tmp_path: Path, *, ending: str = "\n") -> dict[str, str]:
    (tmp_path / "output").write_text(f"earlier=kept{ending}", encoding="utf-8", newline="")
    (tmp_path / "summary.md").write_text(f"# An earlier step{ending}", encoding="utf-8", newline="")
    return {"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": "course/assignment-1-mallory", "GITHUB_ACTOR": "mallory",
            "GITHUB_OUTPUT": str(tmp_path / "output"), "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
            "GITHUB_WORKSPACE": str(tmp_path)}


def _valid_junit(path: Path) -> etree._ElementTree:
    tree = etree.parse(str(path))
    for schema in SCHEMAS.values():
        schema.assertValid(tree)
    return tree


@pytest.mark.slow
@pytest.mark.parametrize("content, word", UNUSABLE)
def test_an_unusable_answers_file_gives_every_ci_output_a_zero_of_the_assignments_points(tmp_path, content, word):
    (tmp_path / "answers.yaml").write_bytes(content)
    done = cvgrade(["submit", "answers.yaml", "--classroom", "--junit", "junit.xml", "--gradescope", "gs.json"],
                   cwd=tmp_path, **_actions(tmp_path))
    assert done.returncode == 2
    outputs = github_outputs(tmp_path / "output")
    assert outputs["earlier"] == "kept"
    result = reporter_decode(outputs["result"])
    # The Classroom reporter records sum(score) of max_score: 0 of the assignment's points, not nothing.
    assert result["max_score"] == POINTS and sum(test["score"] for test in result["tests"]) == 0
    assert result["status"] == "error" and word in result["tests"][0]["message"]
    tree = _valid_junit(tmp_path / "junit.xml")
    assert int(tree.find("testsuite").get("failures")) == len(tree.findall(".//testcase")) == 1 + 37
    assert word in tree.find(".//testcase/failure").get("message")
    summary = (tmp_path / "summary.md").read_text(encoding="utf-8")
    assert summary.startswith("# An earlier step\n") and f"### Assignment 1 for mallory: 0 / {POINTS:g} points" in summary
    assert not any(line.startswith("###") and "assignment\\-1" in line for line in summary.splitlines())
    assert word in summary
    results = json.loads((tmp_path / "gs.json").read_text(encoding="utf-8"))
    assert results["score"] == 0 and sum(test["max_score"] for test in results["tests"]) == POINTS
    assert results["output"].startswith("**Assignment 1**") and word in results["output"]
    assert not (tmp_path / "report.html").exists()  # the report, the JSON and the table are not written


@pytest.mark.parametrize("ending", ["", "\r", "\n", "\r\n", "\nsecond=line"])
@pytest.mark.parametrize("name", ["classroom", "summary"])
def test_added_output_starts_its_own_line_whatever_the_file_ends_with(tmp_path, ending, name):
    platform = tmp_path / ("output" if name == "classroom" else "summary.md")
    before = f"earlier=1{ending}" if name == "classroom" else f"# Earlier{ending}"
    platform.write_text(before, encoding="utf-8", newline="")
    environ = {"GITHUB_ACTIONS": "true", "GITHUB_OUTPUT": str(tmp_path / "output"),
               "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md")}
    api.submit(answers=KEY, outputs={name: str(platform)}, environ=environ)
    text = platform.read_bytes().decode("utf-8")
    assert text.startswith(before)
    if name == "classroom":
        outputs = github_outputs(platform)
        assert outputs["earlier"] == "1" and reporter_decode(outputs["result"])["status"] == "pass"
    else:
        assert "\n### Assignment 1" in text and "Earlier### " not in text


@pytest.mark.parametrize("ending", ["", "\n"])
def test_an_unusable_files_outputs_are_added_on_their_own_line_too(tmp_path, ending):
    (tmp_path / "answers.yaml").write_text("answers: [", encoding="utf-8")
    environ = _actions(tmp_path, ending=ending)
    try:
        api.read_answers(tmp_path / "answers.yaml")
    except api.AnswersFileError as error:
        lines = api.platform_failure(error, outputs=platforms.platform_outputs(environ, classroom=True, stdout_free=True),
                                     answers=tmp_path / "answers.yaml", environ=environ)
    assert lines and lines[0].startswith("::error ")
    assert github_outputs(tmp_path / "output")["earlier"] == "kept"
    assert reporter_decode(github_outputs(tmp_path / "output")["result"])["max_score"] == POINTS


def _free_text_bank(tmp_path: Path) -> Path:
    folder = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    shutil.copy(FIXTURES / "free-text" / "1b.yaml", folder / "1b.yaml")
    return folder


def _free_text_answers(tmp_path: Path, *, wrong: bool = False) -> Path:
    text = KEY.read_text().replace("1b: {difference: inverted, physical: behind, justification: equivalent}",
                                   "1b: {explanation: 'It is upside down.', physical: behind}")
    if wrong:
        text = text.replace("1a: [30, 20]", "1a: [31, 20]")
    path = tmp_path / ("wrong.yaml" if wrong else "answers.yaml")
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("wrong, status", [(False, "pass"), (True, "fail")])
def test_a_free_text_answer_does_not_fail_a_classroom_run(tmp_path, wrong, status):
    bank = _free_text_bank(tmp_path)
    graded = api.submit(answers=_free_text_answers(tmp_path, wrong=wrong), exercises=bank)
    assert any(item.status.value == "manual" for item in graded.items)
    result = classroom_result(graded)
    assert result["status"] == status
    waiting = next(test for test in result["tests"] if test["name"].startswith("1b"))
    assert waiting["status"] == "pass" and "teacher grades" in waiting["message"]


def _junit_of(graded, tmp_path: Path) -> etree._ElementTree:
    path = tmp_path / "junit.xml"
    WRITERS["junit"].write_to(graded, path, OutputOptions(extra={"timings": {"1a": 0.123456, "1b": 12.5}}))
    return _valid_junit(path)


@pytest.mark.parametrize("case", ["key", "wrong", "free-text", "unreadable", "empty"])
def test_junit_is_valid_against_both_schemas(tmp_path, case):
    if case == "key":
        graded = api.submit(answers=KEY)
    elif case == "wrong":
        graded = api.submit(answers=FIXTURES / "wrong-answers.yaml")
    elif case == "free-text":
        graded = api.submit(answers=_free_text_answers(tmp_path), exercises=_free_text_bank(tmp_path))
    elif case == "unreadable":
        graded = unusable_submission(api.load_assignment(), "not valid YAML", student="x", assignment="assignment-1")
    else:
        graded = unusable_submission([], "nothing", student=None, assignment="assignment-1")
    tree = _junit_of(graded, tmp_path)
    assert tree.getroot().get("skipped") is None  # junit-10.xsd allows it on <testsuite> only
    assert all(len(case.get("time").partition(".")[2]) <= 3 for case in tree.findall(".//testcase"))


@pytest.mark.parametrize("assignment, title", [("assignment-1", "Assignment 1"), ("lecture_12", "Lecture 12")])
def test_the_summary_and_gradescope_name_the_assignment_as_the_terminal_does(assignment, title):
    graded = unusable_submission(api.load_assignment(), "why", student=None, assignment=assignment,
                                 title=paths.assignment_title(assignment))
    assert summary_markdown(graded).startswith(f"### {title}: 0 / ")
    results = WRITERS["gradescope"]
    from cvgrader.outputs.writers.gradescope import gradescope_results
    assert gradescope_results(graded, OutputOptions())["output"].startswith(f"**{title}**")
    assert results.name == "gradescope"


def test_gradescopes_fallback_messages_say_only_what_is_true():
    messages = [gradescope.RUN_AUTOGRADER, api.GRADESCOPE_TELL_TEACHER]
    assert not any("has been told" in message for message in messages)
    assert all("tell your teacher" in message for message in messages)
    # The shell's fallback results file is JSON as written.
    line = next(line for line in gradescope.RUN_AUTOGRADER.splitlines() if line.strip().startswith("printf"))
    assert json.loads(line.split("'")[3])["score"] == 0


# --- Gradescope follows no link out of submission/ ---------------------------------------------------

WEEK = EXAMPLES / "course-repo" / "exercises" / "week-1"
WEEK_KEY = EXAMPLES / "course-repo" / "solutions" / "week-1.yaml"


def _tree(root: Path) -> Path:
    shutil.copytree(WEEK, root / "source" / "cvgrader" / "exercises" / "week-1")
    (root / "source" / "cvgrader" / "cvgrade.yaml").write_text("gradescope: {visibility: visible}\n")
    (root / "submission").mkdir()
    (root / "results").mkdir()  # as run_autograder makes it
    (root / "submission_metadata.json").write_text(json.dumps({"users": [{"email": "jdoe@uni.example"}]}))
    return root


def _link_top(root: Path) -> None:
    os.symlink(root / "source" / "cvgrader" / "cvgrade.yaml", root / "submission" / "answers.yaml")


def _link_relative(root: Path) -> None:
    os.symlink("../source/cvgrader/cvgrade.yaml", root / "submission" / "answers.yaml")


def _link_nested(root: Path) -> None:
    (root / "submission" / "repo").mkdir()
    os.symlink("/etc/hostname", root / "submission" / "repo" / "answers.yaml")


def _link_folder(root: Path) -> None:
    os.symlink(root / "source" / "cvgrader", root / "submission" / "repo")
    (root / "source" / "cvgrader" / "answers.yaml").write_text("answers: [\n")


def _link_loop(root: Path) -> None:
    os.symlink("answers.yaml", root / "submission" / "answers.yaml")


def _fifo(root: Path) -> None:
    os.mkfifo(root / "submission" / "answers.yaml")


@pytest.mark.parametrize("make, word", [
    (_link_top, "outside your submission"), (_link_relative, "outside your submission"),
    (_link_nested, "outside your submission"), (_link_loop, "leads nowhere"), (_fifo, "not a regular file"),
    (_link_folder, None),
])
def test_a_submission_linking_out_is_refused_and_its_target_never_read(tmp_path, make, word):
    root = _tree(tmp_path / "autograder")
    make(root)
    results = api.gradescope_run(root=root)
    assert results["score"] == 0
    # Nothing of the target file reaches the student: not its parse errors, not its content.
    assert "visibility" not in results["output"] and "YAML" not in results["output"]
    if word is not None:
        assert word in results["output"] and "submit again" in results["output"]


def test_a_link_inside_the_submission_is_followed(tmp_path):
    root = _tree(tmp_path / "autograder")
    (root / "submission" / "mine.yaml").write_text(WEEK_KEY.read_text())
    os.symlink("mine.yaml", root / "submission" / "answers.yaml")
    assert api.gradescope_run(root=root)["score"] == 6
