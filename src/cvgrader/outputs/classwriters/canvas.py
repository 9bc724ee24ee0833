"""canvas.csv: the class's scores in the layout Canvas's gradebook import reads (Grades > Import).

What Canvas requires, from its importer (instructure/canvas-lms, app/models/gradebook_importer.rb):
- The header row's first cell contains "Student" and its second "ID" (row_has_student_headers?);
  "SIS User ID" then "SIS Login ID" as the third and fourth make them the SIS columns, and the
  last student-information column must be "Section" (update_column_count, header?). So the
  header is `Student, ID, SIS User ID, SIS Login ID, Section`, then one column per assignment.
- An assignment column is matched by a trailing " (<digits>)", the assignment's id
  (Assignment.title_and_id: /\\A(.*)\\s\\((\\d+)\\)\\z/); without one, by the exact title, and otherwise
  Canvas offers to create a new assignment. Headers containing "Current Score", "Final Grade" and
  the like are dropped as non-assignment columns (NON_ASSIGNMENT_COLUMN_HEADERS).
- A row whose first cell contains "Points Possible" sets each column's points (check_for_non_student_row);
  Canvas's own export writes it as "    Points Possible", and so do we.
- A student is matched by the Canvas user ID in the second column, else by SIS User ID, else by SIS
  Login ID, else by name (process_student); "EX" (any case) excuses; a blank cell is no score
  (no_score?), as Canvas's own export writes a student who handed nothing in, and so do we.
- Commas or semicolons: the first three lines decide (identify_delimiter); every line here has the
  same number of comma-separated cells, so commas win.
"""

from __future__ import annotations

import csv
import re
from typing import TextIO

from cvgrader.io.lms import Setting, declare
from cvgrader.grading.class_results import ClassResults
from cvgrader.outputs.classwriters.base import ClassOutputError, ClassOutputOptions, Notes, class_writer, number_cell, setting, text_cell
from cvgrader.outputs.classwriters.lms import LeftOut, LmsRow, checked_identifier, lms_rows

HEADER = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section"]
POINTS_POSSIBLE = "    Points Possible"
EXCUSED = "EX"
# Canvas drops a column whose header contains one of these (its NON_ASSIGNMENT_COLUMN_HEADERS, as a regex).
NOT_AN_ASSIGNMENT = ("Current Score", "Current Points", "Current Grade", "Final Score", "Final Points",
                     "Final Grade", "Override Score", "Override Grade", "Override Status")
_TITLE_WITH_ID = re.compile(r"\A(.*)\s\((\d+)\)\Z", re.DOTALL)
_DIGITS = re.compile(r"^[0-9]+$")

ASSIGNMENT_ID = declare(Setting("canvas_assignment_id", "The number in the assignment's Canvas address "
                                "(…/assignments/N).", "4321", "canvas", metavar="N"))


def assignment_column(results: ClassResults) -> str:
    """The assignment's column header: `<title> (<canvas assignment id>)`, or the title alone.

    Raises ClassOutputError for an id that is not a number, or a title Canvas would misread.
    """
    assignment_id = setting(results, "canvas_assignment_id", str)
    title = " ".join(results.title.split())
    if not title:
        raise ClassOutputError("the assignment has no title to name its Canvas column")
    clash = next((word for word in NOT_AN_ASSIGNMENT if word in title), None)
    if clash:
        raise ClassOutputError(f"Canvas ignores a column whose name contains {clash!r}; give the assignment "
                               "another title")
    if assignment_id is None:
        if _TITLE_WITH_ID.match(title):
            raise ClassOutputError(f"Canvas would read the end of the title {title!r} as an assignment id; "
                                   "set canvas_assignment_id to the assignment's id")
        return title
    if not _DIGITS.match(assignment_id):
        raise ClassOutputError(f"canvas_assignment_id must be the number in the assignment's Canvas address "
                               f"(…/assignments/<number>), not {assignment_id!r}")
    return f"{title} ({assignment_id})"


@class_writer("canvas", "canvas.csv")
def write_canvas(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """The class's scores as a Canvas gradebook import: one assignment column, matched by its id."""
    column = assignment_column(results)
    rows, left_out, general = lms_rows(results, "canvas.csv", excusable=True)
    writer = csv.writer(out, lineterminator="\r\n")
    writer.writerow([*HEADER, text_cell(column)])
    writer.writerow([POINTS_POSSIBLE, "", "", "", "", number_cell(results.max_score)])
    for row in rows:
        ids = _ids(row, left_out)
        if ids is None:
            continue
        name = row.entry.display_name if row.entry is not None else row.student
        section = row.entry.section if row.entry is not None else ""
        grade = EXCUSED if row.excused else "" if row.handed_nothing_in else number_cell(row.score)
        writer.writerow([text_cell(name), *ids, text_cell(section), grade])
    notes = list(general)
    if setting(results, "canvas_assignment_id", str) is None:
        notes.append(f"canvas.csv: no Canvas assignment id is set, so Canvas matches the column {column!r} by that "
                     "title or makes a new assignment; give the number in the assignment's Canvas address "
                     "(…/assignments/<number>) with --canvas-assignment-id or canvas_assignment_id in the course "
                     "config's [lms]")
    return (*notes, *left_out.notes())


def _ids(row: LmsRow, left_out: LeftOut) -> list[str] | None:
    """[Canvas ID, SIS User ID, SIS Login ID], at least one of them set, or None to leave the student out."""
    if row.entry is None:
        login = checked_identifier(row.student, "cvgrader id usable as a login", row, left_out)
        return None if login is None else ["", "", login]
    entry = row.entry
    if not (entry.canvas_id or entry.sis_user_id or entry.sis_login_id):
        left_out.add("have no canvas_id, sis_user_id or sis_login_id in the roster", row.student)
        return None
    ids = []
    for value, column in ((entry.canvas_id, "canvas_id"), (entry.sis_user_id, "sis_user_id"),
                          (entry.sis_login_id, "sis_login_id")):
        if not value:
            ids.append("")
            continue
        safe = checked_identifier(value, column, row, left_out)
        if safe is None:
            return None
        ids.append(safe)
    return ids
