"""A careless or hostile spec: `validate` reports `file:line: path: message` and exits 1, never hangs or crashes."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.cli import main

BASE = """\
id: 2d
title: Rotating a point about another point
topic: modeling transformations
points: 2
kind: rotate_about_point
prompt: Rotate ${{point}}$ by ${{angle}}°$ about ${{centre}}$.
params: {point: [1, 1], angle: 45, centre: [2, 2]}
answer: {type: vector}
"""

# (what the spec adds or changes, words of the expected problem, note)
ROWS = [
    ("variants: {draw: {angle: {range: [0, 1e78]}}}", "too large or too precise", "a bound too large (1e78)"),
    ("variants: {draw: {angle: {range: [0, 1000000]}}}", "at most 100,000 are drawn from", "a range too wide to draw from"),
    ("variants: {draw: {angle: {range: [0, 1], step: 1e-80}}}", "too large or too precise", "a step too fine (1e-80)"),
    ("variants: {draw: {angle: {range: [0, 1e999999999]}}}", "is not a number", "an exponent that builds a huge integer"),
    ("variants: {draw: {angle: {range: ['1/0', 5]}}}", "divides by zero", "a bound of 1/0"),
    ("variants: {draw: {angle: {range: ['sqrt(2)', 5]}}}", "is not a number", "an expression as a bound"),
    ("variants: {draw: {angle: {range: [0, 5], exclude: [0, 1, 2, 3, 4, 5]}}}", "no values once", "all excluded"),
    ("variants: {draw: {point: {each: {range: [1, 3]}, length: 3}}}", "draws a vector of 3 entries, but point is a vector of 2",
     "a vector of the wrong length"),
    ("variants: {draw: {point: {entries: [{range: [1, 3]}]}}}", "draws a vector of 1 entries", "too few entries"),
    ("variants: {draw: {angle: {format: '{a:900000000}', with: {a: {range: [1, 3]}}}}}", "may not have a format spec",
     "a format width that fills memory"),
    ("variants: {draw: {angle: {format: '{a.real.x}', with: {a: {range: [1, 3]}}}}}", "must be a plain name",
     "attribute access on a drawn value"),
    ("variants: {draw: {angle: {format: '{}', with: {a: {range: [1, 3]}}}}}", "must be a plain name", "an empty field"),
    ("variants: {draw: {angle: {format: '{b}', with: {a: {range: [1, 3]}}}}}", "names no value under `with`",
     "a field naming nothing"),
    ("variants: {draw: {angle: {range: [1, 360]}}, constraints: [{positive: 'angle - 40'}, {positive: '46 - angle'}]}",
     "of draws meet the constraints", "a constraint met by few draws"),
    ("variants: {draw: {angle: {range: [1, 360]}}, constraints: [{positive: 'angle - 50'}]}",
     "the printed parameters do not meet this constraint", "a constraint the printed numbers break"),
    ("variants: {draw: {angle: {range: [1, 3]}}, constraints: [{positive: 'angle - 10'}]}",
     "cannot draw a variant", "a constraint no draw meets"),
]


@pytest.mark.parametrize("change, words, note", ROWS, ids=[row[2] for row in ROWS])
def test_a_broken_distribution_is_a_problem_at_its_line(tmp_path: Path, change: str, words: str, note: str) -> None:
    (tmp_path / "2d.yaml").write_text(BASE + change + "\n", encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1, (note, result.output)
    assert words in result.stderr and "2d.yaml:9: variants" in result.stderr, (note, result.stderr)
    assert "Traceback" not in result.output


@pytest.mark.parametrize("points", [".inf", "-.inf", ".nan", "1e308", "0"])
def test_points_must_be_a_sensible_finite_number(tmp_path: Path, points: str) -> None:
    (tmp_path / "2d.yaml").write_text(BASE.replace("points: 2", f"points: {points}"), encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and "2d.yaml:4: points" in result.stderr, result.output


# validate reports the specs it finds wrong (1); check-variants cannot check specs that do not load (2).
@pytest.mark.parametrize("command, code", [("validate", 1), ("check-variants", 2)])
def test_a_folder_with_no_specs_fails_the_gate(tmp_path: Path, command: str, code: int) -> None:
    (tmp_path / "empty-subfolder").mkdir()
    result = CliRunner().invoke(main, [command, str(tmp_path)])
    assert result.exit_code == code and "no exercise files" in result.stderr


@pytest.mark.parametrize("prompt, words", [
    ("Find it. <script>alert(1)</script>", "raw HTML (<script"),
    ("Find it. <img src=x onerror=alert(1)>", "raw HTML (<img"),
    ("Find {{ ''.__class__.__mro__ }} now.", "is not a placeholder"),
    ("Find {% for x in y %}{% endfor %} now.", "is not a placeholder"),
])
def test_markup_or_template_syntax_in_a_prompt_is_refused(tmp_path: Path, prompt: str, words: str) -> None:
    (tmp_path / "2d.yaml").write_text(BASE.replace("prompt: Rotate ${{point}}$ by ${{angle}}°$ about ${{centre}}$.",
                                                   f"prompt: {prompt!r}"), encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and words in result.stderr and "2d.yaml:6: prompt" in result.stderr, result.output


def test_a_mistake_formula_that_is_code_is_refused(tmp_path: Path) -> None:
    (tmp_path / "2d.yaml").write_text(BASE + "mistakes:\n  - {name: m, formula: [\"__import__('os')\", 1], "
                                             "feedback: x}\n", encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and "2d.yaml:10: mistakes" in result.stderr and "Traceback" not in result.output


@pytest.mark.parametrize("value, words", [(".inf", "expected a finite number"), (".nan", "expected a finite number"),
                                          ("1e999", "too large"), ("'10^100000'", "too large"),
                                          ("'9^9^9'", "too large")])
def test_a_huge_or_non_finite_parameter_is_a_problem_at_its_line(tmp_path: Path, value: str, words: str) -> None:
    (tmp_path / "2d.yaml").write_text(BASE.replace("angle: 45", f"angle: {value}"), encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and "2d.yaml:7: params.angle" in result.stderr and words in result.stderr, result.output
    assert "Traceback" not in result.output


CHOICE = """\
id: c1
title: A choice
topic: modeling transformations
points: 1
kind: conceptual
prompt: Which one?
answer:
  type: choice
  select: one
  options:
    - {id: a, text: "The first", correct: true, feedback: "Right."}
    - {id: b, text: "The second", feedback: "Not that one."}
"""


def test_a_plain_choice_spec_validates(tmp_path: Path) -> None:
    (tmp_path / "c1.yaml").write_text(CHOICE, encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize("old, new, where", [
    ('feedback: "Not that one."', "feedback: \"{{ ''.__class__.__mro__ }}\"", "c1.yaml:12: answer.options.1.feedback"),
    ('text: "The second"', 'text: "<script>alert(1)</script>"', "c1.yaml:12: answer.options.1.text"),
    ('feedback: "Right."', 'feedback: "{% for x in y %}{% endfor %}"', "c1.yaml:11: answer.options.0.feedback"),
], ids=["template expression in feedback", "script in text", "template block in feedback"])
def test_markup_or_template_syntax_in_an_option_is_refused(tmp_path: Path, old: str, new: str, where: str) -> None:
    assert old in CHOICE
    (tmp_path / "c1.yaml").write_text(CHOICE.replace(old, new), encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and where in result.stderr, result.output


def test_markup_in_a_detectors_feedback_is_refused(tmp_path: Path) -> None:
    spec = BASE + "detectors:\n  sign_flip: {credit: 0.5, feedback: \"{{ ''.__class__ }} <img src=x onerror=alert(1)>\"}\n"
    (tmp_path / "2d.yaml").write_text(spec, encoding="utf-8")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1 and "2d.yaml:10: detectors.sign_flip.feedback" in result.stderr, result.output
    assert "raw HTML (<img" in result.stderr and "is not a placeholder" in result.stderr
