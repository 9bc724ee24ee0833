"""The bank cache serves an unchanged bank, never a stale one, and survives a broken cache file."""

from __future__ import annotations

import shutil

import pytest

from cvgrader import api
from cvgrader.spec import cache as bankcache
from cvgrader.spec.bank import fingerprint
from cvgrader.io import paths
from cvgrader.engine.solve import solve


@pytest.fixture()
def bank(tmp_path, monkeypatch):
    monkeypatch.setenv("CVGRADER_CACHE_DIR", str(tmp_path / "cache"))
    folder = tmp_path / "bank"
    shutil.copytree(paths.assignment_dir(), folder)
    return folder


def test_second_load_comes_from_the_cache_with_the_same_answers(bank):
    first = api.load_assignment(exercises=bank)
    assert bankcache.load(fingerprint(bank)) is not None
    second = api.load_assignment(exercises=bank)
    assert [e.id for e in second] == [e.id for e in first]
    assert second[0] is not first[0]  # read back, not the same objects
    assert [solve(e).expected for e in second] == [solve(e).expected for e in first]


def test_an_edited_spec_is_not_served_from_the_cache(bank):
    api.load_assignment(exercises=bank)
    spec = bank / "2a.yaml"
    spec.write_text(spec.read_text(encoding="utf-8").replace("t: [2, 3]", "t: [5, 3]"), encoding="utf-8")
    assert bankcache.load(fingerprint(bank)) is None
    exercise = next(e for e in api.load_assignment(exercises=bank) if e.id == "2a")
    assert solve(exercise).expected == (6, 4)


def test_a_broken_spec_is_reported_even_after_a_good_load(bank):
    api.load_assignment(exercises=bank)
    (bank / "2a.yaml").write_text("id: 2a\n", encoding="utf-8")
    with pytest.raises(api.SpecError):
        api.load_assignment(exercises=bank)


def test_a_corrupt_cache_file_is_ignored(bank, tmp_path):
    api.load_assignment(exercises=bank)
    for file in (tmp_path / "cache").glob("*.pickle"):
        file.write_bytes(b"not a pickle")
    assert bankcache.load(fingerprint(bank)) is None
    assert len(api.load_assignment(exercises=bank)) == 37


def test_the_cache_can_be_turned_off(bank, tmp_path, monkeypatch):
    monkeypatch.setenv("CVGRADER_NO_CACHE", "1")
    api.load_assignment(exercises=bank)
    assert not (tmp_path / "cache").exists()


def test_variants_from_cached_templates_equal_fresh_ones(bank):
    first, second = api.load_assignment(exercises=bank), api.load_assignment(exercises=bank)
    assert second.templates and all(second.template(e) is second.templates[e.id] for e in second if e.id in second.templates)
    fresh = first.variants("alice", "a-secret-of-sixteen+")
    cached = second.variants("alice", "a-secret-of-sixteen+")
    assert [v.drawn for v in cached] == [v.drawn for v in fresh]
    assert [v.solution.expected for v in cached] == [v.solution.expected for v in fresh]
    assert sum(bool(v.drawn) for v in cached) >= 15
