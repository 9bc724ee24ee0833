"""`cvgrade gradescope build`: the zip Gradescope takes, and its run_autograder against a fake
/autograder tree: a missing, a broken and a good submission each leave a results.json that says
what happened, never a traceback; and `--gradescope` writes the format Gradescope specifies."""

from __future__ import annotations

import json
import shutil
import stat
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from cvgrader import api

from ci_helpers import EXAMPLES, FIXTURES, clean_environment, cvgrade

WEEK = EXAMPLES / "course-repo" / "exercises" / "week-1"
KEY = EXAMPLES / "course-repo" / "solutions" / "week-1.yaml"
METADATA = {"id": 1, "created_at": "2024-07-01T10:00:00-07:00",
            "assignment": {"due_date": "2024-07-02T23:00:00-07:00", "late_due_date": None, "title": "Week 1"},
            "users": [{"email": "jdoe@uni.example", "id": 11, "name": "J. Doe"}]}


@pytest.fixture(scope="module")
def autograder_zip(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("build")
    config = folder / "cvgrade.toml"
    config.write_text('[gradescope]\nvisibility = "after_due_date"\n', encoding="utf-8")
    output = folder / "autograder.zip"
    notes = api.gradescope_build(output=output, exercises=WEEK, config=config)
    assert any("package index" in note for note in notes)
    return output


def unpack(autograder_zip: Path, root: Path, *, answers: str | None, metadata: dict | None = METADATA) -> Path:
    """A fake /autograder: the zip in source/, a submission, its metadata."""
    with zipfile.ZipFile(autograder_zip) as archive:
        archive.extractall(root / "source")
    (root / "submission").mkdir()
    if answers is not None:
        (root / "submission" / "answers.yaml").write_text(answers, encoding="utf-8")
    if metadata is not None:
        (root / "submission_metadata.json").write_text(json.dumps(metadata), encoding="utf-8")
    return root


def run_autograder(root: Path, **extra: str) -> dict:
    environment = clean_environment(**{"CVGRADER_AUTOGRADER_ROOT": str(root), "CVGRADER_PYTHON": sys.executable,
                                       **extra})
    process = subprocess.run(["bash", str(root / "source" / "run_autograder")], capture_output=True, text=True,
                             env=environment, check=False, cwd=root)
    assert process.returncode == 0, process.stderr
    results = json.loads((root / "results" / "results.json").read_text(encoding="utf-8"))
    assert "Traceback" not in json.dumps(results)
    return results


@pytest.mark.slow
def test_the_zip_has_the_scripts_at_its_root_and_a_wheel_of_this_checkout(autograder_zip):
    with zipfile.ZipFile(autograder_zip) as archive:
        names = archive.namelist()
        modes = {info.filename: info.external_attr >> 16 for info in archive.infolist()}
        wheels = [name for name in names if name.startswith("cvgrader/wheels/cvgrader-") and name.endswith(".whl")]
        assert len(wheels) == 1
        with archive.open(wheels[0]) as handle, zipfile.ZipFile(handle) as wheel:
            inside = set(wheel.namelist())
        config = archive.read("cvgrader/cvgrade.yaml").decode()
    assert {"setup.sh", "run_autograder"} <= set(names)
    assert all(modes[script] & stat.S_IXUSR for script in ("setup.sh", "run_autograder"))
    assert {f"cvgrader/exercises/week-1/{path.name}" for path in WEEK.glob("*.yaml")} <= set(names)
    assert {"cvgrader/api/__init__.py", "cvgrader/outputs/gradescope_package.py"} <= inside
    assert any(name.startswith("cvgrader/data/exercises/") for name in inside)
    assert "after_due_date" in config


@pytest.mark.slow
def test_setup_installs_a_python_of_at_least_3_11(autograder_zip):
    with zipfile.ZipFile(autograder_zip) as archive:
        setup = archive.read("setup.sh").decode()
    assert "sys.version_info >= (3, 11)" in setup and "apt-get install -y -qq python3.11" in setup
    check = subprocess.run(["bash", "-n"], input=setup, text=True, capture_output=True, check=False)
    assert check.returncode == 0, check.stderr  # at least well-formed bash


@pytest.mark.slow
def test_a_good_submission_is_graded_with_the_metadatas_student(autograder_zip, tmp_path):
    root = unpack(autograder_zip, tmp_path / "autograder", answers=KEY.read_text(encoding="utf-8"))
    results = run_autograder(root)
    assert results["score"] == 6 and len(results["tests"]) == 5
    assert results["visibility"] == "after_due_date"
    assert all(test["visibility"] == "after_due_date" and test["status"] == "passed" for test in results["tests"])
    assert {test["number"] for test in results["tests"]} == {"w1a", "w1b", "w1c", "w1d", "w1e"}
    assert "late" not in results["output"]


@pytest.mark.slow
def test_a_missing_submission_says_what_to_upload(autograder_zip, tmp_path):
    results = run_autograder(unpack(autograder_zip, tmp_path / "autograder", answers=None))
    assert results["score"] == 0 and results["tests"] == []
    assert "has no answers.yaml" in results["output"]


@pytest.mark.slow
def test_a_broken_submission_says_where_it_is_broken(autograder_zip, tmp_path):
    results = run_autograder(unpack(autograder_zip, tmp_path / "autograder", answers="answers:\n  w1a: [1, 2\n"))
    assert results["score"] == 0
    assert "answers.yaml:" in results["output"] and "not valid YAML" in results["output"]
    assert "Fix it and submit again" in results["output"]


@pytest.mark.slow
def test_a_late_submission_is_noted_and_a_student_line_of_another_is_refused(autograder_zip, tmp_path):
    late = {**METADATA, "created_at": "2024-07-03T10:00:00-07:00"}
    root = unpack(autograder_zip, tmp_path / "late", answers=KEY.read_text(encoding="utf-8"), metadata=late)
    assert "after the due date" in run_autograder(root)["output"]
    other = "student: asmith@uni.example\n" + KEY.read_text(encoding="utf-8")
    results = run_autograder(unpack(autograder_zip, tmp_path / "other", answers=other))
    assert results["score"] == 0 and "graded as jdoe@uni.example" in results["output"]


@pytest.mark.slow
def test_missing_metadata_or_python_still_leaves_a_results_file(autograder_zip, tmp_path):
    root = unpack(autograder_zip, tmp_path / "autograder", answers=KEY.read_text(encoding="utf-8"), metadata=None)
    assert "its own setup, not because of your answers" in run_autograder(root)["output"]
    shutil.rmtree(root / "results")
    results = run_autograder(root, CVGRADER_PYTHON=str(tmp_path / "no-python-here"))
    assert results["score"] == 0 and "The autograder could not run" in results["output"]


@pytest.mark.slow
def test_gradescope_results_follow_the_specification(tmp_path):
    result = cvgrade(["submit", str(FIXTURES / "wrong-answers.yaml"), "--report", "none", "--gradescope",
                      "results.json"], cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    results = json.loads((tmp_path / "results.json").read_text(encoding="utf-8"))
    graded = api.submit(answers=FIXTURES / "wrong-answers.yaml")
    assert {"score", "execution_time", "output", "output_format", "visibility", "tests"} <= set(results)
    assert results["output_format"] == "md" and results["visibility"] == "visible"
    assert results["score"] == pytest.approx(graded.score)
    assert sum(test["score"] for test in results["tests"]) == pytest.approx(graded.score)
    for test, item in zip(results["tests"], graded.items):
        assert {"name", "number", "score", "max_score", "status", "output", "output_format", "visibility"} <= set(test)
        assert test["status"] in ("passed", "failed") and test["max_score"] == item.max_score
        assert (test["status"] == "passed") == (item.status.value == "correct")


def test_student_text_in_gradescope_markdown_stays_text(tmp_path, hostile_answers):
    from markdown_it import MarkdownIt

    api.submit(answers=hostile_answers, outputs={"gradescope": tmp_path / "results.json"})
    results = json.loads((tmp_path / "results.json").read_text(encoding="utf-8"))
    html = "".join(MarkdownIt("commonmark").render(test["output"]) for test in results["tests"])
    assert "<script" not in html and "<a " not in html and "&lt;script&gt;" in html


def test_an_installed_cvgrader_needs_a_wheel_to_build(tmp_path, monkeypatch):
    from cvgrader.outputs import gradescope_package as gradescope

    monkeypatch.setattr(gradescope, "checkout", lambda: None)
    with pytest.raises(gradescope.GradescopeError, match="--wheel"):
        api.gradescope_build(output=tmp_path / "a.zip", exercises=WEEK)
    assert not (tmp_path / "a.zip").exists()
