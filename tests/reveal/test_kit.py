"""The student kit: sheets for a roster, and a key-less bank that reads answers but cannot tell right from wrong."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from cvgrader import api
from cvgrader.core.formatting import describe_solution

pytestmark = pytest.mark.slow  # a kit for a few students, and cvgrade as a process

SECRET = "kit-test-secret-0123456789"
STUDENTS = ("ann", "bob", "cat")


@pytest.fixture(scope="module")
def kit(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    root = tmp_path_factory.mktemp("kit")
    config = root / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[deadline]\n'
                      "due = 2027-03-01T23:59:00+01:00\n", encoding="utf-8")
    roster = root / "roster.csv"
    roster.write_text("student,name\n" + "".join(f"{s},{s.title()} Example\n" for s in STUDENTS), encoding="utf-8")
    api.release(out=root / "kit", roster=roster, config=config)
    return root / "kit", config


def _right_answers(student: str, config: Path) -> dict:
    """The student's key as an answers file would hold it (choices as ids)."""
    answers = {}
    for entry in api.key(student=student, config=config):
        described = describe_solution(entry.exercise, entry.expected)
        values = {}
        for part, forms in described.items():
            settings = entry.exercise.answer_settings()[part]
            if settings.type == "text":
                continue
            value = sorted(forms["options"]) if "options" in forms else forms["text"]
            values[part] = value[0] if isinstance(value, list) and settings.select == "one" else value
        if values:
            answers[entry.exercise.id] = values[None] if None in values else values
    return answers


def _forms(student: str, config: Path) -> dict[str, list[str]]:
    """Every textual form of each exercise's key for `student` (text, LaTeX, decimal), by exercise id;
    choices (their option ids are on every sheet by design) left out."""
    found: dict[str, list[str]] = {}
    for entry in api.key(student=student, config=config):
        for part, forms in describe_solution(entry.exercise, entry.expected).items():
            if entry.exercise.answer_settings()[part].options:
                continue
            found.setdefault(entry.exercise.id, []).extend(
                form for name in ("text", "latex", "decimal") if (form := forms.get(name)))
    return found


def test_the_kit_has_each_students_files_and_a_bank(kit: tuple[Path, Path]) -> None:
    out, _ = kit
    for student in STUDENTS:
        assert sorted(path.name for path in (out / student).iterdir()) == ["answers.yaml", "sheet.html", "sheet.md"]
        assert f"Student: {student}" in (out / student / "sheet.md").read_text(encoding="utf-8")
        template = yaml.safe_load((out / student / "answers.yaml").read_text(encoding="utf-8"))
        assert template["student"] == student and "3b" in template["answers"]
    bank = json.loads((out / "exercises" / "kit.json").read_text(encoding="utf-8"))
    assert {entry["id"] for entry in bank["exercises"]} >= {"1a", "2i", "3b", "3f"}
    assert not {"mistakes", "params", "formula", "prompt", "solution", "key", "detectors"} & set(bank["exercises"][0])


def test_no_kit_file_holds_the_secret_or_any_students_key(kit: tuple[Path, Path]) -> None:
    out, config = kit
    files = [path for path in out.rglob("*") if path.is_file()]
    assert len(files) == 3 * len(STUDENTS) + 1
    texts = {path: path.read_text(encoding="utf-8") for path in files}
    for path, text in texts.items():
        assert SECRET not in text, path
        assert '"correct"' not in text and "feedback" not in text, path
    for student in STUDENTS:
        for exercise, forms in _forms(student, config).items():
            for path, text in texts.items():
                if path.parent.name in STUDENTS and path.name.startswith("sheet"):
                    # A sheet prints every prompt's numbers, and a small key can be another prompt's
                    # number by chance: look in the exercise's own section only.
                    start = text.find(f"{exercise}. ")
                    text = text[start:text.find("<h2", start + 1) if path.suffix == ".html"
                                else text.find("\n## ", start + 1)]
                for form in forms:
                    assert form not in text, f"{path} holds {student}'s key of {exercise}: {form}"


def _cvgrade(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cvgrader", *args], cwd=cwd, capture_output=True, text=True,
                          check=False)


def test_checking_against_the_kit_cannot_tell_right_from_wrong(kit: tuple[Path, Path], tmp_path: Path) -> None:
    out, config = kit
    right = _right_answers("ann", config)
    wrong = _right_answers("bob", config)  # readable, of the right shapes, and wrong for ann's numbers
    seen = {}
    for name, answers in (("right", right), ("wrong", wrong)):
        path = tmp_path / name / "answers.yaml"
        path.parent.mkdir()
        path.write_text(yaml.safe_dump({"student": "ann", "answers": answers}, allow_unicode=True), encoding="utf-8")
        graded = api.submit(answers=path, config=config)
        seen[name] = (graded.score, _cvgrade("submit", "answers.yaml", "--exercises", str(out / "exercises"),
                                             cwd=path.parent))
    (right_score, right_run), (wrong_score, wrong_run) = seen["right"], seen["wrong"]
    assert right_score > wrong_score + 20  # with the key, the two are far apart
    assert right_run.returncode == wrong_run.returncode == 0, right_run.stdout + right_run.stderr
    assert (right_run.stdout, right_run.stderr) == (wrong_run.stdout, wrong_run.stderr)  # without it, alike
    assert "answers.yaml is readable" in right_run.stdout and "cannot tell whether an answer is right" in right_run.stdout
    assert not (tmp_path / "right" / "report.html").exists()


def test_the_kit_says_what_cannot_be_read_as_grading_does(kit: tuple[Path, Path], tmp_path: Path) -> None:
    out, config = kit
    answers = tmp_path / "answers.yaml"
    answers.write_text("student: ann\nanswers:\n  1a: [1, 2, 3]\n  2d: \"(9/5 23/5)\"\n  3e: [[1, 2], [3, 4]]\n"
                       "  1b: size\n  1h: {M: 3x4, Q: 3x1}\n", encoding="utf-8")
    graded = {item.exercise.id: item for item in api.submit(answers=answers, config=config).items}
    run = _cvgrade("submit", "answers.yaml", "--exercises", str(out / "exercises"), cwd=tmp_path)
    assert run.returncode == 1
    lines = run.stdout.splitlines()
    for exercise, line in (("1a", 3), ("2d", 4), ("3e", 5), ("1b", 6)):
        message = graded[exercise].parts[0].verdict
        expected = message.failure.message if message.failure else message.feedback
        assert any(entry.startswith(f"answers.yaml:{line}: {exercise}: {expected}") for entry in lines), (exercise, lines)
    assert "a part 'Q' that this question does not have" in run.stderr
    refused = _cvgrade("submit", "answers.yaml", "--exercises", str(out / "exercises"), "--json", "x.json", cwd=tmp_path)
    assert refused.returncode == 2 and "has no key" in refused.stderr and not (tmp_path / "x.json").exists()


def test_a_second_release_keeps_a_filled_in_answers_file(kit: tuple[Path, Path], tmp_path: Path) -> None:
    out, config = kit
    roster = tmp_path / "roster.txt"
    roster.write_text("ann\n", encoding="utf-8")
    mine = out / "ann" / "answers.yaml"
    original = mine.read_text(encoding="utf-8")
    mine.write_text(original.replace('"1a":   #', '"1a": [1, 2]   #'), encoding="utf-8")
    try:
        with pytest.raises(api.OutputError, match="answers template"):
            api.release(out=out, roster=roster, config=config)
        assert "[1, 2]" in mine.read_text(encoding="utf-8")
    finally:
        mine.write_text(original, encoding="utf-8")
    api.release(out=out, roster=roster, config=config)  # a blank template is replaced


def test_a_class_sheet_made_section_by_section_is_the_sheet_made_whole(kit: tuple[Path, Path]) -> None:
    from cvgrader.io.course import load_course
    from cvgrader.outputs.report.mathml import markdown_to_html
    from cvgrader.outputs.sheets import HTML_MARK, sheet_markdown

    out, config = kit
    course = load_course(config)
    bank = api.load_assignment(course=course)
    for student in STUDENTS:
        mine = [v.exercise for v in api.Assignment(bank, course).variants(student)]
        whole = markdown_to_html(sheet_markdown(mine, student=student, assignment="assignment-1"))
        page = (out / student / "sheet.html").read_text(encoding="utf-8")
        assert HTML_MARK in page and whole in page


def test_cvgrade_sheet_makes_a_rosters_sheets_in_one_run(kit: tuple[Path, Path], tmp_path: Path) -> None:
    out, config = kit
    roster = tmp_path / "roster.txt"
    roster.write_text("# the lab group\nann\nbob\n", encoding="utf-8")
    run = _cvgrade("sheet", "--roster", str(roster), "--out", "sheets", "--format", "html", "--config", str(config),
                   cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    for student in ("ann", "bob"):
        assert (tmp_path / "sheets" / student / "sheet.html").read_text(encoding="utf-8") == \
            (out / student / "sheet.html").read_text(encoding="utf-8")
        assert (tmp_path / "sheets" / student / "answers.yaml").is_file()
    assert not (tmp_path / "sheets" / "ann" / "sheet.md").exists()
    both = _cvgrade("sheet", "--roster", str(roster), "--student", "ann", cwd=tmp_path)
    assert both.returncode == 2 and "--roster FILE and --out DIR together" in both.stderr


@pytest.mark.parametrize(("change", "message"), [
    (lambda bank: bank["exercises"][0]["answer"].update(shape=[10**9]), "a shape must be whole numbers"),
    (lambda bank: bank["exercises"][0]["answer"].update(type="oracle"), "unknown answer type 'oracle'"),
    (lambda bank: bank.update(kit=99), "not a kit's bank of this cvgrader"),
    (lambda bank: bank.pop("exercises"), "cannot be read as a kit's bank"),
])
def test_a_damaged_kit_is_refused_with_what_to_do(kit: tuple[Path, Path], tmp_path: Path, change, message) -> None:
    out, _ = kit
    bank = json.loads((out / "exercises" / "kit.json").read_text(encoding="utf-8"))
    change(bank)
    (tmp_path / "exercises").mkdir()
    (tmp_path / "exercises" / "kit.json").write_text(json.dumps(bank), encoding="utf-8")
    (tmp_path / "answers.yaml").write_text("answers:\n  1a: [1, 2]\n", encoding="utf-8")
    run = _cvgrade("submit", "answers.yaml", "--exercises", "exercises", cwd=tmp_path)
    assert run.returncode == 2 and message in run.stderr and "Traceback" not in run.stderr, run.stderr
