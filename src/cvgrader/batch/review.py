"""The items that need a person: exported as a CSV to fill in (and a page to read), and the scores and comments brought back."""

from __future__ import annotations

import csv
import getpass
import html
import io
import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from cvgrader.core.errors import CvgraderError
from cvgrader.io.course import LmsSettings
from cvgrader.io.paths import display_path
from cvgrader.core.safetext import cell_value, text_cell
from cvgrader.batch.classexport import check_class_outputs, write_if_changed
from cvgrader.batch.gradebook import Gradebook, now
from cvgrader.batch.grader import GRADED
from cvgrader.batch.misnamed import misnamed_in, part_names
from cvgrader.batch.runner import BatchSummary, _grader_for, refresh, summarise
from cvgrader.batch.settings import Options, class_export, memory, settings_for

NEEDS_A_PERSON = ("manual", "undecided", "error")
# How an earlier review page is known, so that `review export` writes over nothing else.
REVIEW_PAGE_MARK = '<meta name="generator" content="cvgrader review export">'
COLUMNS = ("student", "attempt", "exercise", "part", "reason", "status", "answer", "max_score", "reviewed", "score",
           "comment")
MAX_COMMENT = 2000


def reviewer() -> str:
    """Who imports a review, as the gradebook records it: the account that ran the import."""
    try:
        return getpass.getuser()
    except (KeyError, OSError):  # no name for this uid (a container's): the review is kept all the same
        return ""


class ReviewError(CvgraderError):
    """A review CSV that cannot be imported; every problem is listed, nothing was changed."""

    def __init__(self, problems: Sequence[str], *, path: str | None = None):
        super().__init__("\n".join(problems), path=path)
        self.problems = tuple(problems)

    def lines(self) -> list[str]:
        return list(self.problems)


@dataclass(frozen=True, slots=True)
class ReviewRow:
    student: str
    attempt: int
    exercise: str
    part: str
    reason: str
    status: str
    answer: str
    max_score: float
    score: float | None  # None: nobody has scored it yet (exported blank, for a person to fill in)
    comment: str
    reviewed: bool = False  # a person has scored it already (the score is theirs)


def pending(book: Gradebook, policy: str) -> list[ReviewRow]:
    """Each part of a counted attempt a person should look at: free text and other manual parts,
    answers the checker could not decide, items cvgrader failed on, answers written under a part name
    the question does not have (with the part meant), and wrong answers flagged as right for a
    classmate's numbers; with any score and comment a person already gave (those rows are marked
    reviewed). Parts that are right are not listed, unless a person scored them."""
    rows = []
    counted = sorted(book.counted(policy).items())
    names = part_names(book)
    for student, attempt in counted:
        if attempt.status != GRADED:
            continue
        items = book.items(attempt.id)
        flagged = {item["exercise"]: json.loads(item["matches"]) for item in items}
        # The part a misspelled name most likely means -> (the name written, what was written under it).
        misspelled = {(item["exercise"], meant): (written, answer) for item in items if item["raw"].startswith("{")
                      for written, meant, answer in misnamed_in(json.loads(item["raw"]), names.get(item["exercise"], []))
                      if meant is not None}
        reviews = book.reviews(attempt.id)
        for part in book.parts(attempt.id):
            key = (part["exercise"], part["part"])
            others = flagged.get(part["exercise"]) or []
            answer = json.loads(part["raw"]) if part["raw"] != "null" else ""
            if part["status"] in NEEDS_A_PERSON:
                reason = {"manual": "to be graded by a person", "undecided": "the checker could not decide",
                          "error": "cvgrader failed on it"}[part["status"]]
            elif key in misspelled and part["status"] == "missing":
                written, answer = misspelled[key]
                reason = (f"answered under the part name '{written}', which this question does not have "
                          f"(did you mean '{part['part']}'?); scored 0")
            elif others and part["status"] != "correct":
                reason = "right for the numbers of " + ", ".join(others)
            elif key in reviews:
                reason = "reviewed"
            else:
                continue
            # Exported with a blank score until a person gives one: a score written there, 0 too, is then a
            # person's, where a pre-filled score sent back unchanged would say nothing.
            score, comment = reviews.get(key, (None, ""))
            rows.append(ReviewRow(student, attempt.id, part["exercise"], part["part"], reason, part["status"],
                                  answer, part["max_score"], score, comment, reviewed=key in reviews))
    return rows


def _text(value: object) -> str:
    return value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)


def _cell(value: object) -> str:
    """A cell a spreadsheet shows as text (the class exports' one neutralising function)."""
    return text_cell(_text(value))


def export(*, db: Path, out: Path, policy: str | None = None) -> tuple[Path, Path, int]:
    """Write the review CSV at `out` and a page to read beside it (`out` with .html). Returns both
    paths and the number of rows. Raises GradebookError."""
    with Gradebook.open(db, write=False, create=False) as book:
        rows = pending(book, policy or book.meta("policy") or "best")
        assignment = book.meta("assignment") or ""
    buffer = io.StringIO()
    table = csv.writer(buffer, lineterminator="\n")
    table.writerow(COLUMNS)
    for row in rows:
        table.writerow([text_cell(row.student), row.attempt, text_cell(row.exercise), text_cell(row.part), row.reason,
                        row.status, _cell(row.answer), f"{row.max_score:g}", "yes" if row.reviewed else "",
                        "" if row.score is None else f"{row.score:g}", _cell(row.comment)])
    write_if_changed(out, buffer.getvalue())
    page = out.with_suffix(".html")
    write_if_changed(page, review_page(rows, assignment, out.name))
    return out, page, len(rows)


def review_page(rows: Sequence[ReviewRow], assignment: str, csv_name: str) -> str:
    """A self-contained page listing the rows by exercise, every student text escaped."""
    e = html.escape
    body = []
    for exercise in sorted({row.exercise for row in rows}):
        body.append(f"<h2>{e(exercise)}</h2><table><thead><tr><th>student</th><th>part</th><th>why</th>"
                    "<th>answer</th><th>score</th><th>comment</th></tr></thead><tbody>")
        for row in (row for row in rows if row.exercise == exercise):
            body.append(f"<tr><td>{e(row.student)}</td><td>{e(row.part or '–')}</td><td>{e(row.reason)}</td>"
                        f"<td><pre>{e(_text(row.answer))}</pre></td><td>{'–' if row.score is None else f'{row.score:g}'} / {row.max_score:g}{' (reviewed)' if row.reviewed else ''}</td>"
                        f"<td>{e(row.comment)}</td></tr>")
        body.append("</tbody></table>")
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">" + REVIEW_PAGE_MARK +
            f"<title>{e(assignment)}: answers for a person to review</title><style>"
            "body{font:15px/1.45 system-ui,sans-serif;max-width:70rem;margin:auto;padding:1rem;color:#1f2328}"
            "table{border-collapse:collapse;width:100%;margin-bottom:1.5rem}th,td{border:1px solid #d0d7de;"
            "padding:.3rem .5rem;text-align:left;vertical-align:top}pre{margin:0;white-space:pre-wrap}"
            "</style></head><body>"
            f"<h1>{e(assignment)}: {len(rows)} answers for a person to review</h1>"
            f"<p>Fill in <code>score</code> and <code>comment</code> in <code>{e(csv_name)}</code>, then run "
            f"<code>cvgrade review import {e(csv_name)}</code>.</p>" + "".join(body) + "</body></html>\n")


# A score as people type it: a decimal (a point or a comma) or a fraction of ASCII digits; not 1_0, 1e3, inf
# or full-width digits, which Python's float() would take.
_DECIMAL = re.compile(r"\A[+-]?(?:[0-9]+(?:[.,][0-9]*)?|[.,][0-9]+)\Z")
_FRACTION = re.compile(r"\A([+-]?[0-9]{1,12})\s*/\s*([0-9]{1,12})\Z")
SIGNIFICANT = 4  # a score within rounding to this many significant figures of the maximum is the maximum


def read_score(text: str, maximum: float) -> tuple[float | None, str | None]:
    """A person's score for a part worth `maximum`, as typed (0.5, 0,5, 2/3, 0.6667 for ⅔): the score, or None and
    what is wrong with it. A value above the maximum but equal to it at 4 significant figures is the maximum."""
    written = text.strip()
    shown = f"{maximum:g}"
    hint = f"write a number from 0 to {shown}, e.g. 0.5 or 2/3"
    fraction = _FRACTION.match(written)
    if fraction:
        if int(fraction.group(2)) == 0:
            return None, f"score {written[:40]!r} divides by zero; {hint}"
        score = float(Fraction(int(fraction.group(1)), int(fraction.group(2))))
    elif _DECIMAL.match(written) and len(written) <= 40:
        score = float(written.replace(",", "."))
    else:
        return None, f"score {written[:40]!r} is not a number; {hint}"
    if score > maximum and maximum > 0 and score - maximum <= 0.5 * 10 ** (math.floor(math.log10(maximum)) - SIGNIFICANT + 1):
        return maximum, None  # 0.6667 for a part worth 2/3: the maximum, rounded as people write it
    score += 0.0  # -0 is 0
    if not 0 <= score <= maximum:
        return None, f"score {written[:40]} is outside 0 to {shown}" + (
            f" (for full marks write {Fraction(maximum).limit_denominator(1000)} or {maximum:.{SIGNIFICANT}g})"
            if Fraction(maximum).limit_denominator(1000).denominator > 1 else "")
    return score, None


def read_review(path: Path, book: Gradebook) -> list[ReviewRow]:
    """The rows of a filled-in review CSV, checked against the gradebook. Raises ReviewError listing
    every problem (file:line: message)."""
    where = display_path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as error:
        raise ReviewError([f"{where}: cannot read it: {error}"], path=where) from None
    reader = csv.DictReader(io.StringIO(text))
    missing = [column for column in ("attempt", "exercise", "part", "score", "comment") if column not in
               (reader.fieldnames or [])]
    if missing:
        raise ReviewError([f"{where}:1: the columns {', '.join(missing)} are missing; export the file again with "
                           "cvgrade review export"], path=where)
    problems, rows = [], []
    seen: dict[tuple[int, str, str], tuple[int, ReviewRow]] = {}
    for line, cells in enumerate(reader, start=2):
        # The cells cvgrader neutralised for spreadsheets, as they were before.
        cells = {key: cell_value(value) if key in ("student", "exercise", "part") and isinstance(value, str) else value
                 for key, value in cells.items()}
        try:
            attempt_id = int(cells["attempt"])
        except (TypeError, ValueError):
            problems.append(f"{where}:{line}: attempt {cells['attempt']!r} is not a number")
            continue
        attempt = book.attempt(attempt_id)
        part = next((row for row in book.parts(attempt_id) if row["exercise"] == cells["exercise"]
                     and row["part"] == (cells["part"] or "")), None) if attempt else None
        if attempt is None or part is None:
            problems.append(f"{where}:{line}: the gradebook has no attempt {attempt_id} with exercise "
                            f"{cells['exercise']!r}, part {cells['part']!r}")
            continue
        if cells.get("student") and cells["student"] != attempt.student:
            problems.append(f"{where}:{line}: attempt {attempt_id} is {attempt.student}'s, not {cells['student']}'s")
            continue
        if not (cells["score"] or "").strip() and not (cells.get("comment") or "").strip():
            continue  # left blank: not scored yet
        score, problem = read_score(cells["score"] or "", part["max_score"])
        if problem is not None:
            problems.append(f"{where}:{line}: {problem}")
            continue
        comment = (cells.get("comment") or "").strip()
        if len(comment) > MAX_COMMENT:
            problems.append(f"{where}:{line}: the comment has {len(comment)} characters; at most {MAX_COMMENT}")
            continue
        row = ReviewRow(attempt.student, attempt_id, cells["exercise"], part["part"], cells.get("reason", ""),
                        part["status"], "", part["max_score"], score, cell_value(comment))
        key = (attempt_id, row.exercise, row.part)
        if key in seen:
            first, earlier = seen[key]
            if (earlier.score, earlier.comment) != (row.score, row.comment):
                named = f"{row.exercise} {row.part}".strip()
                problems.append(f"{where}:{line}: attempt {attempt_id}, {named} is also on line {first} with another "
                                "score or comment; keep one of the two rows")
            continue
        seen[key] = (line, row)
        rows.append(row)
    if problems:
        raise ReviewError(problems, path=where)
    return rows


@dataclass(frozen=True, slots=True)
class ImportResult:
    changed: int  # parts whose score or comment changed
    students: tuple[str, ...]
    summary: BatchSummary | None


def import_reviews(*, review: Path, db: Path, out: Path | None = None, exercises: Path | None = None,
                   config: Path | None = None, templates: Path | None = None, roster: Path | None = None,
                   lms: LmsSettings | None = None) -> ImportResult:
    """Bring a filled-in review CSV's scores and comments into the gradebook; the students' totals,
    reports and the class files follow, graded with the exercises and exported with the roster and
    settings given, else those the gradebook remembers (and then remembers). A row left as exported
    changes nothing. Raises ReviewError (nothing changed), GradebookBusy, GradebookError,
    RosterError, ClassOutputError (nothing changed)."""
    with Gradebook.open(db, create=False) as book:
        rows = read_review(review, book)
        changed = []
        for row in rows:
            current = book.reviews(row.attempt).get((row.exercise, row.part))
            stored = next(part for part in book.parts(row.attempt)
                          if part["exercise"] == row.exercise and part["part"] == row.part)
            assert row.score is not None  # read_review gives only scored rows
            if current == (row.score, row.comment) or current is None and not row.comment \
                    and stored["status"] not in NEEDS_A_PERSON and abs(row.score - stored["score"]) < 1e-12:
                continue
            changed.append(row)
        if not changed:
            return ImportResult(0, (), None)
        chosen = settings_for(memory(book), Options(exercises, config, templates, roster, lms or LmsSettings()))
        grader = _grader_for(chosen.setup)
        export = class_export(grader, chosen.lms)
        check_class_outputs(export.results(grader, ()))
        with book.transaction() as connection:
            connection.executemany(
                "INSERT OR REPLACE INTO reviews (attempt, exercise, part, score, comment, reviewed_at, reviewer) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)",
                [(row.attempt, row.exercise, row.part, row.score, row.comment, now(), reviewer()) for row in changed])
        book.set_meta(**chosen.to_remember())
        out = out if out is not None else db.parent
        policy = book.meta("policy") or "best"
        counted = {attempt.id for attempt in book.counted(policy).values()}
        for attempt_id in sorted({row.attempt for row in changed}):
            attempt = book.attempt(attempt_id)
            assert attempt is not None
            refresh(book, grader, attempt, out if attempt_id in counted else None)
        for attempt in book.counted(policy).values():
            if attempt.status == GRADED and attempt.id not in counted:
                refresh(book, grader, attempt, out)  # a person's score made another attempt the best
        summary = summarise(book, grader, out, db, policy, len(book.attempts()), 0, chosen.notes, export=export)
    return ImportResult(len(changed), tuple(sorted({row.student for row in changed})), summary)
