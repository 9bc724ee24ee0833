"""Grading one submission of a batch into what the gradebook stores and the student's two reports, in any process."""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from cvgrader import __version__
from cvgrader.answers import ANSWER_TYPES
from cvgrader.io.answers_file import AnswersFile, AnswersFileError, read_answers
from cvgrader.grading.class_results import GradingStatus
from cvgrader.io.course import load_course
from cvgrader.core.formatting import points
from cvgrader.grading.submission import item_result, unknown_answers
from cvgrader.io.paths import assignment_title
from cvgrader.core.model import Exercise
from cvgrader.core.results import GradedSubmission, ItemResult, Status, Verdict
from cvgrader.grading.reveal import apply_reveal
from cvgrader.io.roster import read_roster
from cvgrader.engine.variants import Variant
from cvgrader.spec.bank import load_bank
from cvgrader.outputs.report.html import ReportRenderer
from cvgrader.outputs.writers import WRITERS, OutputOptions
from cvgrader.batch import copyindex
from cvgrader.batch.discovery import Submission, file_hash, ordering_time, safe_id
from cvgrader.batch.gradebook import StoredAttempt, now
from cvgrader.batch.memo import ItemMemo, remembering_reads
from cvgrader.batch.times import TimesSource, source_of, time_of

GRADED, UNREADABLE, ERROR = (status.value for status in GradingStatus)  # as the gradebook stores them


@dataclass(frozen=True, slots=True)
class Setup:
    """What every process of a run needs to grade alike: paths and switches, nothing loaded."""

    exercises: Path
    config: Path | None = None
    templates: Path | None = None
    reports: bool = True  # render each student's report.html and results.json
    roster: Path | None = None  # a roster CSV given on the command line, in place of the course config's roster
    # Who a submission is: "name", the folder's or file's name, as the platform that collected it
    # says (a repository, a file named by student), so a student: line naming a classmate cannot
    # take their numbers or their grade; "file", the file's student:, where names say nothing.
    ids: str = "name"
    # The instant the run's reports are shown at, for the course's reveal policy (None: the key is
    # hidden or shown as at the time each report is made). Grading never reads it.
    shown_at: datetime | None = None
    # Where submission times come from: a times file (an LMS's download), or one of times.FROM; neither:
    # no source is named, so nothing is late (a student's own submitted: line is not believed by default).
    times: Path | None = None
    times_from: str | None = None
    # The assignment a gradebook grades (its folder's name when first graded): a regrade with a fixed copy of
    # the exercises in another folder is still that assignment, in its reports' titles and the LMS columns.
    assignment: str | None = None


def spec_hash(folder: Path, extension_sources: Sequence[Path] = ()) -> str:
    """A hash of an assignment's spec files and its extensions' code: which version of the exercises
    graded an attempt (a fixed extension solver is a new version, as a fixed spec is)."""
    digest = hashlib.sha256()
    for spec in sorted(folder.glob("*.yaml")):
        digest.update(spec.name.encode() + b"\0" + spec.read_bytes() + b"\0")
    for source in extension_sources:
        digest.update(source.name.encode() + b"\0" + source.read_bytes() + b"\0")
    return digest.hexdigest()[:16]


def inputs_hash(setup: Setup) -> str:
    """What a grader's results depend on besides cvgrader: the specs, the course config and the roster."""
    config = setup.config.read_bytes() if setup.config is not None and setup.config.is_file() else b""
    roster = setup.roster.read_bytes() if setup.roster is not None and setup.roster.is_file() else b""
    times = setup.times.read_bytes() if setup.times is not None and setup.times.is_file() else b""
    return spec_hash(setup.exercises) + hashlib.sha256(config + b"\0" + roster + b"\0" + times).hexdigest()[:16]


def varies(exercise: Exercise) -> bool:
    return exercise.variants is not None and exercise.variants.varies


@dataclass(frozen=True, slots=True)
class Outcome:
    """One submission graded: its gradebook rows, and its reports as text (None when not made)."""

    stored: StoredAttempt
    html: str | None = None
    json: str | None = None


class Grader:
    """A run's grading in one process: the course, the bank and the memory of what the class wrote."""

    def __init__(self, setup: Setup):
        self.setup = setup
        self.course = load_course(setup.config)
        # The class's ids: whose numbers copy checks try, and whom a report warns is not on the roster.
        self.roster = frozenset(self.course.roster if setup.roster is None else
                                (entry.student for entry in read_roster(setup.roster)))
        self.bank = load_bank(setup.exercises, self.course, templates=setup.templates)
        self.spec_hash = spec_hash(setup.exercises, self.bank.extension_sources)
        self.inputs = inputs_hash(setup)
        self.assignment = setup.assignment or setup.exercises.name
        self.times: TimesSource = source_of(setup.times, setup.times_from)
        self.answer_types = remembering_reads(ANSWER_TYPES)  # after the course's extensions registered theirs
        self.memo = ItemMemo(answer_types=self.answer_types, bank=self.bank)
        self.renderer = ReportRenderer(setup.templates)

    @property
    def secret(self) -> str | None:
        return self.course.secret if self.course.variants else None

    def shown(self, graded: GradedSubmission) -> GradedSubmission:
        """`graded` as its student may see it in this run's reports: the course's reveal policy applied."""
        return apply_reveal(graded, self.course.reveal, now=self.setup.shown_at or datetime.now(timezone.utc))

    def variants(self, student: str | None) -> list[Variant]:
        return self.bank.variants(student, self.secret)

    def grade(self, submission: Submission) -> Outcome:
        """Grade one submission; never raises: an unusable file or a fault of cvgrader's becomes its status."""
        data, problem = submission.content()
        digest = file_hash(data if data is not None else f"unreadable: {problem}".encode())
        if problem is not None:
            return self._unusable(submission, digest, UNREADABLE, problem)
        try:
            answers = read_answers(submission.answers)
        except AnswersFileError as error:
            return self._unusable(submission, digest, UNREADABLE, str(error))
        try:
            return self._graded(submission, digest, answers)
        except AnswersFileError as error:
            return self._unusable(submission, digest, UNREADABLE, str(error))
        except Exception as error:  # noqa: BLE001 - one submission's fault must not end the class's batch
            return self._unusable(submission, digest, ERROR, f"{type(error).__name__}: {error}"[:2000])

    def _unusable(self, submission: Submission, digest: str, status: str, reason: str) -> Outcome:
        when, how, _, _ = self.lateness(submission.name, submission, None)
        stored = StoredAttempt(
            student=submission.name, name=submission.name, drawn_for=submission.name, file_hash=digest, source=submission.source,
            submitted=when.isoformat(), submitted_from=how, graded_at=now(), status=status, reason=reason,
            raw_score=0.0, max_score=sum(exercise.points for exercise in self.bank), late_days=0, penalty=0.0,
            score=0.0, version=__version__, spec_hash=self.spec_hash, id_warning=None, warnings=(), items=(),
            parts=(), fingerprints=())
        return Outcome(stored)

    def _graded(self, submission: Submission, digest: str, answers: AnswersFile) -> Outcome:
        if self.course.variants and self.setup.ids == "file" and not answers.student:
            raise AnswersFileError(submission.source, None, "this course gives every student their own numbers: "
                                   "add your student id to the answers file, e.g. student: jdoe")
        by_file = self.setup.ids == "file" and answers.student
        student = safe_id(answers.student) if by_file else submission.name
        drawn_for = answers.student if by_file else submission.name  # whose numbers: the id as written
        id_warning = None
        if answers.student and safe_id(answers.student).casefold() != submission.name.casefold():
            where = "folder" if submission.folder is not None else "file"
            id_warning = (f"the file says student: {answers.student!r} but its {where} is named "
                          f"{submission.name!r}; graded as {student}"
                          + ("" if by_file else f", with {student}'s numbers"))
        when, how, late, penalty = self.lateness(student, submission, answers.submitted)
        mine = self.variants(drawn_for)
        graded = self.grade_answers(answers.answers, student=drawn_for, assignment=answers.assignment, variants=mine)
        warnings = graded.warnings  # stored without the late warning, which follows the score when it changes
        graded = with_lateness(graded, late, penalty)
        html = json_text = None
        if self.setup.reports:
            options = OutputOptions(templates=self.setup.templates, answers_path=submission.answers,
                                    lines=answers.lines, renderer=self.renderer)
            html, json_text = render(self.shown(graded), options)
        stored = StoredAttempt(
            student=student, name=submission.name, drawn_for=drawn_for, file_hash=digest, source=submission.source,
            submitted=when.isoformat(), submitted_from=how, graded_at=now(), status=GRADED, reason=None,
            raw_score=graded.score, max_score=graded.max_score, late_days=late, penalty=penalty,
            score=graded.score * (1 - penalty), version=__version__, spec_hash=self.spec_hash, id_warning=id_warning,
            warnings=warnings, items=item_rows(graded, answers.answers), parts=self.part_rows(graded),
            fingerprints=self.fingerprint_rows(drawn_for, mine))
        return Outcome(stored, html, json_text)

    def lateness(self, student: str, submission: Submission,
                 declared: Any) -> tuple[Any, str, int, float]:
        """When `student`'s `submission` was handed in by the run's source of times, how that is known (the
        gradebook's submitted_from: the source's label, or "none" where it says nothing), the days late and
        the penalty. Where the source says nothing, the time only orders attempts and nothing is late."""
        when = time_of(self.times, student, submission.answers, submission.folder, declared)
        if when is None:
            return ordering_time(submission), "none", 0, 0.0
        deadline = self.course.deadline
        late, penalty = (deadline.late_days(when), deadline.penalty(when)) if deadline else (0, 0.0)
        return when, self.times.label, late, penalty

    def grade_answers(self, answers: Mapping[str, Any], *, student: str, assignment: str | None = None,
                      variants: list[Variant] | None = None) -> GradedSubmission:
        """A student's answers graded against their own numbers (`variants`, made when not given), with
        the roster warning `submit` gives."""
        mine = variants if variants is not None else self.variants(student)
        items = tuple(self.memo.grade(variant, answers.get(variant.exercise.id)) for variant in mine)
        warnings = unknown_answers(self.bank, answers)
        if self.course.variants and self.roster and student not in self.roster:
            warnings += (f"The student id {student!r} is not on the class roster, so these numbers may not "
                         "be the ones on your sheet; check the student: line of your answers file.",)
        return GradedSubmission(student, assignment or self.assignment, items, warnings,
                                title=assignment_title(assignment or self.assignment))

    def part_rows(self, graded: GradedSubmission) -> tuple[tuple[Any, ...], ...]:
        rows = []
        for item in graded.items:
            probing = bool(self.secret) and varies(item.exercise) and item.status is not Status.CORRECT
            for part in item.parts:
                probe = None
                if probing and part.answer is not None:
                    found = copyindex.ranges(part.answer.value, part.settings,
                                             part.settings.tolerance or item.exercise.tolerance)
                    probe = None if found is None else json.dumps(found)
                rows.append((item.exercise.id, part.name or "", raw_json(part.raw),
                             part.answer.text if part.answer is not None else None, part.verdict.status.value,
                             part.score, part.max_score, part.verdict.feedback, part.verdict.diagnosis, probe))
        return tuple(rows)

    def fingerprint_rows(self, student: str, variants: list[Variant] | None = None) -> tuple[tuple[str, str, str], ...]:
        """The fingerprints of a student's own right answers (from `variants`, made when not given), for
        classmates' copy checks."""
        if not self.secret:
            return ()
        rows = []
        for mine in variants if variants is not None else self.variants(student):
            if mine.drawn:
                rows += [(mine.exercise.id, part, json.dumps(found))
                         for part, found in copyindex.fingerprints(mine.exercise, mine.solution.expected)]
        return tuple(rows)


def raw_json(raw: Any) -> str:
    """A raw answer as the gradebook keeps it: JSON (a YAML date or other oddity as its text)."""
    return json.dumps(raw, ensure_ascii=False, default=str)


def item_rows(graded: GradedSubmission, answers: Mapping[str, Any]) -> tuple[tuple[Any, ...], ...]:
    return tuple((item.exercise.id, position, raw_json(answers.get(item.exercise.id)), item.status.value, item.score,
                  item.max_score, item.feedback, item.diagnosis, item.error, json.dumps(list(item.matches_variant_of)))
                 for position, item in enumerate(graded.items))


def with_lateness(graded: GradedSubmission, days: int, penalty: float) -> GradedSubmission:
    """`graded` with a warning that says how late it was and what that costs, when it was late."""
    if not days:
        return graded
    kept = graded.score * (1 - penalty)
    warning = (f"You handed this in {days} day{'s' if days != 1 else ''} after the deadline: {round(100 * penalty)}% "
               f"is taken off, so your score counts as {points(kept)} / {points(graded.max_score)}. Hand in on "
               "time to keep every point.")
    return dataclasses.replace(graded, warnings=(*graded.warnings, warning), late_days=days, penalty=penalty)


def render(graded: GradedSubmission, options: OutputOptions) -> tuple[str, str]:
    """The student's report page and results JSON, as text."""
    html, data = io.StringIO(), io.StringIO()
    WRITERS["html"].write(graded, html, options)
    WRITERS["json"].write(graded, data, options)
    return html.getvalue(), data.getvalue()


def with_reviews_and_matches(graded: GradedSubmission, reviews: Mapping[tuple[str, str], tuple[float, str]],
                             matches: Mapping[str, tuple[str, ...]]) -> GradedSubmission:
    """`graded` with a person's scores and comments in place of the grader's, and the copy checks' notes."""
    items: list[ItemResult] = []
    for item in graded.items:
        parts = []
        for part in item.parts:
            review = reviews.get((item.exercise.id, part.name or ""))
            if review is not None:
                score, comment = review
                credit = score / part.max_score if part.max_score else 0.0
                status = Status.CORRECT if credit >= 1 else Status.PARTIAL if credit > 0 else Status.INCORRECT
                part = dataclasses.replace(part, score=score, verdict=Verdict(
                    status, credit, comment or part.verdict.feedback, part.verdict.diagnosis, part.verdict.entries,
                    concealed=None if comment else part.verdict.concealed))
            parts.append(part)
        changed = item_result(item.exercise, tuple(parts)) if any(
            (item.exercise.id, part.name or "") in reviews for part in item.parts) else item
        if changed is not item:
            changed = dataclasses.replace(changed, error=item.error)
        mine = matches.get(item.exercise.id, ())
        if tuple(changed.matches_variant_of) != tuple(mine):
            changed = dataclasses.replace(changed, matches_variant_of=tuple(mine))
        items.append(changed)
    return dataclasses.replace(graded, items=tuple(items))
