"""moodle.csv: the class's scores and feedback in the layout Moodle's CSV grade import maps by itself.

What Moodle does with the file, from moodle/moodle:
- grade/import/grade_import_form.php (grade_import_mapping_form): the identifying column is
  picked when its header equals the label of a user field, in English "Username", "ID number" or
  "Email address" (the strings username, idnumber, email); a column is mapped to a grade item when
  its header equals the item's name as the gradebook shows it ("Assignment: Assignment 1" for an
  assignment activity) or that name with " (Real)", and to the item's feedback with " (Feedback)"
  (the string gradeexportcolumntype, '{$a->name} ({$a->extra})'). Moodle's own export writes these.
- grade/import/csv/classes/load_data.php: a row whose user is not found aborts the whole import
  (usermappingerrorusernotfound), so students the roster cannot identify are left out; a grade of
  "" or "-" is imported as no grade (update_grade_item), which is what a roster student who handed
  nothing in gets, while students whose file could not be graded are left out, their grade as it was;
  a grade above 100 is refused unless the site allows more (gradepointmax); decimals may use a dot.
- grade/import/lib.php (grade_import_commit) stores imported feedback as FORMAT_MOODLE, which is
  read as HTML: feedback is HTML-escaped here so a student's "<" shows as "<".
"""

from __future__ import annotations

import csv
import html
from typing import TextIO

from cvgrader.io.lms import Setting, declare
from cvgrader.grading.class_results import ClassResults
from cvgrader.core.formatting import points
from cvgrader.core.results import GradedSubmission, Status
from cvgrader.outputs.classwriters.base import ClassOutputError, ClassOutputOptions, Notes, class_writer, number_cell, setting, text_cell
from cvgrader.outputs.classwriters.lms import checked_identifier, lms_rows

# Our setting -> (the roster's column, Moodle's English label of that user field).
IDENTIFIERS = {"username": ("username", "Username"), "idnumber": ("idnumber", "ID number"),
               "email": ("email", "Email address")}
MOODLE_MAX_GRADE = 100  # gradepointmax, unless the site sets unlimitedgrades
MAX_FEEDBACK = 1500  # characters; the report has the rest

IDENTIFIER = declare(Setting("moodle_identifier", "The roster column Moodle matches students by (default: username).",
                             "username", "moodle", choices=tuple(IDENTIFIERS), metavar="[username|idnumber|email]"))
ITEM = declare(Setting("moodle_item", "The grade item's name as Moodle's gradebook shows it (default: Assignment: "
                       "<title>).", "Assignment: Assignment 1", "moodle", metavar="NAME"))


def item_name(results: ClassResults) -> str:
    """The grade item's name as Moodle's gradebook shows it (setting moodle_item), by default that of an
    assignment activity titled like the assignment."""
    name = setting(results, "moodle_item", str) or f"Assignment: {' '.join(results.title.split())}"
    if not name.strip():
        raise ClassOutputError("moodle_item is empty; give the grade item's name as Moodle's gradebook shows it")
    return name.strip()


@class_writer("moodle", "moodle.csv")
def write_moodle(results: ClassResults, out: TextIO, options: ClassOutputOptions) -> Notes:
    """The class's scores and feedback as a Moodle CSV grade import: an identifying column, a grade and a feedback column."""
    chosen = setting(results, "moodle_identifier", str, "username")
    if chosen not in IDENTIFIERS:
        raise ClassOutputError(f"moodle_identifier must be one of {', '.join(IDENTIFIERS)}, not {chosen!r}")
    roster_column, label = IDENTIFIERS[chosen]
    item = item_name(results)
    rows, left_out, general = lms_rows(results, "moodle.csv", excusable=False)
    if results.roster is None and chosen != "username":
        raise ClassOutputError(f"moodle_identifier {chosen} needs a roster with a {roster_column} column")
    writer = csv.writer(out, lineterminator="\r\n")
    writer.writerow([label, text_cell(f"{item} (Real)"), text_cell(f"{item} (Feedback)")])
    too_high = False
    for row in rows:
        value = row.student if row.entry is None else getattr(row.entry, roster_column)
        identifier = checked_identifier(value, roster_column, row, left_out)
        if identifier is None:
            continue
        if row.handed_nothing_in:
            writer.writerow([identifier, "", text_cell(nothing_handed_in(results.title))])
            continue
        assert row.record is not None and row.record.graded is not None
        too_high = too_high or row.score > MOODLE_MAX_GRADE
        writer.writerow([identifier, number_cell(row.score),
                         text_cell(feedback(row.record.graded, row.score, row.record.penalty))])
    notes = list(general)
    if too_high:
        notes.append(f"moodle.csv: some scores are above {MOODLE_MAX_GRADE}; Moodle refuses them unless the site "
                     "allows higher grades (Site administration > Grades > unlimitedgrades)")
    return (*notes, *left_out.notes())


def nothing_handed_in(title: str) -> str:
    """The feedback of a roster student with no submission, as HTML-escaped text."""
    return html.escape(f"cvgrader found no answers of yours for {' '.join(title.split())}, so there is no grade. "
                       "If you handed them in, tell your teacher where.", quote=False)


def feedback(graded: GradedSubmission, score: float, penalty: float) -> str:
    """One paragraph for the student, as HTML-escaped text: the score, then each exercise not fully right."""
    sentences = [f"You scored {points(score)} of {points(graded.max_score)} points."]
    if penalty:
        sentences.append(f"A late penalty of {points(100 * penalty)} % was taken off.")
    for item in graded.items:
        if item.status is Status.CORRECT:
            continue
        line = " ".join(item.feedback.split())
        sentences.append(f"{item.exercise.id} ({points(item.score)} of {points(item.max_score)}): {line}")
    text = " ".join(sentences)
    if len(text) > MAX_FEEDBACK:
        text = text[:MAX_FEEDBACK].rsplit(" ", 1)[0] + " … Open your report for the rest."
    return html.escape(text, quote=False)
