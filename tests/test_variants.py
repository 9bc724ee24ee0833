"""Per-student variants: deterministic, different between students, within their constraints,
graded against each student's own numbers, and the same substituted into a template as solved from scratch."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy
import yaml
from click.testing import CliRunner

from cvgrader import api
from cvgrader.core import formatting
from cvgrader.cli import main
from cvgrader.core.results import Status
from cvgrader.core.values import Product
from cvgrader.engine.variants import Stream, for_student, variant

SECRET = "a-course-secret-for-the-tests"


@pytest.fixture()
def course(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    config = tmp_path / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n\n[class]\nroster = ["alice", "bob", "carol"]\n',
                      encoding="utf-8")
    return config


def answers_from_key(entries) -> dict:
    """What a student who got everything right would write: the key's own text forms."""
    answers = {}
    for entry in entries:
        forms = formatting.describe_solution(entry.exercise, entry.expected)
        answers[entry.exercise.id] = forms[None]["text"] if None in forms else {
            name: part["text"] for name, part in forms.items()}
    return answers


def write_answers(path: Path, student: str, answers: dict) -> Path:
    path.write_text(yaml.safe_dump({"student": student, "answers": answers}, allow_unicode=True), encoding="utf-8")
    return path


def test_the_stream_is_a_pure_function_of_secret_student_and_exercise():
    draws = lambda *key: [Stream(*key).below(1000) for _ in range(3)]  # noqa: E731
    assert [Stream(SECRET, "alice", "1a").below(10**9) for _ in range(1)] == [Stream(SECRET, "alice", "1a").below(10**9)]
    assert draws(SECRET, "alice", "1a") != draws(SECRET, "bob", "1a")
    assert draws(SECRET, "alice", "1a") != draws(SECRET, "alice", "1e")
    assert draws(SECRET, "alice", "1a") != draws("another-secret-entirely", "alice", "1a")


@pytest.mark.slow
def test_variants_are_the_same_in_another_process(course):
    ours = [entry.as_dict() for entry in api.key(student="alice")]
    env = {**os.environ, "PYTHONPATH": str(Path(api.__file__).parents[2]), "CVGRADER_NO_CACHE": "1",
           "PYTHONHASHSEED": "12345"}
    theirs = subprocess.run([sys.executable, "-m", "cvgrader", "key", "--student", "alice", "--json"],
                            capture_output=True, text=True, env=env, cwd=course.parent, check=True)
    assert json.loads(theirs.stdout) == json.loads(json.dumps(ours))


def test_two_students_get_different_numbers_and_fixed_exercises_stay_printed(course):
    alice = {entry.exercise.id: entry for entry in api.key(student="alice")}
    bob = {entry.exercise.id: entry for entry in api.key(student="bob")}
    printed = {entry.exercise.id: entry for entry in api.key()}
    varying = [i for i, entry in alice.items() if entry.exercise.variants and entry.exercise.variants.varies]
    assert len(varying) >= 15
    differ = [i for i in varying if alice[i].drawn != bob[i].drawn]
    assert len(differ) >= len(varying) - 2  # a few small ranges may coincide by chance
    for exercise_id in ("1h", "2e", "3b", "1f", "1c"):  # fixed or without numbers
        assert alice[exercise_id].expected == printed[exercise_id].expected == bob[exercise_id].expected
        assert alice[exercise_id].drawn == {}


def test_without_a_course_config_everyone_gets_the_printed_numbers(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert [e.as_dict() for e in api.key(student="alice")] == [e.as_dict() for e in api.key()]
    graded = api.submit(answers=Path(api.paths.bundled("solutions")) / "assignment-1.yaml")
    assert graded.score == 60


def test_each_students_own_key_scores_full_marks_and_another_students_does_not(course, tmp_path):
    alice_key = answers_from_key(api.key(student="alice"))
    bob_key = answers_from_key(api.key(student="bob"))
    own = api.submit(answers=write_answers(tmp_path / "alice.yaml", "alice", alice_key))
    assert [(i.exercise.id, i.status.value) for i in own.items if i.status is not Status.CORRECT] == []
    assert own.score == own.max_score
    copied = api.submit(answers=write_answers(tmp_path / "copied.yaml", "alice", bob_key))
    assert copied.score < own.score - 15
    # wrong for alice, right for bob: noted for the instructor
    noted = [item for item in copied.items if item.matches_variant_of]
    assert len(noted) >= 10 and all(item.matches_variant_of == ("bob",) for item in noted)
    for_instructor = copied.as_dict(instructor=True)["items"]
    assert any(item.get("matches_variant_of") == ["bob"] for item in for_instructor)
    assert not any("matches_variant_of" in item for item in copied.as_dict()["items"])  # what a student reads


def test_the_report_shows_the_students_own_numbers_and_names_no_other_student(course, tmp_path):
    bob_key = answers_from_key(api.key(student="bob"))
    report = tmp_path / "r.html"
    result = CliRunner().invoke(main, ["submit", str(write_answers(tmp_path / "copied.yaml", "alice", bob_key)),
                                       "--report", str(report)])
    assert result.exit_code == 0 and "bob" not in result.output
    page = report.read_text(encoding="utf-8")
    assert "bob" not in page
    from cvgrader.outputs.report.mathml import markdown_to_html

    alice_1a = next(entry for entry in api.key(student="alice") if entry.exercise.id == "1a")
    f = alice_1a.drawn["f"]
    assert markdown_to_html(f"$f = {f}$").split("<math")[1].split("</math>")[0] in page


@pytest.mark.slow
def test_constraints_hold_and_mistakes_stay_distinguishable_over_many_samples():
    checks = api.check_variants(exercises=api.paths.assignment_dir(), samples=150)
    assert [(check.exercise_id, check.problems) for check in checks if check.problems] == []
    assert sum(check.samples == 150 for check in checks) >= 15


def test_check_variants_finds_a_mistake_a_variant_cannot_tell_apart(tmp_path):
    spec = (api.paths.assignment_dir() / "2b.yaml").read_text(encoding="utf-8")
    # without its constraint, some draws make "added the scale" equal to the right answer
    (tmp_path / "2b.yaml").write_text(spec.split("  constraints:")[0].replace("{range: [2, 5]}", "{range: [2, 2]}")
                                      .replace("exclude: [0]", "exclude: [0, 1, 3, 4, 5, 6, -1, -2, -3, -4, -5, -6]"),
                                      encoding="utf-8")
    result = CliRunner().invoke(main, ["check-variants", str(tmp_path), "--samples", "20"])
    # Every draw would let the mistake pass for the right answer, so none is drawn: the spec is refused
    # when it loads (a draw that does is drawn again, deterministically), with the mistake named.
    assert result.exit_code == 2
    assert "mistake added_scale would be within tolerance of the right answer" in result.output


def test_a_draw_on_which_a_mistake_is_the_key_is_drawn_again(tmp_path):
    from cvgrader.spec.soundness import prove_draws
    from cvgrader.spec import load_exercise
    from cvgrader.engine.variants import for_student
    from cvgrader.engine.variants.distinct import mistake_at_key

    spec = (api.paths.assignment_dir() / "2b.yaml").read_text(encoding="utf-8")
    # without its constraint, one draw in 16 makes "added the scale" equal to the right answer (s = p = 2)
    (tmp_path / "2b.yaml").write_text(spec.split("  constraints:")[0].replace("{range: [2, 5]}", "{range: [2, 2]}")
                                      .replace("exclude: [0]", "exclude: [0, 3, 4, 5, 6, -3, -4, -5, -6]"),
                                      encoding="utf-8")
    exercise = load_exercise(tmp_path / "2b.yaml")
    proof = prove_draws(exercise, draws=400, secret="s" * 16)
    assert proof.problems == () and proof.redrawn > 0, proof
    for student in ("alice", "bob", "mchen"):
        mine = for_student(exercise, student, "s" * 16)
        assert mistake_at_key(mine.exercise, mine.solution) is None
        assert for_student(exercise, student, "s" * 16).drawn == mine.drawn  # the same numbers every run


def test_submit_needs_a_student_id_when_variants_are_on(course, tmp_path):
    answers = tmp_path / "a.yaml"
    answers.write_text("answers:\n  1a: [30, 20]\n", encoding="utf-8")
    result = CliRunner().invoke(main, ["submit", str(answers), "--report", str(tmp_path / "r.html")])
    assert result.exit_code == 2 and "add your student id" in result.output


@pytest.mark.parametrize(("config", "message"), [
    ('[variants]\nenabled = true\n', "variants are enabled but there is no secret"),
    ('[variants]\nenabled = true\nsecret = "short"\n', "use at least 16 characters"),
    ('[variants]\nenabled = "yes"\n', "variants.enabled: expected true or false"),
    ('[variant]\nenabled = true\n', "unknown section 'variant'"),
    ('[variants]\nenabled = true\nsecret_env = "CVGRADE_TEST_UNSET_SECRET"\n', "CVGRADE_TEST_UNSET_SECRET is not set"),
    ('[variants\n', "cvgrade.toml"),
])
def test_a_broken_course_config_is_refused_with_its_file(tmp_path, monkeypatch, config, message):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("CVGRADE_TEST_UNSET_SECRET", raising=False)
    (tmp_path / "cvgrade.toml").write_text(config, encoding="utf-8")
    result = CliRunner().invoke(main, ["key", "--student", "alice"])
    assert result.exit_code == 2 and message in result.output and "Traceback" not in result.output


def test_the_secret_may_come_from_the_environment(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "cvgrade.yaml").write_text("variants:\n  enabled: true\n  secret_env: CVGRADE_TEST_SECRET\n",
                                           encoding="utf-8")
    monkeypatch.setenv("CVGRADE_TEST_SECRET", SECRET)
    from_env = [e.as_dict() for e in api.key(student="alice")]
    (tmp_path / "cvgrade.yaml").unlink()
    (tmp_path / "cvgrade.toml").write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n', encoding="utf-8")
    assert from_env == [e.as_dict() for e in api.key(student="alice")]


def test_sheet_shows_the_students_numbers_and_writes_a_template(course, tmp_path):
    result = CliRunner().invoke(main, ["sheet", "--student", "alice", "--output", str(tmp_path / "s.md"),
                                       "--answers", str(tmp_path / "answers.yaml")])
    assert result.exit_code == 0, result.output
    sheet = (tmp_path / "s.md").read_text(encoding="utf-8")
    alice = {entry.exercise.id: entry for entry in api.key(student="alice")}
    f = alice["1a"].drawn["f"]
    assert f"Let $f = {f}$" in sheet and "{{" not in sheet
    template = yaml.safe_load((tmp_path / "answers.yaml").read_text(encoding="utf-8"))
    assert template["student"] == "alice"
    assert set(template["answers"]) == set(alice)
    assert set(template["answers"]["1d"]) == {"homogeneous", "another"}
    assert set(template["answers"]["1h"]) == {"M", "K", "I", "0"}
    # a filled-in answers file is never overwritten without --force
    again = CliRunner().invoke(main, ["sheet", "--student", "alice", "--output", str(tmp_path / "s.md"),
                                      "--answers", str(tmp_path / "answers.yaml")])
    assert again.exit_code == 2 and "exists" in again.output


def test_sheet_as_html_has_math_and_escapes_the_student_id(course, tmp_path):
    result = CliRunner().invoke(main, ["sheet", "--student", "<b>eve</b>", "--format", "html", "--output",
                                       str(tmp_path / "s.html"), "--answers", str(tmp_path / "a.yaml")])
    assert result.exit_code == 0, result.output
    page = (tmp_path / "s.html").read_text(encoding="utf-8")
    assert "<math" in page and "<b>eve</b>" not in page and "&lt;b&gt;eve&lt;/b&gt;" in page


def test_a_student_id_not_on_the_roster_is_warned_about(course, tmp_path):
    graded = api.submit(answers=write_answers(tmp_path / "a.yaml", "alcie", {"1a": [1, 2]}))
    assert any("'alcie' is not on the class roster" in warning for warning in graded.warnings)
    graded = api.submit(answers=write_answers(tmp_path / "b.yaml", "alice", {"1a": [1, 2]}))
    assert not any("roster" in warning for warning in graded.warnings)


@pytest.mark.slow
def test_the_lecture_set_draws_sound_variants_too():
    checks = api.check_variants(exercises=api.paths.bundled("exercises") / "lecture-12", samples=30)
    assert [(check.exercise_id, check.problems) for check in checks if check.problems] == []
    assert sum(check.samples == 30 for check in checks) >= 15


BUNDLED_SETS = ("assignment-1", "lecture-12")


def drawn_specs() -> list[tuple[str, str]]:
    """(set, spec id) of every bundled spec that draws parameters, read from the files themselves."""
    found = []
    for name in BUNDLED_SETS:
        for path in sorted((api.paths.bundled("exercises") / name).glob("*.yaml")):
            rules = yaml.safe_load(path.read_text(encoding="utf-8")).get("variants") or {}
            if rules.get("draw") and not rules.get("fixed"):
                found.append((name, path.stem))
    return found


@pytest.fixture(scope="module")
def bundled_sets() -> dict[str, dict]:
    folder = api.paths.bundled("exercises")
    return {name: {exercise.id: exercise for exercise in api.load_assignment(exercises=folder / name)}
            for name in BUNDLED_SETS}


def test_the_specs_compared_below_are_every_varying_spec(bundled_sets):
    varying = [(name, exercise_id) for name, bank in bundled_sets.items()
               for exercise_id, exercise in bank.items() if exercise.variants is not None and exercise.variants.varies]
    assert sorted(drawn_specs()) == sorted(varying) and len(varying) >= 30


def value_equal(ours, theirs) -> bool:
    """Whether two expected-answer values are the same values, whatever the form SymPy left them in."""
    if isinstance(ours, dict) or isinstance(theirs, dict):
        return (isinstance(ours, dict) and isinstance(theirs, dict) and ours.keys() == theirs.keys()
                and all(value_equal(ours[key], theirs[key]) for key in ours))
    if isinstance(ours, tuple):
        return isinstance(theirs, tuple) and len(ours) == len(theirs) and all(map(value_equal, ours, theirs))
    if isinstance(ours, sympy.MatrixBase):
        return (isinstance(theirs, sympy.MatrixBase) and ours.shape == theirs.shape
                and all(map(value_equal, list(ours), list(theirs))))
    if isinstance(ours, Product):
        return (isinstance(theirs, Product) and len(ours.factors) == len(theirs.factors)
                and all((a.name, a.inverse, a.transpose) == (b.name, b.inverse, b.transpose)
                        and value_equal(a.args, b.args) for a, b in zip(ours.factors, theirs.factors)))
    if isinstance(ours, sympy.Expr) and isinstance(theirs, sympy.Expr):
        return ours == theirs or sympy.simplify(ours - theirs) == 0
    return ours == theirs


def test_value_equal_tells_forms_from_values():
    root2 = sympy.sqrt(2)
    assert value_equal((sympy.Integer(1), root2 / 2), (sympy.Integer(1), 1 / root2))
    assert value_equal({"M": sympy.ImmutableMatrix([[sympy.cos(sympy.pi / 4)]])},
                       {"M": sympy.ImmutableMatrix([[root2 / 2]])})
    assert not value_equal((sympy.Integer(1), root2), (sympy.Integer(1), root2 + 1))
    assert not value_equal(sympy.ImmutableMatrix([[1, 2]]), sympy.ImmutableMatrix([[1], [2]]))
    assert not value_equal({"a": sympy.Integer(1)}, {"b": sympy.Integer(1)})


@pytest.mark.parametrize(("set_name", "exercise_id"), drawn_specs(), ids=lambda value: value)
def test_a_templated_variant_equals_the_same_variant_solved_from_scratch(bundled_sets, set_name, exercise_id):
    exercise = bundled_sets[set_name][exercise_id]
    for student in ("alice", "bob", "carol"):
        templated = for_student(exercise, student, SECRET)  # the key's path: the template, substituted
        scratch = variant(exercise, student=student, secret=SECRET)  # no template: solved for these numbers
        assert templated.drawn == scratch.drawn and templated.drawn
        assert value_equal(templated.solution.expected, scratch.solution.expected), student
        assert templated.solution.mistakes.keys() == scratch.solution.mistakes.keys()
        for name in scratch.solution.mistakes:
            assert value_equal(templated.solution.mistakes[name], scratch.solution.mistakes[name]), (student, name)
