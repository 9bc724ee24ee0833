"""The Lecture 12 exercise set: it validates, its key scores full marks, and the
wrong-answers fixture earns each diagnosis it was written to earn."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from cvgrader import api
from cvgrader.spec import load_exercise

from expected import differences, expected_for

ROOT = Path(__file__).resolve().parents[1]
SET = ROOT / "exercises" / "lecture-12"
KEY = ROOT / "solutions" / "lecture-12.yaml"
WRONG = ROOT / "tests" / "fixtures" / "lecture-12-wrong.yaml"

LECTURE_KINDS = {"translation_3d", "scaling_3d", "rotation_3d", "orthonormality", "euler_angles",
                 "perspective_projection", "camera_chain", "dlt_equations", "dlt_point_count", "dlt_calibration",
                 "calibrate_and_decompose", "camera_centre_from_pose", "camera_location", "decompose_camera",
                 "compose_camera"}


@pytest.mark.slow
def test_the_set_validates_and_covers_every_kind():
    result = api.validate(exercises=SET)
    assert not result.problems, "\n".join(map(str, result.problems))
    kinds = {yaml.safe_load(path.read_text(encoding="utf-8"))["kind"] for path in SET.glob("*.yaml")}
    assert len(list(SET.glob("*.yaml"))) >= 15
    assert kinds == LECTURE_KINDS


@pytest.mark.slow
def test_the_key_scores_full_marks():
    graded = api.submit(answers=KEY, exercises=SET)
    wrong = [(item.exercise.id, item.feedback) for item in graded.items if item.score != item.max_score]
    assert not wrong
    assert graded.score == graded.max_score


def test_the_key_explains_every_exercise():
    data = yaml.safe_load(KEY.read_text(encoding="utf-8"))
    ids = {path.stem for path in SET.glob("*.yaml")}
    assert set(data["answers"]) == ids
    assert set(data["explanations"]) == ids
    assert all(len(text.strip()) > 80 for text in data["explanations"].values())


@pytest.mark.slow
def test_a_wrong_answers_file_earns_each_diagnosis_it_should():
    expected = expected_for(WRONG)
    assert set(expected) == {path.stem for path in SET.glob("*.yaml")}
    assert all(entry["diagnosis"] is not None for entry in expected.values())
    graded = api.submit(answers=WRONG, exercises=SET)
    assert differences(graded, expected) == []
    assert graded.score < graded.max_score / 2
