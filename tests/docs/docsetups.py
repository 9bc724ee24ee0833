"""The named set-ups a documentation page's scenario starts from: each builds a folder as a reader has it."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import yaml

from cvgrader import api

ROOT = Path(__file__).resolve().parents[2]
WEEK_1 = ROOT / "examples" / "course-repo" / "exercises" / "week-1"

# A question answered in words, graded by a person: what a TA's review export lists.
FREE_TEXT = """\
id: w1f
title: Why the pinhole image is upside down
topic: geometric image formation
points: 2
kind: conceptual
prompt: Explain in one or two sentences why a pinhole camera's image is upside down.
answer:
  type: text
  model: The rays from the scene cross at the pinhole, so the top of the scene lands at the bottom.
"""

ROSTER = """\
student,name,canvas_id,sis_user_id,sis_login_id,section,username,email,excused
ann,Ann Archer,1001,S1001,ann.a,Lab A,ann,ann@example.edu,
ben,Ben Bell,1002,S1002,ben.b,Lab A,ben,ben@example.edu,
lee,Lee Lane,1010,S1010,lee.l,Lab B,lee,lee@example.edu,
kim,Kim Kay,1011,S1011,kim.k,Lab B,kim,kim@example.edu,
"""

# Ann is right everywhere; Ben projects with the wrong sign and misses a question; Lee leaves two
# out. Kim, on the roster, hands nothing in.
ANSWERS = {
    "ann": {"w1a": [4, -2], "w1b": [4, 1], "w1c": "w_zero", "w1d": "rotation", "w1e": "inverted",
            "w1f": "The rays cross at the pinhole, so top and bottom swap."},
    "ben": {"w1a": [-4, 2], "w1b": [4, 1], "w1c": "w_zero", "w1d": "translation", "w1e": "inverted",
            "w1f": "Because the lens flips it."},
    "lee": {"w1a": [4, -2], "w1b": [4, 1], "w1c": "w_zero",
            "w1f": "Light travels in straight lines through the hole and crosses there."},
}


def empty_folder(folder: Path) -> None:
    """Nothing: a reader who has only installed cvgrader."""


def checkout(folder: Path) -> None:
    """The repository's bundled keys and examples, as a clone has them (the bank itself is bundled)."""
    for name in ("solutions", "examples"):
        shutil.copytree(ROOT / name, folder / name)


def student_repository(folder: Path) -> None:
    """A student's repository made from examples/student-repo: its answers template and workflows."""
    shutil.copytree(ROOT / "examples" / "student-repo", folder, dirs_exist_ok=True)


def exercise_repository(folder: Path) -> None:
    """A course's exercise repository made from examples/course-repo: a small set and its key."""
    shutil.copytree(ROOT / "examples" / "course-repo", folder, dirs_exist_ok=True)


def class_of_3(folder: Path) -> None:
    """Week 1's exercises and a free-text question, three students' answers files and a roster of four."""
    exercises = folder / "exercises" / "week-1"
    shutil.copytree(WEEK_1, exercises)
    (exercises / "w1f.yaml").write_text(FREE_TEXT, encoding="utf-8")
    submissions = folder / "submissions"
    submissions.mkdir()
    for student, answers in ANSWERS.items():
        (submissions / f"{student}.yaml").write_text(yaml.safe_dump({"answers": answers}), encoding="utf-8")
    (folder / "roster.csv").write_text(ROSTER, encoding="utf-8")


def graded_class_of_3(folder: Path) -> None:
    """The class of 3 graded into graded/, as `cvgrade grade submissions/ --out graded/ ...` leaves it."""
    class_of_3(folder)
    api.grade(submissions=[folder / "submissions"], out=folder / "graded", exercises=folder / "exercises" / "week-1",
              roster=folder / "roster.csv")


def course_with_variants(folder: Path) -> None:
    """A course config that gives every student their own numbers, and its roster of four."""
    (folder / "roster.csv").write_text(ROSTER, encoding="utf-8")
    (folder / "cvgrade.toml").write_text('[variants]\nenabled = true\nsecret = "docs-course-secret-0123456789"\n'
                                        '[class]\nroster_file = "roster.csv"\n', encoding="utf-8")
    (folder / "answers.yaml").write_text("student: ann\nanswers:\n  1a: [-30, -20]\n", encoding="utf-8")


SETUPS: dict[str, Callable[[Path], None]] = {
    "an empty folder": empty_folder,
    "a checkout": checkout,
    "a student repository": student_repository,
    "an exercise repository": exercise_repository,
    "a class of 3 students": class_of_3,
    "a graded class of 3 students": graded_class_of_3,
    "a course with variants and a roster": course_with_variants,
}
