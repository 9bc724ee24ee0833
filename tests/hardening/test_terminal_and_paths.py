"""Student text printed by `cvgrade` is literal (no Rich markup), ids make no file outside the folder
asked for, a sheet's id reads back in `submit`, and outputs overwrite only what cvgrader wrote."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.cli import main
from cvgrader.outputs.sheets import sheet_file_name

from hostile import cvgrade, small_bank

MARKUP = "[/]"
RESTYLE = "[reverse blink]x"


def markup_answers(folder: Path) -> Path:
    answers = folder / "answers.yaml"
    answers.write_text(json.dumps({"student": MARKUP, "assignment": RESTYLE,
                                   "answers": {"1a": f"{RESTYLE} [bold]y[/bold]", "1g": RESTYLE,
                                               "1b": {"explanation": RESTYLE}, RESTYLE: 1}}), encoding="utf-8")
    return answers


@pytest.mark.slow
def test_rich_markup_in_ids_answers_and_feedback_is_printed_literally(tmp_path):
    bank = small_bank(tmp_path)
    process = cvgrade(["submit", str(markup_answers(tmp_path)), "--exercises", str(bank), "--report", "none"],
                      cwd=tmp_path)
    assert process.returncode == 0, process.stderr
    out = process.stdout
    assert f"for {MARKUP}" in out  # the title, where "[/]" once crashed the table
    assert "You wrote '[reverse', which is not one of the options" in " ".join(out.split()).replace("│ ", "")
    assert f"does not have: {RESTYLE}" in out  # the unknown id in the warning
    assert "\x1b[" not in out  # no style reached the output, blink or any


def test_the_table_through_click_is_literal_too(tmp_path):
    bank = small_bank(tmp_path)
    result = CliRunner().invoke(main, ["submit", str(markup_answers(tmp_path)), "--exercises", str(bank),
                                       "--report", "none"], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert f"for {MARKUP}" in result.output and f"have: {RESTYLE}" in " ".join(result.output.split())


def test_a_student_id_in_a_refusal_is_printed_literally(tmp_path):
    bank = small_bank(tmp_path)
    answers = markup_answers(tmp_path)
    result = CliRunner().invoke(main, ["submit", str(answers), "--exercises", str(bank), "--report", "none",
                                       "--student", "[bold]x"], catch_exceptions=False)
    assert result.exit_code == 2
    assert f"says student: {MARKUP}, but you are graded as [bold]x" in result.output


@pytest.mark.slow
@pytest.mark.parametrize("student", ["jdoe😀", "Zoë Ångström", "0123", "yes", "a b", "x" * 150])
def test_a_sheet_for_any_id_is_graded_as_that_student(tmp_path, student):
    bank = small_bank(tmp_path)
    made = cvgrade(["sheet", "--student", student, "--exercises", str(bank)], cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    graded = cvgrade(["submit", "answers.yaml", "--exercises", str(bank), "--report", "none", "--json", "-"],
                     cwd=tmp_path)
    assert graded.returncode == 0, graded.stderr
    assert json.loads(graded.stdout)["student"] == student
    bound = cvgrade(["submit", "answers.yaml", "--exercises", str(bank), "--report", "none", "--student", student],
                    cwd=tmp_path)
    assert bound.returncode == 0, bound.stderr


@pytest.mark.parametrize("student", ["../../escaped", "../", "..", "/tmp/absolute", "a/b/c", "a\\..\\b", "C:evil",
                                     "a\x00b", "~root", ".hidden", "x" * 5000, "\u202eexe.md"])
def test_an_id_never_makes_sheet_write_outside_the_folder(tmp_path, monkeypatch, student):
    work = tmp_path / "work"
    work.mkdir()
    bank = small_bank(tmp_path)
    monkeypatch.chdir(work)  # the default sheet name lands in the working folder
    result = CliRunner().invoke(main, ["sheet", "--student", student, "--exercises", str(bank),
                                       "--answers", str(work / "answers.yaml")], catch_exceptions=False)
    name = sheet_file_name(student, "md")
    assert "/" not in name and "\\" not in name and "\x00" not in name and len(name.encode()) < 255
    # Nothing but the bank and the work folder: no file climbed out of it.
    assert sorted(path.name for path in tmp_path.iterdir()) == ["bank", "work"]
    if result.exit_code == 0:
        assert [path.name for path in work.rglob("sheet-*")] == [name]
    assert result.exit_code in (0, 1), result.output


@pytest.mark.slow
def test_sheet_writes_its_default_name_in_the_working_folder(tmp_path):
    bank = small_bank(tmp_path)
    made = cvgrade(["sheet", "--student", "../../escaped", "--exercises", str(bank)], cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    assert (tmp_path / "sheet-.._.._escaped.md").is_file()
    assert not (tmp_path.parent.parent / "escaped.md").exists()


# --- overwriting ------------------------------------------------------------------------------

@pytest.mark.slow
def test_report_refuses_a_file_cvgrader_did_not_write_unless_forced(tmp_path):
    bank = small_bank(tmp_path)
    answers = markup_answers(tmp_path)
    notes = tmp_path / "notes.html"
    notes.write_text("<p>my own notes</p>", encoding="utf-8")
    refused = cvgrade(["submit", str(answers), "--exercises", str(bank), "--report", str(notes)], cwd=tmp_path)
    assert refused.returncode == 2
    assert "notes.html exists and is not a report cvgrader wrote" in refused.stderr and "--force" in refused.stderr
    assert notes.read_text(encoding="utf-8") == "<p>my own notes</p>"

    forced = cvgrade(["submit", str(answers), "--exercises", str(bank), "--report", str(notes), "--force"],
                     cwd=tmp_path)
    assert forced.returncode == 0, forced.stderr
    assert '<meta name="generator" content="cvgrader">' in notes.read_text(encoding="utf-8")
    again = cvgrade(["submit", str(answers), "--exercises", str(bank), "--report", str(notes)], cwd=tmp_path)
    assert again.returncode == 0, again.stderr  # a previous report is replaced without --force


@pytest.mark.slow
def test_force_never_writes_over_the_answers_or_through_a_link(tmp_path):
    bank = small_bank(tmp_path)
    answers = markup_answers(tmp_path)
    before = answers.read_bytes()
    target = tmp_path / "target.txt"
    target.write_text("keep", encoding="utf-8")
    (tmp_path / "link.html").symlink_to(target)
    for report, message in ((answers, "is the answers file being graded"), (tmp_path / "link.html", "symbolic link")):
        process = cvgrade(["submit", str(answers), "--exercises", str(bank), "--report", str(report), "--force"],
                          cwd=tmp_path)
        assert process.returncode == 2 and message in process.stderr
    assert answers.read_bytes() == before and target.read_text(encoding="utf-8") == "keep"


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["md", "html"])
def test_sheet_output_refuses_a_file_cvgrader_did_not_write_unless_forced(tmp_path, fmt):
    bank = small_bank(tmp_path)
    mine = tmp_path / f"mine.{fmt}"
    mine.write_text("my essay", encoding="utf-8")
    args = ["sheet", "--student", "jdoe", "--exercises", str(bank), "--format", fmt, "--output", str(mine)]
    refused = cvgrade(args, cwd=tmp_path)
    assert refused.returncode == 2 and "is not a sheet cvgrader wrote" in refused.stderr
    assert mine.read_text(encoding="utf-8") == "my essay" and not (tmp_path / "answers.yaml").exists()
    assert cvgrade([*args, "--force"], cwd=tmp_path).returncode == 0
    (tmp_path / "answers.yaml").unlink()
    again = cvgrade(args, cwd=tmp_path)  # its own sheet is replaced; the template was removed
    assert again.returncode == 0, again.stderr


@pytest.mark.slow
def test_sheet_refuses_links_and_one_file_for_both(tmp_path):
    bank = small_bank(tmp_path)
    target = tmp_path / "target.txt"
    target.write_text("keep", encoding="utf-8")
    (tmp_path / "link.md").symlink_to(target)
    base = ["sheet", "--student", "jdoe", "--exercises", str(bank), "--force"]
    linked_sheet = cvgrade([*base, "--output", "link.md"], cwd=tmp_path)
    linked_answers = cvgrade([*base, "--answers", "link.md"], cwd=tmp_path)
    same = cvgrade([*base, "--output", "a.yaml", "--answers", "a.yaml"], cwd=tmp_path)
    assert linked_sheet.returncode == linked_answers.returncode == same.returncode == 2
    assert "symbolic link" in linked_sheet.stderr and "symbolic link" in linked_answers.stderr
    assert "give them different files" in same.stderr
    assert target.read_text(encoding="utf-8") == "keep" and not (tmp_path / "a.yaml").exists()
