"""No output a student sees holds the course secret, a classmate's numbers or a classmate's id, and a
weak secret is refused with the name of the setting that gave it."""

from __future__ import annotations

import base64
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader import api
from cvgrader.core import formatting
from cvgrader.cli import main
from cvgrader.io.course import CourseConfigError, load_course
from cvgrader.outputs.writers import WRITERS

from hostile import cvgrade

SECRET = "Zq8-course-secret-Xv3Lm9Pw2Kd7"
ROSTER = ("alice", "bob", "carol")


def course(folder: Path) -> Path:
    config = folder / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster = {list(ROSTER)!r}\n'
                      .replace("'", '"'), encoding="utf-8")
    return config


def key_texts(student: str, config: Path) -> dict[str, set[str]]:
    """Per exercise, every form of the student's expected answers and drawn numbers as text."""
    texts: dict[str, set[str]] = {}
    for entry in api.key(student=student, config=config):
        forms = {str(value) for value in entry.drawn.values()}
        for described in formatting.describe_solution(entry.exercise, entry.expected).values():
            forms |= {described["text"], described["latex"], str(described["decimal"])}
        texts[entry.exercise.id] = forms
    return texts


def test_no_output_holds_the_secret_or_a_classmates_numbers(tmp_path, monkeypatch):
    config = course(tmp_path)
    cache = tmp_path / "cache"
    monkeypatch.setenv("CVGRADER_CACHE_DIR", str(cache))
    monkeypatch.delenv("CVGRADER_NO_CACHE", raising=False)
    mine, theirs = key_texts("alice", config), key_texts("bob", config)
    # A classmate's value that is also one of alice's own (or a short number anyone might write) says nothing.
    # and neither does one every student's sheet prints (an example in a hint): carol's sheet shows those.
    third = api.sheet(student="carol", config=config)
    generic = third.text + third.answers_template + api.sheet(student="carol", config=config, format="html").text
    telling = {text for exercise, forms in theirs.items() for text in forms
               if len(text) >= 6 and text not in generic
               and not any(text in own or own in text for forms_ in mine.values() for own in forms_ if len(own) >= 6)}
    assert len(telling) >= 10, "the test needs numbers that differ between the two students"

    answers = tmp_path / "answers.yaml"
    answers.write_text("student: alice\nanswers:\n  1a: [1, 2]\n  2a: nonsense(\n  1g: up_to_scale\n",
                       encoding="utf-8")
    outputs = {"html": "report.html", "json": "results.json", "junit": "junit.xml", "gradescope": "gs.json",
               "summary": "summary.md", "annotations": "annotations.txt", "classroom": "classroom.txt",
               "table": "table.txt"}
    api.submit(answers=answers, config=config, outputs={name: tmp_path / file for name, file in outputs.items()})
    runner = CliRunner()
    monkeypatch.chdir(tmp_path)
    printed = [runner.invoke(main, ["submit", str(answers), "--config", str(config), "--report", "none",
                                    "--json", "-"]),
               runner.invoke(main, ["submit", str(answers), "--config", str(config), "--report", "none",
                                    "--student", "bob"]),  # refused: the file says alice
               runner.invoke(main, ["sheet", "--student", "alice", "--config", str(config), "--format", "html",
                                    "--answers", "template.yaml"]),
               runner.invoke(main, ["sheet", "--student", "alice", "--config", str(config), "--force"])]
    assert [result.exit_code for result in printed] == [0, 2, 0, 0]

    seen = {path.name: path.read_bytes() for path in tmp_path.rglob("*") if path.is_file() and path.name != "cvgrade.toml"}
    seen |= {f"printed {n}": (result.stdout + result.stderr).encode() for n, result in enumerate(printed)}
    assert {"sheet-alice.md", "sheet-alice.html", "template.yaml", "results.json"} <= set(seen)
    assert any(name.endswith(".pickle") for name in seen), "the cache was written, and is searched"
    for name, data in seen.items():
        assert SECRET.encode() not in data, name
        leaked = [text for text in telling if text.encode() in data]
        assert not leaked, (name, leaked)


def test_the_search_would_find_a_classmates_numbers(tmp_path):
    """The other half of the test above: bob's own sheet holds the numbers it looks for."""
    config = course(tmp_path)
    mine, theirs = key_texts("alice", config), key_texts("bob", config)
    sheet = api.sheet(student="bob", config=config).text
    found = {text for forms in theirs.values() for text in forms if text in sheet and len(text) >= 2}
    assert found - {text for forms in mine.values() for text in forms}


@pytest.mark.slow
@pytest.mark.parametrize(("settings", "environ", "message"), [
    ('secret = "short"', {}, "variants.secret is too short; use at least 16 characters"),
    ('secret = ""', {}, "variants.secret is empty; use at least 16 characters"),
    ('secret_env = "CVG_TEST_SECRET"', {"CVG_TEST_SECRET": "short"},
     "variants.secret_env (the environment variable CVG_TEST_SECRET) is too short; use at least 16 characters"),
    ('secret_env = "CVG_TEST_SECRET"', {"CVG_TEST_SECRET": ""},
     "variants.secret_env (the environment variable CVG_TEST_SECRET) is empty"),
    ('secret_env = "CVG_TEST_SECRET"', {}, "variants.secret_env: the environment variable CVG_TEST_SECRET is not set"),
])
def test_a_weak_secret_is_refused_naming_the_setting_used(tmp_path, monkeypatch, settings, environ, message):
    monkeypatch.delenv("CVG_TEST_SECRET", raising=False)
    for name, value in environ.items():
        monkeypatch.setenv(name, value)
    config = tmp_path / "cvgrade.toml"
    config.write_text(f"[variants]\nenabled = true\n{settings}\n", encoding="utf-8")
    with pytest.raises(CourseConfigError) as caught:
        load_course(config)
    assert message in str(caught.value)
    assert "short" not in str(caught.value).replace("too short", "")  # the value itself is never shown
    answers = tmp_path / "answers.yaml"
    answers.write_text("student: alice\nanswers: {}\n", encoding="utf-8")
    process = cvgrade(["submit", str(answers), "--config", str(config), "--report", "none"], cwd=tmp_path, **environ)
    assert process.returncode == 2 and message in process.stderr


CLASSMATE = "Kbx-classmate-73"  # an id no other text of the outputs could hold by chance


def test_no_output_a_student_sees_names_a_classmate_the_answers_are_right_for(tmp_path, monkeypatch):
    config = tmp_path / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster = ["alice", "{CLASSMATE}"]\n',
                      encoding="utf-8")
    theirs = {entry.exercise.id: entry.expected for entry in api.key(student=CLASSMATE, config=config)}
    answers = tmp_path / "answers.yaml"
    # alice hands in her classmate's right answers of two exercises whose numbers vary
    written = {exercise: [str(value) for value in theirs[exercise]] for exercise in ("1a", "2c")}
    answers.write_text(json.dumps({"student": "alice", "answers": written}), encoding="utf-8")
    files = {name: tmp_path / f"out-{name}.txt" for name in WRITERS}
    graded = api.submit(answers=answers, config=config, outputs=files)
    # The premise: the copy check found the classmate, for the instructor.
    assert {item.exercise.id for item in graded.items if item.matches_variant_of == (CLASSMATE,)} == {"1a", "2c"}
    assert set(files) >= {"html", "json", "table", "junit", "gradescope", "classroom", "summary", "annotations"}

    shown = {name: path.read_text(encoding="utf-8") for name, path in files.items()}
    shown["classroom (decoded)"] = base64.b64decode(shown["classroom"].strip().split("=", 1)[1]).decode("utf-8")
    monkeypatch.chdir(tmp_path)
    printed = CliRunner().invoke(main, ["submit", str(answers), "--config", str(config), "--report", "none",
                                        "--json", "-"])
    assert printed.exit_code == 0, printed.output
    shown["printed"] = printed.stdout + printed.stderr
    for name, text in shown.items():
        assert CLASSMATE not in text, name
    assert "alice" in shown["json"] and json.loads(shown["json"])["items"]  # the search reads real outputs

    # Only an instructor's run, asked for, names them.
    for_instructor = CliRunner().invoke(main, ["submit", str(answers), "--config", str(config), "--report", "none",
                                               "--json", "-", "--instructor"])
    items = json.loads(for_instructor.stdout)["items"]
    assert {item["id"]: item.get("matches_variant_of") for item in items if item["id"] in ("1a", "2c")} \
        == {"1a": [CLASSMATE], "2c": [CLASSMATE]}
