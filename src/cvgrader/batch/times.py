"""When a class's work was handed in: only from a source the instructor names (an LMS's download, the files' clocks, the repositories' commits, the students' own submitted: lines, or the grading run's clock)."""

from __future__ import annotations

import csv
import io
import os
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import datetime, timezone
from email.utils import parsedate_to_datetime
from pathlib import Path

from cvgrader.core.errors import CvgraderError
from cvgrader.batch.discovery import safe_id
from cvgrader.io.paths import display_path

# The sources `--times-from` names; a times file (`--times FILE`) is the other kind.
FROM = ("mtime", "commit", "field", "clock", "none")
FILE, NONE = "file", "none"
MAX_TIMES_BYTES = 10_000_000
MAX_TIMES_ROWS = 100_000
_DESCRIBED = {"mtime": "the answers files' modification times", "commit": "the last commit of each student's repository",
              "field": "the students' own submitted: lines", "clock": "this grading run's clock",
              NONE: "no source of submission times"}


class TimesError(CvgraderError, ValueError):
    """A times file that cannot be used; str() lists each problem as file:line: message."""


@dataclass(frozen=True, slots=True)
class TimesSource:
    """Where submission times come from: `kind` is FILE (with each student's time), one of FROM, or NONE."""

    kind: str = NONE
    path: Path | None = None
    times: Mapping[str, datetime] = field(default_factory=dict)  # a times file's, by student id

    @property
    def named(self) -> bool:
        """Whether the instructor named a source: without one, no work is late."""
        return self.kind != NONE

    def describe(self) -> str:
        """The source in words, for the summary: e.g. "times.csv" or "the last commit of each student's repository"."""
        if self.kind == FILE:
            return display_path(self.path) if self.path is not None else "the times file"
        return _DESCRIBED[self.kind]

    @property
    def label(self) -> str:
        """What the gradebook's attempts.submitted_from says of a time from this source."""
        return f"file {self.path.name}" if self.kind == FILE and self.path is not None else self.kind


def describe_label(label: str) -> str:
    """A gradebook's attempts.submitted_from in words (the summary's)."""
    if label.startswith("file "):
        return label.removeprefix("file ")
    return _DESCRIBED.get(label, label)


def source_of(times: Path | None, times_from: str | None) -> TimesSource:
    """The source a run names. Raises TimesError for an unusable times file, ValueError for both or an unknown word."""
    if times is not None and times_from is not None:
        raise ValueError("give either --times FILE or --times-from, not both")
    if times is not None:
        # Keyed as the gradebook keys students: by their ids made safe as file names.
        return TimesSource(FILE, times, {safe_id(student): moment for student, moment in read_times(times).items()})
    if times_from is not None:
        if times_from not in FROM:
            raise ValueError(f"--times-from must be one of {', '.join(FROM)}, not {times_from!r}")
        return TimesSource(times_from)  # "none": a remembered source dropped
    return TimesSource()


def parse_moment(text: str) -> datetime | None:
    """A time as LMS downloads write it, with its time zone: ISO 8601 (2026-03-02T10:15:00+01:00, a space for the
    T, Z, +0100) or RFC 2822 (Mon, 02 Mar 2026 10:15:00 +0100). None when unreadable or without a time zone."""
    text = text.strip()
    if not text or len(text) > 64:
        return None
    try:
        moment = datetime.fromisoformat(text)
    except ValueError:
        try:
            moment = parsedate_to_datetime(text)
        except (TypeError, ValueError, IndexError):
            return None
    return moment if moment.tzinfo is not None and moment.utcoffset() is not None else None


def read_times(path: Path) -> dict[str, datetime]:
    """Each student's submission time from a CSV with the columns `student` and `submitted` (others are
    ignored, so an LMS's download can be used as it is). Raises TimesError listing every problem."""
    where = display_path(path)
    try:
        if path.stat().st_size > MAX_TIMES_BYTES:
            raise TimesError(f"{where}: larger than {MAX_TIMES_BYTES // 1_000_000} MB")
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise TimesError(f"{where}: not UTF-8 text ({error.reason}); save it as CSV UTF-8") from None
    except OSError as error:
        raise TimesError(f"{where}: cannot read it: {error.strerror}") from None
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = [cell.strip().casefold() for cell in next(reader, [])]
        if "student" not in header or "submitted" not in header:
            raise TimesError(f"{where}:1: the times file needs the columns student and submitted, "
                             "e.g. student,submitted then jdoe,2026-03-01T23:12:00+01:00")
        who, when = header.index("student"), header.index("submitted")
        times: dict[str, datetime] = {}
        problems = []
        for row in reader:
            line = reader.line_num
            if not any(cell.strip() for cell in row):
                continue
            if len(times) >= MAX_TIMES_ROWS:
                raise TimesError(f"{where}:{line}: more than {MAX_TIMES_ROWS} rows")
            student = row[who].strip() if who < len(row) else ""
            written = row[when].strip() if when < len(row) else ""
            moment = parse_moment(written)
            if not student:
                problems.append(f"{where}:{line}: the student cell is empty")
            elif moment is None:
                problems.append(f"{where}:{line}: {written[:64]!r} is not a time with its time zone; write e.g. "
                                "2026-03-01T23:12:00+01:00")
            elif student in times and times[student] != moment:
                problems.append(f"{where}:{line}: {student} is listed twice, with different times")
            else:
                times[student] = moment
    except csv.Error as error:
        raise TimesError(f"{where}:{reader.line_num}: not valid CSV: {error}") from None
    if problems:
        raise TimesError("\n".join(problems))
    return times


def time_of(source: TimesSource, student: str, answers: Path, folder: Path | None,
            declared: datetime | None) -> datetime | None:
    """When `student`'s work (the file `answers`, in their repository `folder`, saying `declared` in its
    submitted: line) was handed in, by `source`; None when the source does not say (no source, no row)."""
    if source.kind == FILE:
        return source.times.get(student)
    if source.kind == "field":
        return declared
    if source.kind == "commit":
        return commit_time(folder) if folder is not None and (folder / ".git").exists() else None
    if source.kind == "mtime":
        return file_time(answers)
    if source.kind == "clock":
        return datetime.now(timezone.utc)
    return None


def file_time(path: Path) -> datetime | None:
    try:
        return datetime.fromtimestamp(path.stat().st_mtime, timezone.utc)
    except OSError:
        return None


def commit_time(folder: Path) -> datetime | None:
    """The time of the last commit of the repository `folder`, or None."""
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
