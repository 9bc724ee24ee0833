"""The class roster CSV: each student's id as cvgrader knows it, their LMS ids, section and excusals."""

from __future__ import annotations

import csv
import dataclasses
import io
import re
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

from cvgrader.core.errors import CvgraderError
from cvgrader.core.safetext import normal_id
from cvgrader.io.paths import display_path

MAX_ROSTER_BYTES = 10_000_000  # a roster of 100,000 students is a few megabytes
MAX_ROSTER_ROWS = 100_000
MAX_CELL_LENGTH = 500

# The columns a roster may have; `student` is the only one required.
COLUMNS = ("student", "name", "first_name", "last_name", "canvas_id", "sis_user_id", "sis_login_id", "section",
           "username", "idnumber", "email", "excused")
LMS_ID_COLUMNS = ("canvas_id", "sis_user_id", "sis_login_id", "username", "idnumber", "email")
_EXCUSED_WORDS = {"yes", "true", "1", "x", "ex", "excused"}
_NOT_EXCUSED_WORDS = {"", "no", "false", "0"}
_DIGITS = re.compile(r"^[0-9]+$")


class RosterError(CvgraderError):
    """A roster CSV that cannot be used; str() names the file and line."""


@dataclass(frozen=True, slots=True)
class RosterEntry:
    """One student of the roster; an empty string is a column the roster leaves blank."""

    student: str  # the id cvgrader knows the student by (the answers file's `student:`)
    name: str = ""
    first_name: str = ""
    last_name: str = ""
    canvas_id: str = ""  # Canvas's numeric user ID
    sis_user_id: str = ""
    sis_login_id: str = ""
    section: str = ""
    username: str = ""  # the LMS login: Moodle's username, Blackboard's Username
    idnumber: str = ""  # Moodle's ID number
    email: str = ""
    excused: tuple[str, ...] = ()  # assignment names excused, or ("*",) for every assignment

    @property
    def display_name(self) -> str:
        """The name people know the student by, falling back to the id."""
        return self.name or " ".join(part for part in (self.first_name, self.last_name) if part) or self.student

    def is_excused(self, assignment: str, title: str) -> bool:
        """Whether the student is excused from this assignment (named by folder or by title, in any
        case and with any spaces, hyphens or underscores: assignment-1 is Assignment 1)."""
        wanted = {_comparable(assignment), _comparable(title)}
        return any(name == "*" or _comparable(name) in wanted for name in self.excused)


def _comparable(name: str) -> str:
    return re.sub(r"[\s_-]+", "", name.casefold())


@dataclass(frozen=True, slots=True)
class Roster:
    """The roster's students, by cvgrader student id, in the file's order."""

    entries: Mapping[str, RosterEntry]
    source: Path | None = None
    # The roster names no LMS id (no canvas_id, sis_*, username, idnumber or email column): each student's
    # id stands for their LMS login, as without a roster, rather than leaving everyone out of the exports.
    ids_as_logins: bool = False

    def get(self, student: str) -> RosterEntry | None:
        return self.entries.get(student)

    def __iter__(self) -> Iterator[RosterEntry]:
        return iter(self.entries.values())

    def __len__(self) -> int:
        return len(self.entries)


def read_roster(path: Path) -> Roster:
    """The roster in the CSV file at `path` (UTF-8, a byte-order mark allowed; comma-separated, a header row).

    Raises RosterError for a file that cannot be read or has an unknown column, no `student`
    column, a student listed twice or without an id, a Canvas ID that is not a number, or is too big.
    """
    where = display_path(path)
    try:
        if path.stat().st_size > MAX_ROSTER_BYTES:
            raise RosterError(f"{where}: the roster is larger than {MAX_ROSTER_BYTES // 1_000_000} MB", path=where)
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as error:
        raise RosterError(f"{where}: the roster is not UTF-8 text ({error.reason}); save it as CSV UTF-8", path=where) from None
    except OSError as error:
        raise RosterError(f"{where}: cannot read the roster: {error.strerror}", path=where) from None
    return parse_roster(text, where=where, source=path)


def parse_roster(text: str, *, where: str = "roster", source: Path | None = None) -> Roster:
    """The roster in CSV `text`; `where` names it in messages. Raises RosterError as read_roster does."""
    reader = csv.reader(io.StringIO(text.removeprefix("\ufeff"), newline=""))
    try:
        header = next(reader, None)
        if header is None:
            raise RosterError(f"{where}: the roster is empty; its first row names the columns, e.g. student,name", path=where)
        # Canvas's own exports name the columns "SIS User ID" and so on: spaces stand for underscores.
        columns = [re.sub(r"[\s-]+", "_", name.strip().casefold()) for name in header]
        unknown = [name for name in columns if name not in COLUMNS]
        if unknown:
            raise RosterError(f"{where}:1: unknown column {unknown[0]!r}; the columns are: {', '.join(COLUMNS)}", path=where, line=1)
        if "student" not in columns:
            raise RosterError(f"{where}:1: the roster needs a 'student' column with each student's id", path=where, line=1)
        twice = sorted({name for name in columns if columns.count(name) > 1})
        if twice:
            raise RosterError(f"{where}:1: the column {twice[0]!r} appears twice", path=where, line=1)
        ids_only = not set(columns) & set(LMS_ID_COLUMNS)
        entries: dict[str, RosterEntry] = {}
        for row in reader:
            line = reader.line_num
            if len(entries) >= MAX_ROSTER_ROWS:
                raise RosterError(f"{where}:{line}: the roster has more than {MAX_ROSTER_ROWS} students", path=where, line=line)
            if not any(cell.strip() for cell in row):
                continue
            if len(row) > len(columns):
                raise RosterError(f"{where}:{line}: {len(row)} cells, but the header names {len(columns)} columns", path=where, line=line)
            cells = {name: cell.strip() for name, cell in zip(columns, row)}
            too_long = next((name for name, cell in cells.items() if len(cell) > MAX_CELL_LENGTH), None)
            if too_long:
                raise RosterError(f"{where}:{line}: {too_long}: longer than {MAX_CELL_LENGTH} characters", path=where, line=line)
            entry = _entry(cells, where, line)
            if ids_only:
                entry = dataclasses.replace(entry, username=entry.student, sis_login_id=entry.student)
            if entry.student in entries:
                raise RosterError(f"{where}:{line}: the student {entry.student!r} is listed twice", path=where, line=line)
            entries[entry.student] = entry
    except csv.Error as error:
        raise RosterError(f"{where}:{reader.line_num}: not valid CSV: {error}", path=where, line=reader.line_num) from None
    return Roster(entries, source, ids_as_logins=ids_only)


def _entry(cells: dict[str, str], where: str, line: int) -> RosterEntry:
    student = normal_id(cells.get("student", ""))
    if not student:
        raise RosterError(f"{where}:{line}: the student column is empty; give the id the student writes "
                          "in their answers file", path=where, line=line)
    canvas_id = cells.get("canvas_id", "")
    if canvas_id and not _DIGITS.match(canvas_id):
        raise RosterError(f"{where}:{line}: canvas_id: expected Canvas's numeric user ID, got {canvas_id!r}", path=where, line=line)
    return RosterEntry(
        student=student, name=cells.get("name", ""), first_name=cells.get("first_name", ""),
        last_name=cells.get("last_name", ""), canvas_id=canvas_id, sis_user_id=cells.get("sis_user_id", ""),
        sis_login_id=cells.get("sis_login_id", ""), section=cells.get("section", ""),
        username=cells.get("username", ""), idnumber=cells.get("idnumber", ""), email=cells.get("email", ""),
        excused=_excused(cells.get("excused", "")))


def _excused(cell: str) -> tuple[str, ...]:
    """A yes-word excuses from every assignment; anything else is a list of assignment names, split by ';'."""
    if cell.casefold() in _NOT_EXCUSED_WORDS:
        return ()
    if cell.casefold() in _EXCUSED_WORDS:
        return ("*",)
    return tuple(name.strip() for name in cell.split(";") if name.strip())


def roster_of_ids(students: Iterable[str]) -> Roster:
    """A roster of bare student ids (the course config's list, or a text file of one id a line): each id
    stands for the student's LMS login too, as it does for the exports without any roster."""
    entries: dict[str, RosterEntry] = {}
    for student in map(normal_id, students):
        entries.setdefault(student, RosterEntry(student, username=student, sis_login_id=student))
    return Roster(entries, ids_as_logins=True)
