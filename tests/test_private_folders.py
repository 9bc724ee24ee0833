"""Every test keeps its state in folders of its own inside pytest's basetemp, and so do its subprocesses."""

from __future__ import annotations

import json
import os
import pwd
import subprocess
import sys
import tempfile
from pathlib import Path

from cvgrader import api
from cvgrader.spec import cache as bankcache

REAL_HOME = Path(pwd.getpwuid(os.getuid()).pw_dir)


def test_home_cache_and_tmpdir_are_the_tests_own_and_start_empty(private_folders, tmp_path_factory):
    basetemp = tmp_path_factory.getbasetemp()
    for folder in (private_folders.home, private_folders.cache, private_folders.tmp):
        assert folder.is_relative_to(basetemp) and not folder.is_relative_to(REAL_HOME)
        assert list(folder.iterdir()) == []
    assert Path.home() == private_folders.home
    assert bankcache.cache_dir() == private_folders.cache
    assert Path(tempfile.gettempdir()) == private_folders.tmp


def test_a_subprocess_inherits_them(private_folders):
    code = ("import json, pathlib, tempfile, cvgrader.spec.cache as b; "
            "print(json.dumps([str(pathlib.Path.home()), str(b.cache_dir()), tempfile.gettempdir()]))")
    seen = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                          env={**os.environ, "PYTHONPATH": str(Path(api.__file__).parents[2])})
    assert json.loads(seen.stdout) == [str(private_folders.home), str(private_folders.cache), str(private_folders.tmp)]


def test_loading_the_bank_writes_its_cache_only_there(private_folders):
    api.load_assignment()
    assert len(list(private_folders.cache.glob("*.pickle"))) == 1
