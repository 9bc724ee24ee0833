"""A graded submission built by hand on the real Assignment 1 exercises: every status, every kind of answer."""

from __future__ import annotations

import dataclasses
from html.parser import HTMLParser

import pytest
import sympy

from cvgrader.api import load_assignment
from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.core.failure import FormatFailure
from cvgrader.answers.bounds import UNDECIDED_FEEDBACK
from cvgrader.core.results import EntryVerdict, GradedSubmission, ItemResult, PartResult, Shown, Status, Verdict

HOSTILE_NAME = "<script>alert(1)</script>"
HOSTILE_ANSWER = "<img src=x onerror=alert(1)>"


@pytest.fixture(scope="session")
def exercises() -> dict[str, Exercise]:
    return {exercise.id: exercise for exercise in load_assignment()}


def _part(exercise: Exercise, name: str | None, raw: object, answer: Shown | None, expected: Shown | None,
          verdict: Verdict, points: float | None = None) -> PartResult:
    points = exercise.points / len(exercise.answer_settings()) if points is None else points
    return PartResult(name, exercise.answer_settings()[name], raw, answer, expected, verdict, verdict.credit * points, points)


def _item(exercise: Exercise, status: Status, *parts: PartResult) -> ItemResult:
    wrong = next((part for part in parts if part.verdict.status is not Status.CORRECT), parts[0])
    return ItemResult(exercise, status, sum(part.score for part in parts), exercise.points, wrong.verdict.feedback,
                      next((part.verdict.diagnosis for part in parts if part.verdict.diagnosis), None), parts)


def _shown(value: object, text: str, latex: str, choices: tuple[str, ...] = ()) -> Shown:
    return Shown(value, lambda _value: (text, latex), choices)


def _choice(option_id: str) -> Shown:
    return _shown(frozenset({option_id}), option_id, rf"\text{{{option_id}}}", (option_id,))


MATRIX_2H = _shown(sympy.ImmutableMatrix([[sympy.Rational(1, 3), 0, 0], [0, sympy.Rational(1, 2), 0], [0, 0, 1]]),
                   "[[1/3, 0, 0], [0, 1/2, 0], [0, 0, 1]]",
                   r"\left[\begin{matrix}\frac{1}{3} & 0 & 0\\0 & \frac{1}{2} & 0\\0 & 0 & 1\end{matrix}\right]")
WRONG_2H = _shown(sympy.ImmutableMatrix([[-3, 0, 0], [0, -2, 0], [0, 0, 1]]), "[[-3, 0, 0], [0, -2, 0], [0, 0, 1]]",
                  r"\left[\begin{matrix}-3 & 0 & 0\\0 & -2 & 0\\0 & 0 & 1\end{matrix}\right]")


@pytest.fixture(scope="session")
def submission(exercises: dict[str, Exercise]) -> GradedSubmission:
    ex = exercises
    right = "Right."
    # A free-text question: Assignment 1 has none, so 4d is given a text answer here.
    free = dataclasses.replace(ex["4d"], answer=AnswerSettings(type="text", model="The eye has three kinds of cone."))
    items = (
        _item(ex["1a"], Status.CORRECT, _part(
            ex["1a"], None, "[30, 20]", _shown((sympy.Integer(30), sympy.Integer(20)), "[30, 20]", r"\left(30, 20\right)"),
            _shown((sympy.Integer(30), sympy.Integer(20)), "[30, 20]", r"\left(30, 20\right)"),
            Verdict(Status.CORRECT, 1.0, right, entries=(EntryVerdict((0,), True), EntryVerdict((1,), True))))),
        _item(ex["1b"], Status.PARTIAL,
              _part(ex["1b"], "difference", "inverted", _choice("inverted"), _choice("inverted"),
                    Verdict(Status.CORRECT, 1.0, right)),
              _part(ex["1b"], "physical", "front", _choice("front"), _choice("behind"),
                    Verdict(Status.INCORRECT, 0.0, "A real pinhole camera has its film behind the hole.",
                            "image_plane_in_front")),
              _part(ex["1b"], "justification", None, None, _choice("equivalent"),
                    Verdict(Status.MISSING, 0.0, "You gave no answer."))),
        _item(ex["2h"], Status.INCORRECT, _part(
            ex["2h"], None, [[-3, 0, 0], [0, -2, 0], [0, 0, 1]], WRONG_2H, MATRIX_2H,
            Verdict(Status.INCORRECT, 0.0, ex["2h"].mistakes[0].feedback, "negated_scale",
                    entries=tuple(EntryVerdict((row, col), (row, col) not in {(0, 0), (1, 1)})
                                  for row in range(3) for col in range(3))))),
        _item(ex["1e"], Status.MISSING, _part(
            ex["1e"], None, None, None, None, Verdict(Status.MISSING, 0.0, "You gave no answer."))),
        _item(ex["4b"], Status.INVALID, _part(
            ex["4b"], None, HOSTILE_ANSWER, None, None,
            Verdict(Status.INVALID, 0.0, "Your answer could not be read.",
                    failure=FormatFailure("You wrote the character '<', which cannot be used in an answer.",
                                          HOSTILE_ANSWER, 0, "pi*L*d^2*cos(alpha)^4/(4*f^2)")))),
        _item(free, Status.MANUAL, _part(
            free, None, "Because the eye has three kinds of cone,\nso three primaries match most colours.",
            _shown("Because the eye has three kinds of cone,\nso three primaries match most colours.",
                   "Because the eye has three kinds of cone,\nso three primaries match most colours.", ""),
            None, Verdict(Status.MANUAL, 0.0, "Recorded for your teacher to grade."))),
        _item(ex["1g"], Status.CORRECT, _part(
            ex["1g"], None, "up_to_scale", _choice("up_to_scale"), _choice("up_to_scale"),
            Verdict(Status.CORRECT, 1.0, right))),
        _item(ex["4g"], Status.PARTIAL,
              _part(ex["4g"], "use", "luminance", _choice("luminance"), None, Verdict(Status.CORRECT, 1.0, right)),
              _part(ex["4g"], "Y", 0.18, _shown(sympy.Rational(18, 100), "0.18", "0.18"), None,
                    Verdict(Status.INCORRECT, 0.0, "Y of (1, 0, 0) is its R weight, 0.17697: round it as 0.177."))),
        _item(ex["4b"], Status.UNDECIDED, _part(
            ex["4b"], None, "L*pi/4*(d/f)^2*cos(alpha)^4 + sin(x)^2 + cos(x)^2 - 1", None, None,
            Verdict(Status.UNDECIDED, 0.0, "The checker could not decide this answer within its bounds; "
                                           "a person will look at it."))),
        _item(ex["2a"], Status.ERROR, _part(
            ex["2a"], None, "[1, 2]", None, None, Verdict(Status.ERROR, 0.0, "cvgrader could not grade this answer."))),
    )
    return GradedSubmission(HOSTILE_NAME, "Assignment 1", items, ("These answers are for exercises this "
                                                                 "assignment does not have: 9z",))


@pytest.fixture(scope="session")
def rendered(submission: GradedSubmission) -> str:
    from cvgrader.outputs.report.html import render_html

    return render_html(submission)


@pytest.fixture(scope="session")
def parse() -> type[Elements]:
    return Elements


class Elements(HTMLParser):
    """Every element of a page with its attributes, and its text, as a browser's tokenizer sees them."""

    def __init__(self, page: str) -> None:
        super().__init__(convert_charrefs=True)
        self.elements: list[tuple[str, dict[str, str | None]]] = []
        self.text: list[str] = []
        self.feed(page)
        self.close()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.elements.append((tag, dict(attrs)))

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.handle_starttag(tag, attrs)

    def handle_data(self, data: str) -> None:
        self.text.append(data)

    def names(self) -> set[str]:
        return {name for name, _ in self.elements}

    def attributes(self) -> set[str]:
        return {attribute for _, attrs in self.elements for attribute in attrs}
