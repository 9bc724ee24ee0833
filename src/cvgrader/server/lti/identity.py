"""Who a launch is: the LMS user's ids from the id_token, matched to one roster student by the course's lti.match."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cvgrader.io.roster import read_roster
from cvgrader.server.grader import ServedCourse
from cvgrader.server.settings import ServerSettings

CUSTOM = "https://purl.imsglobal.org/spec/lti/claim/custom"
EXT = "https://purl.imsglobal.org/spec/lti/claim/ext"
ROLES = "https://purl.imsglobal.org/spec/lti/claim/roles"
CONTEXT = "https://purl.imsglobal.org/spec/lti/claim/context"
LEARNER = "http://purl.imsglobal.org/vocab/lis/v2/membership#Learner"
TEACHING = ("http://purl.imsglobal.org/vocab/lis/v2/membership#Instructor",
            "http://purl.imsglobal.org/vocab/lis/v2/membership#ContentDeveloper",
            "http://purl.imsglobal.org/vocab/lis/v2/membership/Instructor#TeachingAssistant")


def _given(value: Any) -> str:
    """A claim's text; an unsubstituted Canvas variable ($Canvas.user.id) is none."""
    text = str(value or "").strip()
    return "" if text.startswith("$") else text


def launch_ids(body: dict[str, Any]) -> dict[str, str]:
    """The ids a roster can hold, as this launch gives them: canvas_id, username and email."""
    custom = body.get(CUSTOM) or {}
    ext = body.get(EXT) or {}
    return {"canvas_id": _given(custom.get("canvas_user_id")),
            # Canvas: the custom field the developer key adds; Moodle: its ext claim.
            "username": _given(custom.get("username")) or _given(ext.get("user_username")),
            "email": _given(body.get("email"))}


def is_teacher(body: dict[str, Any]) -> bool:
    roles = body.get(ROLES) or []
    return any(role in TEACHING for role in roles) and LEARNER not in roles


def roster_csv(settings: ServerSettings, bank: ServedCourse) -> Path | None:
    if settings.roster is not None and settings.roster.suffix.casefold() == ".csv":
        return settings.roster
    return bank.course.roster_csv


def match_student(ids: dict[str, str], *, match: str, settings: ServerSettings, bank: ServedCourse) -> str | None:
    """The roster student whose `match` column equals the launch's; None when there is no such student.
    Emails and usernames compare without regard to case, as LMSs treat them."""
    wanted = ids.get(match, "")
    if not wanted:
        return None
    csv = roster_csv(settings, bank)
    if csv is None:  # a roster of ids only: the ids are the LMS usernames
        if match == "username" and bank.students is not None:
            return next((student for student in bank.students if student.casefold() == wanted.casefold()), None)
        return None
    for entry in read_roster(csv):
        value = getattr(entry, match)
        if value and (value == wanted if match == "canvas_id" else value.casefold() == wanted.casefold()):
            return entry.student
    return None
