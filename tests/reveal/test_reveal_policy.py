"""The reveal policy: before the deadline no output a student sees holds the key, after it every one may."""

from __future__ import annotations

import base64
import json
from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io.course import CourseConfigError, RevealPolicy, load_course
from cvgrader.core.formatting import describe_solution
from cvgrader.grading.reveal import apply_reveal

SLOW = pytest.mark.slow  # api.submit on the whole assignment, or validating the bank

DUE = datetime(2026, 3, 1, 23, 59, tzinfo=timezone(timedelta(hours=1)))
BEFORE, AFTER = DUE - timedelta(minutes=1), DUE + timedelta(minutes=1)
# Wrong on purpose: 3b is a mistake whose feedback writes out the key, 3f leaves options out.
ANSWERS = ("answers:\n  1a: [1, 2]\n  3b: R (P - T)\n  3f: {intrinsic: [R], extrinsic: [T]}\n"
           "  2i: R(-45) T(-1, -2)\n  2d: [1, 1]\n")
KEY_FEEDBACK = ("Rᵀ(P − T)", "You left out: K*", "T(−t) R(−θ)")


@pytest.fixture
def course(tmp_path: Path) -> Path:
    config = tmp_path / "cvgrade.toml"
    config.write_text(f"[deadline]\ndue = {DUE.isoformat()}\n", encoding="utf-8")
    return config


def _keys() -> list[str]:
    """The key's text forms that no wrong answer of ANSWERS nor the report's prompts hold (choices left out)."""
    found = []
    for entry in api.key():
        if entry.exercise.id not in {"1a", "2d", "2i", "3b"}:
            continue
        for forms in describe_solution(entry.exercise, entry.expected).values():
            found += [forms["text"], forms["latex"]]
    return found


def _submit(tmp_path: Path, config: Path | None, now: datetime) -> tuple[api.GradedSubmission, dict[str, str]]:
    answers = tmp_path / "answers.yaml"
    answers.write_text(ANSWERS, encoding="utf-8")
    out = tmp_path / now.strftime("%H%M")
    out.mkdir()
    names = {"html": "report.html", "json": "results.json", "junit": "junit.xml", "gradescope": "gradescope.json",
             "summary": "summary.md", "annotations": "annotations.txt", "classroom": "output.txt",
             "table": "table.txt"}
    graded = api.submit(answers=answers, config=config, now=now,
                        outputs={name: out / file for name, file in names.items()})
    texts = {name: (out / file).read_text(encoding="utf-8") for name, file in names.items()}
    for name in ("json", "gradescope"):  # as a program reading them sees the text, \u escapes or not
        texts[name] = json.dumps(json.loads(texts[name]), ensure_ascii=False)
    # The Classroom result is base64 JSON: read it as the reporter does.
    texts["classroom"] = base64.b64decode(texts["classroom"].strip().split("=", 1)[1]).decode("utf-8")
    return graded, texts


@SLOW
def test_before_the_deadline_no_output_holds_the_key_and_after_it_they_do(tmp_path: Path, course: Path) -> None:
    before, hidden = _submit(tmp_path, course, BEFORE)
    after, shown = _submit(tmp_path, course, AFTER)
    assert [item.score for item in before.items] == [item.score for item in after.items]  # the grade ignores `now`
    assert [item.status for item in before.items] == [item.status for item in after.items]
    assert all(part.expected is None for item in before.items for part in item.parts)
    keys = _keys()
    for name, text in hidden.items():
        for secret in (*keys, *KEY_FEEDBACK):
            assert secret not in text, f"{name} shows {secret!r} before the deadline"
    assert "Expected:" not in hidden["html"] and "expected:" not in hidden["junit"]
    assert "after the deadline, 2026-03-01 23:59+01:00" in hidden["json"]
    for name in ("html", "json", "junit", "summary", "table", "gradescope", "classroom", "annotations"):
        # The summary backslash-escapes Markdown punctuation; the table wraps lines.
        assert "Rᵀ(P − T)" in " ".join(shown[name].replace("\\", "").replace("│", " ").split()), name
    assert "Expected:" in shown["html"] and "expected:" in shown["junit"]
    assert all(secret in shown["json"] for secret in KEY_FEEDBACK)  # each was there to be hidden
    assert sum(key in shown["junit"] for key in keys) >= 3  # the HTML shows them as MathML


@SLOW
def test_the_bare_bank_is_practice_and_shows_the_key(tmp_path: Path) -> None:
    graded, texts = _submit(tmp_path, None, BEFORE)
    assert "Expected:" in texts["html"] and "You left out: K*" in texts["json"]
    assert any(part.expected is not None for item in graded.items for part in item.parts)


@SLOW
def test_an_instructor_run_shows_everything(tmp_path: Path, course: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text(ANSWERS, encoding="utf-8")
    graded = api.submit(answers=answers, config=course, now=BEFORE, instructor=True)
    assert any(part.expected is not None for item in graded.items for part in item.parts)


@SLOW
def test_apply_reveal_is_pure_and_counts_attempts(tmp_path: Path, course: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text(ANSWERS, encoding="utf-8")
    full = api.submit(answers=answers, now=BEFORE)  # practice: everything in it
    policy = RevealPolicy("after_deadline", DUE, after_attempts=3)
    hidden = apply_reveal(full, policy, now=BEFORE, attempts_used=2)
    assert hidden is not full and any(part.expected is not None for item in full.items for part in item.parts)
    assert all(part.expected is None for item in hidden.items for part in item.parts)
    item_3b = next(item for item in hidden.items if item.exercise.id == "3b")
    assert "Rᵀ" not in item_3b.feedback and item_3b.diagnosis == "rotation_not_inverted"
    assert apply_reveal(full, policy, now=BEFORE, attempts_used=3) is full
    assert apply_reveal(full, policy, now=AFTER) is full
    assert apply_reveal(full, RevealPolicy("never"), now=AFTER + timedelta(days=999), attempts_used=99) is not full
    with pytest.raises(ValueError, match="time zone"):
        apply_reveal(full, policy, now=datetime(2026, 1, 1))


@pytest.mark.parametrize(("config", "expected"), [
    ("", "always"),
    ("[deadline]\ndue = 2026-03-01T23:59:00+01:00\n", "after_deadline"),
    ('[variants]\nenabled = true\nsecret = "0123456789abcdefXYZ"\n', "after_deadline"),
    ('[deadline]\ndue = 2026-03-01T23:59:00+01:00\n[reveal]\nexpected = "always"\n', "always"),
    ('[reveal]\nexpected = "never"\n', "never"),
])
def test_the_default_follows_what_the_course_config_turns_on(tmp_path: Path, config: str, expected: str) -> None:
    path = tmp_path / "cvgrade.toml"
    path.write_text(config, encoding="utf-8")
    assert load_course(path).reveal.expected == expected


@pytest.mark.parametrize(("section", "message"), [
    ('expected = "later"', "reveal.expected: expected one of always, after_deadline, never"),
    ("after_attempts = 0", "reveal.after_attempts: expected a whole number"),
    ('expected = "never"\nafter_attempts = 2', 'only counts with expected = "after_deadline"'),
    ("when = 1", "reveal.when: unknown key"),
])
def test_a_bad_reveal_section_is_refused_with_what_to_write(tmp_path: Path, section: str, message: str) -> None:
    path = tmp_path / "cvgrade.toml"
    path.write_text(f"[reveal]\n{section}\n", encoding="utf-8")
    with pytest.raises(CourseConfigError, match=message.replace("(", r"\(").replace(")", r"\)")):
        load_course(path)


@SLOW
def test_validate_flags_feedback_that_writes_out_a_hidden_key(tmp_path: Path, course: Path) -> None:
    bank = tmp_path / "bank"
    bank.mkdir()
    spec = (Path(api.paths.assignment_dir()) / "3b.yaml").read_text(encoding="utf-8")
    (bank / "3b.yaml").write_text("\n".join(line for line in spec.splitlines() if "reveals_key" not in line) + "\n",
                                  encoding="utf-8")
    flagged = api.validate(exercises=bank, config=course)
    assert [problem.path for problem in flagged.problems] == ["mistakes.0.feedback", "mistakes.1.feedback"]
    assert all(problem.line and "reveals_key: true" in problem.message for problem in flagged.problems)
    assert api.validate(exercises=bank).ok  # practice shows the key anyway
    assert api.validate(exercises=api.paths.assignment_dir(), config=course).ok  # the bundled bank marks its own


@SLOW
def test_a_spec_that_hides_its_answer_hides_feedback_that_spells_it_out(tmp_path: Path) -> None:
    bank = tmp_path / "bank"
    bank.mkdir()
    spec = (Path(api.paths.assignment_dir()) / "3b.yaml").read_text(encoding="utf-8")
    (bank / "3b.yaml").write_text(spec + "reveal: feedback\n", encoding="utf-8")
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  3b: R (P - T)\n", encoding="utf-8")
    (item,) = api.submit(answers=answers, exercises=bank, now=BEFORE).items  # practice: the course shows all
    assert item.diagnosis == "rotation_not_inverted" and item.score == 1
    assert "Rᵀ(P − T)" not in item.feedback and item.parts[0].expected is None


@pytest.mark.slow
def test_a_class_run_writes_reports_as_the_policy_allows_at_its_time(tmp_path: Path, course: Path) -> None:
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    (submissions / "ann.yaml").write_text(ANSWERS, encoding="utf-8")
    pages = {}
    for name, now in (("before", BEFORE), ("after", AFTER)):
        api.grade(submissions=[submissions], out=tmp_path / name, config=course, now=now)
        pages[name] = ((tmp_path / name / "ann" / "report.html").read_text(encoding="utf-8"),
                       (tmp_path / name / "ann" / "results.json").read_text(encoding="utf-8"))
    (html, data), (html_after, data_after) = pages["before"], pages["after"]
    assert "Expected:" not in html and "Rᵀ(P − T)" not in html
    assert "Rᵀ(P − T)" not in json.dumps(json.loads(data), ensure_ascii=False)
    assert "Rᵀ(P − T)" in json.dumps(json.loads(data_after), ensure_ascii=False)
    assert json.loads(data)["score"] == json.loads(data_after)["score"]
    assert "Expected:" in html_after and "Rᵀ(P − T)" in html_after
