"""Past one process and one machine: worker processes, a Dask cluster and shards merged all give the gradebook
one process gives."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from cvgrader import api
from cvgrader.batch import discover
from cvgrader.batch.discovery import in_shard

from batchkit import content, copy_marks


def test_worker_processes_give_the_gradebook_one_process_gives(submissions, tmp_path):
    api.grade(submissions=[submissions], out=tmp_path / "one", workers=1)
    api.grade(submissions=[submissions], out=tmp_path / "two", workers=2)
    assert content(tmp_path / "two" / "gradebook.sqlite") == content(tmp_path / "one" / "gradebook.sqlite")
    for report in (tmp_path / "one").rglob("report.html"):
        assert (tmp_path / "two" / report.relative_to(tmp_path / "one")).read_text() == report.read_text()


def test_a_dask_cluster_gives_the_gradebook_one_process_gives(submissions, tmp_path):
    distributed = pytest.importorskip("distributed", reason="dask is not installed: pip install 'cvgrader[dask]'")
    api.grade(submissions=[submissions], out=tmp_path / "one", workers=1)
    import dask

    # Dask's scratch space goes in the test's own folder, not the machine's temporary one.
    with dask.config.set({"temporary-directory": str(tmp_path / "scratch")}), distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        api.grade(submissions=[submissions], out=tmp_path / "dask", dask=cluster.scheduler_address)
    assert content(tmp_path / "dask" / "gradebook.sqlite") == content(tmp_path / "one" / "gradebook.sqlite")


def test_shards_share_out_every_submission_once_whatever_the_order(submissions):
    found = discover([submissions])
    shares = [[s.name for s in found if in_shard(s, index, 3)] for index in (1, 2, 3)]
    assert sorted(sum(shares, [])) == sorted(s.name for s in found)
    assert all(shares)  # twelve names, three shares: none is empty
    assert [[s.name for s in reversed(found) if in_shard(s, 1, 3)]][0] == list(reversed(shares[0]))


def test_merged_shards_give_the_gradebook_and_reports_one_run_gives(submissions, tmp_path):
    api.grade(submissions=[submissions], out=tmp_path / "whole")
    for index in (1, 2):
        api.grade(submissions=[submissions], out=tmp_path / f"shard-{index}", shard=(index, 2))
    summary = api.merge(shards=[tmp_path / "shard-1", tmp_path / "shard-2"], out=tmp_path / "merged")
    assert content(tmp_path / "merged" / "gradebook.sqlite") == content(tmp_path / "whole" / "gradebook.sqlite")
    assert (tmp_path / "merged" / "grades.csv").read_text() == (tmp_path / "whole" / "grades.csv").read_text()
    for report in (tmp_path / "whole").rglob("results.json"):
        assert json.loads((tmp_path / "merged" / report.relative_to(tmp_path / "whole")).read_text()) == \
            json.loads(report.read_text())
    again = api.merge(shards=[tmp_path / "shard-1", tmp_path / "shard-2"], out=tmp_path / "merged")
    assert again.graded == summary.graded
    assert content(tmp_path / "merged" / "gradebook.sqlite") == content(tmp_path / "whole" / "gradebook.sqlite")


@pytest.mark.slow
def test_shards_of_a_course_with_variants_check_copies_across_the_class_once_merged(variant_course, tmp_path):
    roster_config, generated = variant_course
    submissions = Path(shutil.copytree(generated, tmp_path / "submissions"))
    # Without a roster, a shard knows only its own students' numbers; the merge knows the class's.
    config = tmp_path / "cvgrade.toml"
    config.write_text(roster_config.read_text().split("[class]")[0])
    found = discover([submissions])
    copier = next(s for s in found if in_shard(s, 1, 2))
    source = next(s for s in found if in_shard(s, 2, 2))
    theirs = next(entry for entry in api.key(student=source.name, config=config) if entry.exercise.id == "1a")
    data = yaml.safe_load(copier.answers.read_text())
    data["answers"]["1a"] = [str(value) for value in theirs.expected]
    copier.answers.write_text(yaml.safe_dump(data))
    for index in (1, 2):
        api.grade(submissions=[submissions], out=tmp_path / f"shard-{index}", shard=(index, 2), config=config)
    assert "1a" not in copy_marks(tmp_path / "shard-1" / "gradebook.sqlite", copier.name)
    api.merge(shards=[tmp_path / "shard-1", tmp_path / "shard-2"], out=tmp_path / "merged", config=config)
    assert copy_marks(tmp_path / "merged" / "gradebook.sqlite", copier.name)["1a"] == [source.name]
    # Where the student's own files are concerned, the merge changes nothing: they name no classmate.
    merged = json.loads((tmp_path / "merged" / copier.name / "results.json").read_text())
    assert not any("matches_variant_of" in item for item in merged["items"])
    assert source.name in (tmp_path / "merged" / "class-report.html").read_text(encoding="utf-8")
