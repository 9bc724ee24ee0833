"""Answer groups: per question, the class's counted answers grouped by how each was read and what the
checker said of it, so that a person's score and comment for a group reach every member, and stay
through regrades.

Groups are made from the server's own checks (the checker's verdicts, which a person's review does
not overwrite). A group's grade is kept under its reading and brought into the batch gradebook as a
review of each member's part every time the gradebook is written: a student who checks again and
whose counted answer reads the same stays in the group; one whose counted answer changes leaves it.
"""

from __future__ import annotations

import csv
import hashlib
import json
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from cvgrader import api
from cvgrader.batch.gradebook import Gradebook
from cvgrader.server.grader import ServedCourse
from cvgrader.server.store import Store, counted_check
from cvgrader.server.typed import SINGLE


@dataclass
class AnswerGroup:
    exercise: str
    part: str  # '' for a single answer
    reading: str  # JSON [answer as read (or as typed, when unreadable), status]: the group's key
    answer: str
    status: str
    score: float  # what the checker gave each member
    max_score: float
    members: list[str] = field(default_factory=list)
    grade: tuple[float, str] | None = None  # a person's (score, comment) for every member

    @property
    def id(self) -> str:
        """A short name of the group for a form (the reading may be long)."""
        return hashlib.sha256(f"{self.part}\0{self.reading}".encode()).hexdigest()[:16]


def answer_groups(store: Store, bank: ServedCourse, assignment: str, exercise: str) -> list[AnswerGroup]:
    """The groups of one exercise's parts among every student's counted check, largest first."""
    grades = store.group_grades(assignment)
    by_student: dict[str, list] = {}
    for check in store.checks(None, assignment, exercise):
        by_student.setdefault(check.student, []).append(check)
    groups: dict[tuple[str, str], AnswerGroup] = {}
    for student, checks in sorted(by_student.items()):
        counted = counted_check(checks, bank.course.attempts.counts)
        if counted is None:
            continue
        for part in counted.parts:
            key = SINGLE if part["name"] is None else part["name"]
            answer = part.get("answer")
            if answer is None:
                answer = counted.answers.get(key, "").strip()
            reading = json.dumps([answer, part["status"]], ensure_ascii=False)
            group = groups.setdefault((key, reading), AnswerGroup(
                exercise, key, reading, answer, part["status"], part["score"], part["max_score"],
                grade=grades.get((exercise, key, reading))))
            group.members.append(student)
    return sorted(groups.values(), key=lambda group: (group.part, -len(group.members), group.answer))


def apply_group_grades(*, store: Store, bank: ServedCourse, assignment: str, db: Path, out: Path) -> int:
    """Bring every graded group's score and comment into the gradebook as a review of each member's part
    in their counted attempt (the totals, reports and class files follow); returns how many parts changed."""
    if not store.group_grades(assignment) or not db.exists():
        return 0
    with Gradebook.open(db, write=False, create=False) as book:
        attempts = {student: attempt.id for student, attempt in book.counted(book.meta("policy") or "last").items()}
    rows = []
    for exercise in bank.assignments[assignment].exercises:
        for group in answer_groups(store, bank, assignment, exercise.id):
            if group.grade is not None:
                score, comment = group.grade
                rows += [[student, attempts[student], exercise.id, group.part, f"{score:g}", comment]
                         for student in group.members if student in attempts]
    if not rows:
        return 0
    with tempfile.TemporaryDirectory() as scratch:
        review = Path(scratch) / "groups.csv"
        with review.open("w", encoding="utf-8", newline="") as stream:
            table = csv.writer(stream, lineterminator="\n")
            table.writerow(["student", "attempt", "exercise", "part", "score", "comment"])
            table.writerows(rows)
        return api.review_import(review=review, db=db, out=out).changed
