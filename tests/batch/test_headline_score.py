"""One headline score (issue 18, item 14): a late student's report, results and terminal lead with what the LMS gets, the
penalty beside it; every mean of the summary and the class report says whether it is before or after penalties."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from browser import look_at
from cvgrader.io import paths
from cvgrader.cli import main

KEY = paths.bundled("solutions") / "assignment-1.yaml"


@pytest.fixture(scope="module")
def late_class(tmp_path_factory) -> tuple[Path, str]:
    """ann on time; bob 2 days late with 2 points lost (0.2 off); cy 1 day late, all right (0.1 off)."""
    root = tmp_path_factory.mktemp("late")
    folder = root / "in"
    folder.mkdir()
    for student, when, answers in (("ann", "2026-03-01T12:00:00+01:00", {}),
                                   ("bob", "2026-03-03T01:00:00+01:00", {"1a: [30, 20]": "1a: [3, 2]"}),
                                   ("cy", "2026-03-02T08:00:00+01:00", {})):
        text = KEY.read_text().replace("student: answer-key", f"student: {student}\nsubmitted: {when}")
        for right, wrong in answers.items():
            text = text.replace(right, wrong)
        (folder / f"{student}.yaml").write_text(text)
    config = root / "cvgrade.toml"
    config.write_text("[deadline]\ndue = 2026-03-01T23:59:00+01:00\npenalty_per_day = 0.1\n")
    out = root / "out"
    result = CliRunner().invoke(main, ["grade", str(folder), "--out", str(out), "--config", str(config),
                                       "--times-from", "field", "--quiet"])
    assert result.exit_code == 0, result.output
    return out, result.output


def test_a_late_reports_headline_is_what_the_lms_gets_with_the_penalty_beside_it(late_class, chromium, tmp_path):
    out, _ = late_class
    lms = {row["student"]: row["total"] for row in csv.DictReader((out / "grades.csv").open())}
    assert lms == {"ann": "60", "bob": "46.4", "cy": "54"}
    # Before: "Total: 58 / 60" on bob's page, while 46.4 went to the LMS.
    seen = look_at(chromium, out / "bob" / "report.html", tmp_path / "bob.png")
    assert "Total: 46.4 / 60 points (77%)" in seen["text"]
    assert "After the late penalty: 20% off for 2 days late; your answers earned 58 points before it." in seen["text"]
    cy = look_at(chromium, out / "cy" / "report.html", tmp_path / "cy.png")
    assert "Total: 54 / 60 points (90%)" in cy["text"] and "10% off for 1 day late" in cy["text"]
    ann = look_at(chromium, out / "ann" / "report.html", tmp_path / "ann.png")
    assert "Total: 60 / 60 points (100%)" in ann["text"] and "late penalty" not in ann["text"]


def test_results_json_leads_with_the_score_that_counts(late_class):
    out, _ = late_class
    bob = json.loads((out / "bob" / "results.json").read_text())
    assert (bob["score"], bob["score_before_penalty"], bob["late_days"], bob["late_penalty"]) == \
        (46.4, 58, 2, pytest.approx(0.2))
    ann = json.loads((out / "ann" / "results.json").read_text())
    assert ann["score"] == 60 and "score_before_penalty" not in ann


def test_every_mean_says_whether_it_is_before_or_after_penalties(late_class, chromium, tmp_path):
    out, output = late_class
    # (60 + 46.4 + 54) / 3 = 53.47 after; (60 + 58 + 60) / 3 = 59.33 before.
    assert "Mean score after late penalties (what the LMS exports hold): 53.47 / 60 (59.33 before them)." in output
    seen = look_at(chromium, out / "class-report.html", tmp_path / "class.png")
    text = seen["text"]
    assert "53.47\nmean score after late penalties" in text or "53.47 mean score after late penalties" in text
    assert "59.33\nmean score before late penalties" in text or "59.33 mean score before late penalties" in text
    assert "mean before late penalties" in text and "mean (before late penalties)" in text


def test_the_terminal_total_of_a_late_submission_says_its_penalty():
    from cvgrader.api import load_assignment
    from cvgrader.grading.submission import grade_submission
    from cvgrader.batch.grader import with_lateness
    from cvgrader.outputs.writers.terminal import total_line
    import yaml

    answers = yaml.safe_load(KEY.read_text())["answers"]
    graded = grade_submission(load_assignment(), answers, student="bob", assignment="assignment-1")
    assert total_line(graded) == "Total: 60 / 60"
    assert total_line(with_lateness(graded, 3, 0.3)) == \
        "Total: 42 / 60 (after the late penalty of 30% for 3 days late; 60 before it)"
