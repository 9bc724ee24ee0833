"""Grading every stored answer again after an exercise is fixed: what would change, and then (when asked) changing it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from cvgrader.io.course import LmsSettings
from cvgrader.batch.classexport import check_class_outputs
from cvgrader.batch.gradebook import Gradebook
from cvgrader.batch.grader import GRADED, Setup
from cvgrader.batch.runner import BatchSummary, _grader_for, check_copies, refresh, regraded, summarise
from cvgrader.batch.settings import Options, class_export, memory, settings_for


@dataclass(frozen=True, slots=True)
class ScoreChange:
    """One attempt whose score a regrade changes."""

    student: str
    attempt: int
    counted: bool  # whether it is the attempt that counts for the student (under the run's policy)
    old: float
    new: float

    @property
    def delta(self) -> float:
        return self.new - self.old


@dataclass(frozen=True, slots=True)
class RegradeResult:
    changes: tuple[ScoreChange, ...]  # largest change first
    attempts: int  # graded attempts regraded
    written: bool
    summary: BatchSummary | None = None  # after writing: the class files written again
    notes: tuple[str, ...] = ()  # what was taken from the gradebook's memory, and what changed from it


def setup_for(book: Gradebook, *, exercises: Path | None, config: Path | None, templates: Path | None) -> Setup:
    """How a gradebook's attempts were graded (its exercises and course config), with overrides.
    Raises ValueError when it does not say and none is given (settings.settings_for also says what it chose)."""
    return settings_for(memory(book), Options(exercises, config, templates)).setup


def regrade(*, db: Path, exercises: Path | None = None, config: Path | None = None, templates: Path | None = None,
            write: bool = False, out: Path | None = None, roster: Path | None = None,
            lms: LmsSettings | None = None) -> RegradeResult:
    """Grade every graded attempt in the gradebook again from its stored answers against the
    current exercises (by default those it remembers; others given are used, and remembered once
    written). Returns whose score changes and by how much; with `write`, stores the new results,
    rewrites the reports of counted attempts and the class files (in `out`, default the
    gradebook's folder), with `roster` and `lms` over those the gradebook remembers. Raises
    GradebookBusy, GradebookError, SpecError, CourseConfigError, RosterError, ClassOutputError."""
    with Gradebook.open(db, create=False) as book:
        chosen = settings_for(memory(book), Options(exercises, config, templates, roster, lms or LmsSettings()),
                              regrade_hint=False)
        grader = _grader_for(chosen.setup)
        export = class_export(grader, chosen.lms)
        check_class_outputs(export.results(grader, ()))
        policy = book.meta("policy") or "best"
        counted = {attempt.id for attempt in book.counted(policy).values()}
        changes, done = [], {}
        graded = [attempt for attempt in book.attempts() if attempt.status == GRADED]
        for attempt in graded:
            done[attempt.id] = regraded(book, grader, attempt)
            new = done[attempt.id][0].score * (1 - attempt.penalty)
            if abs(new - attempt.score) > 1e-9:
                changes.append(ScoreChange(attempt.student, attempt.id, attempt.id in counted, attempt.score, new))
        changes.sort(key=lambda change: (-abs(change.delta), change.student, change.attempt))
        if not write:
            return RegradeResult(tuple(changes), len(graded), False, notes=chosen.notes)
        out = out if out is not None else db.parent
        for attempt in graded:
            refresh(book, grader, attempt, out if attempt.id in counted else None, stamp=True, done=done[attempt.id])
        book.set_meta(spec_hash=grader.spec_hash, **chosen.to_remember())
        check_copies(book, grader, policy)
        for attempt in book.counted(policy).values():
            # A new best attempt: its reports are written afresh (copy-check marks live in the gradebook).
            if attempt.status == GRADED and attempt.id not in counted:
                refresh(book, grader, attempt, out)
        summary = summarise(book, grader, out, db, policy, len(book.attempts()), 0, chosen.notes, export=export)
    return RegradeResult(tuple(changes), len(graded), True, summary, chosen.notes)


def changes_table(changes: Sequence[ScoreChange]) -> list[str]:
    """The changes as lines for a person: student, attempt, old → new (±delta)."""
    return [f"{change.student} (attempt {change.attempt}{', counted' if change.counted else ''}): "
            f"{change.old:g} → {change.new:g} ({change.delta:+g})" for change in changes]
