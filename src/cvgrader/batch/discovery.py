"""Finding a class's submissions (answers files, per-student folders, files named one by one), with ids safe as paths."""

from __future__ import annotations

import dataclasses
import errno
import hashlib
import re
import stat
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from cvgrader.core.errors import CvgraderError
from cvgrader.io.answers_file import MAX_BYTES
from cvgrader.outputs.classwriters import CLASS_WRITERS
from cvgrader.io.paths import display_path
from cvgrader.core.safetext import normal_id

ANSWERS_NAME = "answers.yaml"  # the file a per-student folder (a student's repository) holds
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]")
MAX_ID_LENGTH = 64
# Names of what a run writes at the top of OUT: a student of that name must not collide with them.
RESERVED = frozenset({*(writer.filename for writer in (CLASS_WRITERS[name] for name in CLASS_WRITERS)),
                      "gradebook.sqlite", "gradebook.sqlite-wal", "gradebook.sqlite-shm", "gradebook.sqlite.lock",
                      "review.csv", "review.html"})


def safe_id(raw: str) -> str:
    """`raw` as a file name: itself when it is already safe, else cleaned and suffixed with a short
    hash of the original, so that two ids that clean to the same name stay apart. The id is first put
    in its one form (NFC), so a name written in NFD (as macOS names files) is the same student."""
    raw = normal_id(raw)
    cleaned = _UNSAFE.sub("_", raw)[:MAX_ID_LENGTH].lstrip(".")
    if cleaned and cleaned == raw and cleaned.lower() not in RESERVED:
        return cleaned
    return f"{cleaned or 'student'}-{hashlib.sha256(raw.encode('utf-8', 'surrogatepass')).hexdigest()[:8]}"


@dataclass(frozen=True, slots=True)
class Submission:
    """One answers file to grade, as found; `problem` says why it cannot be read at all."""

    name: str  # the id its file or folder name gives, made safe
    answers: Path
    source: str  # as the instructor would name it in a message
    folder: Path | None = None  # the student's own folder (a repository, perhaps), in that layout
    problem: str | None = None

    def content(self) -> tuple[bytes | None, str | None]:
        """The file's bytes, or None and why they cannot be had. Only a regular file is opened, and
        without blocking: a FIFO or a device put there (or swapped in since discovery) is refused."""
        if self.problem is not None:
            return None, self.problem
        unusable = special_file(self.answers)
        if unusable is not None:
            return None, unusable
        try:
            descriptor = os.open(self.answers, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
        except OSError as error:
            return None, f"cannot read the file: {error.strerror}"
        with os.fdopen(descriptor, "rb") as stream:
            found = os.fstat(stream.fileno())
            if not stat.S_ISREG(found.st_mode):  # swapped since it was looked at
                return None, f"{display_path(self.answers)} is {_what(found.st_mode)}, not a file; it is not read"
            if found.st_size > MAX_BYTES:
                return None, f"the file is {found.st_size:,} bytes; at most {MAX_BYTES:,} are accepted"
            try:
                data = stream.read(MAX_BYTES + 1)
            except OSError as error:
                return None, f"cannot read the file: {error.strerror}"
        if len(data) > MAX_BYTES:  # it grew while being read
            return None, f"the file is more than {MAX_BYTES:,} bytes; at most {MAX_BYTES:,} are accepted"
        return data, None

    def key(self) -> str:
        """What identifies this attempt: the hash of its bytes, or of why it has none (so an unreadable
        submission is recorded once, and again only once it changes)."""
        data, problem = self.content()
        return file_hash(data if data is not None else f"unreadable: {problem}".encode())


def file_hash(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


class DiscoveryError(CvgraderError):
    """SUBMISSIONS names nothing that could hold answers."""


def _what(mode: int) -> str:
    """A kind of file that is not a regular one, as a message names it."""
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISDIR(mode):
        return "a folder"
    return "a special file"


def special_file(path: Path) -> str | None:
    """Why `path` is not a regular file that can be read without blocking (a FIFO, a device, a socket,
    a folder, a link that loops or leads nowhere), or None when it is one. Raises nothing."""
    try:
        mode = os.stat(path).st_mode  # through links: those leading outside are refused before this
    except OSError as error:
        if error.errno == errno.ELOOP:
            return f"{display_path(path)} is a link that loops back on itself; it is not followed"
        if error.errno == errno.ENOENT and os.path.islink(path):
            return f"{display_path(path)} is a link to nothing"
        return f"cannot read {display_path(path)}: {error.strerror}"
    return None if stat.S_ISREG(mode) else f"{display_path(path)} is {_what(mode)}, not a file; it is not read"


def _mode(path: Path) -> int | None:
    """The mode of what `path` leads to, None when it leads nowhere (a looping or broken link)."""
    try:
        return os.stat(path).st_mode
    except OSError:
        return None


def discover(inputs: Sequence[Path], *, exclude: Sequence[Path] = ()) -> list[Submission]:
    """Every submission under `inputs`, sorted by name then source.

    A folder holding *.yaml files is a folder of answers files (one per student, named by the
    file); a folder of folders each holding answers.yaml is the repository layout (named by the
    folder); a file is one submission. Hidden entries are skipped, and so are the folders in
    `exclude` (a run's OUT and its gradebook's folder, when they lie inside SUBMISSIONS) and any
    folder holding a gradebook (an earlier run's OUT). Only regular files are read: a FIFO, a device,
    a socket or a link that loops or leads nowhere, where an answers file should be, becomes a
    submission with a problem, as does a link that points outside the folder it was found in.
    Raises DiscoveryError when an input does not exist, or nothing is found.
    """
    skipped = {_real(path) for path in exclude}
    found: list[Submission] = []
    for given in inputs:
        mode = _mode(given)
        if mode is not None and stat.S_ISDIR(mode):
            found += _folder(given, skipped)
        elif mode is not None or os.path.islink(given):
            found.append(Submission(safe_id(_stem(given)), given, display_path(given), problem=special_file(given)))
        else:
            raise DiscoveryError(f"{display_path(given)}: no such file or folder")
    if not found:
        raise DiscoveryError(f"no submissions in {', '.join(display_path(given) for given in inputs)}: give a folder "
                             f"of answers files (*.yaml), a folder of folders each holding {ANSWERS_NAME}, or the files")
    return sorted(found, key=lambda submission: (submission.name, submission.source))


def _real(path: Path) -> Path:
    try:
        return path.resolve()
    except (OSError, RuntimeError):  # a link that loops: nothing inside SUBMISSIONS resolves to it
        return path.absolute()


def _is_answers_name(entry: Path) -> bool:
    return entry.suffix in (".yaml", ".yml")


def is_output_folder(folder: Path) -> bool:
    """Whether `folder` is what a run writes (OUT, or a --db folder): it holds a gradebook."""
    return any(os.path.lexists(folder / name) for name in ("gradebook.sqlite", "gradebook.sqlite.lock"))


def _folder(root: Path, skipped: set[Path]) -> Iterable[Submission]:
    real_root = _real(root)
    entries = sorted(entry for entry in root.iterdir() if not entry.name.startswith("."))
    modes = {entry: _mode(entry) for entry in entries}
    # Without answers files of its own, the folder is the repository layout: every folder in it is a student's.
    repositories = not any(_is_answers_name(entry) and not (modes[entry] is not None and stat.S_ISDIR(modes[entry]))
                           for entry in entries)
    for entry in entries:
        source = display_path(entry)
        mode = modes[entry]
        if mode is not None and stat.S_ISDIR(mode):
            if _real(entry) in skipped or (not entry.is_symlink() and is_output_folder(entry)):
                continue  # OUT, or a gradebook's folder, inside SUBMISSIONS: what a run wrote, not a student
            name = safe_id(entry.name)
            problem = _outside(entry, real_root)
            answers = entry / ANSWERS_NAME
            if problem is None and not os.path.lexists(answers):
                if not repositories:
                    continue  # beside answers files, a folder of something else (notes, images)
                others = sorted(path.name for path in entry.glob("*.y*ml") if _mode(path) is not None
                                and stat.S_ISREG(_mode(path) or 0))[:3]
                found = f" (it holds {', '.join(others)})" if others else " (it is empty)" if not any(
                    entry.iterdir()) else ""
                problem = f"no {ANSWERS_NAME} in {source}{found}; name the answers file {ANSWERS_NAME}"
            if problem is None:
                problem = _outside(answers, _real(entry)) or special_file(answers)
            yield Submission(name, answers, display_path(answers), folder=entry, problem=problem)
        elif _is_answers_name(entry) and not repositories:
            yield Submission(safe_id(_stem(entry)), entry, source,
                             problem=_outside(entry, real_root) or special_file(entry))
        elif repositories and (mode is None or not stat.S_ISREG(mode)):
            # Where every entry is a student's folder, one that is a FIFO, a device or a looping link is listed.
            yield Submission(safe_id(entry.name), entry, source, problem=_outside(entry, real_root) or special_file(entry))


def _outside(path: Path, root: Path) -> str | None:
    """Why `path` is not followed (a link that leads outside `root`), or None."""
    if not path.is_symlink():
        return None
    try:
        target = path.resolve(strict=True)
    except (OSError, RuntimeError):
        return special_file(path)  # a link that loops or leads nowhere
    if target == root or root in target.parents:
        return None
    return f"{display_path(path)} is a link to somewhere outside the submissions; it is not followed"


def one_spelling(found: Sequence[Submission], known: Iterable[str] = ()) -> list[Submission]:
    """The case policy: an id is kept as written, except that one differing only in case from exactly one
    `known` id (the roster's) takes the roster's spelling; two submissions whose ids still differ only
    in case are both refused, since a case-insensitive file system (macOS, Windows) would give their
    reports one folder in OUT."""
    spelling: dict[str, list[str]] = {}
    for student in known:
        spelling.setdefault(student.casefold(), []).append(student)
    named = []
    for submission in found:
        roster = spelling.get(submission.name.casefold(), [])
        if submission.name not in roster and len(roster) == 1:
            submission = dataclasses.replace(submission, name=roster[0])
        named.append(submission)
    names: dict[str, set[str]] = {}
    for submission in named:
        names.setdefault(submission.name.casefold(), set()).add(submission.name)
    checked = []
    for submission in named:
        clash = sorted(names[submission.name.casefold()] - {submission.name})
        if clash and submission.problem is None:
            submission = dataclasses.replace(submission, problem=(
                f"its id {submission.name} differs from {', '.join(clash)} only in case; on a case-insensitive "
                "file system their reports would share a folder: rename one of them (ids are kept as written, "
                "see the case policy in docs/security.md)"))
        checked.append(submission)
    return checked


def _stem(path: Path) -> str:
    return path.name.removesuffix(".yaml").removesuffix(".yml") if path.suffix in (".yaml", ".yml") else path.name


def in_shard(submission: Submission, index: int, count: int) -> bool:
    """Whether `submission` is in share `index` (1..count): a stable hash of its name, so every
    machine of a matrix agrees without talking to the others, and a student's files stay together."""
    digest = hashlib.sha256(submission.name.encode()).digest()
    return int.from_bytes(digest[:8], "big") % count == index - 1


def ordering_time(submission: Submission) -> datetime:
    """A time that orders a student's attempts where no source of submission times is named (the file's
    modification time, else now): it decides which attempt is first or last, never whether one is late."""
    try:
        return datetime.fromtimestamp(submission.answers.stat().st_mtime, timezone.utc)
    except OSError:
        return datetime.now(timezone.utc)
