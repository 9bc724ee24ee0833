"""`cvgrade grade` on a generated class: reports per student, the gradebook, idempotent and kill-safe runs,
resubmissions and policies, deadlines, one run at a time, unusable submissions listed."""

from __future__ import annotations

import csv
import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch import Gradebook, GradebookBusy, runner
from cvgrader.cli import main

from batchkit import ROOT, content

KEY = paths.bundled("solutions") / "assignment-1.yaml"


def grade(submissions: Path, out: Path, **options):
    return api.grade(submissions=[submissions], out=out, **options)


@pytest.mark.slow
def test_a_class_gets_a_report_and_results_each_a_gradebook_and_grades(submissions, tmp_path):
    out = tmp_path / "out"
    summary = grade(submissions, out)
    students = sorted(path.stem for path in submissions.glob("*.yaml"))
    assert summary.found == len(students) == 12
    graded = {record[0] for record in sqlite3.connect(out / "gradebook.sqlite").execute(
        "SELECT student FROM attempts WHERE status = 'graded'")}
    assert graded and graded <= set(students) | {f"{name}-x" for name in students}
    for student in graded:
        data = json.loads((out / student / "results.json").read_text())
        assert data["max_score"] == 60 and len(data["items"]) == 37
        assert "<!DOCTYPE html>" in (out / student / "report.html").read_text()
    rows = list(csv.DictReader((out / "grades.csv").open()))
    assert {row["student"] for row in rows} == graded | {failed[0] for failed in summary.failed}
    assert summary.graded == len(graded) and summary.mean is not None and 0 < summary.mean < 60
    assert len(summary.hardest) == 5 and summary.hardest[0][1] <= summary.hardest[-1][1] < 1  # only items some lost
    # The stored scores are the reports' scores.
    book = sqlite3.connect(out / "gradebook.sqlite")
    for student, score in book.execute("SELECT student, score FROM attempts WHERE status = 'graded'"):
        assert json.loads((out / student / "results.json").read_text())["score"] == pytest.approx(score, abs=1e-4)
    versions = {row for row in book.execute("SELECT DISTINCT cvgrader_version, spec_hash FROM attempts")}
    assert len(versions) == 1 and all(versions.pop())


def test_item_results_keep_the_raw_answer_status_score_and_diagnosis(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "wrong.yaml").write_bytes((ROOT / "tests" / "fixtures" / "wrong-answers.yaml").read_bytes())
    grade(folder, tmp_path / "out")
    book = sqlite3.connect(tmp_path / "out" / "gradebook.sqlite")
    raw, status, score, diagnosis = book.execute(
        "SELECT raw, status, score, diagnosis FROM items WHERE exercise = '1a'").fetchone()
    assert (status, score, diagnosis) == ("partial", 1.0, "image_plane_behind")
    assert json.loads(raw) == [-30, -20]


def test_a_second_run_on_unchanged_inputs_changes_nothing(submissions, tmp_path):
    out = tmp_path / "out"
    first = grade(submissions, out)
    before = content(out / "gradebook.sqlite")
    times = {path: path.stat().st_mtime_ns for path in out.rglob("*") if path.is_file() and "gradebook" not in path.name}
    again = grade(submissions, out)
    assert again.graded_now == 0
    assert content(out / "gradebook.sqlite") == before
    assert {path: path.stat().st_mtime_ns for path in times} == times
    # The exports' notes (who is left out, and why) are said again: a rerun before an upload shows them too.
    exports = [note for note in first.notes if note.startswith(("canvas.csv", "moodle.csv", "blackboard.tsv"))]
    assert exports and all(note in again.notes for note in exports)


def test_a_run_stopped_part_way_then_started_again_loses_and_duplicates_nothing(submissions, tmp_path, monkeypatch):
    whole = tmp_path / "whole"
    grade(submissions, whole)
    out = tmp_path / "stopped"
    stored = runner.store
    calls = []

    def store_then_stop(*args, **kwargs):
        if len(calls) == 5:
            raise KeyboardInterrupt  # as if killed while the sixth submission was being stored
        calls.append(1)
        return stored(*args, **kwargs)

    monkeypatch.setattr(runner, "store", store_then_stop)
    with pytest.raises(KeyboardInterrupt):
        grade(submissions, out)
    assert len(content(out / "gradebook.sqlite")["attempts"]) == 5
    monkeypatch.setattr(runner, "store", stored)
    again = grade(submissions, out)
    assert again.graded_now == 12 - 5
    assert content(out / "gradebook.sqlite") == content(whole / "gradebook.sqlite")
    for report in whole.rglob("results.json"):
        assert (out / report.relative_to(whole)).read_text() == report.read_text()


@pytest.mark.slow
def test_a_run_killed_at_any_moment_is_finished_by_the_next(submissions, tmp_path):
    whole = tmp_path / "whole"
    grade(submissions, whole)
    out = tmp_path / "killed"
    command = [sys.executable, "-m", "cvgrader", "grade", str(submissions), "--out", str(out), "--quiet"]
    environment = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    process = subprocess.Popen(command, env=environment, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(2000):  # until a few submissions are stored; bounded by a count of looks
            if process.poll() is not None:
                break
            try:
                if sqlite3.connect(out / "gradebook.sqlite").execute("SELECT count(*) FROM attempts").fetchone()[0] >= 3:
                    break
            except sqlite3.Error:
                pass
            time.sleep(0.01)
    finally:
        if process.poll() is None:
            process.send_signal(signal.SIGKILL)
        process.wait()
    grade(submissions, out)
    assert content(out / "gradebook.sqlite") == content(whole / "gradebook.sqlite")
    assert sorted(path.relative_to(out) for path in out.rglob("results.json")) == \
        sorted(path.relative_to(whole) for path in whole.rglob("results.json"))


def test_one_unusable_submission_is_listed_and_the_rest_graded(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "good.yaml").write_bytes(KEY.read_bytes().replace(b"student: answer-key", b"student: good"))
    (folder / "broken.yaml").write_text("answers: [1, 2\n")
    (folder / "strange.yaml").write_text("answers: {}\nnickname: bob\n")
    (folder / "undated.yaml").write_text("answers: {}\nsubmitted: last tuesday\n")
    summary = grade(folder, tmp_path / "out")
    reasons = {student: reason for student, _, reason in summary.failed}
    assert set(reasons) == {"broken", "strange", "undated"}
    assert "not valid YAML" in reasons["broken"] and "unknown top-level key 'nickname'" in reasons["strange"]
    assert "undated.yaml:2: 'submitted' must be a date and time with its time zone" in reasons["undated"]
    assert summary.graded == 1
    rows = {row["student"]: row for row in csv.DictReader((tmp_path / "out" / "grades.csv").open())}
    assert rows["good"]["grading_status"] == "graded" and rows["broken"]["grading_status"] == "unreadable file"


def test_a_resubmission_is_a_new_attempt_and_the_policy_chooses_which_counts(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    answers = folder / "ann.yaml"
    right = KEY.read_text().replace("student: answer-key", "student: ann\nsubmitted: 2026-03-01T10:00:00+00:00")
    answers.write_text(right)
    out = tmp_path / "out"
    grade(folder, out)
    answers.write_text(right.replace("1a: [30, 20]", "1a: [3, 2]").replace("2026-03-01T10", "2026-03-02T10"))
    grade(folder, out)
    with Gradebook.open(out / "gradebook.sqlite") as book:
        attempts = book.attempts("ann")
        assert [attempt.score for attempt in attempts] == [60, 58]
        assert book.counted("best")["ann"].score == 60
        assert book.counted("last")["ann"].score == 58
        assert book.counted("first")["ann"].score == 60
    assert json.loads((out / "ann" / "results.json").read_text())["score"] == 60  # best, the default
    grade(folder, tmp_path / "last", policy="last")  # a fresh gradebook sees only the current file
    assert json.loads((tmp_path / "last" / "ann" / "results.json").read_text())["score"] == 58


def test_late_work_loses_the_course_penalty_per_day_begun(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    for student, when in (("early", "2026-03-01T12:00:00+01:00"), ("late", "2026-03-03T01:00:00+01:00")):
        (folder / f"{student}.yaml").write_text(KEY.read_text().replace(
            "student: answer-key", f"student: {student}\nsubmitted: {when}"))
    config = tmp_path / "cvgrade.toml"
    config.write_text("[deadline]\ndue = 2026-03-01T23:59:00+01:00\npenalty_per_day = 0.1\n")
    grade(folder, tmp_path / "out", config=config, times_from="field")
    rows = {row["student"]: row for row in csv.DictReader((tmp_path / "out" / "grades.csv").open())}
    assert float(rows["early"]["total"]) == 60 and rows["early"]["late_days"] == "0"
    assert float(rows["late"]["total"]) == pytest.approx(48) and rows["late"]["late_days"] == "2"
    warnings = json.loads((tmp_path / "out" / "late" / "results.json").read_text())["warnings"]
    assert any("2 days after the deadline" in warning and "48 / 60" in warning for warning in warnings)


@pytest.mark.parametrize("section, message", [
    ("due = 2026-03-01T23:59:00\n", "give a date and time with its time zone"),
    ("due = 2026-03-01T23:59:00Z\npenalty_per_day = 2\n", "expected a fraction from 0 to 1"),
])
def test_a_deadline_without_a_time_zone_or_with_a_strange_penalty_is_refused(tmp_path, section, message):
    config = tmp_path / "cvgrade.toml"
    config.write_text("[deadline]\n" + section)
    with pytest.raises(api.CourseConfigError, match=message):
        grade(tmp_path, tmp_path / "out", config=config)


def test_a_folder_without_submissions_is_unusable_input(tmp_path):
    (tmp_path / "empty").mkdir()
    result = CliRunner().invoke(main, ["grade", str(tmp_path / "empty"), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2 and "no submissions in" in result.output


def test_the_time_of_the_last_commit_is_when_a_repository_was_handed_in(tmp_path):
    if subprocess.run(["git", "--version"], capture_output=True).returncode != 0:
        pytest.skip("git is not installed")
    repository = tmp_path / "repos" / "kim"
    repository.mkdir(parents=True)
    (repository / "answers.yaml").write_text(KEY.read_text().replace("student: answer-key", "student: kim"))
    environment = {**os.environ, "GIT_AUTHOR_DATE": "2026-03-05T09:00:00+00:00",
                   "GIT_COMMITTER_DATE": "2026-03-05T09:00:00+00:00", "GIT_AUTHOR_NAME": "k",
                   "GIT_AUTHOR_EMAIL": "k@example.org", "GIT_COMMITTER_NAME": "k", "GIT_COMMITTER_EMAIL": "k@example.org",
                   "HOME": str(tmp_path)}
    for command in (["init", "-q"], ["add", "answers.yaml"], ["commit", "-qm", "answers"]):
        subprocess.run(["git", "-C", str(repository), *command], check=True, env=environment, capture_output=True)
    grade(tmp_path / "repos", tmp_path / "out", times_from="commit")
    with Gradebook.open(tmp_path / "out" / "gradebook.sqlite") as book:
        attempt = book.attempts("kim")[0]
    assert (attempt.submitted.isoformat(), attempt.submitted_from) == ("2026-03-05T09:00:00+00:00", "commit")


def test_a_second_run_on_a_gradebook_in_use_refuses_with_a_clear_message(submissions, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    with Gradebook.open(out / "gradebook.sqlite"):
        with pytest.raises(GradebookBusy, match="in use by another cvgrade run .*pid"):
            grade(submissions, out)
        result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(out), "--quiet"])
        assert result.exit_code == 4 and "wait for it to finish" in result.output
    assert grade(submissions, out).graded_now == 12  # and once it is free, the run goes ahead


def test_the_cli_prints_a_closing_summary(submissions, tmp_path):
    result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(tmp_path / "out"), "--quiet"])
    assert result.exit_code == 0, result.output
    assert "Graded 12 students" in result.output or "Graded 11 students" in result.output
    assert "Hardest items:" in result.output and "Mean score after late penalties (what the LMS exports hold):" in result.output
    assert f"Reports: {tmp_path / 'out'}/<student>/report.html" in result.output


def test_an_item_cvgrader_fails_on_is_listed_for_review_and_exits_3(submissions, tmp_path, monkeypatch):
    from cvgrader.grading import submission as grading

    real = grading.grade_exercise

    def failing(exercise, raw, solution, answer_types=None, **keywords):
        if exercise.id == "2k":
            raise RuntimeError("a solver bug")
        return real(exercise, raw, solution, **keywords) if answer_types is None else \
            real(exercise, raw, solution, answer_types, **keywords)

    monkeypatch.setattr(grading, "grade_exercise", failing)
    monkeypatch.setattr(runner, "_GRADER", None)  # this process's grader remembers the class's items
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(out), "--quiet"])
    assert result.exit_code == 3 and "cvgrader failed to grade" in result.output
    api.review_export(db=out / "gradebook.sqlite", out=tmp_path / "review.csv")
    rows = list(csv.DictReader((tmp_path / "review.csv").open()))
    assert rows and {row["exercise"] for row in rows} == {"2k"}
    assert {row["reason"] for row in rows} == {"cvgrader failed on it"}


@pytest.mark.parametrize("shard", ["0/2", "3/2", "one/two"])
def test_a_shard_is_i_of_n_counting_from_one(submissions, tmp_path, shard):
    result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(tmp_path / "o"), "--shard", shard])
    assert result.exit_code == 2 and "e.g. 2/4" in result.output


@pytest.mark.slow
@pytest.mark.parametrize("with_variants", [False, True])
def test_each_students_results_are_what_submit_gives_them(submissions, variant_course, tmp_path, with_variants):
    config, folder = variant_course if with_variants else (None, submissions)
    out = tmp_path / "out"
    grade(folder, out, config=config)
    compared = 0
    for path in sorted(folder.glob("*.yaml")):
        try:
            alone = api.submit(answers=path, config=config, outputs={"json": tmp_path / "alone.json"})
        except api.AnswersFileError:
            continue
        from_batch = json.loads((out / alone.student / "results.json").read_text())
        assert from_batch == json.loads((tmp_path / "alone.json").read_text()), path.name
        compared += 1
    assert compared >= 5


@pytest.mark.slow
def test_progress_is_told_how_many_of_how_many_are_done(submissions, tmp_path):
    seen = []
    api.grade(submissions=[submissions], out=tmp_path / "out", workers=2, progress=lambda done, total: seen.append((done, total)))
    assert seen[0] == (0, 12) and seen[-1] == (12, 12)
    assert [done for done, _ in seen] == sorted(done for done, _ in seen)


def test_a_class_that_got_everything_right_has_no_hardest_item(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    key = (ROOT / "solutions" / "assignment-1.yaml").read_text()
    for student in ("ann", "ben"):
        (folder / f"{student}.yaml").write_text(key.replace("student: answer-key", f"student: {student}"))
    summary = api.grade(submissions=[folder], out=tmp_path / "out")
    assert summary.hardest == ()  # and the free text nobody has graded yet is waiting, not lost
