"""Who is graded: the platform's identity (GitHub Actions, Gradescope) or an id the caller binds, never the file alone."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from cvgrader.core.errors import CvgraderError
from cvgrader.core.safetext import normal_id

MAX_METADATA_BYTES = 5_000_000  # previous_submissions can be long, but not this long
MAX_ID_LENGTH = 200


class IdentityError(CvgraderError):
    """Platform metadata that says nothing usable about who submitted."""


@dataclass(frozen=True, slots=True)
class Identity:
    """A student id and where it came from, said so a student can check it ("the repository name …")."""

    student: str
    source: str

    def __post_init__(self) -> None:
        # A platform's name in the one form every other id takes (NFC, no surrounding blanks).
        object.__setattr__(self, "student", normal_id(self.student))


def bound(student: str) -> Identity:
    """The identity a caller gives (`cvgrade submit --student ID`)."""
    return Identity(student, "--student")


def from_github(environ: Mapping[str, str], *, repository_prefix: str | None = None) -> Identity | None:
    """The student of a GitHub Actions run, or None outside GitHub Actions.

    GitHub Classroom names each student's repository `<assignment>-<login>`. With a course's
    `repository_prefix`, the login is what follows `<prefix>-`; without one, a repository name
    ending in `-<actor>` names the actor; otherwise the actor who started the run (a teacher's
    push is then graded as the teacher: set the prefix to avoid that).
    """
    if environ.get("GITHUB_ACTIONS") != "true":
        return None
    repository = environ.get("GITHUB_REPOSITORY", "").rpartition("/")[2]
    actor = environ.get("GITHUB_ACTOR", "").strip()
    if repository_prefix:
        start = f"{repository_prefix}-"
        if repository.lower().startswith(start.lower()) and len(repository) > len(start):
            return Identity(repository[len(start):][:MAX_ID_LENGTH], f"the repository name {repository}")
    if actor and repository.lower().endswith(f"-{actor.lower()}"):
        return Identity(repository[-len(actor):][:MAX_ID_LENGTH], f"the repository name {repository}")
    if actor:
        return Identity(actor[:MAX_ID_LENGTH], f"the GitHub account {actor} that started this run")
    return None


@dataclass(frozen=True, slots=True)
class GradescopeSubmission:
    """What cvgrader reads from Gradescope's submission_metadata.json."""

    student: Identity
    created_at: datetime | None
    due_date: datetime | None
    late_due_date: datetime | None
    group: tuple[str, ...]  # every submitter's id, the graded one first

    @property
    def late(self) -> bool:
        return self.created_at is not None and self.due_date is not None and self.created_at > self.due_date


def read_gradescope_metadata(path: Path, *, field: str = "email") -> GradescopeSubmission:
    """The submitter and dates of a Gradescope submission; the first of a group's users is graded.

    Raises IdentityError when the file is missing, unreadable, or names no user with `field`.
    """
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise IdentityError(f"cannot read {path.name}: {error.strerror}") from None
    if len(raw) > MAX_METADATA_BYTES:
        raise IdentityError(f"{path.name} is {len(raw):,} bytes; at most {MAX_METADATA_BYTES:,} are read")
    try:
        data = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise IdentityError(f"{path.name} is not JSON: {error}") from None
    if not isinstance(data, dict):
        raise IdentityError(f"{path.name} is not a JSON object")
    users = data.get("users")
    ids = [normal_id(str(user[field]))[:MAX_ID_LENGTH] for user in users or ()
           if isinstance(user, dict) and user.get(field) not in (None, "")] if isinstance(users, list) else []
    if not ids:
        raise IdentityError(f"{path.name} lists no user with a {field!r}; check gradescope.student in the course config")
    assignment = data.get("assignment") if isinstance(data.get("assignment"), dict) else {}
    who = Identity(ids[0], f"your Gradescope account ({field})")
    return GradescopeSubmission(who, _moment(data.get("created_at")), _moment(assignment.get("due_date")),
                                _moment(assignment.get("late_due_date")), tuple(ids))


def _moment(value: Any) -> datetime | None:
    if not isinstance(value, str):
        return None
    try:
        moment = datetime.fromisoformat(value)
    except ValueError:
        return None
    return moment if moment.tzinfo is not None else None  # a naive time cannot be compared with an aware one
