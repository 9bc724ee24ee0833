"""Every output replaces (or adds to) only its own earlier output: a person's file at any destination
is left as it was unless --force, each writer knowing its own output by how it starts."""

from __future__ import annotations

import json
import shutil
import zipfile
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.outputs import safety
from cvgrader.outputs.writers import WRITERS
from cvgrader.outputs.writers.base import HEAD_BYTES

from hostile import FIXTURES, cvgrade, small_bank

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
MINE = "my own notes: do not lose them\n"  # a person's file, where a typo sends an output
ANSWERS = FIXTURES / "wrong-answers.yaml"  # wrong answers, so that every output has something to say
BUILT_IN = {"html", "json", "table", "junit", "gradescope", "classroom", "summary", "annotations"}


@pytest.fixture(scope="module")
def bank(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return small_bank(tmp_path_factory.mktemp("overwrite"))


def written(name: str, bank: Path, folder: Path) -> Path:
    """The writer's own output, as a first run leaves it."""
    path = folder / f"{name}.out"
    api.submit(answers=ANSWERS, exercises=bank, outputs={name: path})
    assert path.stat().st_size > 0
    return path


def test_every_writer_knows_its_own_output():
    assert set(WRITERS) >= BUILT_IN
    assert all(WRITERS[name].recognises is not None for name in BUILT_IN)


@pytest.mark.parametrize("name", sorted(BUILT_IN))
def test_a_persons_file_is_refused_unless_forced_and_an_earlier_output_is_replaced(name, bank, tmp_path):
    path = tmp_path / f"{name}.out"
    path.write_text(MINE, encoding="utf-8")
    with pytest.raises(api.OutputError) as refused:
        api.submit(answers=ANSWERS, exercises=bank, outputs={name: path})
    noun = WRITERS[name].noun
    assert f"exists and is not a{'n' if noun[0] in 'aeiou' else ''} {noun} cvgrader wrote" in str(refused.value)
    assert "--force" in str(refused.value)
    assert path.read_text(encoding="utf-8") == MINE

    api.submit(answers=ANSWERS, exercises=bank, outputs={name: path}, force=True)
    forced = path.read_text(encoding="utf-8")
    assert forced != MINE
    # With --force an append writer adds to the file; the others replace it.
    assert forced.startswith(MINE) is WRITERS[name].append

    (tmp_path / "fresh").mkdir()
    fresh = written(name, bank, tmp_path / "fresh")
    first = fresh.read_text(encoding="utf-8")
    if not WRITERS[name].append:
        # At its end, and in its own form: still known as the writer's, and gone once it is replaced.
        first += "::notice::STALE\n" if name == "annotations" else "STALE\n"
        fresh.write_text(first, encoding="utf-8")
    api.submit(answers=ANSWERS, exercises=bank, outputs={name: fresh})  # its own output: no --force needed
    again = fresh.read_text(encoding="utf-8")
    if WRITERS[name].append:
        assert again.startswith(first) and len(again) > len(first)
    else:
        assert "STALE" not in again and again.startswith(first[:20])


def test_no_writer_takes_another_writers_output_for_its_own(bank, tmp_path):
    outputs = {name: written(name, bank, tmp_path) for name in sorted(BUILT_IN)}
    recognised = {(mine, theirs) for mine in BUILT_IN for theirs, path in outputs.items()
                  if WRITERS[mine].may_overwrite(path)}
    assert recognised == {(name, name) for name in BUILT_IN}


def test_an_empty_or_missing_file_holds_nothing_to_lose(tmp_path):
    empty = tmp_path / "empty"
    empty.touch()
    for name in BUILT_IN:
        assert WRITERS[name].may_overwrite(empty) and WRITERS[name].may_overwrite(tmp_path / "missing")


def test_a_long_output_is_known_by_its_start_even_cut_mid_line(tmp_path):
    line = "::error file=answers.yaml,line=3,title=1a%3A incorrect::xy" + "é" * 98 + "\n"
    # 255 bytes a line: the head ends one byte into a line, a lone ":" that is no workflow command.
    assert len(line.encode()) == 255 and HEAD_BYTES % 255 == 1
    lines = line * (3 * HEAD_BYTES // 255)
    long = tmp_path / "annotations.txt"
    long.write_text(lines, encoding="utf-8")
    assert WRITERS["annotations"].may_overwrite(long)
    long.write_text("a person's line\n" + lines, encoding="utf-8")
    assert not WRITERS["annotations"].may_overwrite(long)


@pytest.mark.slow
@pytest.mark.parametrize(("option", "name"), [("--report", "html"), ("--json", "json"), ("--junit", "junit"),
                                              ("--gradescope", "gradescope")])
def test_submits_options_refuse_a_persons_file_unless_forced(bank, tmp_path, option, name):
    path = tmp_path / "mine.txt"
    path.write_text(MINE, encoding="utf-8")
    base = ["submit", str(ANSWERS), "--exercises", str(bank), "--report", "none", option, str(path)]
    refused = cvgrade(base, cwd=tmp_path)
    assert refused.returncode == 2
    assert f"mine.txt exists and is not a {WRITERS[name].noun} cvgrader wrote" in refused.stderr
    assert path.read_text(encoding="utf-8") == MINE
    assert cvgrade([*base, "--force"], cwd=tmp_path).returncode == 0
    assert cvgrade(base, cwd=tmp_path).returncode == 0  # now its own earlier output


@pytest.mark.slow
@pytest.mark.parametrize(("variable", "name", "options"), [("GITHUB_STEP_SUMMARY", "summary", []),
                                                          ("GITHUB_OUTPUT", "classroom", ["--classroom"])])
def test_the_platforms_own_step_files_are_added_to_whatever_they_hold(bank, tmp_path, variable, name, options):
    # What an earlier command of the step wrote there belongs there: cvgrader adds after it.
    earlier = "## Lint\n\nok\n" if name == "summary" else "lint=ok\n"
    step_file = tmp_path / "step-file"
    step_file.write_text(earlier, encoding="utf-8")
    env = {"GITHUB_ACTIONS": "true", variable: str(step_file)}
    process = cvgrade(["submit", str(ANSWERS), "--exercises", str(bank), "--report", "none", *options],
                      cwd=tmp_path, **env)
    assert process.returncode == 0, process.stderr
    text = step_file.read_text(encoding="utf-8")
    assert text.startswith(earlier) and len(text) > len(earlier) + 40
    # The same file named as an output by someone, not by the platform, is not added to.
    step_file.write_text(earlier, encoding="utf-8")
    with pytest.raises(api.OutputError):
        api.submit(answers=ANSWERS, exercises=bank, outputs={name: step_file})
    assert step_file.read_text(encoding="utf-8") == earlier


@pytest.mark.slow
def test_preview_output_refuses_a_persons_file_unless_forced(tmp_path):
    spec = EXAMPLES / "course-repo" / "exercises" / "week-1"
    page = tmp_path / "page.html"
    page.write_text(MINE, encoding="utf-8")
    refused = cvgrade(["preview", str(spec), "--output", str(page)], cwd=tmp_path)
    assert refused.returncode == 2 and "page.html exists and is not a preview cvgrader wrote" in refused.stderr
    assert page.read_text(encoding="utf-8") == MINE
    assert cvgrade(["preview", str(spec), "--output", str(page), "--force"], cwd=tmp_path).returncode == 0
    assert '<meta name="generator" content="cvgrader">' in page.read_text(encoding="utf-8")
    assert cvgrade(["preview", str(spec), "--output", str(page)], cwd=tmp_path).returncode == 0

    folder = tmp_path / "pages"  # one page per spec: a person's file among them stops the run before any is written
    folder.mkdir()
    first = sorted(spec.glob("*.yaml"))[0].stem
    (folder / f"{first}.html").write_text(MINE, encoding="utf-8")
    refused = cvgrade(["preview", str(spec), "--output", str(folder)], cwd=tmp_path)
    assert refused.returncode == 2 and f"{first}.html exists and is not a preview" in refused.stderr
    assert [path.name for path in folder.iterdir()] == [f"{first}.html"]


@pytest.mark.slow
def test_gradescope_build_output_refuses_a_persons_file_unless_forced(tmp_path):
    wheel = tmp_path / "cvgrader-0.0.0-py3-none-any.whl"
    wheel.write_bytes(b"a wheel's bytes: build_zip only carries them")
    week = EXAMPLES / "course-repo" / "exercises" / "week-1"
    output = tmp_path / "autograder.zip"
    with zipfile.ZipFile(output, "w") as archive:  # a zip of the person's own, not an autograder
        archive.writestr("thesis.tex", MINE)
    before = output.read_bytes()
    base = ["gradescope", "build", "--exercises", str(week), "-o", str(output), "--wheel", str(wheel)]
    refused = cvgrade(base, cwd=tmp_path)
    assert refused.returncode == 2 and "exists and is not an autograder zip cvgrader wrote" in refused.stderr
    assert output.read_bytes() == before
    assert cvgrade([*base, "--force"], cwd=tmp_path).returncode == 0
    assert cvgrade(base, cwd=tmp_path).returncode == 0  # its own zip is rebuilt
    with zipfile.ZipFile(output) as archive:
        assert "run_autograder" in archive.namelist()


@pytest.mark.slow
def test_check_codequality_refuses_a_persons_file_or_a_link_and_replaces_its_own_report(tmp_path):
    course = tmp_path / "course"
    shutil.copytree(EXAMPLES / "course-repo", course)
    report = course / "cq.json"
    report.write_text(MINE, encoding="utf-8")
    refused = cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json"], cwd=course)
    assert refused.returncode == 2 and "cq.json exists and is not a Code Quality report cvgrader wrote" in refused.stderr
    assert "checked:" not in refused.stdout  # refused before the checks ran
    assert report.read_text(encoding="utf-8") == MINE
    assert cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json", "--force"],
                   cwd=course).returncode == 0
    assert json.loads(report.read_text(encoding="utf-8")) == []
    spec = course / "exercises" / "week-1" / "w1b.yaml"
    spec.write_text(spec.read_text(encoding="utf-8").replace("points: 1", "points: -1"), encoding="utf-8")
    # its own report, now with issues
    found = cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json"], cwd=course)
    assert found.returncode == 1 and json.loads(report.read_text(encoding="utf-8"))
    assert safety.is_codequality_report(report)

    target = tmp_path / "target.txt"
    target.write_text(MINE, encoding="utf-8")
    report.unlink()
    report.symlink_to(target)
    linked = cvgrade(["check", "exercises", "--draws", "200", "--codequality", "cq.json", "--force"], cwd=course)
    assert linked.returncode == 2 and "symbolic link" in linked.stderr
    assert target.read_text(encoding="utf-8") == MINE
