"""One Bank, loaded in one place and passed down: no memo in module globals, every cache bounded,
and a fixed course extension graded with its new key by submit, grade and regrade alike."""

from __future__ import annotations

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.api import Assignment, AnswersError
from cvgrader.core.memo import BoundedMemo, IdentityMemo
from cvgrader.core.results import Status
from cvgrader.io import paths
from cvgrader.io.course import Course
from cvgrader.io.yamlio import load_file
from cvgrader.spec import extensions
from cvgrader.spec.bank import Bank, load_bank
from test_extension_points import COURSE_KINDS, MIDPOINT_SPEC

PACKAGE = Path(api.__file__).resolve().parents[1]
KEY = paths.bundled("solutions") / "assignment-1.yaml"

# --- no memo in module globals -----------------------------------------------------------------

_MUTATORS = {"pop", "popitem", "setdefault", "update", "clear", "append", "add", "move_to_end", "__setitem__"}


def _module_memos(path: Path) -> list[str]:
    """Module-level dicts, lists or sets that the module's functions write into: state on the side."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    containers = set()
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
        value = getattr(node, "value", None)
        made = isinstance(value, (ast.Dict, ast.List, ast.Set)) or (
            isinstance(value, ast.Call) and getattr(value.func, "id", getattr(value.func, "attr", ""))
            in {"dict", "list", "set", "OrderedDict", "defaultdict"})
        containers |= {target.id for target in targets if isinstance(target, ast.Name) and made}
    written = []
    for function in (node for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))):
        for inner in ast.walk(function):
            if isinstance(inner, (ast.Assign, ast.AugAssign)):
                for target in getattr(inner, "targets", [getattr(inner, "target", None)]):
                    if isinstance(target, ast.Subscript) and isinstance(target.value, ast.Name) \
                            and target.value.id in containers:
                        written.append(f"{path.relative_to(PACKAGE)}:{inner.lineno}: {target.value.id}[...] =")
            elif isinstance(inner, ast.Call) and isinstance(inner.func, ast.Attribute) \
                    and isinstance(inner.func.value, ast.Name) and inner.func.value.id in containers \
                    and inner.func.attr in _MUTATORS:
                written.append(f"{path.relative_to(PACKAGE)}:{inner.lineno}: {inner.func.value.id}.{inner.func.attr}()")
    return written


# A warning printed once per process is about that process's output, not a remembered result.
SAID_ONCE = {"io/cachedir.py": "_warned"}


def test_no_module_keeps_a_memo_in_its_globals() -> None:
    found = [line for path in sorted(PACKAGE.rglob("*.py")) for line in _module_memos(path)
             if not (str(path.relative_to(PACKAGE)) in SAID_ONCE
                     and f" {SAID_ONCE[str(path.relative_to(PACKAGE))]}" in line)]
    assert not found, "module-level containers written by functions (keep them in the object that asks):\n" + \
        "\n".join(found)


def test_the_memo_walk_sees_a_module_level_memo(tmp_path: Path) -> None:
    probe = PACKAGE / "_probe_for_the_memo_walk.py"
    try:
        probe.write_text("_SEEN = {}\n\ndef f(x):\n    _SEEN[id(x)] = x\n    _SEEN.pop(1)\n", encoding="utf-8")
        assert len(_module_memos(probe)) == 2
    finally:
        probe.unlink()


def test_object_ids_are_memo_keys_only_where_the_entry_holds_its_object() -> None:
    # id() is a key only in IdentityMemo, whose entries hold their argument (an id cannot be reused
    # while its entry lives), and in an instance that holds what it keys.
    users = sorted(str(path.relative_to(PACKAGE)) for path in PACKAGE.rglob("*.py")
                   if re.search(r"(?<![\w.])(?<!def )id\(", path.read_text(encoding="utf-8")))
    assert users == ["batch/classexport.py", "core/memo.py"]


def test_memos_are_bounded_and_an_identity_memo_holds_its_argument() -> None:
    memo: BoundedMemo[int, int] = BoundedMemo(3)
    for key in range(10):
        memo.get_or_make(key, lambda key=key: key * key)
    assert len(memo) == 3
    assert memo.get_or_make(9, lambda: -1) == 81  # kept: among the last three
    assert memo.get_or_make(0, lambda: -1) == -1  # dropped long ago
    with pytest.raises(ValueError):
        BoundedMemo(0)
    held = IdentityMemo(2)
    made = []
    first, second = [1], [1]  # equal but distinct: an identity memo tells them apart
    assert held.get_or_make(first, lambda value: made.append(value) or "a") == "a"
    assert held.get_or_make(second, lambda value: made.append(value) or "b") == "b"
    assert held.get_or_make(first, lambda value: "again") == "a" and len(made) == 2


def test_the_report_renderer_memos_are_bounded() -> None:
    from cvgrader.outputs.report.html import ReportRenderer

    renderer = ReportRenderer()
    graded = Assignment.load().grade(load_file(KEY).data["answers"], student="jdoe")
    first = renderer.render(graded)
    assert renderer.render(graded) == first
    assert 0 < len(renderer._sections) <= ReportRenderer.SECTIONS_AT_MOST


# --- one Bank ----------------------------------------------------------------------------------

def test_the_bank_holds_each_exercise_with_its_solution_and_template() -> None:
    bank = load_bank()
    assert isinstance(bank, Bank) and len(bank) == 37 and bank[0] is bank.exercises[0]
    assert set(bank.solutions) == {exercise.id for exercise in bank}
    assert bank.key_file is not None and bank.key_file.name == "assignment-1.yaml"
    varying = [exercise for exercise in bank if exercise.id in bank.templates]
    assert varying and all(bank.template(exercise) is bank.templates[exercise.id] for exercise in varying)
    assert len(bank.fingerprint) == 64


def test_an_assignment_grades_an_answers_dict_as_submit_grades_the_file(tmp_path: Path) -> None:
    answers = load_file(KEY).data["answers"]
    graded = Assignment.load().grade(answers, student="jdoe")
    submitted = api.submit(answers=KEY, outputs={})
    assert [(item.exercise.id, item.status, item.score) for item in graded.items] == \
           [(item.exercise.id, item.status, item.score) for item in submitted.items]
    assert graded.score == graded.max_score == 60 and graded.title == "Assignment 1"
    wrong = Assignment.load().grade({**answers, "1a": [1, 2]}, student="jdoe")
    assert next(item for item in wrong.items if item.exercise.id == "1a").status is Status.INCORRECT


def test_an_assignment_gives_a_students_key_and_sheet() -> None:
    assignment = Assignment.load()
    assert [entry.expected for entry in assignment.key()] == [entry.expected for entry in api.key()]
    sheet = assignment.sheet("jdoe")
    assert "jdoe" in sheet.answers_template and "1a" in sheet.answers_template
    assert sheet.text == api.sheet(student="jdoe").text


def _nested(depth: int) -> list:
    value: list = [1]
    for _ in range(depth):
        value = [value]
    return value


@pytest.mark.parametrize("answers, message", [
    ([["1a", 1]], "mapping"),
    ({"1a": object()}, "not object"),
    ({"1a": {1, 2}}, "not set"),
    ({"1a": {(1, 2): 3}}, "key must be text"),
    ({"1a": _nested(40)}, "nested more than"),
    ({"1a": [0] * 60_000}, "more than 50,000 values"),
])
def test_an_answers_dict_that_no_answers_file_could_hold_is_refused(answers: object, message: str) -> None:
    with pytest.raises(AnswersError, match=message):
        Assignment.load().grade(answers, student="jdoe")  # type: ignore[arg-type]


# --- extensions: fingerprinted, reported every time ---------------------------------------------

def test_a_failing_installed_extension_is_reported_every_time_with_its_name(monkeypatch: pytest.MonkeyPatch) -> None:
    class Broken:
        name, value, module = "broken-plugin", "broken_plugin_kinds", "broken_plugin_kinds"

        def load(self) -> object:
            raise ImportError("no module named broken_plugin_kinds")

    monkeypatch.setattr(extensions.importlib.metadata, "entry_points",
                        lambda group: [Broken()] if group == "cvgrader.kinds" else [])
    for _ in range(3):  # not only the first time: a later call must not skip it silently
        with pytest.raises(extensions.ExtensionError, match="installed extension 'broken-plugin'"):
            extensions.load_extensions(Course())


# The course's midpoint kind of the extension tests, with a bug: the sum where the half of it belongs.
FIXED_KIND = COURSE_KINDS
BUGGY_KIND = COURSE_KINDS.replace("(x + y) / 2 for", "(x + y) for")
# Its spec without the mistakes: the buggy key would make the summed mistake the answer itself.
SPEC = MIDPOINT_SPEC.split("mistakes:")[0]


@pytest.mark.slow
def test_a_fixed_extension_is_graded_with_its_new_key_by_submit_grade_and_regrade(tmp_path: Path) -> None:
    course = tmp_path / "course"
    (course / "set").mkdir(parents=True)
    (course / "course_kinds.py").write_text(BUGGY_KIND, encoding="utf-8")
    (course / "cvgrade.toml").write_text('extensions = ["course_kinds"]\n', encoding="utf-8")
    (course / "set" / "m1.yaml").write_text(SPEC, encoding="utf-8")
    submissions = course / "submissions"
    submissions.mkdir()
    (submissions / "ada.yaml").write_text("answers:\n  m1: [1.5, 0.5]\n", encoding="utf-8")
    (course / "answers.yaml").write_text("answers:\n  m1: [1.5, 0.5]\n", encoding="utf-8")
    env = {"CVGRADER_CACHE_DIR": str(tmp_path / "cache")}

    def cvgrade(*args: str) -> subprocess.CompletedProcess[str]:
        # A new process each time, as a course runs it: a kind's registration is global.
        import os

        return subprocess.run([sys.executable, "-m", "cvgrader", *args], cwd=course, capture_output=True, text=True,
                              env={**os.environ, **env})

    def submitted_status() -> str:
        run = cvgrade("submit", "answers.yaml", "--exercises", "set", "--json", "-", "--report", "none", "--force")
        assert run.returncode == 0, run.stderr
        return json.loads(run.stdout)["items"][0]["status"]

    def score_of(student: str) -> float:
        rows = (course / "out" / "grades.csv").read_text(encoding="utf-8").splitlines()
        header = rows[0].split(",")
        row = next(line.split(",") for line in rows[1:] if line.split(",")[0] == student)
        return float(row[header.index("total")])

    assert submitted_status() == "incorrect"  # the buggy solver's key is (3, 1)
    graded = cvgrade("grade", "submissions", "--exercises", "set", "--out", "out")
    assert graded.returncode == 0, graded.stderr
    assert score_of("ada") == 0

    (course / "course_kinds.py").write_text(FIXED_KIND, encoding="utf-8")
    assert submitted_status() == "correct"  # not the cached bank of the buggy solver
    (submissions / "bea.yaml").write_text("answers:\n  m1: [1.5, 0.5]\n", encoding="utf-8")
    again = cvgrade("grade", "submissions", "--exercises", "set", "--out", "out")
    assert again.returncode == 0, again.stderr
    assert score_of("bea") == 1  # a new submission is graded with the fixed key
    assert "the exercises changed" in again.stdout + again.stderr  # and ada's old grade is named as old
    regraded = cvgrade("regrade", "--db", "out/gradebook.sqlite", "--yes")
    assert regraded.returncode == 0, regraded.stderr
    assert score_of("ada") == 1
