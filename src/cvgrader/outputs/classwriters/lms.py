"""Who goes into an LMS export: the roster's students, graded, excused or with nothing handed in, and who is left out."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

from cvgrader.io.lms import Setting, declare
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord
from cvgrader.io.roster import RosterEntry
from cvgrader.outputs.classwriters.base import ClassOutputError, Notes, identifier_cell

NAMES_SHOWN = 20  # students named in one note before "and N more"

# The settings every LMS export reads (each export declares its own in its module).
TITLE = declare(Setting("title", "The assignment's name in the exports' columns (default: from the exercises "
                                 "folder, e.g. Assignment 1).", "Assignment 1", "all"))
EXCUSED = declare(Setting("excused", "A student excused from this assignment (EX in Canvas); repeat for more.",
                          "jdoe", "all", many=True, metavar="ID"))


@dataclass(frozen=True, slots=True)
class LmsRow:
    """One student's row of an export: a graded submission, an excusal, or a roster student who handed nothing in."""

    student: str
    entry: RosterEntry | None  # None without a roster
    record: SubmissionRecord | None  # None for a student who handed nothing in
    excused: bool = False

    @property
    def handed_nothing_in(self) -> bool:
        """A roster student with no submission and no excusal: their grade cell is left blank, no grade."""
        return self.record is None and not self.excused

    @property
    def score(self) -> float:
        assert self.record is not None and not self.excused
        return self.record.score


class LeftOut:
    """The students an export leaves out, grouped by the reason, as notes for the instructor."""

    def __init__(self, filename: str):
        self.filename = filename
        self._by_reason: dict[str, list[str]] = defaultdict(list)

    def add(self, reason: str, student: str) -> None:
        """Note that `student` is left out because they `reason` (a phrase after "who")."""
        self._by_reason[reason].append(student)

    def notes(self) -> Notes:
        """One note per reason, naming the first students left out for it."""
        notes = []
        for reason, students in self._by_reason.items():
            said = reason if len(students) != 1 else _singular(reason)
            notes.append(f"{self.filename}: left out {len(students)} student{'s' if len(students) != 1 else ''} "
                         f"who {said}: {_listed(students)}")
        return tuple(notes)


def lms_rows(results: ClassResults, filename: str, *, excusable: bool) -> tuple[list[LmsRow], LeftOut, Notes]:
    """The rows an export writes, who it leaves out, and general notes.

    With a roster: its students in its order, those who handed nothing in too (a blank grade, as
    each LMS's own export writes one), and the excused (when the LMS can take an excusal,
    `excusable`). Without one: every graded submission, the cvgrader id standing in for the LMS
    login, and the excused. Students excused are the roster's and those of the setting
    `excused`. Graded students not on the roster are in no export; the batch's summary and the
    class report name them once.
    """
    left_out = LeftOut(filename)
    by_student = {record.student: record for record in results.records}
    excused = excused_ids(results)
    rows: list[LmsRow] = []
    if results.roster is None:
        for record in results.records:
            if record.student in excused:
                continue
            if record.status is GradingStatus.GRADED:
                rows.append(LmsRow(record.student, None, record))
            else:
                left_out.add(_ungraded(record), record.student)
        for student in sorted(excused):
            if excusable:
                rows.append(LmsRow(student, None, by_student.get(student), excused=True))
            else:
                left_out.add(_NOT_EXCUSABLE, student)
        general = (f"{filename}: there is no roster, so each student's cvgrader id is used as their LMS login; "
                   "give a roster (see docs/lms.md) to match students by their LMS ids",)
        return rows, left_out, general + _waiting_note(filename, rows)
    for entry in results.roster:
        record = by_student.get(entry.student)
        if entry.student in excused or entry.is_excused(results.assignment, results.title):
            if excusable:
                rows.append(LmsRow(entry.student, entry, record, excused=True))
            else:
                left_out.add(_NOT_EXCUSABLE, entry.student)
        elif record is None or record.status is GradingStatus.GRADED:
            rows.append(LmsRow(entry.student, entry, record))
        else:
            left_out.add(_ungraded(record), entry.student)
    strangers = sorted(excused - {entry.student for entry in results.roster})
    general = (f"{filename}: the setting excused names {_listed(strangers)}, not on the roster: check the "
               "spelling",) if strangers else ()
    if results.roster.ids_as_logins:
        general += (f"{filename}: the roster has no LMS id columns, so each student's id is used as their LMS "
                    "login; add canvas_id, sis_user_id, username or email columns to match students otherwise",)
    return rows, left_out, general + _waiting_note(filename, rows)


def _listed(students: list[str]) -> str:
    shown = ", ".join(students[:NAMES_SHOWN])
    return shown + (f" and {len(students) - NAMES_SHOWN} more" if len(students) > NAMES_SHOWN else "")


def _waiting_note(filename: str, rows: list[LmsRow]) -> tuple[str, ...]:
    """A note naming the students whose exported grade leaves out points still waiting for a person."""
    waiting = [row.student for row in rows if not row.excused and row.record is not None
               and row.record.graded is not None and row.record.graded.pending_max_score > 0]
    if not waiting:
        return ()
    many = len(waiting) != 1
    return (f"{filename}: {len(waiting)} student{'s' if many else ''} ha{'ve' if many else 's'} answers waiting for "
            f"a person (free text, undecided), counted as 0 in this file until reviewed (cvgrade review export): "
            f"{_listed(waiting)}",)


def is_excused(results: ClassResults, student: str) -> bool:
    """Whether `student` is excused from this assignment: by the setting `excused` or by the roster."""
    entry = results.roster.get(student) if results.roster is not None else None
    return student in excused_ids(results) or entry is not None and entry.is_excused(results.assignment, results.title)


def excused_ids(results: ClassResults) -> set[str]:
    """The students the setting `excused` names. Raises ClassOutputError when it is not a list of ids."""
    excused = results.settings.get("excused") or ()
    if isinstance(excused, str) or not isinstance(excused, (list, tuple)) \
            or not all(isinstance(student, str) for student in excused):
        raise ClassOutputError(f"the setting excused must be a list of student ids, not {excused!r}")
    return set(excused)


_NOT_EXCUSABLE = "are excused (this LMS's import cannot mark an excusal: set it by hand)"


# Reasons are written for several students ("who have no canvas_id"); one student "has".
_SINGULAR = {"have": "has", "are": "is", "were": "was"}


def _singular(reason: str) -> str:
    verb, _, rest = reason.partition(" ")
    return f"{_SINGULAR[verb]} {rest}" if verb in _SINGULAR else reason


def _ungraded(record: SubmissionRecord) -> str:
    return ("handed in a file that could not be read" if record.status is GradingStatus.UNREADABLE
            else "have a submission cvgrader failed to grade")


def checked_identifier(value: str, column: str, row: LmsRow, left_out: LeftOut) -> str | None:
    """`value` as an identifier cell, or None (noting why) when it is blank or starts like a formula."""
    if not value:
        left_out.add(f"have no {column} in the roster", row.student)
        return None
    safe = identifier_cell(value)
    if safe is None:
        left_out.add(f"have a {column} starting like a spreadsheet formula", row.student)
    return safe
