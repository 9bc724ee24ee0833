"""`cvgrade submit --junit`: valid against a JUnit schema, one testcase per exercise, failures with
the feedback, points in system-out, student text escaped."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from lxml import etree

from cvgrader import api
from cvgrader.grading.submission import error_item
from cvgrader.core.results import GradedSubmission, Status
from cvgrader.outputs.writers import WRITERS, OutputOptions

from ci_helpers import FIXTURES, HOSTILE, cvgrade

SCHEMA = etree.XMLSchema(etree.parse(str(FIXTURES / "junit.xsd")))


def junit_of(graded: GradedSubmission, tmp_path: Path) -> etree._ElementTree:
    path = tmp_path / "junit.xml"
    WRITERS["junit"].write_to(graded, path)
    tree = etree.parse(str(path))  # strict: any character XML cannot hold fails here
    SCHEMA.assertValid(tree)
    return tree


@pytest.mark.slow
def test_each_exercise_is_a_testcase_and_each_answer_not_right_a_failure_with_its_feedback(tmp_path):
    result = cvgrade(["submit", str(FIXTURES / "wrong-answers.yaml"), "--report", "none", "--junit", "junit.xml"],
                     cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    tree = etree.parse(str(tmp_path / "junit.xml"))
    SCHEMA.assertValid(tree)
    graded = api.submit(answers=FIXTURES / "wrong-answers.yaml")
    cases = tree.findall(".//testcase")
    assert len(cases) == len(graded.items) == 37
    assert {case.get("classname") for case in cases} == {"assignment-1"}
    names = [case.get("name") for case in cases]
    assert len(set(names)) == len(names)  # GitLab keeps only the first of a duplicate pair
    for case, item in zip(cases, graded.items):
        assert case.get("name") == f"{item.exercise.id} {item.exercise.title}"
        assert float(case.get("time")) >= 0
        assert case.findtext("system-out").startswith(f"{item.score:g}/{item.max_score:g} points")
        failure = case.find("failure")
        assert (failure is None) == (item.status is Status.CORRECT), item.exercise.id
        if failure is not None:
            assert failure.get("type") == item.status.value
            assert " ".join(item.parts[0].verdict.feedback.split()) in failure.text or \
                any(" ".join(part.verdict.feedback.split()) in failure.text for part in item.parts)
    suite = tree.find("testsuite")
    assert int(suite.get("failures")) == sum(item.status is not Status.CORRECT for item in graded.items)
    assert suite.find("properties/property[@name='score']").get("value") == f"{graded.score:g}"


def test_the_key_has_no_failure(tmp_path):
    graded = api.submit(answers=api.paths.bundled("solutions") / "assignment-1.yaml")
    tree = junit_of(graded, tmp_path)
    assert tree.findall(".//failure") == [] and len(tree.findall(".//testcase")) == 37


def test_student_text_is_escaped_and_the_file_stays_valid_xml(tmp_path, hostile_answers):
    graded = api.submit(answers=hostile_answers)
    tree = junit_of(graded, tmp_path)
    text = "".join(tree.getroot().itertext())
    # The student's text comes back as text (the control character replaced), never as markup.
    assert HOSTILE.replace("\x01", "\ufffd").split(" \ufffd")[0] in text
    assert tree.findall(".//script") == []
    raw = (tmp_path / "junit.xml").read_text(encoding="utf-8")
    assert "<script>" not in raw and "\x01" not in raw and "&lt;script&gt;" in raw


def test_an_item_cvgrader_failed_to_grade_is_an_error_and_a_person_graded_one_is_skipped(tmp_path):
    graded = api.submit(answers=api.paths.bundled("solutions") / "assignment-1.yaml")
    broken = error_item(graded.items[0].exercise, [1, 2], RuntimeError("solver fault"))
    manual = dataclasses.replace(graded.items[1], status=Status.MANUAL)
    tree = junit_of(dataclasses.replace(graded, items=(broken, manual, *graded.items[2:])), tmp_path)
    cases = tree.findall(".//testcase")
    assert cases[0].find("error") is not None and cases[0].find("failure") is None
    assert cases[1].find("skipped") is not None
    suite = tree.find("testsuite")
    assert (suite.get("errors"), suite.get("skipped"), suite.get("failures")) == ("1", "1", "0")


def test_duplicate_names_are_made_unique(tmp_path):
    graded = api.submit(answers=api.paths.bundled("solutions") / "assignment-1.yaml")
    twice = dataclasses.replace(graded, items=(graded.items[0], graded.items[0]))
    names = [case.get("name") for case in junit_of(twice, tmp_path).findall(".//testcase")]
    assert len(set(names)) == 2 and names[1].startswith(names[0])


@pytest.mark.parametrize("bad", ["<testsuites><testsuite tests='x' name='a'/></testsuites>",
                                 "<testsuites><testsuite tests='1' name='a'><testcase name='n'/></testsuite></testsuites>"])
def test_the_schema_refuses_what_junit_readers_refuse(bad):
    # The vendored schema must be able to fail: a count that is not a number, a case without classname.
    assert not SCHEMA.validate(etree.fromstring(bad))


def test_junit_writer_works_without_timings():
    from io import StringIO

    graded = api.submit(answers=api.paths.bundled("solutions") / "assignment-1.yaml")
    out = StringIO()
    WRITERS["junit"].write(graded, out, OutputOptions())
    SCHEMA.assertValid(etree.fromstring(out.getvalue().encode()))
