"""cvgrader's cache folder, used only when the current user alone can write to it."""

from __future__ import annotations

import os
import stat
import sys
import tempfile
from pathlib import Path

# Whoever can write a cache file chooses code that the grader runs (a pickle, Jinja bytecode), so a
# folder, or a file in it, that someone else owns or may write is never read from or written to.
_WRITABLE_BY_OTHERS = stat.S_IWGRP | stat.S_IWOTH

_warned: set[str] = set()


def cache_dir() -> Path | None:
    """The cache folder, created (mode 0700) when missing.

    Returns $CVGRADER_CACHE_DIR, else the platform's user cache folder for cvgrader
    (~/.cache/cvgrader on Linux); None when CVGRADER_NO_CACHE is set, when the folder cannot be
    created, or when it is not a folder of the current user's that no one else may write (then
    one line on standard error says so, once per process). Raises nothing.
    """
    if os.environ.get("CVGRADER_NO_CACHE"):
        return None
    chosen = os.environ.get("CVGRADER_CACHE_DIR")
    if not chosen:
        # Lazy for start-up time: only a run without CVGRADER_CACHE_DIR needs it.
        from platformdirs import user_cache_dir

        chosen = user_cache_dir("cvgrader", appauthor=False)
    return _safe_folder(Path(chosen))


def subfolder(name: str) -> Path | None:
    """The folder `name` inside the cache folder, under the same rule as cache_dir; None if unsafe or off."""
    directory = cache_dir()
    return None if directory is None else _safe_folder(directory / name)


def read(path: Path) -> bytes | None:
    """The bytes of the cache file `path`, or None when it is missing, unreadable or not safe to trust.

    A file is trusted when it is a regular file (not a symlink) of the current user's that no one
    else may write. Raises nothing.
    """
    try:
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_BINARY", 0))
    except (OSError, ValueError):
        return None
    try:
        with os.fdopen(descriptor, "rb") as handle:
            # Checked on the open file, so a file swapped in after the check is not what is read.
            if _problem(os.fstat(handle.fileno()), folder=False) is not None:
                return None
            return handle.read()
    except (OSError, ValueError, MemoryError):
        return None


def write(path: Path, data: bytes) -> None:
    """Replace the cache file `path` by `data` atomically: readers see the old file or the new one.

    Raises OSError when it cannot be written (the caller decides whether that matters).
    """
    handle = tempfile.NamedTemporaryFile(dir=path.parent, prefix=path.name, suffix=".tmp", delete=False)
    try:
        with handle:
            handle.write(data)
        try:
            os.replace(handle.name, path)
        except IsADirectoryError:
            os.rmdir(path)  # an empty folder where an entry belongs; a full one is left, and stays a miss
            os.replace(handle.name, path)
    except BaseException:
        try:
            os.unlink(handle.name)
        except OSError:
            pass
        raise


def _safe_folder(path: Path) -> Path | None:
    # Resolved once and used from then on, so a symlink changed after the check cannot redirect us;
    # a link to a folder of one's own is fine, and the folder itself is what is checked.
    try:
        path = Path(os.path.realpath(path))
        try:
            path.mkdir(parents=True, mode=0o700)
        except FileExistsError:
            pass
        found = os.lstat(path)
    except (OSError, ValueError):
        return None
    problem = _problem(found, folder=True)
    if problem is not None:
        _warn(path, problem)
        return None
    return path


def _problem(found: os.stat_result, *, folder: bool) -> str | None:
    if folder and not stat.S_ISDIR(found.st_mode):
        return "is not a folder"
    if not folder and not stat.S_ISREG(found.st_mode):
        return "is not a regular file"
    getuid = getattr(os, "getuid", None)
    if getuid is None:
        # Windows: no POSIX owner or mode bits; the default folder is under the user's own profile,
        # protected by its ACLs, and a folder named in CVGRADER_CACHE_DIR is the user's choice.
        return None
    if found.st_uid != getuid():
        return "belongs to another user"
    if found.st_mode & _WRITABLE_BY_OTHERS:
        return "can be written by other users"
    return None


def _warn(path: Path, problem: str) -> None:
    if str(path) in _warned:
        return
    _warned.add(str(path))
    print(f"cvgrader: not using the cache: {path} {problem}; use a folder only you can write (chmod 700), "
          "or set CVGRADER_CACHE_DIR to one.", file=sys.stderr)
