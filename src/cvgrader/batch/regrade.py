"""Grading every stored answer again after an exercise is fixed: what would change, and then (when asked) changing it."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any
from dataclasses import dataclass
from pathlib import Path

from cvgrader.io.course import LmsSettings
from cvgrader.batch.classexport import check_class_outputs
from cvgrader.batch.gradebook import Gradebook
from cvgrader.batch.grader import GRADED, Setup
from cvgrader.batch.runner import BatchSummary, _grader_for, check_copies, refresh, regraded, summarise
from cvgrader.batch.settings import Options, class_export, memory, settings_for


@dataclass(frozen=True, slots=True)
class PartChange:
    """One part whose score, status or recognised mistake a regrade changes."""

    exercise: str
    part: str  # '' for a single answer
    old_score: float
    new_score: float
    old_status: str
    new_status: str
    old_mistake: str | None  # the diagnosis: a spec's mistake or a generic detector's name
    new_mistake: str | None

    def describe(self) -> str:
        """E.g. "1b difference: 0 → 0.6667, incorrect (mistake behind_model) → correct"."""
        def state(status: str, mistake: str | None) -> str:
            return status + (f" (mistake {mistake})" if mistake else "")

        where = f"{self.exercise} {self.part}".strip()
        said = f"{where}: {self.old_score:.4g} → {self.new_score:.4g}"
        before, after = state(self.old_status, self.old_mistake), state(self.new_status, self.new_mistake)
        return said + (f", {before} → {after}" if before != after else "")


@dataclass(frozen=True, slots=True)
class ScoreChange:
    """One attempt whose score a regrade changes, and the parts that change it."""

    student: str
    attempt: int
    counted: bool  # whether it is the attempt that counts for the student (under the run's policy)
    old: float
    new: float
    parts: tuple[PartChange, ...] = ()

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
                changes.append(ScoreChange(attempt.student, attempt.id, attempt.id in counted, attempt.score, new,
                                           part_changes(book, grader, attempt.id, done[attempt.id][0])))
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


def part_changes(book: Gradebook, grader: Any, attempt: int, graded: Any) -> tuple[PartChange, ...]:
    """The parts of `attempt` whose score, status or mistake differ between the gradebook and `graded`."""
    old = {(row["exercise"], row["part"]): row for row in book.parts(attempt)}
    found = []
    for exercise, part, _, _, status, score, _, _, diagnosis, _ in grader.part_rows(graded):
        before = old.get((exercise, part))
        if before is None:
            found.append(PartChange(exercise, part, 0.0, score, "none", status, None, diagnosis))
        elif abs(before["score"] - score) > 1e-9 or before["status"] != status or before["diagnosis"] != diagnosis:
            found.append(PartChange(exercise, part, before["score"], score, before["status"], status,
                                    before["diagnosis"], diagnosis))
    return tuple(found)


def changes_table(changes: Sequence[ScoreChange]) -> list[str]:
    """The changes as lines for a person: student, attempt, old → new (±delta), then each part that changed."""
    lines = []
    for change in changes:
        lines.append(f"{change.student} (attempt {change.attempt}{', counted' if change.counted else ''}): "
                     f"{change.old:g} → {change.new:g} ({change.delta:+g})")
        lines += [f"    {part.describe()}" for part in change.parts]
    return lines
