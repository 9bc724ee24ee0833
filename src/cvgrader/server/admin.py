"""What an instructor does to a server's records from the command line: issue personal links, revoke them."""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

from cvgrader.io.course import load_course
from cvgrader.server.grader import roster_ids
from cvgrader.server.store import Store
from cvgrader.server.tokens import STUDENT, new_token


@dataclass(frozen=True, slots=True)
class Issued:
    student: str
    token: str
    link: str


def sign_in_link(base_url: str, token: str) -> str:
    return f"{base_url.rstrip('/')}/signin?token={quote(token)}"


def issue_tokens(*, db: str, students: Iterable[str], base_url: str, role: str = STUDENT) -> list[Issued]:
    """A new token and link for each student (older tokens keep working until revoked); only the hashes are stored."""
    issued = []
    store = Store.open(db)
    try:
        for student in students:
            token = new_token()
            store.add_token(token, student=student, role=role)
            issued.append(Issued(student, token, sign_in_link(base_url, token)))
    finally:
        store.close()
    return issued


def roster_students(roster: Path | None, config: Path | None) -> list[str]:
    """The students to issue links to: the roster file's, else the course config's. Raises RosterError,
    CourseConfigError, or ValueError when there is no roster at all."""
    found = roster_ids(roster, load_course(config))
    if not found:
        raise ValueError("no roster: give --roster FILE, or set class.roster_file in the course config")
    return sorted(found)


def tokens_csv(issued: Iterable[Issued]) -> str:
    """The CSV an instructor mails merge from: student,token,link."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", "token", "link"])
    writer.writerows([entry.student, entry.token, entry.link] for entry in issued)
    return out.getvalue()


def revoke(*, db: str, student: str) -> int:
    """Revoke every token of `student` and end their sessions; returns how many tokens there were."""
    store = Store.open(db)
    try:
        return store.revoke(student)
    finally:
        store.close()
