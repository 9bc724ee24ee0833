"""A class of real graded submissions of Assignment 1 and its roster, to open the class report with."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from cvgrader.api import load_assignment
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord
from cvgrader.grading.copies import note_other_variants
from cvgrader.core.formatting import plain
from cvgrader.grading.submission import error_item, grade_submission
from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.io.roster import parse_roster
from cvgrader.engine.variants import for_student

REPO = Path(__file__).resolve().parents[2]
KEY = yaml.safe_load((REPO / "solutions" / "assignment-1.yaml").read_text(encoding="utf-8"))["answers"]
SECRET = "class-report-test-secret"
HOSTILE_ID = "<img src=x onerror=alert(1)>"
HOSTILE_ANSWER = "<script>alert('answer')</script>"
FORMULA_ID = "=1+2"
FREE_TEXT = "The eye has three kinds of cone, so three primaries match most colours."

# The roster: Canvas and SIS ids, Moodle and Blackboard logins, sections; lee is excused and handed
# nothing in, max handed nothing in, jon (graded) is not on it, and ben's SIS login starts like a formula.
ROSTER_CSV = """\ufeffStudent,Name,First_Name,Last_Name,Canvas_ID,SIS_User_ID,SIS_Login_ID,Section,Username,IDNumber,Email,Excused
ann,Ann Archer,Ann,Archer,1001,S1001,ann.a,Lab A,ann,ID-1,ann@example.edu,
ben,"Ben, Jr.",Ben,Baker,1002,,@ben,Lab A,ben,ID-2,ben@example.edu,no
cat,Zoë Cat,Zoë,Cat,,S1003,,Lab B,cat,ID-3,cat@example.edu,
dan,=HYPERLINK("http://x"),Dan,Dunn,1004,S1004,dan.d,Lab B,dan,ID-4,dan@example.edu,
eve,Eve Evans,Eve,Evans,1005,S1005,eve.e,Lab B,,ID-5,eve@example.edu,
fay,Fay Fox,Fay,Fox,1006,S1006,fay.f,Lab A,fay,ID-6,fay@example.edu,
gus,Gus Gray,Gus,Gray,1007,S1007,gus.g,Lab A,gus,ID-7,gus@example.edu,
hal,Hal Hill,Hal,Hill,1008,S1008,hal.h,Lab A,hal,ID-8,hal@example.edu,
ivy,Ivy Ives,Ivy,Ives,1009,S1009,ivy.i,Lab B,ivy,ID-9,ivy@example.edu,
lee,Lee Lane,Lee,Lane,1010,S1010,lee.l,Lab B,lee,ID-10,lee@example.edu,yes
max,Max Moss,Max,Moss,1011,S1011,max.m,Lab B,max,ID-11,max@example.edu,
<img src=x onerror=alert(1)>,Hostile,,,1012,S1012,hostile,Lab A,hostile,ID-12,h@example.edu,
=1+2,Formula,,,1013,S1013,formula,Lab A,formula,ID-13,f@example.edu,
"""


def _with(**changes: Any) -> dict[str, Any]:
    return {**KEY, **changes}


# Each student's answers: the key with some typical mistakes, and a few unusual wrong answers that
# two students share (dan and eve: 1i and 2k; and a shape, 1h, which coincides by design).
ANSWERS: dict[str, dict[str, Any]] = {
    "ann": _with(),
    "ben": _with(**{"1a": [-30, -20], "2a": [-1, -2]}),
    "cat": _with(**yaml.safe_load((REPO / "tests" / "fixtures" / "wrong-answers.yaml").read_text())["answers"]),
    "dan": _with(**{"1i": [7, 7], "2k": [1.5, 2.5], "2e": "R T", "1h": {**KEY["1h"], "M": "5x5"}}),
    "eve": _with(**{"1i": [7, 7], "2k": [1.5, 2.5], "1a": [-30, -20], "1h": {**KEY["1h"], "M": "5x5"}}),
    "fay": _with(**{"1e": None, "2c": "cos(45", "3b": "R (P - T)"}),
    "gus": _with(**{"1a": [-30, -20], "2a": [-1, -2], "2e": "R T", "1i": [18, 46, 10], "2k": [1.2, 2.9]}),
    HOSTILE_ID: _with(**{"4b": HOSTILE_ANSWER, "2j": [3, 1]}),
    FORMULA_ID: _with(**{"2j": [3, 1], "1a": [31, 21]}),
}


@pytest.fixture(scope="session")
def bank() -> list[Exercise]:
    """Assignment 1, with 4d asking for free text (Assignment 1 has none) so that items wait for a person."""
    exercises = load_assignment()
    return [dataclasses.replace(exercise, answer=AnswerSettings(type="text", model=FREE_TEXT, key=FREE_TEXT))
            if exercise.id == "4d" else exercise for exercise in exercises]


def _graded(bank: list[Exercise], student: str, answers: dict[str, Any]) -> SubmissionRecord:
    answers = {**answers, "4d": FREE_TEXT} if "4d" in answers else answers
    answers = {key: value for key, value in answers.items() if value is not None}
    graded = grade_submission(bank, answers, student=student, assignment="assignment-1")
    return SubmissionRecord(student, GradingStatus.GRADED, graded, f"submissions/{student}.yaml")


@pytest.fixture(scope="session")
def klass(bank: list[Exercise]) -> ClassResults:
    records = {student: _graded(bank, student, answers) for student, answers in ANSWERS.items()}
    # gus's 2a failed inside cvgrader; fay handed in late.
    gus = records["gus"].graded
    assert gus is not None
    broken = tuple(error_item(item.exercise, KEY["2a"], RuntimeError("solver <b>crashed</b>"))
                   if item.exercise.id == "2a" else item for item in gus.items)
    records["gus"] = dataclasses.replace(records["gus"], graded=dataclasses.replace(gus, items=broken))
    records["fay"] = dataclasses.replace(records["fay"], late_days=2, penalty=0.1)
    # jon has his own numbers and answered 2a with kim's: right for kim, wrong for him.
    printed = {exercise.id: exercise for exercise in bank}
    kims = for_student(printed["2a"], "kim", SECRET).solution.expected
    jons_answers = {"2a": plain(kims)}
    mine = [for_student(exercise, "jon", SECRET) for exercise in bank]
    jon = grade_submission([v.exercise for v in mine], jons_answers, student="jon", assignment="assignment-1",
                           solutions={v.exercise.id: v.solution for v in mine})
    jon = note_other_variants(jon, jons_answers, bank, roster=["jon", "kim"], secret=SECRET)
    records["jon"] = SubmissionRecord("jon", GradingStatus.GRADED, jon, "submissions/jon.yaml",
                                      id_warning="the file says student: jonny, its folder jon")
    records["hal"] = SubmissionRecord("hal", GradingStatus.UNREADABLE, None, "submissions/hal.yaml",
                                      reason="line 3: <b>expected a mapping</b>")
    records["ivy"] = SubmissionRecord("ivy", GradingStatus.ERROR, None, "submissions/ivy",
                                      reason="ValueError: <script>bad</script>")
    roster = parse_roster(ROSTER_CSV, where="roster.csv")
    return ClassResults("assignment-1", "Assignment 1", tuple(bank), tuple(records[s] for s in sorted(records)),
                        settings={"canvas_assignment_id": "4321", "blackboard_column_id": 664617}, roster=roster)


@pytest.fixture()
def write(tmp_path: Path) -> Callable[..., tuple[str, tuple[str, ...]]]:
    """Write a class output into tmp_path; returns the file's text (as bytes decoded strictly) and the notes."""
    from cvgrader.outputs.classwriters import CLASS_WRITERS

    def run(name: str, results: ClassResults) -> tuple[str, tuple[str, ...]]:
        writer = CLASS_WRITERS[name]
        notes = writer.write_to(results, tmp_path)
        data = (tmp_path / writer.filename).read_bytes()
        assert not data.startswith(b"\xef\xbb\xbf"), "no byte-order mark"
        return data.decode("utf-8"), notes

    return run


# The browser is tests/conftest.py's session `chromium`: Playwright's sync API runs one at a time.


@pytest.fixture(scope="session")
def roster_text() -> str:
    return ROSTER_CSV


@pytest.fixture(scope="session")
def payloads() -> dict[str, str]:
    """The hostile student texts the class holds: an id with markup, an id that is a formula, an answer with a script."""
    return {"id": HOSTILE_ID, "formula": FORMULA_ID, "answer": HOSTILE_ANSWER}
