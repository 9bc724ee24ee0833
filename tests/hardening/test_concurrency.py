"""Twenty `cvgrade submit` processes on one cold cache folder: no crash, no corrupt cache, and the
grades of one run at a time."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cvgrader.spec import cache as bankcache
from cvgrader.spec.bank import fingerprint
from cvgrader.io import cachedir

from hostile import FIXTURES, environment, small_bank

RUNS = 20


def submit(answers: Path, bank: Path, out: Path, cache: Path, home: Path) -> subprocess.Popen[str]:
    env = environment(CVGRADER_CACHE_DIR=str(cache), HOME=str(home), XDG_DATA_HOME=str(home / ".local" / "share"))
    env.pop("CVGRADER_NO_CACHE", None)
    return subprocess.Popen([sys.executable, "-m", "cvgrader", "submit", str(answers), "--exercises", str(bank),
                             "--report", str(out / "r.html"), "--json", str(out / "r.json")], cwd=out,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def finish(process: subprocess.Popen[str]) -> tuple[int, str]:
    # Only a guard against a hung suite, far above any run's time; no speed is asserted.
    _, err = process.communicate(timeout=900)
    return process.returncode, err


@pytest.mark.slow
def test_twenty_submits_on_one_cold_cache_agree_with_one_run_alone(tmp_path):
    # Wrong answers with their diagnoses, on a small bank: twenty runs of the whole bank take a minute
    # on two cores, and the race is in the cache, which a small bank fills as the whole one does.
    answers = FIXTURES / "wrong-answers.yaml"
    bank = small_bank(tmp_path)
    home, home_alone = tmp_path / "home", tmp_path / "home-alone"  # the twenty make their signing key at once
    home.mkdir()
    home_alone.mkdir()
    alone = tmp_path / "alone"
    alone.mkdir()
    assert finish(submit(answers, bank, alone, tmp_path / "cache-alone", home_alone)) == (0, "")
    expected = json.loads((alone / "r.json").read_text(encoding="utf-8"))
    assert len({item["status"] for item in expected["items"]}) >= 2  # grades that could come out otherwise

    cache = tmp_path / "cache"
    folders = [tmp_path / f"run-{n}" for n in range(RUNS)]
    for folder in folders:
        folder.mkdir()
    processes = [submit(answers, bank, folder, cache, home) for folder in folders]
    outcomes = [finish(process) for process in processes]
    assert outcomes == [(0, "")] * RUNS
    for folder in folders:
        assert json.loads((folder / "r.json").read_text(encoding="utf-8")) == expected
        assert (folder / "r.html").stat().st_size > 5_000

    names = sorted(path.name for path in cache.iterdir())
    entry = f"{fingerprint(bank)}.pickle"
    assert names == sorted([entry, "templates"])
    assert not [path for path in cache.rglob("*") if path.name.endswith(".tmp")]
    # The first runs made the signing key together: one key, which every entry is signed with.
    keys = home / ".local" / "share" / "cvgrader"
    assert sorted(path.name for path in keys.iterdir()) == [cachedir.KEY_FILE]
    later = submit(answers, bank, alone, cache, home)  # and the cache they left serves a later run
    assert finish(later) == (0, "")
    assert json.loads((alone / "r.json").read_text(encoding="utf-8")) == expected
