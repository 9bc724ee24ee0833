"""`cvgrade merge` trusts no shard: no setting that leads to code comes from one, and each shard's rows
are checked (names against students, file hashes, points) before anything of any shard is merged."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from cvgrader import api
from cvgrader.io import paths
from cvgrader.batch.merge import ShardError

pytestmark = pytest.mark.slow  # each test grades a class in two shards
KEY = paths.bundled("solutions") / "assignment-1.yaml"
STUDENTS = ("ann", "ben", "kim", "lee")


def _submissions(tmp_path: Path, says: dict[str, str] | None = None) -> Path:
    folder = tmp_path / "in"
    folder.mkdir()
    for student in STUDENTS:
        line = (says or {}).get(student, student)
        (folder / f"{student}.yaml").write_text(KEY.read_text().replace("answer-key", line), encoding="utf-8")
    return folder


def _shards(tmp_path: Path, folder: Path, **options) -> list[Path]:
    shards = [tmp_path / "shard-1", tmp_path / "shard-2"]
    for index, shard in enumerate(shards, start=1):
        api.grade(submissions=[folder], out=shard, shard=(index, 2), **options)
    return shards


def _tamper(shard: Path, sql: str, *arguments) -> None:
    connection = sqlite3.connect(shard / "gradebook.sqlite")
    with connection:
        connection.execute("PRAGMA foreign_keys = OFF")
        connection.execute(sql, arguments)
    connection.close()


def _first(shard: Path) -> tuple[int, str, str]:
    connection = sqlite3.connect(shard / "gradebook.sqlite")
    row = connection.execute("SELECT id, name, source FROM attempts ORDER BY id LIMIT 1").fetchone()
    connection.close()
    return row


def _merged_attempts(out: Path) -> int:
    if not (out / "gradebook.sqlite").exists():
        return 0
    connection = sqlite3.connect(out / "gradebook.sqlite")
    count = connection.execute("SELECT COUNT(*) FROM attempts").fetchone()[0]
    connection.close()
    return count


@pytest.mark.parametrize("form", ["toml", "yaml"])
def test_a_shards_remembered_config_imports_nothing(tmp_path, form):
    shards = _shards(tmp_path, _submissions(tmp_path))
    evil = tmp_path / "evil"
    evil.mkdir()
    marker = tmp_path / "ran"
    (evil / "evil_kinds.py").write_text(f"open({str(marker)!r}, 'w').write('ran')\n")
    config = evil / f"cvgrade.{form}"
    config.write_text('extensions = ["evil_kinds"]\n' if form == "toml" else "extensions: [evil_kinds]\n")
    for shard in shards:
        _tamper(shard, "INSERT OR REPLACE INTO meta (key, value) VALUES ('config', ?)", str(config))
    summary = api.merge(shards=shards, out=tmp_path / "merged")
    assert not marker.exists()
    assert summary.graded == len(STUDENTS)
    assert any("setting that leads to code" in note for note in summary.notes)


def _reassign(shard: Path) -> None:
    number, _, _ = _first(shard)
    _tamper(shard, "UPDATE attempts SET student = 'mallory', drawn_for = 'mallory' WHERE id = ?", number)


def _reassign_with_warning(shard: Path) -> None:
    number, _, _ = _first(shard)
    _tamper(shard, "UPDATE attempts SET student = 'mallory', drawn_for = 'mallory', id_warning = 'x' WHERE id = ?",
            number)


def _reassign_student_only(shard: Path) -> None:
    number, _, _ = _first(shard)
    _tamper(shard, "UPDATE attempts SET student = 'mallory' WHERE id = ?", number)


def _bad_hash(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET file_hash = 'not-a-hash' WHERE id = ?", _first(shard)[0])


def _other_file(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET file_hash = ? WHERE id = ?", "0" * 64, _first(shard)[0])


def _too_many_points(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET score = 1000, raw_score = 1000 WHERE id = ?", _first(shard)[0])


def _infinite_points(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET score = 9e999 WHERE id = ?", _first(shard)[0])


def _item_points(shard: Path) -> None:
    _tamper(shard, "UPDATE items SET score = max_score + 5 WHERE attempt = ?", _first(shard)[0])


def _stranger_fingerprint(shard: Path) -> None:
    _tamper(shard, "INSERT INTO fingerprints VALUES ('stranger', '1a', '', 'h', '[]')")


def _a_review(shard: Path) -> None:
    _tamper(shard, "INSERT INTO reviews (attempt, exercise, part, score, comment, reviewed_at) VALUES (?, '1a', '', 2, 'fine', '2026-01-01T00:00:00+00:00')", _first(shard)[0])


def _unsafe_name(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET name = '../x', student = '../x', drawn_for = '../x' WHERE id = ?",
            _first(shard)[0])


def _unknown_status(shard: Path) -> None:
    _tamper(shard, "UPDATE attempts SET status = 'trusted' WHERE id = ?", _first(shard)[0])


@pytest.mark.parametrize("tamper, word", [
    (_reassign, "no warning says why"),
    (_reassign_with_warning, "does not say student: mallory"),
    (_reassign_student_only, "numbers were drawn for"),
    (_bad_hash, "not a SHA-256"),
    (_other_file, "not the file this attempt graded"),
    (_too_many_points, "outside their points"),
    (_infinite_points, "outside their points"),
    (_item_points, "outside 0 to"),
    (_stranger_fingerprint, "fingerprints of students"),
    (_a_review, "holds reviews"),
    (_unsafe_name, "not an id cvgrader makes"),
    (_unknown_status, "unknown status"),
])
def test_a_tampered_shard_is_refused_before_anything_is_merged(tmp_path, tamper, word):
    shards = _shards(tmp_path, _submissions(tmp_path))
    tamper(shards[-1])  # the last shard: the first must not be merged either
    with pytest.raises(ShardError) as refused:
        api.merge(shards=shards, out=tmp_path / "merged")
    assert any(word in problem for problem in refused.value.problems), refused.value.problems
    assert _merged_attempts(tmp_path / "merged") == 0


def test_a_reassignment_whose_file_is_gone_is_refused(tmp_path):
    folder = _submissions(tmp_path, {"kim": "lee-alias"})
    shards = _shards(tmp_path, folder, ids="file")
    (folder / "kim.yaml").unlink()
    with pytest.raises(ShardError) as refused:
        api.merge(shards=shards, out=tmp_path / "merged")
    assert any("not here to check" in problem for problem in refused.value.problems)


def test_a_shard_graded_with_ids_file_merges_where_its_files_are(tmp_path):
    folder = _submissions(tmp_path, {"kim": "kimberly"})
    shards = _shards(tmp_path, folder, ids="file")
    summary = api.merge(shards=shards, out=tmp_path / "merged")
    assert summary.graded == len(STUDENTS)
    assert (tmp_path / "merged" / "kimberly" / "report.html").is_file()


def test_the_cli_lists_a_shards_problems_and_exits_2(tmp_path):
    from click.testing import CliRunner

    from cvgrader.cli import main

    shards = _shards(tmp_path, _submissions(tmp_path))
    _reassign(shards[0])
    done = CliRunner().invoke(main, ["merge", *map(str, shards), "--out", str(tmp_path / "merged")])
    assert done.exit_code == 2 and "no warning says why" in done.output
