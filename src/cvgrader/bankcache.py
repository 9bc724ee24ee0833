"""A per-user cache of validated, solved exercise folders, so grading skips re-validating an unchanged bank.

Validating specs (JSON Schema) and solving them exactly costs more than grading one submission;
both depend only on the spec files and on cvgrader itself, so their result is kept, keyed by a
fingerprint of both. The cache is an optimisation only: any failure to read or write it is ignored.
"""

from __future__ import annotations

import hashlib
import io
import os
import pickle
import tempfile
from pathlib import Path

from . import __version__
from .cachedir import cache_dir
from .engine import Solution, remember, solve
from .kinds import KINDS
from .model import REQUIRED, Exercise, Kind
from .variants import Template, cached_template, remember_template


def _varies(exercise: Exercise) -> bool:
    return exercise.variants is not None and exercise.variants.varies

_PACKAGE = Path(__file__).resolve().parent


class _BankPickler(pickle.Pickler):
    # Solvers and checks are code: a pickled exercise refers to a registered kind by name. A formula
    # spec's own Kind is data (its solver a plain object) and is kept whole; the marker of a
    # required parameter must stay the one marker.
    def persistent_id(self, obj: object) -> tuple[str, str] | None:
        if obj is REQUIRED:
            return ("required", "")
        return ("kind", obj.name) if isinstance(obj, Kind) and KINDS.get(obj.name) is obj else None


class _BankUnpickler(pickle.Unpickler):
    def persistent_load(self, pid: tuple[str, str]) -> object:
        kind, name = pid
        if kind == "required":
            return REQUIRED
        if kind != "kind" or name not in KINDS:
            raise pickle.UnpicklingError(f"unknown kind {name!r}")
        return KINDS[name]


def fingerprint(folder: Path) -> str:
    digest = hashlib.sha256(f"cvgrader {__version__}\n".encode())
    # cvgrader's own code decides what a spec means: a changed solver must not serve an old key.
    for source in sorted(_PACKAGE.rglob("*.py")):
        stat = source.stat()
        digest.update(f"{source.relative_to(_PACKAGE)} {stat.st_size} {stat.st_mtime_ns}\n".encode())
    for spec in sorted(folder.glob("*.yaml")):
        digest.update(spec.name.encode() + b"\0" + spec.read_bytes() + b"\0")
    return digest.hexdigest()


def load(folder: Path) -> list[Exercise] | None:
    """The cached exercises of `folder` (their solutions primed in the engine), or None."""
    directory = cache_dir()
    if directory is None:
        return None
    try:
        data = (directory / f"{fingerprint(folder)}.pickle").read_bytes()
        # Only this user's own cache directory (mode 0700) is read, written by cvgrader itself.
        entries: list[tuple[Exercise, Solution, Template | None]] = _BankUnpickler(io.BytesIO(data)).load()
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError, TypeError, ValueError):
        return None
    for exercise, solution, template in entries:
        remember(exercise, solution)
        if template is not None:
            remember_template(exercise, template)
    return [exercise for exercise, _, _ in entries]


def store(folder: Path, exercises: list[Exercise]) -> None:
    directory = cache_dir()
    if directory is None:
        return
    try:
        directory.mkdir(parents=True, exist_ok=True, mode=0o700)
        # Templates (each varying spec solved once with symbols) cost more than the rest together,
        # and every graded student of a course with variants needs all of them.
        entries = [(exercise, solve(exercise), cached_template(exercise) if _varies(exercise) else None)
                   for exercise in exercises]
        buffer = io.BytesIO()
        _BankPickler(buffer, protocol=pickle.HIGHEST_PROTOCOL).dump(entries)
        data = buffer.getvalue()
        with tempfile.NamedTemporaryFile(dir=directory, delete=False, suffix=".tmp") as handle:
            handle.write(data)
        os.replace(handle.name, directory / f"{fingerprint(folder)}.pickle")  # atomic: readers never see half a file
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        pass
