"""Submission times come only from a source the instructor names (issue 18, item 10): a times file, the files'
clocks, the repositories' commits, the students' own submitted: lines or the run's clock; without one, no penalty."""

from __future__ import annotations

import csv
import os
from datetime import datetime, timezone
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch import Gradebook
from cvgrader.batch.times import TimesError, parse_moment, read_times
from cvgrader.cli import main

KEY = paths.bundled("solutions") / "assignment-1.yaml"
DEADLINE = "[deadline]\ndue = 2026-03-01T23:59:00+01:00\npenalty_per_day = 0.1\n"


def _class(tmp_path: Path, students: dict[str, str | None]) -> tuple[Path, Path]:
    """Answers files (the key) for `students`, each with its submitted: line (None: none), and a course with a deadline."""
    folder = tmp_path / "in"
    folder.mkdir()
    for student, when in students.items():
        line = f"student: {student}" + (f"\nsubmitted: {when}" if when else "")
        (folder / f"{student}.yaml").write_text(KEY.read_text().replace("student: answer-key", line))
    config = tmp_path / "cvgrade.toml"
    config.write_text(DEADLINE)
    return folder, config


def _totals(out: Path) -> dict[str, tuple[str, str]]:
    return {row["student"]: (row["total"], row["late_days"]) for row in csv.DictReader((out / "grades.csv").open())}


def test_files_without_submitted_lines_and_no_source_lose_nothing_and_the_summary_says_why(tmp_path):
    # The case: a deadline, files with no submitted: line, written months after it (unzipped, copied).
    # Before: every student was that many days late by the files' clocks, and the only sign was the mean.
    folder, config = _class(tmp_path, {"ann": None, "bob": None, "cy": None})
    written = datetime(2026, 12, 18, 9, 0, tzinfo=timezone.utc).timestamp()  # 292 days after the deadline
    for file in folder.iterdir():
        os.utime(file, (written, written))
    result = CliRunner().invoke(main, ["grade", str(folder), "--out", str(tmp_path / "out"), "--config", str(config),
                                       "--quiet"])
    assert result.exit_code == 0, result.output
    assert _totals(tmp_path / "out") == {name: ("60", "0") for name in ("ann", "bob", "cy")}
    assert "no late penalty was applied" in result.output and "no source of submission times was named" in result.output
    assert "--times FILE" in result.output


def test_a_students_own_late_submitted_line_is_not_believed_by_default(tmp_path):
    folder, config = _class(tmp_path, {"ann": "2026-03-04T10:00:00+01:00", "bob": "2026-02-01T10:00:00+01:00"})
    api.grade(submissions=[folder], out=tmp_path / "out", config=config)
    assert _totals(tmp_path / "out") == {"ann": ("60", "0"), "bob": ("60", "0")}
    with Gradebook.open(tmp_path / "out" / "gradebook.sqlite") as book:
        assert {attempt.submitted_from for attempt in book.attempts()} == {"none"}
    # Named, it counts: ann is 3 days late.
    summary = api.grade(submissions=[folder], out=tmp_path / "field", config=config, times_from="field")
    assert _totals(tmp_path / "field") == {"ann": ("42", "3"), "bob": ("60", "0")}
    assert summary.lateness.late == (("ann", 3, pytest.approx(0.3)),)
    assert summary.lateness.sources == ("the students' own submitted: lines",)


def test_a_times_file_as_an_lms_lists_them_decides_who_is_late_and_the_summary_names_it(tmp_path):
    # The students' own lines say on time; the LMS's download says otherwise, in three spellings of a zoned time.
    folder, config = _class(tmp_path, {name: "2026-03-01T10:00:00+01:00" for name in ("ann", "bob", "cy", "dee")})
    times = tmp_path / "times.csv"
    times.write_text("Student,Submitted,Section\n"
                     "ann,2026-03-02 10:15:00 +0100,A\n"           # 1 day late
                     "bob,2026-03-03T08:00:00Z,A\n"                # 2 days late (09:00 at +01:00)
                     "cy,\"Sun, 01 Mar 2026 20:00:00 +0000\",B\n")  # on time; dee has no row
    result = CliRunner().invoke(main, ["grade", str(folder), "--out", str(tmp_path / "out"), "--config", str(config),
                                       "--times", str(times), "--quiet"])
    assert result.exit_code == 0, result.output
    assert _totals(tmp_path / "out") == {"ann": ("54", "1"), "bob": ("48", "2"), "cy": ("60", "0"), "dee": ("60", "0")}
    assert "Late work: 2 students handed in after the deadline" in result.output
    assert "by " in result.output and "times.csv" in result.output
    assert "bob (2 days, −20%), ann (1 day, −10%)" in result.output
    assert "1 student has no submission time from the source named, so no penalty: dee" in result.output


@pytest.mark.parametrize("text, problem", [
    ("student,submitted\nann,2026-03-02 10:15\n", "is not a time with its time zone"),
    ("student,submitted\nann,yesterday\n", "is not a time with its time zone"),
    ("student,when\nann,2026-03-02T10:15:00Z\n", "needs the columns student and submitted"),
    ("student,submitted\nann,2026-03-02T10:15:00Z\nann,2026-03-03T10:15:00Z\n", "listed twice, with different times"),
])
def test_a_times_file_without_time_zones_or_columns_is_refused_with_its_line(tmp_path, text, problem):
    times = tmp_path / "times.csv"
    times.write_text(text)
    with pytest.raises(TimesError, match=problem):
        read_times(times)
    folder, config = _class(tmp_path, {"ann": None})
    result = CliRunner().invoke(main, ["grade", str(folder), "--out", str(tmp_path / "out"), "--config", str(config),
                                       "--times", str(times), "--quiet"])
    assert result.exit_code == 2 and problem in result.output and "times.csv:" in result.output


@pytest.mark.parametrize("text, offset_hours", [
    ("2026-03-01T23:59:00+01:00", 1), ("2026-03-01 23:59:00 +0530", 5.5), ("2026-03-01T23:59:00Z", 0),
    ("Sun, 01 Mar 2026 23:59:00 -0500", -5),
])
def test_lms_time_spellings_keep_their_time_zone(text, offset_hours):
    assert parse_moment(text).utcoffset().total_seconds() == offset_hours * 3600


def test_a_source_named_later_changes_the_grades_already_in_the_gradebook_and_is_remembered(tmp_path):
    folder, config = _class(tmp_path, {"ann": None, "bob": None})
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, config=config)
    assert _totals(out) == {"ann": ("60", "0"), "bob": ("60", "0")}
    times = tmp_path / "times.csv"
    times.write_text("student,submitted\nann,2026-03-02T10:00:00+01:00\nbob,2026-03-01T10:00:00+01:00\n")
    api.grade(submissions=[folder], out=out, config=config, times=times)  # nothing new to grade: only the times
    assert _totals(out) == {"ann": ("54", "1"), "bob": ("60", "0")}
    assert "1 day after the deadline" in (out / "ann" / "report.html").read_text()
    again = api.grade(submissions=[folder], out=out, config=config)  # the times file is remembered
    assert _totals(out) == {"ann": ("54", "1"), "bob": ("60", "0")}
    assert any("times.csv" in note for note in again.notes)
    api.grade(submissions=[folder], out=out, config=config, times_from="none")  # and dropped
    assert _totals(out) == {"ann": ("60", "0"), "bob": ("60", "0")}
    assert "after the deadline" not in (out / "ann" / "report.html").read_text()


def test_the_runs_own_clock_is_a_source_a_ci_run_can_name(tmp_path):
    folder, config = _class(tmp_path, {"ann": None})
    summary = api.grade(submissions=[folder], out=tmp_path / "out", config=config, times_from="clock")
    # The deadline of 2026-03-01 has passed by this run's clock, so the penalty applies (capped at 100 %).
    with Gradebook.open(tmp_path / "out" / "gradebook.sqlite") as book:
        attempt = book.attempts("ann")[0]
    assert attempt.submitted_from == "clock" and attempt.late_days > 0 and attempt.score < 60
    assert summary.lateness.sources == ("this grading run's clock",)


def test_a_file_source_named_later_retimes_earlier_attempts_but_the_clock_does_not(tmp_path):
    folder, config = _class(tmp_path, {"ann": "2026-03-03T10:00:00+01:00", "bob": None})
    out = tmp_path / "out"
    api.grade(submissions=[folder], out=out, config=config)
    assert _totals(out) == {"ann": ("60", "0"), "bob": ("60", "0")}
    api.grade(submissions=[folder], out=out, config=config, times_from="field")  # ann's line, now believed
    assert _totals(out) == {"ann": ("48", "2"), "bob": ("60", "0")}  # bob's file says nothing: no penalty
    api.grade(submissions=[folder], out=out, config=config, times_from="clock")
    assert _totals(out) == {"ann": ("48", "2"), "bob": ("60", "0")}  # no earlier attempt arrived just now
