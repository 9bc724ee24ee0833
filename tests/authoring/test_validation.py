"""Validation as an author meets it: every problem of a file in one pass, each with a suggestion where a
name is near a known one, YAML errors at their own line, and mistakes that could never fire refused."""

from __future__ import annotations

import shutil
from pathlib import Path

from click.testing import CliRunner

from cvgrader.cli import main
from cvgrader.spec import load_exercise

from spec_files import problems_of

PLANTED = Path(__file__).resolve().parent / "fixtures" / "ten-planted" / "2d.yaml"

# Each planted mistake: where it is reported, a fragment of what is said, and the edit that fixes it.
TEN = [
    ("prompt", "(did you mean 'angle'?)", ("${{anlge}}°$", "${{angle}}°$")),
    ("answer.up_to_scal", "unknown key (did you mean 'up_to_scale'?)", ("  up_to_scal: true\n", "")),
    ("tolerence", "unknown key (did you mean 'tolerance'?)", ("tolerence:", "tolerance:")),
    ("mistakes.0.credit", "expected a number <= 1, got 1.5", ("credit: 1.5", "credit: 0.5")),
    ("mistakes.1.params.anlge", "has no parameter 'anlge' (did you mean 'angle'?)", ("{anlge:", "{angle:")),
    ("mistakes.2.formula", "You wrote 'centre'", ('"point1 - centre"', '"point1 - centre1"')),
    ("mistakes.3", "gives the right answer for the printed numbers", ("params: {point: [1, 1]}", "params: {point: [0, 0]}")),
    ("mistakes.4.answer", "add printed_only: true", ("    answer: [2, 0.59]\n", "    answer: [2, 0.59]\n    printed_only: true\n")),
    ("detectors.transposed", "never applies to a vector answer", ("  transposed: {credit: 0.5}", "  swapped_coordinates: {credit: 0.5}")),
    ("variants.constraints.0", "the printed parameters do not meet this constraint", ('"centre1 - 2"', '"centre1 - 3"')),
]

GOOD = """\
id: 2d
title: Rotating a point about another point
topic: modeling transformations
points: 2
kind: rotate_about_point
prompt: Rotate {{point}} by {{angle}}° about {{centre}}.
params:
  point: [1, 1]
  angle: 45
  centre: [2, 2]
answer:
  type: vector
"""


def test_ten_planted_mistakes_are_all_reported_in_one_pass(tmp_path):
    path = tmp_path / "2d.yaml"
    shutil.copyfile(PLANTED, path)
    problems = problems_of(path)
    assert len(problems) == len(TEN), "\n".join(problems)
    for (where, fragment, _), problem in zip(TEN, problems):
        assert f": {where}: " in problem and fragment in problem, problem
    # Fixing exactly the ten reported leaves nothing: there was no second pass to come.
    text = path.read_text(encoding="utf-8")
    for _, _, (old, new) in TEN:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    path.write_text(text, encoding="utf-8")
    assert load_exercise(path).id == "2d"


def test_the_validate_command_reports_them_all_and_counts_them(tmp_path):
    shutil.copyfile(PLANTED, tmp_path / "2d.yaml")
    result = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert result.exit_code == 1
    assert "1 of 1 spec files have problems (10 in all)." in result.output


def test_a_misspelled_kind_gets_the_nearest_kind(write_spec):
    [problem] = problems_of(write_spec("2d.yaml", GOOD.replace("kind: rotate_about_point", "kind: rotate_abuot_point")))
    assert ":5: kind: unknown exercise kind 'rotate_abuot_point'" in problem
    assert problem.endswith("(did you mean 'rotate_about_point'?)")


def test_far_off_names_get_no_suggestion(write_spec):
    [problem] = problems_of(write_spec("2d.yaml", GOOD + "zebra: 1\n"))
    assert "zebra: unknown key; expected one of:" in problem and "did you mean" not in problem


def test_a_misspelled_enum_value_gets_the_nearest_value(write_spec):
    [problem] = problems_of(write_spec("2d.yaml", GOOD + "reveal: feedbak\n"))
    assert "reveal: expected one of: answer, feedback, verdict; got 'feedbak' (did you mean 'feedback'?)" in problem


def test_an_unclosed_bracket_is_reported_on_its_own_line(write_spec):
    lines = GOOD.splitlines()
    lines[8] = "  point: [1, 1"  # line 9 of the file
    [problem] = problems_of(write_spec("2d.yaml", "\n".join(lines) + "\n"))
    assert ":9: not valid YAML: the '[' opened on this line is never closed" in problem
    assert "add ']'" in problem


def test_an_unclosed_quote_is_reported_on_its_own_line(write_spec):
    [problem] = problems_of(write_spec("2d.yaml", GOOD.replace("topic: modeling transformations",
                                                         "topic: 'modeling transformations")))
    assert ":3: not valid YAML: a quote opened on this line is never closed" in problem


def test_a_colon_in_unquoted_feedback_says_what_to_do(write_spec):
    spec = GOOD + "mistakes:\n  - name: m\n    params: {centre: [0, 0]}\n    feedback: Careful: you rotated about the origin.\n"
    [problem] = problems_of(write_spec("2d.yaml", spec))
    assert ":16: not valid YAML: mapping values are not allowed" in problem
    assert "put the text in quotes, or write it as a block with |" in problem


def test_a_literal_mistake_in_a_varying_spec_is_refused_unless_printed_only(write_spec):
    spec = GOOD + ("mistakes:\n  - name: typed\n    answer: [2, 0.59]\n    feedback: f\n"
                   "variants:\n  draw:\n    angle: {family: readable_angles}\n")
    [problem] = problems_of(write_spec("2d.yaml", spec))
    assert ":15: mistakes.0.answer: a literal answer fits only the printed numbers" in problem
    assert "write it as a formula (formula:) or as changed parameters (params:)" in problem
    accepted = spec.replace("    feedback: f\n", "    feedback: f\n    printed_only: true\n")
    assert load_exercise(write_spec("2d.yaml", accepted)).mistakes[0].name == "typed"
    fixed = GOOD + "mistakes:\n  - name: typed\n    answer: [2, 0.59]\n    feedback: f\n"  # no variants: fine as it is
    assert load_exercise(write_spec("2d.yaml", fixed)).mistakes[0].answer == [2, 0.59]


def test_printed_only_belongs_to_literal_answers(write_spec):
    spec = GOOD + "mistakes:\n  - name: m\n    params: {centre: [0, 0]}\n    printed_only: true\n    feedback: f\n"
    [problem] = problems_of(write_spec("2d.yaml", spec))
    assert "mistakes.0.printed_only: only a literal answer (answer:) can be meant for the printed numbers" in problem


def test_a_mistake_equal_to_the_right_answer_is_refused_even_up_to_scale(write_spec):
    spec = """\
    id: h
    title: t
    topic: t
    points: 1
    kind: formula
    prompt: p
    declare: {p: vector 2, q: vector 2}
    params: {p: [1, 2], q: [4, 3]}
    answer: {type: homogeneous, formula: "cross(hom(p), hom(q))"}
    mistakes:
      - {name: reversed, formula: "cross(hom(q), hom(p))", feedback: f}
    """
    [problem] = problems_of(write_spec("h.yaml", spec))
    assert ":11: mistakes.0: gives the right answer for the printed numbers ([1, -3, 5])" in problem


def test_a_schema_fault_in_one_mistake_does_not_hide_another_mistake(write_spec):
    spec = GOOD + ("mistakes:\n  - {name: m1, params: {centre: [0, 0]}, credit: 2, feedback: f}\n"
                   "  - {name: m2, formula: [\"nope\", 0], feedback: f}\n")
    problems = problems_of(write_spec("2d.yaml", spec))
    assert [problem.split(": ")[1] for problem in problems] == ["mistakes.0.credit", "mistakes.1.formula"]


def test_a_broken_answer_does_not_make_its_mistakes_look_broken(write_spec):
    spec = """\
    id: 1d
    title: t
    topic: t
    points: 1
    kind: to_homogeneous
    prompt: p
    params: {point: [1, 1]}
    answer:
      parts:
        homogeneous: {type: homogenous}
        another: {type: homogeneous}
    mistakes:
      - {name: m, part: another, formula: [1, 1, 0], feedback: f}
    """
    [problem] = problems_of(write_spec("1d.yaml", spec))
    assert "answer.parts.homogeneous.type: expected one of:" in problem and "(did you mean 'homogeneous'?)" in problem


def test_a_formula_spec_without_declare_is_told_what_to_declare(tmp_path, write_spec):
    spec = """\
    id: nodecl
    title: t
    topic: t
    points: 1
    kind: formula
    prompt: p
    params: {p: [1, 2]}
    answer: {type: vector, formula: p}
    """
    problems = problems_of(write_spec("nodecl.yaml", spec))
    assert problems == [f"{tmp_path / 'nodecl.yaml'}:1: declare: missing; a formula exercise declares each parameter "
                        "with its type, e.g. declare: {d: vector 3, K: matrix 3x3}",
                        f"{tmp_path / 'nodecl.yaml'}:7: params.p: not declared; add it under declare: with its type"]
