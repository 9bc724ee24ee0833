"""An installed wheel works outside a checkout: the bank, templates and key ship as package data."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_the_wheel_grades_the_bundled_assignment_outside_the_checkout(tmp_path):
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path / "dist"),
                            str(REPO)], capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    [wheel] = (tmp_path / "dist").glob("cvgrader-*.whl")
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    assert len(list((site / "cvgrader" / "data" / "exercises" / "assignment-1").glob("*.yaml"))) == 37

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site), "CVGRADER_NO_CACHE": "1"}
    where = subprocess.run([sys.executable, "-c", "import cvgrader.io.paths as p; print(p.bundled('templates'))"],
                           cwd=elsewhere, env=env, capture_output=True, text=True, check=True)
    assert Path(where.stdout.strip()) == site / "cvgrader" / "data" / "templates"

    key = site / "cvgrader" / "data" / "solutions" / "assignment-1.yaml"
    graded = subprocess.run([sys.executable, "-m", "cvgrader", "submit", str(key), "--json", "-"],
                            cwd=elsewhere, env=env, capture_output=True, text=True)
    assert graded.returncode == 0, graded.stderr
    assert json.loads(graded.stdout)["score"] == 60
    assert (elsewhere / "report.html").stat().st_size > 10_000
