"""Finding a class's submissions (answers files, per-student folders, files named one by one), with ids safe as paths."""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from cvgrader.core.errors import CvgraderError
from cvgrader.io.answers_file import MAX_BYTES
from cvgrader.outputs.classwriters import CLASS_WRITERS
from cvgrader.io.paths import display_path

ANSWERS_NAME = "answers.yaml"  # the file a per-student folder (a student's repository) holds
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]")
MAX_ID_LENGTH = 64
# Names of what a run writes at the top of OUT: a student of that name must not collide with them.
RESERVED = frozenset({*(writer.filename for writer in (CLASS_WRITERS[name] for name in CLASS_WRITERS)),
                      "gradebook.sqlite", "gradebook.sqlite-wal", "gradebook.sqlite-shm", "gradebook.sqlite.lock",
                      "review.csv", "review.html"})


def safe_id(raw: str) -> str:
    """`raw` as a file name: itself when it is already safe, else cleaned and suffixed with a short
    hash of the original, so that two ids that clean to the same name stay apart."""
    cleaned = _UNSAFE.sub("_", raw.strip())[:MAX_ID_LENGTH].lstrip(".")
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
        """The file's bytes, or None and why they cannot be had."""
        if self.problem is not None:
            return None, self.problem
        try:
            size = self.answers.stat().st_size
            if size > MAX_BYTES:
                return None, f"the file is {size:,} bytes; at most {MAX_BYTES:,} are accepted"
            return self.answers.read_bytes(), None
        except OSError as error:
            return None, f"cannot read the file: {error.strerror}"

    def key(self) -> str:
        """What identifies this attempt: the hash of its bytes, or of why it has none (so an unreadable
        submission is recorded once, and again only once it changes)."""
        data, problem = self.content()
        return file_hash(data if data is not None else f"unreadable: {problem}".encode())


def file_hash(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


class DiscoveryError(CvgraderError):
    """SUBMISSIONS names nothing that could hold answers."""


def discover(inputs: Sequence[Path]) -> list[Submission]:
    """Every submission under `inputs`, sorted by name then source.

    A folder holding *.yaml files is a folder of answers files (one per student, named by the
    file); a folder of folders each holding answers.yaml is the repository layout (named by the
    folder); a file is one submission. Hidden entries are skipped. A link that points outside
    the folder it was found in is not followed: it becomes a submission with a problem. Raises
    DiscoveryError when an input does not exist, or nothing is found.
    """
    found: list[Submission] = []
    for given in inputs:
        if given.is_file() and not given.is_dir():
            found.append(Submission(safe_id(_stem(given)), given, display_path(given)))
        elif given.is_dir():
            found += _folder(given)
        else:
            raise DiscoveryError(f"{display_path(given)}: no such file or folder")
    if not found:
        raise DiscoveryError(f"no submissions in {', '.join(display_path(given) for given in inputs)}: give a folder "
                             f"of answers files (*.yaml), a folder of folders each holding {ANSWERS_NAME}, or the files")
    return sorted(found, key=lambda submission: (submission.name, submission.source))


def _folder(root: Path) -> Iterable[Submission]:
    real_root = root.resolve()
    entries = sorted(entry for entry in root.iterdir() if not entry.name.startswith("."))
    # Without answers files of its own, the folder is the repository layout: every folder in it is a student's.
    repositories = not any(entry.is_file() and entry.suffix in (".yaml", ".yml") for entry in entries)
    for entry in entries:
        source = display_path(entry)
        if entry.is_file() and entry.suffix in (".yaml", ".yml"):
            problem = _outside(entry, real_root)
            yield Submission(safe_id(_stem(entry)), entry, source, problem=problem)
        elif entry.is_dir():
            name = safe_id(entry.name)
            problem = _outside(entry, real_root)
            answers = entry / ANSWERS_NAME
            if problem is None and not answers.exists() and not answers.is_symlink():
                if not repositories:
                    continue  # beside answers files, a folder of something else (notes, images)
                others = sorted(path.name for path in entry.glob("*.y*ml") if path.is_file())[:3]
                found = f" (it holds {', '.join(others)})" if others else " (it is empty)" if not any(
                    entry.iterdir()) else ""
                problem = f"no {ANSWERS_NAME} in {source}{found}; name the answers file {ANSWERS_NAME}"
            if problem is None:
                problem = _outside(answers, entry.resolve())
            yield Submission(name, answers, display_path(answers), folder=entry, problem=problem)


def _outside(path: Path, root: Path) -> str | None:
    """Why `path` is not followed (a link that leads outside `root`), or None."""
    if not path.is_symlink():
        return None
    target = path.resolve()
    if target == root or root in target.parents:
        return None
    return f"{display_path(path)} is a link to somewhere outside the submissions; it is not followed"


def _stem(path: Path) -> str:
    return path.name.removesuffix(".yaml").removesuffix(".yml") if path.suffix in (".yaml", ".yml") else path.name


def in_shard(submission: Submission, index: int, count: int) -> bool:
    """Whether `submission` is in share `index` (1..count): a stable hash of its name, so every
    machine of a matrix agrees without talking to the others, and a student's files stay together."""
    digest = hashlib.sha256(submission.name.encode()).digest()
    return int.from_bytes(digest[:8], "big") % count == index - 1


def submitted_time(submission: Submission, declared: datetime | None) -> tuple[datetime, str]:
    """When the work was handed in, and how that is known: the file's `submitted:` field, else the
    last commit of the student's repository, else the file's modification time."""
    if declared is not None:
        return declared, "field"
    if submission.folder is not None and (submission.folder / ".git").exists():
        committed = _commit_time(submission.folder)
        if committed is not None:
            return committed, "commit"
    try:
        return datetime.fromtimestamp(submission.answers.stat().st_mtime, timezone.utc), "mtime"
    except OSError:
        return datetime.now(timezone.utc), "graded"


def _commit_time(folder: Path) -> datetime | None:
    # A student's repository is not trusted: no pager, no fsmonitor hook, no user or system config.
    environment = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "GIT_CONFIG_NOSYSTEM": "1",
                   "GIT_CONFIG_GLOBAL": os.devnull, "GIT_TERMINAL_PROMPT": "0", "HOME": str(folder)}
    try:
        done = subprocess.run(["git", "--no-pager", "-c", "core.fsmonitor=false", "-c", f"safe.directory={folder}",
                               "-C", str(folder), "log", "-1", "--format=%cI"],
                              capture_output=True, text=True, timeout=20, env=environment, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    try:
        return datetime.fromisoformat(done.stdout.strip()) if done.returncode == 0 and done.stdout.strip() else None
    except ValueError:
        return None
