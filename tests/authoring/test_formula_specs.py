"""Formula specs: declared parameters checked at load, answers of the shape their type grades, mistakes and
constraints in the formula language, variants of the declared parameters, and the bank cache."""

from __future__ import annotations


import pytest
import sympy

from cvgrader import api
from cvgrader.spec import cache as bankcache
from cvgrader.spec.bank import fingerprint
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_exercise
from cvgrader.spec import load_exercise
from cvgrader.engine.variants import for_student, template_for, variant

from spec_files import problems_of

VANISHING = """\
id: vp
title: A vanishing point
topic: projective geometry
points: 2
kind: formula
prompt: Lines with direction ${{d}}$ seen by $K = {{K}}$.
declare:
  K: {type: matrix 3x3, doc: the intrinsic matrix}
  d: vector 3
  A: vector 3
params:
  K: [[800, 0, 320], [0, 800, 240], [0, 0, 1]]
  d: [1, -1, 2]
  A: [0, 1, 4]
where:
  v: K d
answer:
  type: vector
  formula: dehom(v)
mistakes:
  - name: base_point
    formula: dehom(K A)
    feedback: You projected the base point A.
  - name: swapped_axes
    params: {d: "[entry(d, 2), entry(d, 1), entry(d, 3)]"}
    credit: 0.5
    feedback: You swapped x and y.
variants:
  draw:
    d: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 4]}]}
  constraints:
    - nonzero: "entry(d, 1) - entry(d, 2)"
    - nonzero: "norm(cross(A, d))"
"""


def test_a_formula_spec_declares_its_parameters_and_solves_exactly(write_spec):
    exercise = load_exercise(write_spec("vp.yaml", VANISHING))
    assert [(param.name, param.type.value, param.length or param.shape) for param in exercise.kind.params] == [
        ("K", "matrix", (3, 3)), ("d", "vector", 3), ("A", "vector", 3)]
    assert exercise.kind.param("K").doc == "the intrinsic matrix" and exercise.kind.answer == "vector"
    solution = solve(exercise)
    assert solution.expected == (720, -160)
    assert solution.mistakes == {"base_point": (320, 440), "swapped_axes": (-80, 640)}
    assert exercise.kind.symbolic


def test_answers_and_mistakes_are_graded_like_any_other_kind(write_spec):
    exercise = load_exercise(write_spec("vp.yaml", VANISHING))
    solution = solve(exercise)
    assert grade_exercise(exercise, "[720, -160]", solution).score == 2
    swapped = grade_exercise(exercise, [-80, 640], solution)
    assert (swapped.diagnosis, swapped.score) == ("swapped_axes", 1)
    assert grade_exercise(exercise, [1440, -320, 2], solution).diagnosis == "not_dehomogenised"


def test_variants_draw_the_declared_parameters_and_keep_the_constraints(write_spec):
    exercise = load_exercise(write_spec("vp.yaml", VANISHING))
    template = template_for(exercise)
    assert template.solution is not None  # solved once with symbols, substituted per student
    for student in ("ada", "grace", "alan", "edsger"):
        mine = variant(exercise, student=student, secret="s" * 16, template=template)
        fresh = solve(mine.exercise)
        d = mine.exercise.params["d"]
        assert d[0] != d[1] and mine.solution.expected == fresh.expected
        assert dict(mine.solution.mistakes) == dict(fresh.mistakes)
        k = exercise.params["K"]
        image = k * sympy.Matrix(d)
        assert mine.solution.expected == (image[0] / image[2], image[1] / image[2])


def test_a_spec_that_needs_a_large_solve_is_solved_per_student(write_spec):
    spec = """\
    id: sq
    title: t
    topic: t
    points: 1
    kind: formula
    prompt: p
    declare: {A: matrix 4x4, b: vector 4}
    params: {A: [[2, 1, 0, 0], [1, 3, 1, 0], [0, 1, 4, 1], [0, 0, 1, 5]], b: [1, 2, 3, 4]}
    answer: {type: vector, formula: "solve(A, b)"}
    variants: {draw: {b: {each: {range: [1, 9]}, length: 4}}}
    """
    exercise = load_exercise(write_spec("sq.yaml", spec))
    assert not exercise.kind.symbolic and template_for(exercise).solution is None
    mine = for_student(exercise, "ada", "s" * 16)
    assert sympy.Matrix(exercise.params["A"]) * sympy.Matrix(mine.solution.expected) == sympy.Matrix(mine.exercise.params["b"])


def test_a_formula_spec_comes_back_whole_from_the_bank_cache(tmp_path, monkeypatch, write_spec):
    monkeypatch.setenv("CVGRADER_CACHE_DIR", str(tmp_path / "cache"))
    folder = tmp_path / "bank"
    folder.mkdir()
    write_spec("vp.yaml", VANISHING, folder=folder)
    first = api.load_assignment(exercises=folder)
    entries = bankcache.load(fingerprint(folder))
    assert entries is not None
    cached = [exercise for exercise, _, _ in entries]
    assert cached[0] is not first[0]
    assert cached[0].kind.params == first[0].kind.params and cached[0].kind.params[0].required
    assert solve(cached[0]).expected == (720, -160)
    assert for_student(cached[0], "ada", "s" * 16).solution.expected == for_student(first[0], "ada", "s" * 16).solution.expected


PROBLEMS = [
    # (what to change in VANISHING, where the problem is reported, what it says)
    (("  d: vector 3\n", "  d: vektor 3\n"), ":9: declare.d:", "expected a type such as number, angle, vector 3 or matrix 3x4"),
    (("  A: vector 3\n", "  T: vector 3\n"), ":10: declare.T:", "'T' is a function or constant of the formula language"),
    (("where:\n  v: K d", "where:\n  dot: K d"), ":16: where.dot:", "is a function or constant of the formula language"),
    (("  A: [0, 1, 4]\n", "  A: [0, 1, 4]\n  a: 3\n"), ":15: params.a:", "not declared; add it under declare: with its type (did you mean 'A'?)"),
    (("  A: [0, 1, 4]\n", ""), ":11: params:", "missing A; give the printed value of every declared parameter"),
    (("  d: [1, -1, 2]", "  d: [1, -1]"), ":13: params.d:", "declared a vector of 3 entries, got 2"),
    (("  type: vector\n", "  type: number\n"), ":19: answer.formula:",
     "gives a vector of 2 entries, which a number answer cannot grade; grade it as direction, homogeneous, vector"),
    (("  formula: dehom(v)\n", ""), ":17: answer.formula:", "missing; a formula exercise computes each answer from a formula"),
    (("  v: K d", "  v: K d A"), ":16: where.v:", "cannot evaluate 'K d A' (at character 5): You multiplied K d (3×1) by A (3×1)"),
    (("formula: dehom(v)", "formula: dehom(w)"), ":19: answer.formula:", "You wrote 'w', which is no parameter, step or function here"),
    (("    formula: dehom(K A)", "    formula: dehom(K a)"), ":22: mistakes.0.formula:", "Did you mean 'A'?"),
    (("nonzero: \"norm(cross(A, d))\"", "nonzero: \"norm(crss(A, d))\""), ":33: variants.constraints.1:",
     "cannot be evaluated: cannot evaluate 'norm(crss(A, d))' (at character 6): You wrote 'crss'"),
]


@pytest.mark.parametrize(("edit", "where", "message"), PROBLEMS, ids=[where for _, where, _ in PROBLEMS])
def test_a_faulty_formula_spec_is_reported_where_the_fault_is(edit, where, message, write_spec):
    old, new = edit
    assert VANISHING.count(old) == 1
    problems = problems_of(write_spec("vp.yaml", VANISHING.replace(old, new)))
    assert any(where in problem and message in problem for problem in problems), problems


def test_only_a_formula_spec_has_declare_where_and_answer_formulas(write_spec):
    spec = """\
    id: 2d
    title: t
    topic: t
    points: 1
    kind: rotate_about_point
    prompt: p
    declare: {x: number}
    params: {point: [1, 1], angle: 45, centre: [2, 2]}
    answer: {type: vector, formula: "[1, 2]"}
    """
    problems = problems_of(write_spec("2d.yaml", spec))
    assert any(":7: declare: only a formula exercise has declare:" in problem for problem in problems)
    assert any(":9: answer.formula: the rotate_about_point kind computes this answer itself" in problem
               for problem in problems)


def test_a_choice_part_is_keyed_in_the_spec_beside_computed_parts(write_spec):
    spec = """\
    id: mixed
    title: t
    topic: t
    points: 2
    kind: formula
    prompt: p
    declare: {l: vector 3, m: vector 3}
    params: {l: [1, 0, -1], m: [0, 1, -1]}
    answer:
      parts:
        point: {type: vector, formula: "dehom(cross(l, m))"}
        finite:
          type: choice
          options:
            - {id: "yes", text: the lines meet, correct: true}
            - {id: "no", text: they are parallel}
    """
    exercise = load_exercise(write_spec("mixed.yaml", spec))
    assert solve(exercise).expected == {"point": (1, 1), "finite": frozenset({"yes"})}
    keyed = spec.replace("          type: choice\n", "          type: choice\n          formula: l\n")
    [problem] = problems_of(write_spec("mixed.yaml", keyed))
    assert "answer.parts.finite.formula: a choice answer is keyed in the spec; remove formula" in problem


def test_a_draw_of_the_wrong_length_is_refused_when_the_spec_loads(write_spec):
    spec = VANISHING.replace("d: {entries: [{range: [-3, 3]}, {range: [-3, 3]}, {range: [1, 4]}]}",
                             "d: {each: {range: [1, 3]}, length: 2}")
    [problem] = problems_of(write_spec("vp.yaml", spec))
    assert ":30: variants.draw.d: draws a vector of 2 entries, but d is a vector of 3 entries" in problem


def test_an_angle_is_in_degrees_and_feeds_the_degrees_detector(write_spec):
    spec = """\
    id: rot
    title: t
    topic: t
    points: 1
    kind: formula
    prompt: p
    declare: {theta: angle, p: vector 2}
    params: {theta: 30, p: [2, 0]}
    answer: {type: vector, formula: "dehom(R(theta) hom(p))"}
    """
    exercise = load_exercise(write_spec("rot.yaml", spec))
    assert solve(exercise).expected == (sympy.sqrt(3), 1)
    wrong = [float(2 * sympy.cos(30)), float(2 * sympy.sin(30))]  # 30 read as radians
    assert grade_exercise(exercise, wrong, solve(exercise)).diagnosis == "degrees_as_radians"


def test_a_formula_kind_is_cached_as_a_recipe_and_junk_makes_none(write_spec):
    from cvgrader.engine.kinds.formula import kind_from_recipe, recipe

    exercise = load_exercise(write_spec("vp.yaml", VANISHING))
    made = kind_from_recipe(recipe(exercise.kind))
    assert made == exercise.kind and made.params == exercise.kind.params
    assert made.solve(exercise.params) == (720, -160)
    assert recipe(api.load_assignment()[0].kind) is None  # a registered kind is cached by its name
    for junk in [("x",), (("K", "matrix", "doc", None, (3, 3), None),) * 6, None, "formula"]:
        with pytest.raises(ValueError):
            kind_from_recipe(junk)
