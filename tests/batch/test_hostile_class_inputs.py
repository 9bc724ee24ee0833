"""A class folder built to hurt: FIFOs, looping links, devices and sockets where answers should be,
OUT and the gradebook inside SUBMISSIONS, and one person's id in several Unicode forms and cases."""

from __future__ import annotations

import csv
import os
import socket
import stat
import unicodedata
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch import discover, safe_id
from cvgrader.batch.discovery import one_spelling
from cvgrader.grading.identity import from_github, read_gradescope_metadata
from cvgrader.io.roster import parse_roster
from cvgrader.core.safetext import normal_id

KEY = paths.bundled("solutions") / "assignment-1.yaml"
NFC, NFD = unicodedata.normalize("NFC", "zoë"), unicodedata.normalize("NFD", "zoë")


def _answers(student: str) -> bytes:
    return KEY.read_bytes().replace(b"student: answer-key", f"student: {student}".encode())


def _fifo(path: Path) -> None:
    os.mkfifo(path)


def _loop(path: Path) -> None:
    os.symlink(path.name, path)  # a link to itself


def _loop_pair(path: Path) -> None:
    other = path.with_name(f"{path.name}.other")
    os.symlink(other.name, path)
    os.symlink(path.name, other)


def _dangling(path: Path) -> None:
    os.symlink("nowhere.yaml", path)


def _socket(path: Path) -> None:
    server = socket.socket(socket.AF_UNIX)
    server.bind(str(path))
    server.close()  # the socket file stays


def _device(path: Path) -> None:
    os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(1, 3))  # /dev/null's numbers


def _folder(path: Path) -> None:
    path.mkdir()


SPECIALS = [  # (what is put where an answers file should be, the word its problem says, needs root)
    pytest.param(_fifo, "FIFO", False, id="fifo"),
    pytest.param(_loop, "loops", False, id="self-loop"),
    pytest.param(_loop_pair, "loops", False, id="two-link-loop"),
    pytest.param(_dangling, "link to nothing", False, id="dangling"),
    pytest.param(_socket, "socket", False, id="socket"),
    pytest.param(_device, "device", True, id="device"),
]


def _maybe_skip(root_only: bool) -> None:
    if root_only and os.geteuid() != 0:
        pytest.skip("making a device node needs root")


@pytest.mark.parametrize("make, word, root_only", SPECIALS)
@pytest.mark.slow
def test_a_special_file_in_the_repository_layout_is_listed_and_the_class_is_graded(tmp_path, make, word, root_only):
    _maybe_skip(root_only)
    repos = tmp_path / "repos"
    for name in ("kim", "lee"):
        (repos / name).mkdir(parents=True)
    (repos / "kim" / "answers.yaml").write_bytes(_answers("kim"))
    make(repos / "lee" / "answers.yaml")
    found = {submission.name: submission for submission in discover([repos])}
    assert found["kim"].problem is None and word in found["lee"].problem
    summary = api.grade(submissions=[repos], out=tmp_path / "out")
    assert summary.graded == 1
    assert [(student, word in reason) for student, _, reason in summary.failed] == [("lee", True)]


@pytest.mark.parametrize("make, word, root_only", SPECIALS)
@pytest.mark.slow
def test_a_special_file_in_the_flat_layout_is_listed_not_skipped(tmp_path, make, word, root_only):
    _maybe_skip(root_only)
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "kim.yaml").write_bytes(_answers("kim"))
    make(folder / "lee.yaml")
    found = {submission.name: submission for submission in discover([folder]) if not submission.name.endswith("other")}
    assert found["kim"].problem is None and word in found["lee"].problem
    summary = api.grade(submissions=[folder], out=tmp_path / "out")
    assert summary.graded == 1 and "lee" in {student for student, _, _ in summary.failed}


@pytest.mark.parametrize("make, word, root_only", SPECIALS[:5])
def test_a_special_file_named_on_the_command_line_is_a_submission_with_a_problem(tmp_path, make, word, root_only):
    target = tmp_path / "lee.yaml"
    make(target)
    (found,) = [submission for submission in discover([target]) if submission.source.endswith("lee.yaml")]
    assert word in found.problem
    assert found.content() == (None, found.problem)


def test_a_device_named_directly_is_not_opened():
    (found,) = discover([Path(os.devnull)])
    assert "device" in found.problem


def test_a_fifo_swapped_in_after_discovery_is_not_read(tmp_path):
    # Between discovery and reading, the file becomes a FIFO: reading it must neither block nor read it.
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "kim.yaml").write_bytes(_answers("kim"))
    (submission,) = discover([folder])
    (folder / "kim.yaml").unlink()
    os.mkfifo(folder / "kim.yaml")
    data, problem = submission.content()
    assert data is None and "FIFO" in problem


@pytest.mark.parametrize("where", ["out", "db"])
@pytest.mark.parametrize("layout", ["repos", "flat"])
@pytest.mark.slow
def test_what_a_run_writes_inside_submissions_is_never_graded_as_a_student(tmp_path, where, layout):
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    for name in ("kim", "lee"):
        if layout == "repos":
            (submissions / name).mkdir()
            (submissions / name / "answers.yaml").write_bytes(_answers(name))
        else:
            (submissions / f"{name}.yaml").write_bytes(_answers(name))
    out = submissions / "graded" if where == "out" else tmp_path / "out"
    db = None if where == "out" else submissions / "book" / "gradebook.sqlite"
    if db is not None:
        db.parent.mkdir()
    for _ in range(2):  # the second run finds OUT (or the gradebook's folder) inside SUBMISSIONS
        summary = api.grade(submissions=[submissions], out=out, db=db)
        assert summary.graded == 2 and not summary.failed
    rows = list(csv.reader((out / "grades.csv").open(encoding="utf-8")))
    assert sorted(row[0] for row in rows[1:]) == ["kim", "lee"]


@pytest.mark.slow
def test_an_earlier_runs_out_inside_submissions_is_skipped_too(tmp_path):
    submissions = tmp_path / "submissions"
    (submissions / "kim").mkdir(parents=True)
    (submissions / "kim" / "answers.yaml").write_bytes(_answers("kim"))
    api.grade(submissions=[submissions], out=submissions / "old-run")
    summary = api.grade(submissions=[submissions], out=tmp_path / "new-run")
    assert summary.graded == 1 and not summary.failed


# --- one id per person ---------------------------------------------------------------------------

@pytest.mark.parametrize("raw, expected", [
    (NFD, NFC), (NFC, NFC), (f"  {NFD}\t", NFC), ("A\u030a", "\u00c5"), ("jdoe", "jdoe"),
    ("\u212b", "\u00c5"),  # the ångström sign is Å in NFC
])
def test_an_id_has_one_form(raw, expected):
    assert normal_id(raw) == expected
    assert safe_id(raw) == safe_id(expected)


@pytest.mark.parametrize("file_form, roster_form", [(NFD, NFC), (NFC, NFD), (NFD, NFD), (NFC, NFC)])
@pytest.mark.parametrize("layout", ["repos", "flat"])
@pytest.mark.slow
def test_a_student_written_in_another_unicode_form_is_one_student(tmp_path, file_form, roster_form, layout):
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    if layout == "repos":
        (submissions / file_form).mkdir()
        (submissions / file_form / "answers.yaml").write_bytes(_answers(roster_form))
    else:
        (submissions / f"{file_form}.yaml").write_bytes(_answers(roster_form))
    roster = tmp_path / "roster.csv"
    roster.write_text(f"student,name\n{roster_form},Zoë Z\n", encoding="utf-8")
    summary = api.grade(submissions=[submissions], out=tmp_path / "out", roster=roster)
    assert summary.graded == 1 and not summary.absent and not summary.off_roster and not summary.id_warnings
    rows = list(csv.reader((tmp_path / "out" / "grades.csv").open(encoding="utf-8")))
    assert len(rows) == 2 and rows[1][rows[0].index("grading_status")] == "graded"


@pytest.mark.parametrize("ids", ["name", "file"])
@pytest.mark.slow
def test_the_student_line_in_another_form_is_the_same_student(tmp_path, ids):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / f"{NFC}.yaml").write_bytes(_answers(NFD))
    summary = api.grade(submissions=[folder], out=tmp_path / "out", ids=ids)
    assert summary.graded == 1 and not summary.id_warnings


@pytest.mark.parametrize("source", ["roster-csv", "config-list", "gradescope", "github"])
def test_platform_and_roster_names_take_the_one_form(tmp_path, source):
    if source == "roster-csv":
        (entry,) = parse_roster(f"student\n{NFD}\n")
        found = entry.student
    elif source == "config-list":
        config = tmp_path / "cvgrade.toml"
        config.write_text(f'[class]\nroster = ["{NFD}"]\n', encoding="utf-8")
        found = api.load_course(config).roster[0]
    elif source == "gradescope":
        metadata = tmp_path / "submission_metadata.json"
        metadata.write_text('{"users": [{"email": "%s@uni.example"}]}' % NFD, encoding="utf-8")
        found = read_gradescope_metadata(metadata).student.student.removesuffix("@uni.example")
    else:
        found = from_github({"GITHUB_ACTIONS": "true", "GITHUB_REPOSITORY": f"course/a1-{NFD}",
                             "GITHUB_ACTOR": NFD}).student
    assert found == NFC


def test_submit_binds_a_student_given_in_another_form(tmp_path):
    answers = tmp_path / "answers.yaml"
    answers.write_bytes(_answers(NFC))
    graded = api.submit(answers=answers, student=NFD, outputs={})
    assert graded.student == NFC


@pytest.mark.parametrize("names, roster, expected", [
    (["Bob"], ["bob"], {"bob": None}),  # the roster's spelling wins
    (["bob"], ["Bob"], {"Bob": None}),
    (["Bob", "bob"], [], {"Bob": "only in case", "bob": "only in case"}),
    (["Bob", "bob"], ["bob"], {"bob": "only in case"}),  # both become bob: one is refused below as a clash
    (["Bob", "kim"], ["BOB", "Bob"], {"Bob": None, "kim": None}),  # a roster with both: kept as written
    (["ANN"], ["ann", "Ann"], {"ANN": None}),  # two roster spellings: which one is unclear, kept as written
])
def test_the_case_policy(tmp_path, names, roster, expected):
    folder = tmp_path / "in"
    folder.mkdir()
    for name in names:
        (folder / f"{name}.yaml").write_bytes(_answers(name))
    found = one_spelling(discover([folder]), roster)
    problems: dict[str, str | None] = {}
    for submission in found:
        problem = submission.problem
        problems[submission.name] = problems.get(submission.name) or (
            "only in case" if problem and "only in case" in problem else problem)
    if names == ["Bob", "bob"] and roster == ["bob"]:
        # Both take the roster's spelling: the same person twice, graded as one student with two attempts.
        assert [submission.name for submission in found] == ["bob", "bob"]
        assert all(submission.problem is None for submission in found)
    else:
        assert problems == expected


@pytest.mark.slow
def test_ids_that_differ_only_in_case_never_share_a_folder(tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("Bob", "bob", "kim"):
        (folder / f"{name}.yaml").write_bytes(_answers(name))
    summary = api.grade(submissions=[folder], out=tmp_path / "out")
    assert summary.graded == 1
    assert sorted(student for student, _, _ in summary.failed) == ["Bob", "bob"]
    assert sorted(path.name for path in (tmp_path / "out").iterdir() if path.is_dir()) == ["kim"]
