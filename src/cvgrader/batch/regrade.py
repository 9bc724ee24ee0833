"""Grading every stored answer again after an exercise is fixed: what would change, and then (when asked) changing it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..course import find_config
from .gradebook import Gradebook
from .grader import GRADED, Setup
from .runner import BatchSummary, _grader_for, check_copies, refresh, regraded, summarise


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


def setup_for(book: Gradebook, *, exercises: Path | None, config: Path | None, templates: Path | None) -> Setup:
    """How a gradebook's attempts were graded (its exercises and course config), with overrides."""
    stored = book.meta("exercises")
    folder = exercises.resolve() if exercises is not None else Path(stored) if stored else None
    if folder is None:
        raise ValueError(f"{book.path} does not say which exercises graded it; pass --exercises DIR")
    stored_config = book.meta("config")
    chosen = config.resolve() if config is not None else Path(stored_config) if stored_config else find_config()
    return Setup(folder, chosen, templates.resolve() if templates is not None else None)


def regrade(*, db: Path, exercises: Path | None = None, config: Path | None = None, templates: Path | None = None,
            write: bool = False, out: Path | None = None) -> RegradeResult:
    """Grade every graded attempt in the gradebook again from its stored answers against the
    current exercises. Returns whose score changes and by how much; with `write`, stores the new
    results, rewrites the reports of counted attempts and the class files (in `out`, default the
    gradebook's folder). Raises GradebookBusy, GradebookError, SpecError, CourseConfigError."""
    with Gradebook.open(db, create=False) as book:
        setup = setup_for(book, exercises=exercises, config=config, templates=templates)
        grader = _grader_for(setup)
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
            return RegradeResult(tuple(changes), len(graded), False)
        out = out if out is not None else db.parent
        for attempt in graded:
            refresh(book, grader, attempt, out if attempt.id in counted else None, stamp=True, done=done[attempt.id])
        book.set_meta(spec_hash=grader.spec_hash, exercises=str(setup.exercises))
        check_copies(book, grader, policy)
        for attempt in book.counted(policy).values():
            # A new best attempt: its reports are written afresh (copy-check marks live in the gradebook).
            if attempt.status == GRADED and attempt.id not in counted:
                refresh(book, grader, attempt, out)
        summary = summarise(book, grader, out, db, policy, len(book.attempts()), 0)
    return RegradeResult(tuple(changes), len(graded), True, summary)


def changes_table(changes: Sequence[ScoreChange]) -> list[str]:
    """The changes as lines for a person: student, attempt, old → new (±delta)."""
    return [f"{change.student} (attempt {change.attempt}{', counted' if change.counted else ''}): "
            f"{change.old:g} → {change.new:g} ({change.delta:+g})" for change in changes]
