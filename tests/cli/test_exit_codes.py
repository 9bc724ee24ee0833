"""Every error cvgrader raises has one base and one exit code, the same in every command; a bug of its own exits 3."""

from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

import cvgrader
from cvgrader import api
from cvgrader.cli import main
from cvgrader.core.errors import CvgraderError, ExitCode

ROOT = Path(__file__).resolve().parents[2]
BUNDLED = ROOT / "exercises" / "assignment-1"


def _all_error_classes() -> list[type[CvgraderError]]:
    for module in pkgutil.walk_packages(cvgrader.__path__, "cvgrader."):
        if module.name != "cvgrader.__main__":
            try:
                importlib.import_module(module.name)
            except ModuleNotFoundError as missing:  # an optional extra not installed (the server's, dask)
                if (missing.name or "").startswith("cvgrader"):
                    raise
    found, todo = [], [CvgraderError]
    while todo:
        for sub in todo.pop().__subclasses__():
            found.append(sub)
            todo.append(sub)
    return sorted(set(found), key=lambda cls: f"{cls.__module__}.{cls.__qualname__}")


def _sample(cls: type[CvgraderError]) -> CvgraderError:
    """An instance of `cls` as cvgrader raises it, located where the class has a file to point at."""
    from cvgrader.spec import Problem

    samples = {
        "SpecError": lambda: cls([Problem("exercises/set/2d.yaml", 7, "params.angle", "expected a number"),
                                  Problem("exercises/set/3d.yaml", 2, "kind", "unknown kind")]),
        "AnswersFileError": lambda: cls("answers.yaml", 3, "expected a mapping"),
        "YamlError": lambda: cls("a tab where YAML wants spaces", 4),
        "_OverBudget": lambda: cls("too many values", 9),
        "ReviewError": lambda: cls(["review.csv:2: score 'x' is not a number", "review.csv:3: score 9 is outside"],
                                   path="review.csv"),
        "FormulaProblem": lambda: cls("cannot evaluate f/0", ("answer", "formula")),
        "ShardError": lambda: cls(["shard-1.sqlite: attempt 3 names bob but was drawn for ann"]),
    }
    made = samples.get(cls.__name__)
    return made() if made is not None else cls(f"a {cls.__name__} for the test", path="somewhere.yaml", line=5)


ERRORS = _all_error_classes()


def test_every_error_class_has_the_one_base_and_a_code_that_means_one_thing() -> None:
    names = {cls.__name__ for cls in ERRORS}
    # The errors issue 17 counted under 22 bases, each now a CvgraderError.
    assert names >= {"SpecError", "CourseConfigError", "ExtensionError", "AnswersFileError", "OutputError",
                     "ClassOutputError", "RosterError", "GradebookError", "GradebookBusy", "DiscoveryError",
                     "ReviewError", "IdentityError", "GradescopeError", "SkeletonError", "VariantError", "YamlError",
                     "ValueProblem", "FormulaProblem", "ShapeError", "RegistryError"}
    assert {cls.exit_code for cls in ERRORS} == {ExitCode.UNUSABLE, ExitCode.BUSY}
    assert [cls.__name__ for cls in ERRORS if cls.exit_code is ExitCode.BUSY] == ["GradebookBusy"]


def test_an_error_carries_its_file_and_line() -> None:
    spec = _sample(next(cls for cls in ERRORS if cls.__name__ == "SpecError"))
    assert (spec.path, spec.line, spec.location) == ("exercises/set/2d.yaml", 7, "exercises/set/2d.yaml:7")
    answers = _sample(next(cls for cls in ERRORS if cls.__name__ == "AnswersFileError"))
    assert (answers.path, answers.line) == ("answers.yaml", 3) and str(answers) == "answers.yaml:3: expected a mapping"


def test_a_broken_course_config_is_located_at_its_file(tmp_path: Path) -> None:
    from cvgrader.io.course import CourseConfigError, load_course

    config = tmp_path / "cvgrade.yaml"
    config.write_text("variants:\n  enabled: true\n  secret: [unclosed\n", encoding="utf-8")
    with pytest.raises(CourseConfigError) as refused:
        load_course(config)
    assert refused.value.path is not None and refused.value.path.endswith("cvgrade.yaml") and refused.value.line


# Each command, and the api function it calls: the error is raised from there.
COMMANDS = {
    "key": ("key", lambda tmp: ["key"]),
    "submit": ("submit", lambda tmp: ["submit", str(tmp / "answers.yaml"), "--report", "none"]),
    "grade": ("grade", lambda tmp: ["grade", str(tmp), "--out", str(tmp / "out"), "--quiet"]),
    "regrade": ("regrade", lambda tmp: ["regrade", "--db", str(tmp / "gradebook.sqlite")]),
}


@pytest.mark.parametrize("error_class", ERRORS, ids=[cls.__name__ for cls in ERRORS])
def test_the_same_error_gives_the_same_code_and_message_in_every_command(tmp_path: Path, monkeypatch, error_class):
    (tmp_path / "answers.yaml").write_text("answers: {}\n", encoding="utf-8")
    (tmp_path / "gradebook.sqlite").write_bytes(b"")
    error = _sample(error_class)
    codes = {}
    for command, (function, arguments) in COMMANDS.items():
        def refuse(**_: object) -> None:
            raise error

        monkeypatch.setattr(api, function, refuse)
        result = CliRunner().invoke(main, arguments(tmp_path))
        codes[command] = result.exit_code
        assert "Traceback" not in result.output and "fault of its own" not in result.output, (command, result.output)
        for line in error.lines():
            assert line in result.stderr, (command, result.stderr)
    assert set(codes.values()) == {int(error_class.exit_code)}, codes


def _broken_bank(tmp_path: Path) -> Path:
    bank = tmp_path / "bank"
    bank.mkdir()
    (bank / "2d.yaml").write_text("id: 2d\nkind: nonsense\n", encoding="utf-8")
    return bank


@pytest.mark.parametrize("setup, commands, code", [
    # a course config that cannot be used, met by any command that reads it
    ("config", [["validate", "{bank}"], ["key"], ["submit", "{answers}", "--report", "none"],
                ["sheet", "--student", "ann", "--output", "{tmp}/s.md", "--answers", "{tmp}/a.yaml"],
                ["grade", "{answers}", "--out", "{tmp}/out", "--quiet"]], 2),
    # a bank whose specs do not load, met by the commands that need it loaded
    ("bank", [["key", "--exercises", "{broken}"], ["submit", "{answers}", "--exercises", "{broken}", "--report",
                                                     "none"],
              ["schema", "--answers", "--exercises", "{broken}"], ["check-variants", "{broken}"],
              ["grade", "{answers}", "--out", "{tmp}/out", "--exercises", "{broken}", "--quiet"]], 2),
    # an output that would overwrite a person's file
    ("output", [["submit", "{answers}", "--report", "{tmp}/mine.html"],
                ["sheet", "--student", "ann", "--output", "{tmp}/mine.html", "--answers", "{tmp}/a.yaml"],
                ["preview", str(BUNDLED / "2a.yaml"), "--output", "{tmp}/mine.html"]], 2),
    # a file that is not a gradebook
    ("gradebook", [["regrade", "--db", "{tmp}/mine.html"], ["review", "export", "--db", "{tmp}/mine.html", "--out",
                                                            "{tmp}/review.csv"]], 2),
])
def test_a_real_error_exits_with_its_code_from_every_command_that_meets_it(tmp_path, monkeypatch, setup, commands,
                                                                            code):
    monkeypatch.chdir(tmp_path)
    answers = tmp_path / "answers.yaml"
    answers.write_text("student: ann\nanswers:\n  2a: [1, 2]\n", encoding="utf-8")
    (tmp_path / "mine.html").write_text("<p>my own page</p>\n", encoding="utf-8")
    if setup == "config":
        (tmp_path / "cvgrade.toml").write_text("[variants]\nenabled = true\n", encoding="utf-8")
    fill = {"bank": str(BUNDLED), "broken": str(_broken_bank(tmp_path)), "answers": str(answers), "tmp": str(tmp_path)}
    for command in commands:
        result = CliRunner().invoke(main, [part.format(**fill) for part in command])
        assert result.exit_code == code, (command, result.output)
        assert "Traceback" not in result.output and "fault of its own" not in result.output, (command, result.output)
    assert (tmp_path / "mine.html").read_text(encoding="utf-8") == "<p>my own page</p>\n"


BATCH = {
    "grade": ("cvgrader.batch.grade_class", lambda tmp: ["grade", str(tmp / "in"), "--out", str(tmp / "out"),
                                                         "--quiet"], "out"),
    "regrade": ("cvgrader.batch.regrade.regrade", lambda tmp: ["regrade", "--db", str(tmp / "book" / "gradebook.sqlite")],
                "book"),
    "merge": ("cvgrader.batch.merge.merge", lambda tmp: ["merge", str(tmp / "in"), "--out", str(tmp / "out")], "out"),
}


@pytest.mark.parametrize("command", list(BATCH))
@pytest.mark.parametrize("bug", [ValueError("a bug that looks like bad input"), KeyError("items"),
                                 ZeroDivisionError("division by zero")], ids=["ValueError", "KeyError", "ZeroDivision"])
def test_a_bug_in_a_batch_command_exits_3_with_its_traceback_beside_the_gradebook(tmp_path, monkeypatch, command,
                                                                                    bug):
    target, arguments, folder = BATCH[command]
    (tmp_path / "in").mkdir()
    (tmp_path / "book").mkdir()
    (tmp_path / "book" / "gradebook.sqlite").write_bytes(b"")
    module, name = target.rsplit(".", 1)

    def broken(**_: object) -> None:
        raise bug

    monkeypatch.setattr(importlib.import_module(module), name, broken)
    result = CliRunner().invoke(main, arguments(tmp_path))
    assert result.exit_code == 3, result.output
    message = result.stderr.strip()
    assert len(message.splitlines()) == 1 and "fault of its own, not of your input" in message, message
    saved = Path(re.search(r"its traceback is saved in (\S+):", message).group(1))
    assert saved.parent == tmp_path / folder and saved.is_file()
    text = saved.read_text(encoding="utf-8")
    assert "Traceback" in text and type(bug).__name__ in text and f"cvgrade {command} failed" in text


def test_a_bug_elsewhere_leaves_its_traceback_in_the_users_log_folder(tmp_path, monkeypatch, private_folders):
    def broken(**_: object) -> None:
        raise AttributeError("'NoneType' object has no attribute 'expected'")

    monkeypatch.setattr(api, "key", broken)
    result = CliRunner().invoke(main, ["key"])
    assert result.exit_code == 3 and "fault of its own" in result.stderr
    saved = Path(re.search(r"its traceback is saved in (\S+):", result.stderr).group(1))
    assert saved.is_relative_to(private_folders.home) and "AttributeError" in saved.read_text(encoding="utf-8")


@pytest.mark.slow  # grade loads the bank before it meets the lock
def test_a_gradebook_another_run_holds_exits_4_in_grade_and_regrade(tmp_path: Path) -> None:
    fcntl = pytest.importorskip("fcntl")
    from cvgrader.batch import Gradebook

    db = tmp_path / "out" / "gradebook.sqlite"
    db.parent.mkdir()
    with Gradebook.open(db):
        pass
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "ann.yaml").write_text("answers: {}\n", encoding="utf-8")
    with (tmp_path / "out" / "gradebook.sqlite.lock").open("a+", encoding="utf-8") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as another run holds it
        held.write("pid 1, since now\n")
        held.flush()
        for command in (["grade", str(tmp_path / "in"), "--out", str(tmp_path / "out"), "--quiet"],
                        ["regrade", "--db", str(db), "--yes"]):
            result = CliRunner().invoke(main, command)
            assert result.exit_code == 4 and "in use by another cvgrade run" in result.stderr, (command, result.output)


def test_the_exit_codes_page_lists_every_code_with_its_name() -> None:
    page = (ROOT / "docs" / "exit-codes.md").read_text(encoding="utf-8")
    for code in ExitCode:
        assert f"| {code.value} | `{code.name}` |" in page, code
