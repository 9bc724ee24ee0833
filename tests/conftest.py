"""Shared test set-up: private folders for the run and for each test, a Hypothesis profile, one browser, spec files."""

from __future__ import annotations

import tempfile
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import configuration, settings

from browser import chromium  # noqa: F401  (a session fixture: one browser for the whole run)

# SymPy's first call of a kind of simplification is slow (caches warm up), and these machines are
# shared: a per-example deadline would fail on timing, not on behaviour. Derandomised so a CI
# failure reproduces on a developer's machine, which also makes an example database pointless.
settings.register_profile("cvgrader", deadline=None, derandomize=True, max_examples=50, database=None)
settings.load_profile("cvgrader")


@dataclass(frozen=True, slots=True)
class PrivateFolders:
    """Where a test's processes keep their state: each is empty when the test starts."""

    home: Path
    cache: Path  # CVGRADER_CACHE_DIR
    tmp: Path  # TMPDIR


def _make_private(root: Path) -> PrivateFolders:
    folders = PrivateFolders(root / "home", root / "cvgrader-cache", root / "tmp")
    for folder in (folders.home, folders.cache, folders.tmp):
        folder.mkdir(mode=0o700)
    return folders


def _environment(folders: PrivateFolders) -> dict[str, str]:
    return {"HOME": str(folders.home), "XDG_CACHE_HOME": str(folders.home / ".cache"),
            "XDG_CONFIG_HOME": str(folders.home / ".config"), "XDG_DATA_HOME": str(folders.home / ".local" / "share"),
            "XDG_STATE_HOME": str(folders.home / ".local" / "state"),
            "CVGRADER_CACHE_DIR": str(folders.cache), "TMPDIR": str(folders.tmp)}


_session = pytest.MonkeyPatch()


@pytest.hookimpl(trylast=True)
def pytest_configure(config: pytest.Config) -> None:
    # Test modules load the bank while they are collected, and session fixtures (the browser) start
    # before any test's own folders exist: both get folders of the run, inside pytest's basetemp.
    # The tmpdir plugin makes its factory in its own pytest_configure, hence trylast.
    folders = _make_private(config._tmp_path_factory.mktemp("session", numbered=False))
    for name, value in _environment(folders).items():
        _session.setenv(name, value)
    _session.setattr(tempfile, "tempdir", str(folders.tmp))
    # Hypothesis keeps its files in ./.hypothesis by default, which is the checkout.
    configuration.set_hypothesis_home_dir(folders.home / ".hypothesis")


def pytest_unconfigure(config: pytest.Config) -> None:
    _session.undo()
    configuration.set_hypothesis_home_dir(None)


@pytest.fixture(autouse=True)
def private_folders(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> PrivateFolders:
    """A HOME, a bank cache and a TMPDIR of the test's own, which its subprocesses inherit too."""
    folders = _make_private(tmp_path_factory.mktemp("private"))
    for name, value in _environment(folders).items():
        monkeypatch.setenv(name, value)
    monkeypatch.setattr(tempfile, "tempdir", str(folders.tmp))
    return folders


@pytest.fixture
def write_spec(tmp_path: Path) -> Callable[..., Path]:
    """Writes a spec file NAME with TEXT (dedented) in the test's folder, or in `folder`, and returns its path."""

    def write(name: str, text: str, folder: Path | None = None) -> Path:
        path = (tmp_path if folder is None else folder) / name
        path.write_text(textwrap.dedent(text), encoding="utf-8")
        return path

    return write
