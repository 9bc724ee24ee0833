"""A small generated class (bench/make_class.py) and a course with variants, made once per session."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from batchkit import SECRET, make_class


@pytest.fixture(scope="session")
def generated(tmp_path_factory) -> Path:
    """Twelve students' answers files, the same every run."""
    folder = tmp_path_factory.mktemp("class") / "submissions"
    make_class.make_class(folder, 12, seed=7)
    return folder


@pytest.fixture
def submissions(generated, tmp_path) -> Path:
    """A copy of the generated class that a test may change."""
    return Path(shutil.copytree(generated, tmp_path / "submissions"))


@pytest.fixture(scope="session")
def variant_course(tmp_path_factory) -> tuple[Path, Path]:
    """A course with variants on (and its roster), and six students' answers for their own numbers."""
    folder = tmp_path_factory.mktemp("variants")
    students = [f"s{number:05d}" for number in range(1, 7)]
    (folder / "roster.txt").write_text("\n".join(students) + "\n")
    config = folder / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster_file = "roster.txt"\n')
    make_class.make_class(folder / "submissions", 6, seed=3, secret=SECRET)
    return config, folder / "submissions"
