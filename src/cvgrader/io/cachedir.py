"""cvgrader's cache folder, used only when the current user alone can write it, and its signed entries."""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import stat
import sys
import tempfile
from pathlib import Path

from cvgrader.core.safetext import terminal_text

# Whoever can write a cache file chooses code that the grader runs (a pickle, Jinja bytecode), so a
# folder, or a file in it, that someone else owns or may write is never read from or written to.
_WRITABLE_BY_OTHERS = stat.S_IWGRP | stat.S_IWOTH

# Every entry is signed, and an entry whose signature is wrong is a miss before a byte of it is
# unpickled or unmarshalled. The restricted unpickler decides which classes a pickle may build, but
# not how deep it nests: 150 KB of nested tuples used as a dict key make CPython's hashing recurse
# in C until it segfaults, and a Jinja bytecode file is code that runs. Bounding the pickle's shape
# instead (walking its opcodes with pickletools before loading) would cost every warm run a pass in
# Python over the whole bank and would still leave the bytecode file trusted; an HMAC costs a hash.
# The key lives outside the cache folder (in the user's data folder, mode 0600), so a file that
# reaches the cache some other way (copied, restored from a CI cache, planted, cut short) was not
# signed with it. The owner and mode checks stay the boundary: whoever can write both folders is you.
KEY_FILE = "cache.key"
_KEY_BYTES = 32
_TAG_BYTES = hashlib.sha256().digest_size
_PRIVATE = 0o077  # a key that others may read (or write) can be forged with: it is replaced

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
    """The data `write` stored in the cache file `path`, or None when the file is missing,
    unreadable, not safe to trust, or not signed with this user's cache key (planted, copied from
    elsewhere, or damaged).

    A file is trusted when it is a regular file (not a symlink) of the current user's that no one
    else may write. Raises nothing.
    """
    signed = _read_private(path, _WRITABLE_BY_OTHERS)
    key = signing_key()
    if signed is None or key is None or len(signed) < _TAG_BYTES:
        return None
    tag, data = signed[:_TAG_BYTES], signed[_TAG_BYTES:]
    return data if hmac.compare_digest(tag, _tag(key, path.name, data)) else None


def write(path: Path, data: bytes) -> None:
    """Replace the cache file `path` by `data`, signed with this user's cache key, atomically:
    readers see the old file or the new one.

    Raises OSError when it cannot be written or there is no usable key (the caller decides whether
    that matters).
    """
    key = signing_key()
    if key is None:
        raise OSError("no cache key to sign the entry with")
    _replace(path, _tag(key, path.name, data) + data)


def signing_key() -> bytes | None:
    """This user's cache key: the KEY_FILE in cvgrader's user data folder (~/.local/share/cvgrader
    on Linux), made (mode 0600) when missing, and replaced when it is damaged or others may read it.

    Returns None when CVGRADER_NO_CACHE is set, when the key cannot be made, or when it cannot be
    kept safe (its folder is not the user's alone: one line on standard error says so). Raises nothing.
    """
    if os.environ.get("CVGRADER_NO_CACHE"):
        return None
    # Lazy for start-up time, as in cache_dir.
    from platformdirs import user_data_dir

    folder = _safe_folder(Path(user_data_dir("cvgrader", appauthor=False)),
                          advice="make it a folder only you can write (chmod 700)", what="the cache key's folder")
    if folder is None:
        return None
    path = folder / KEY_FILE
    # Read each time it is asked for (a few times a command): a key remembered on the side would
    # outlive a key file replaced by another process.
    key = _read_private(path, _PRIVATE)
    if key is None or len(key) != _KEY_BYTES:
        try:
            key = _new_key(path, replace=key is not None or os.path.lexists(path))
        except OSError:
            return None
    return key


def _new_key(path: Path, *, replace: bool) -> bytes:
    """A fresh key at `path`; when none was there, the one another process made first wins."""
    key = secrets.token_bytes(_KEY_BYTES)
    handle = tempfile.NamedTemporaryFile(dir=path.parent, prefix=path.name, suffix=".tmp", delete=False)  # 0600
    try:
        with handle:
            handle.write(key)
        if replace:
            os.replace(handle.name, path)
            return key
        try:
            # A link fails where a file is already there, so concurrent first runs agree on one key.
            os.link(handle.name, path)
        except FileExistsError:
            theirs = _read_private(path, _PRIVATE)
            if theirs is None or len(theirs) != _KEY_BYTES:
                raise OSError("the cache key another process made is not usable") from None
            return theirs
        except OSError:  # a file system without hard links
            os.replace(handle.name, path)
        return key
    finally:
        try:
            os.unlink(handle.name)
        except OSError:
            pass


def _tag(key: bytes, name: str, data: bytes) -> bytes:
    # The entry's name is signed with it, so a signed entry cannot be served under another bank's name.
    message = b"cvgrader cache entry\0" + name.encode("utf-8", "surrogateescape") + b"\0"
    return hmac.new(key, message + data, hashlib.sha256).digest()


def _read_private(path: Path, forbidden: int) -> bytes | None:
    """The bytes of `path` when it is a regular file of the current user's with none of the
    `forbidden` mode bits, else None. Raises nothing."""
    try:
        descriptor = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_BINARY", 0))
    except (OSError, ValueError):
        return None
    try:
        with os.fdopen(descriptor, "rb") as handle:
            # Checked on the open file, so a file swapped in after the check is not what is read.
            if _problem(os.fstat(handle.fileno()), folder=False, forbidden=forbidden) is not None:
                return None
            return handle.read()
    except (OSError, ValueError, MemoryError):
        return None


def _replace(path: Path, data: bytes) -> None:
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


_CACHE_ADVICE = "use a folder only you can write (chmod 700), or set CVGRADER_CACHE_DIR to one"


def _safe_folder(path: Path, *, advice: str = _CACHE_ADVICE, what: str = "") -> Path | None:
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
        _warn(f"{what} {path}".strip(), problem, advice)
        return None
    return path


def _problem(found: os.stat_result, *, folder: bool, forbidden: int = _WRITABLE_BY_OTHERS) -> str | None:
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
    if found.st_mode & forbidden & _WRITABLE_BY_OTHERS:
        return "can be written by other users"
    if found.st_mode & forbidden:
        return "can be read by other users"
    return None


def _warn(subject: str, problem: str, advice: str) -> None:
    if subject in _warned:
        return
    _warned.add(subject)
    print(terminal_text(f"cvgrader: not using the cache: {subject} {problem}; {advice}."), file=sys.stderr)
