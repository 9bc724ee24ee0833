"""Names and Role Provisioning Services: the LMS course's learners written into the course roster (CSV).

A student already on the roster keeps their id and columns (matched by the course's lti.match); a
learner new to the roster gets one from their LMS username, else their email's local part, else
their LMS user id. Every learner's LMS user id is remembered, so their scores can go back before they
have launched the tool themselves.
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import replace
from pathlib import Path
from typing import Any

from pylti1p3.names_roles import NamesRolesProvisioningService
from pylti1p3.service_connector import ServiceConnector

from cvgrader.core.errors import CvgraderError
from cvgrader.io.course import LtiSettings
from cvgrader.io.roster import RosterEntry, read_roster
from cvgrader.server.lti.config import tool_conf
from cvgrader.server.lti.service import MEMBERS_KEY, USER_KEY
from cvgrader.server.store import Store

LEARNER_ROLES = ("Learner", "http://purl.imsglobal.org/vocab/lis/v2/membership#Learner")
WRITTEN = ("student", "name", "first_name", "last_name", "canvas_id", "sis_user_id", "sis_login_id", "section",
           "username", "idnumber", "email", "excused")
_SAFE_ID = re.compile(r"[^A-Za-z0-9._@-]+")


class RosterSyncError(CvgraderError, ValueError):
    """The LMS could not be asked for its class list; str() says what to do."""


def members_url(store: Store, lti: LtiSettings) -> str:
    found = [url for key, url in store.lti_keys(MEMBERS_KEY).items() if key[len(MEMBERS_KEY):] in lti.contexts]
    if not found:
        raise RosterSyncError("the LMS has not told this server where its class list is yet: open the tool once "
                              "from the course (any launch), or give --url with the course's memberships address")
    return found[0]


def fetch_members(lti: LtiSettings, url: str, *, requests_session: Any = None) -> list[dict[str, Any]]:
    conf = tool_conf(lti)
    connector = ServiceConnector(conf.find_registration(lti.issuer), requests_session=requests_session)
    try:
        return NamesRolesProvisioningService(connector, {"context_memberships_url": url}).get_members()
    except Exception as error:  # noqa: BLE001 - the LMS refused or could not be reached
        raise RosterSyncError(f"the LMS's class list could not be read: {type(error).__name__}: {error}") from None


def is_learner(member: dict[str, Any]) -> bool:
    return any(role in LEARNER_ROLES or role.endswith("#Learner") for role in member.get("roles", [])) \
        and member.get("status", "Active") == "Active"


def merge_members(entries: list[RosterEntry], members: list[dict[str, Any]], *, match: str) -> tuple[list[RosterEntry], dict[str, str]]:
    """The roster with the LMS's learners added, and each learner's roster id -> LMS user id."""
    by_match = {getattr(entry, match).casefold(): entry for entry in entries if getattr(entry, match)}
    taken = {entry.student for entry in entries}
    merged = list(entries)
    users: dict[str, str] = {}
    for member in members:
        if not is_learner(member):
            continue
        username = str(member.get("ext_user_username") or member.get("username") or "")
        email = str(member.get("email") or "")
        canvas_id = str(member.get("canvas_user_id") or "")
        value = {"canvas_id": canvas_id, "username": username, "email": email}[match]
        known = by_match.get(value.casefold()) if value else None
        if known is None:
            student = _SAFE_ID.sub("-", username or email.split("@")[0] or str(member["user_id"])).strip("-")
            while student in taken:
                student += "-2"
            known = RosterEntry(student, name=str(member.get("name") or ""),
                                first_name=str(member.get("given_name") or ""),
                                last_name=str(member.get("family_name") or ""), canvas_id=canvas_id,
                                username=username, email=email)
            merged.append(known)
            taken.add(student)
            if value:
                by_match[value.casefold()] = known
        elif not known.email and email:
            merged[merged.index(known)] = replace(known, email=email)
        users[known.student] = str(member["user_id"])
    return merged, users


def roster_text(entries: list[RosterEntry]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(WRITTEN)
    for entry in entries:
        writer.writerow([*(getattr(entry, name) for name in WRITTEN[:-1]), ";".join(entry.excused)])
    return out.getvalue()


def sync_roster(*, lti: LtiSettings, store: Store, out: Path, url: str | None = None,
                requests_session: Any = None) -> tuple[int, int]:
    """Fill the roster CSV at `out` (kept, and added to, when it exists) from the LMS; returns (learners, new)."""
    members = fetch_members(lti, url or members_url(store, lti), requests_session=requests_session)
    entries = list(read_roster(out)) if out.exists() else []
    merged, users = merge_members(entries, members, match=lti.match)
    for student, user in users.items():
        store.lti_put(USER_KEY + student, user)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(roster_text(merged), encoding="utf-8")
    tmp.replace(out)
    return len(users), len(merged) - len(entries)
