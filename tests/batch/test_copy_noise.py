"""Copy checks flag what could be copying, not what a recognised mistake or the student's own numbers explain.

A one-exercise class whose numbers are drawn from two values, so that the spec's own mistake for one
student is the right answer for another's numbers: five students make that mistake (not a sign of
copying), two share a wrong number nobody else has (flagged), and one hands in a classmate's right
answer that is wrong for his own numbers (flagged).
"""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.batch import Gradebook
from cvgrader.batch.classexport import class_results
from cvgrader.outputs.classwriters.analysis import analyse
from cvgrader.cli import main

from batchkit import copy_marks

SECRET = "copy-noise-tests-secret-0123"
SPEC = """\
id: cn-01
title: One more
topic: arithmetic
points: 1
kind: formula
prompt: |
  What is ${{a}} + 1$?
declare:
  a: {type: number, doc: the number given}
params:
  a: 2
answer:
  type: number
  formula: a + 1
mistakes:
  - name: forgot_the_one
    formula: a
    feedback: >-
      You wrote the number you were given. Add one to it.
variants:
  draw:
    a: {choices: [2, 3]}
"""


@pytest.fixture(scope="module")
def course(tmp_path_factory) -> dict[str, object]:
    """The exercise, a course with variants on, and students picked by the number each was drawn."""
    folder = tmp_path_factory.mktemp("copy-noise")
    exercises = folder / "exercises" / "one-more"
    exercises.mkdir(parents=True)
    (exercises / "cn-01.yaml").write_text(SPEC)
    candidates = [f"st{number:02d}" for number in range(1, 41)]
    config = folder / "cvgrade.toml"
    (folder / "roster.txt").write_text("\n".join(candidates) + "\n")
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster_file = "roster.txt"\n')
    drawn: dict[str, list[str]] = {"2": [], "3": []}
    for student in candidates:
        [entry] = api.key(exercises=exercises, student=student, config=config)
        drawn[str(entry.drawn["a"])].append(student)
    assert len(drawn["2"]) >= 4 and len(drawn["3"]) >= 4, drawn
    return {"folder": folder, "exercises": exercises, "config": config, "twos": drawn["2"], "threes": drawn["3"]}


def write_class(folder: Path, answers: dict[str, object]) -> Path:
    submissions = folder / "submissions"
    submissions.mkdir()
    for student, answer in answers.items():
        (submissions / f"{student}.yaml").write_text(f"student: {student}\nanswers:\n  cn-01: {answer}\n")
    return submissions


@pytest.fixture(params=[1, 2], ids=["one-process", "two-workers"])
def graded(course, tmp_path, request) -> dict[str, object]:
    """The class graded, its copy checks in this process or in two forked workers."""
    twos, threes = course["twos"], course["threes"]
    # The spec's own mistake: each writes their own a. For threes[:3] that is 3, a two's right answer.
    mistaken = {student: int(a) for a, group in (("3", threes[:3]), ("2", twos[:2])) for student in group}
    answers: dict[str, object] = dict(mistaken)
    answers[twos[2]] = 41.5  # a wrong number of their own...
    answers[threes[3]] = 41.5  # ...that one classmate shares
    answers[twos[3]] = 4  # a three's right answer, and for a two no known mistake
    submissions = write_class(tmp_path, answers)
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["grade", str(submissions), "--out", str(out), "--quiet", "--exercises",
                                       str(course["exercises"]), "--config", str(course["config"]),
                                       "--workers", str(request.param)])
    assert result.exit_code == 0, result.output
    return {"out": out, "mistaken": sorted(mistaken), "sharers": sorted([twos[2], threes[3]]), "copier": twos[3]}


def items(out: Path) -> dict[str, dict[str, object]]:
    """Each student's item as their results.json holds it, with the classmates the gradebook marks it right for."""
    found = {}
    for path in out.glob("*/results.json"):
        item = json.loads(path.read_text())["items"][0]
        assert "matches_variant_of" not in item  # the student's own file names no classmate
        marks = copy_marks(out / "gradebook.sqlite", path.parent.name).get(item["id"])
        found[path.parent.name] = {**item, **({"matches_variant_of": marks} if marks else {})}
    return found


def test_a_recognised_mistake_is_not_flagged_and_a_shared_unique_number_is(course, graded) -> None:
    out = graded["out"]
    found = items(out)
    for student in graded["mistaken"]:
        assert found[student]["diagnosis"] == "forgot_the_one"
        assert "matches_variant_of" not in found[student], student  # right for a two, but a known mistake
    flagged = found[graded["copier"]]
    assert flagged["status"] == "incorrect" and flagged["diagnosis"] is None
    assert set(flagged["matches_variant_of"]) == set(course["threes"])  # every three's answer is 4
    with Gradebook.open(out / "gradebook.sqlite", write=False) as book:
        results = class_results(book, api.load_assignment(exercises=course["exercises"]), policy="best",
                                assignment="one-more")
    analysis = analyse(results)
    assert [(shared.written, shared.students) for shared in analysis.shared_answers] == \
        [("41.5", tuple(graded["sharers"]))]
    assert [(match.student, match.exercise) for match in analysis.variant_matches] == [(graded["copier"], "cn-01")]
    page = (out / "class-report.html").read_text()
    shared = page[page.index('<table class="shared-answers">'):page.index('<h3>Most similar pairs')]
    assert "41.5" in shared and not any(student in shared for student in graded["mistaken"])
    matches = page[page.index('<table class="variant-matches">'):]
    assert re.findall(r"<tr><td><code>([^<]*)</code></td><td><code>cn-01", matches) == [graded["copier"]]


def test_a_right_answer_a_person_marked_down_is_no_copy_of_classmates_with_the_same_numbers(course, graded) -> None:
    out = graded["out"]
    right = next(student for student in course["twos"][4:] if student not in graded["mistaken"])
    submissions = out.parent / "submissions"
    (submissions / f"{right}.yaml").write_text(f"student: {right}\nanswers:\n  cn-01: 3\n")
    runner = CliRunner()
    grade = ["grade", str(submissions), "--out", str(out), "--quiet", "--exercises", str(course["exercises"]),
             "--config", str(course["config"])]
    assert runner.invoke(main, grade).exit_code == 0
    with Gradebook.open(out / "gradebook.sqlite", write=False) as book:
        attempt = book.attempts(right)[0].id
    review = out.parent / "review.csv"
    with review.open("w", newline="") as stream:
        table = csv.writer(stream)
        table.writerow(["student", "attempt", "exercise", "part", "score", "comment"])
        table.writerow([right, attempt, "cn-01", "", "0", "Show your working to earn this point."])
    result = runner.invoke(main, ["review", "import", str(review), "--db", str(out / "gradebook.sqlite"),
                                  "--exercises", str(course["exercises"]), "--config", str(course["config"])])
    assert result.exit_code == 0, result.output
    assert runner.invoke(main, grade).exit_code == 0
    mine = items(out)[right]
    # graded wrong by a person, yet right for the student's own numbers, which other twos share
    assert mine["status"] == "incorrect" and "matches_variant_of" not in mine
    assert "matches_variant_of" in items(out)[graded["copier"]]  # the copier is still flagged


def test_submit_marks_the_copier_and_not_the_recognised_mistake(course, tmp_path) -> None:
    twos, threes = course["twos"], course["threes"]
    files = write_class(tmp_path, {threes[0]: 3, twos[0]: 4})
    mistaken = api.submit(answers=files / f"{threes[0]}.yaml", exercises=course["exercises"], config=course["config"])
    copied = api.submit(answers=files / f"{twos[0]}.yaml", exercises=course["exercises"], config=course["config"])
    assert mistaken.items[0].diagnosis == "forgot_the_one" and mistaken.items[0].matches_variant_of == ()
    assert set(copied.items[0].matches_variant_of) == set(threes)
