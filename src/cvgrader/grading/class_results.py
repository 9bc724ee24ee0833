"""A class's graded work: one record per submission, as batch grading, the gradebook and class-level writers share it."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from enum import Enum

from cvgrader.core.model import Exercise
from cvgrader.core.results import GradedSubmission
from cvgrader.io.roster import Roster


class GradingStatus(Enum):
    """Whether a submission could be graded at all (an item's own status is in its results)."""

    GRADED = "graded"
    UNREADABLE = "unreadable file"  # the answers file could not be used: see `reason`
    ERROR = "error"  # cvgrader failed on it: see `reason`, for the instructor


@dataclass(frozen=True, slots=True)
class SubmissionRecord:
    """One student's counted submission in a class's batch."""

    student: str  # the id, sanitised: safe as a file name
    status: GradingStatus
    graded: GradedSubmission | None  # None unless status is GRADED
    source: str  # the answers file (or folder) as given, for messages
    reason: str | None = None  # why it is not graded
    submitted: datetime | None = None
    late_days: int = 0
    penalty: float = 0.0  # fraction of the score taken off for lateness, 0..1
    attempt: int = 1  # which attempt of the student's this is
    id_warning: str | None = None  # e.g. the file's `student:` disagrees with its folder's name

    @property
    def score(self) -> float:
        """The score after any late penalty; 0 for a submission that was not graded."""
        return 0.0 if self.graded is None else self.graded.score * (1 - self.penalty)


@dataclass(frozen=True, slots=True)
class ClassResults:
    """Everything a class-level writer (grades CSV, LMS exports, class report) needs."""

    assignment: str  # the folder name of the assignment, e.g. assignment-1
    title: str  # as people name it, e.g. Assignment 1
    exercises: tuple[Exercise, ...]  # in the order students see them
    records: tuple[SubmissionRecord, ...]  # sorted by student id
    settings: dict[str, object] = field(default_factory=dict)  # e.g. canvas assignment id, roster mapping
    # The class roster (roster.read_roster): LMS ids, sections and excusals the LMS exports need;
    # None: the exports use each student's cvgrader id as their LMS login.
    roster: Roster | None = None

    @property
    def max_score(self) -> float:
        return sum(exercise.points for exercise in self.exercises)
