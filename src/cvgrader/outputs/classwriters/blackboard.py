"""blackboard.tsv: the class's scores as a tab-delimited file for Blackboard Grade Center's Work Offline > Upload.

What Blackboard requires, from its Grade Center help ("Uploading or Downloading Grade Center Items for
Working Offline", library.blackboard.com) and files that uploaded (nbeaver/offline-grades-upload):
- A header row, then one student a line; each student is identified by the Username column.
- A column is matched to an existing Grade Center column by the Column ID after "|" in its header,
  written by Grade Center's own download as `<name> [Total Pts: <points> Score] |<column id>` (older
  versions leave out "Score"); a header without a Column ID creates a new text column with 0 points.
- A blank grade cell is no grade, as Grade Center's own download writes it: a roster student who
  handed nothing in gets one.
- Tab-delimited data needs no quote character (comma-delimited data does), so cells here are never
  quoted: tabs, line breaks and double quotes inside a cell are replaced, and nothing can split a row.
"""

from __future__ import annotations

import re
from typing import TextIO

from cvgrader.io.lms import Setting, declare
from cvgrader.grading.class_results import ClassResults
from cvgrader.outputs.classwriters.base import ClassOutputError, ClassOutputOptions, Notes, class_writer, number_cell, setting, text_cell
from cvgrader.outputs.classwriters.lms import checked_identifier, lms_rows

_DIGITS = re.compile(r"^[0-9]+$")
_SPLITS_A_ROW = re.compile(r"[\t\r\n\"]+")

COLUMN = declare(Setting("blackboard_column", "The Grade Center column's name (default: the title).", "Assignment 1",
                         "blackboard", metavar="NAME"))
COLUMN_ID = declare(Setting("blackboard_column_id", "The Grade Center column's Column ID, the number after '|' in a "
                            "Grade Center download's header.", "664617", "blackboard", metavar="N"))


def grade_column(results: ClassResults) -> str:
    """The grade column's header: with a Column ID (setting blackboard_column_id) as Grade Center names it,
    else the column name alone (setting blackboard_column, by default the title), which makes a new column.

    Raises ClassOutputError for a Column ID that is not a number.
    """
    name = " ".join((setting(results, "blackboard_column", str) or results.title).split())
    column_id = setting(results, "blackboard_column_id", str)
    if column_id is None:
        return name
    if not _DIGITS.match(column_id):
        raise ClassOutputError(f"blackboard_column_id must be the number after '|' in the column's header in a "
                               f"Grade Center download, not {column_id!r}")
    return f"{name} [Total Pts: {number_cell(results.max_score)} Score] |{column_id}"


def tsv_cell(text: str) -> str:
    """A cell that cannot split its row or column: tabs, line breaks and double quotes become a space."""
    return _SPLITS_A_ROW.sub(" ", text)


@class_writer("blackboard", "blackboard.tsv")
def write_blackboard(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """The class's scores as a Blackboard Grade Center upload: tab-delimited, a Username column and the grade column."""
    column = grade_column(results)
    rows, left_out, general = lms_rows(results, "blackboard.tsv", excusable=False)
    lines = ["\t".join(["Last Name", "First Name", "Username", tsv_cell(text_cell(column))])]
    for row in rows:
        login = row.student if row.entry is None else row.entry.username
        username = checked_identifier(tsv_cell(login), "username", row, left_out)
        if username is None:
            continue
        last = row.entry.last_name if row.entry is not None else ""
        first = row.entry.first_name if row.entry is not None else ""
        lines.append("\t".join([tsv_cell(text_cell(last)), tsv_cell(text_cell(first)), username,
                                "" if row.handed_nothing_in else number_cell(row.score)]))
    out.write("\r\n".join(lines) + "\r\n")
    notes = list(general)
    if setting(results, "blackboard_column_id", str) is None:
        notes.append("blackboard.tsv: no blackboard_column_id is set, so Blackboard will make a new text column "
                     "with 0 points; to fill the assignment's own column, give its Column ID (the number after '|' "
                     "in its header in a Grade Center download) with --blackboard-column-id or blackboard_column_id "
                     "in the course config's [lms]")
    return (*notes, *left_out.notes())
