"""The course configuration (cvgrade.toml or cvgrade.yaml): variants and their secret, the roster, extensions, the deadline, the reveal policy, the LMS exports."""

from __future__ import annotations

import math
import os
import re
import tomllib
from dataclasses import dataclass
from datetime import date, datetime, timedelta
from pathlib import Path
from typing import Any

from cvgrader.core.safetext import normal_id
from cvgrader.core.errors import CvgraderError
from cvgrader.io.lms import LmsSettings, parse_section
from cvgrader.io.paths import display_path
from cvgrader.io.roster import RosterError, read_roster
from cvgrader.io.yamlio import YamlError, load_file

CONFIG_NAMES = ("cvgrade.toml", "cvgrade.yaml")
_MODULE_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
MIN_SECRET_LENGTH = 16  # a short secret can be brute-forced from one student's sheet


class CourseConfigError(CvgraderError):
    """A course configuration that cannot be used; str() names the file."""


VISIBILITIES = ("visible", "after_due_date", "after_published", "hidden")  # Gradescope's words
GRADESCOPE_ID_FIELDS = ("email", "sid", "id", "name")  # fields of a user in submission_metadata.json


@dataclass(frozen=True, slots=True)
class GradescopeSettings:
    """How results appear on Gradescope, and which field of a submitter is their student id."""

    visibility: str = "visible"
    student: str = "email"


@dataclass(frozen=True, slots=True)
class GitHubSettings:
    """GitHub Classroom names each student's repository <prefix>-<login>; the prefix, where a course sets it."""

    repository_prefix: str | None = None


@dataclass(frozen=True, slots=True)
class Deadline:
    """When work is due, and the fraction of its score taken off for each day (or part of one) it is late."""

    due: datetime  # with its time zone: a deadline must not move with the machine grading it
    penalty_per_day: float = 0.0

    def late_days(self, submitted: datetime) -> int:
        """Whole days, each begun counting as one, from the deadline to `submitted`; 0 when on time."""
        late = submitted - self.due
        return 0 if late <= timedelta(0) else math.ceil(late / timedelta(days=1))

    def penalty(self, submitted: datetime) -> float:
        """The fraction of the score taken off, 0..1."""
        return min(1.0, self.late_days(submitted) * self.penalty_per_day)


REVEAL_EXPECTED = ("always", "after_deadline", "never")  # when a student may read the key


@dataclass(frozen=True, slots=True)
class RevealPolicy:
    """When a student is shown the expected answers (and the feedback that spells them out).

    `always` shows them (practice); `after_deadline` once `due` has passed, or once a student has
    used `after_attempts` attempts where attempts are counted; `never` keeps them hidden. Deciding
    is cvgrader.grading.reveal's job; this is only what the course config says.
    """

    expected: str = "always"
    due: datetime | None = None  # the course deadline's due time, with its time zone
    after_attempts: int | None = None

    def shows_key(self, *, now: datetime, attempts_used: int | None = None) -> bool:
        """Whether the key may be shown at `now` to a student who has used `attempts_used` attempts
        (None where nobody counts them)."""
        if self.expected == "always":
            return True
        if self.expected == "never":
            return False
        if self.after_attempts is not None and attempts_used is not None and attempts_used >= self.after_attempts:
            return True
        return self.due is not None and now >= self.due


ATTEMPT_POLICIES = ("best", "last", "first")  # which of a student's checks of an item counts

LTI_MATCHES = ("canvas_id", "username", "email")  # the roster column an LTI launch's user is matched on
_LTI_TEXT = ("issuer", "client_id", "auth_login_url", "auth_token_url", "key_set_url", "private_key_file", "match")
_LTI_LISTS = ("deployment_ids", "contexts")


@dataclass(frozen=True, slots=True)
class LtiSettings:
    """The course config's [lti]: the one LMS registration the course server trusts (cvgrader.server.lti).
    Empty (issuer None) when the course does not use LTI."""

    issuer: str | None = None  # the platform's iss, e.g. https://canvas.instructure.com
    client_id: str = ""  # the developer key's Client ID (Canvas) or the tool's Client ID (Moodle)
    deployment_ids: tuple[str, ...] = ()
    auth_login_url: str = ""  # the platform's OIDC authorization endpoint
    auth_token_url: str = ""  # its OAuth2 token endpoint (for roster and grades)
    key_set_url: str = ""  # its public keys (JWKS)
    private_key_file: Path | None = None  # the tool's RSA key (PEM); its public half is served as the tool's JWKS
    contexts: tuple[str, ...] = ()  # the LMS course ids (context ids) this course server serves
    match: str = "username"  # one of LTI_MATCHES

    @property
    def enabled(self) -> bool:
        return self.issuer is not None


@dataclass(frozen=True, slots=True)
class AttemptSettings:
    """How often a student may check each item on the course server, and which check counts."""

    per_item: int | None = None  # None: as often as they like
    counts: str = "best"  # one of ATTEMPT_POLICIES


@dataclass(frozen=True, slots=True)
class Course:
    """What a course has set. Without a config file, variants are off: everyone gets the printed numbers."""

    variants: bool = False
    secret: str | None = None
    roster: tuple[str, ...] = ()  # student ids, for noting answers that fit another student's variant
    path: Path | None = None
    # Python modules of the course's own kinds and answer types, imported from the course folder.
    extensions: tuple[str, ...] = ()
    gradescope: GradescopeSettings = GradescopeSettings()
    github: GitHubSettings = GitHubSettings()
    deadline: Deadline | None = None
    lms: LmsSettings = LmsSettings()
    roster_csv: Path | None = None  # class.roster_file when it is a CSV roster with LMS ids (roster.read_roster)
    attempts: AttemptSettings = AttemptSettings()
    reveal: RevealPolicy = RevealPolicy()  # the bare bundled bank is practice: the key is shown
    lti: LtiSettings = LtiSettings()

    @property
    def folder(self) -> Path | None:
        return self.path.parent if self.path is not None else None


def find_config(start: Path | None = None) -> Path | None:
    """cvgrade.toml or cvgrade.yaml in `start` (default: the working directory), or None."""
    folder = (start or Path.cwd()).resolve()
    for name in CONFIG_NAMES:
        if (folder / name).is_file():
            return folder / name
    return None


def load_course(path: Path | None = None) -> Course:
    """The course at `path`, or in cvgrade.toml / cvgrade.yaml of the working directory, or no course."""
    path = path if path is not None else find_config()
    if path is None:
        return Course()
    where = display_path(path)
    data = _read(path, where)
    unknown = sorted(set(data) - {"variants", "class", "extensions", "gradescope", "github", "deadline", "lms",
                                  "attempts", "reveal", "lti"})
    if unknown:
        raise CourseConfigError(f"{where}: unknown section {unknown[0]!r}; expected: variants, class, extensions, "
                                "gradescope, github, deadline, reveal, lms, attempts, lti", path=where)
    extensions = data.get("extensions", [])
    if not isinstance(extensions, list) or not all(isinstance(name, str) and _MODULE_NAME.match(name)
                                                   for name in extensions):
        raise CourseConfigError(f"{where}: extensions: expected a list of Python module names, "
                                'e.g. extensions = ["course_kinds"]', path=where)
    variants = _section(data, "variants", {"enabled", "secret", "secret_env"}, where)
    roster_section = _section(data, "class", {"roster", "roster_file"}, where)
    enabled = variants.get("enabled", False)
    if not isinstance(enabled, bool):
        raise CourseConfigError(f"{where}: variants.enabled: expected true or false", path=where)
    secret = variants.get("secret")
    # Messages name the setting the config used, and never the secret's value.
    setting = "variants.secret"
    if "secret_env" in variants:
        variable = str(variants["secret_env"])
        setting = f"variants.secret_env (the environment variable {variable})"
        secret = os.environ.get(variable)
        if enabled and secret is None:
            raise CourseConfigError(f"{where}: variants.secret_env: the environment variable {variable} is not set", path=where)
    if secret is not None:
        secret = str(secret)
    if enabled and secret is None:
        raise CourseConfigError(f"{where}: variants are enabled but there is no secret; set variants.secret "
                                "or variants.secret_env", path=where)
    if secret is not None and len(secret) < MIN_SECRET_LENGTH:
        state = "is empty" if not secret else "is too short"
        raise CourseConfigError(f"{where}: {setting} {state}; use at least {MIN_SECRET_LENGTH} characters", path=where)
    roster, roster_csv = _roster(roster_section, path, where)
    deadline = _deadline(_section(data, "deadline", {"due", "penalty_per_day"}, where), where)
    reveal = _reveal(_section(data, "reveal", {"expected", "after_attempts"}, where), where,
                     graded=enabled or deadline is not None, deadline=deadline)
    return Course(enabled, secret, roster, path,
                  tuple(extensions), _gradescope(data, where), _github(data, where), deadline,
                  _lms(_section(data, "lms", None, where), where), roster_csv,
                  _attempts(_section(data, "attempts", {"per_item", "counts"}, where), where), reveal,
                  _lti(_section(data, "lti", {*_LTI_TEXT, *_LTI_LISTS}, where), path, where))


def _lti(section: dict[str, Any], path: Path, where: str) -> LtiSettings:
    if not section:
        return LtiSettings()
    for name in _LTI_TEXT:
        if name in section and not isinstance(section[name], str):
            raise CourseConfigError(f'{where}: lti.{name}: expected text, e.g. {name} = "..."')
    for name in _LTI_LISTS:
        value = section.get(name, [])
        if not isinstance(value, list) or not all(isinstance(item, (str, int)) and not isinstance(item, bool)
                                                  for item in value):
            raise CourseConfigError(f'{where}: lti.{name}: expected a list of ids, e.g. {name} = ["1"]')
    missing = [name for name in ("issuer", "client_id", "auth_login_url", "auth_token_url", "key_set_url",
                                 "private_key_file") if not section.get(name)]
    if missing:
        raise CourseConfigError(f"{where}: lti.{missing[0]}: missing; the [lti] section needs issuer, client_id, "
                                "auth_login_url, auth_token_url, key_set_url and private_key_file")
    match = section.get("match", "username")
    if match not in LTI_MATCHES:
        raise CourseConfigError(f"{where}: lti.match: expected one of {', '.join(LTI_MATCHES)}")
    if not section.get("contexts"):
        raise CourseConfigError(f"{where}: lti.contexts: name the LMS course ids this server serves, "
                                'e.g. contexts = ["4f1c..."] (a launch from any other course is refused)')
    return LtiSettings(section["issuer"], section["client_id"], tuple(str(item) for item in section.get("deployment_ids", [])),
                       section["auth_login_url"], section["auth_token_url"], section["key_set_url"],
                       path.parent / section["private_key_file"], tuple(str(item) for item in section["contexts"]),
                       match)


def _attempts(section: dict[str, Any], where: str) -> AttemptSettings:
    per_item = section.get("per_item")
    if per_item is not None and (isinstance(per_item, bool) or not isinstance(per_item, int) or per_item < 1):
        raise CourseConfigError(f"{where}: attempts.per_item: expected a whole number of checks, at least 1, "
                                "e.g. per_item = 3", path=where)
    counts = section.get("counts", "best")
    if counts not in ATTEMPT_POLICIES:
        raise CourseConfigError(f"{where}: attempts.counts: expected one of {', '.join(ATTEMPT_POLICIES)}", path=where)
    return AttemptSettings(per_item, counts)


def _reveal(section: dict[str, Any], where: str, *, graded: bool, deadline: Deadline | None) -> RevealPolicy:
    # A course that hands out its own numbers or sets a deadline is grading, not offering practice:
    # its key waits for the deadline unless it says otherwise.
    expected = section.get("expected", "after_deadline" if graded else "always")
    if expected not in REVEAL_EXPECTED:
        raise CourseConfigError(f"{where}: reveal.expected: expected one of {', '.join(REVEAL_EXPECTED)}, "
                                'e.g. expected = "after_deadline"')
    attempts = section.get("after_attempts")
    if attempts is not None:
        if isinstance(attempts, bool) or not isinstance(attempts, int) or attempts < 1:
            raise CourseConfigError(f"{where}: reveal.after_attempts: expected a whole number of attempts, at least 1, "
                                    "e.g. after_attempts = 3")
        if expected != "after_deadline":
            raise CourseConfigError(f"{where}: reveal.after_attempts: only counts with expected = \"after_deadline\" "
                                    f"(this config says {expected!r}); remove it or change expected")
    return RevealPolicy(expected, deadline.due if deadline is not None else None, attempts)


def _lms(section: dict[str, Any], where: str) -> LmsSettings:
    try:
        return parse_section(section)  # each key as the export that reads it declares it (cvgrader.io.lms)
    except ValueError as error:
        raise CourseConfigError(f"{where}: {error}", path=where) from None


def _deadline(section: dict[str, Any], where: str) -> Deadline | None:
    if not section:
        return None
    due = section.get("due")
    if isinstance(due, str):
        try:
            due = datetime.fromisoformat(due.strip())
        except ValueError:
            due = None
    if isinstance(due, date) and not isinstance(due, datetime):
        due = None  # a day alone leaves the hour and the time zone to guess
    if not isinstance(due, datetime) or due.tzinfo is None:
        raise CourseConfigError(f"{where}: deadline.due: give a date and time with its time zone, "
                                "e.g. due = 2026-03-01T23:59:00+01:00", path=where)
    penalty = section.get("penalty_per_day", 0.0)
    if isinstance(penalty, bool) or not isinstance(penalty, (int, float)) or not 0 <= penalty <= 1:
        raise CourseConfigError(f"{where}: deadline.penalty_per_day: expected a fraction from 0 to 1, e.g. 0.1", path=where)
    return Deadline(due, float(penalty))


def _read(path: Path, where: str) -> dict[str, Any]:
    if path.suffix == ".toml":
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
            raise CourseConfigError(f"{where}: {error}", path=where) from None
    else:
        try:
            data = load_file(path).data or {}
        except YamlError as error:
            raise CourseConfigError(f"{where}:{error.line}: {error.message}" if error.line else f"{where}: {error.message}", path=where, line=error.line) from None
    if not isinstance(data, dict):
        raise CourseConfigError(f"{where}: expected sections such as [variants]", path=where)
    return data


def _section(data: dict[str, Any], name: str, keys: set[str] | None, where: str) -> dict[str, Any]:
    """The table `name` of the config; with `keys`, refusing any other key (None: its reader checks them)."""
    section = data.get(name, {})
    if not isinstance(section, dict):
        raise CourseConfigError(f"{where}: {name}: expected a section", path=where)
    if keys is None:
        return section
    unknown = sorted(set(section) - keys)
    if unknown:
        raise CourseConfigError(f"{where}: {name}.{unknown[0]}: unknown key; expected one of: {', '.join(sorted(keys))}", path=where)
    return section


def _gradescope(data: dict[str, Any], where: str) -> GradescopeSettings:
    section = _section(data, "gradescope", {"visibility", "student"}, where)
    settings = GradescopeSettings(**section)
    if settings.visibility not in VISIBILITIES:
        raise CourseConfigError(f"{where}: gradescope.visibility: expected one of {', '.join(VISIBILITIES)}", path=where)
    if settings.student not in GRADESCOPE_ID_FIELDS:
        raise CourseConfigError(f"{where}: gradescope.student: expected one of {', '.join(GRADESCOPE_ID_FIELDS)}", path=where)
    return settings


def _github(data: dict[str, Any], where: str) -> GitHubSettings:
    section = _section(data, "github", {"repository_prefix"}, where)
    prefix = section.get("repository_prefix")
    if prefix is not None and (not isinstance(prefix, str) or not prefix.strip()):
        raise CourseConfigError(f"{where}: github.repository_prefix: expected the start of the repository names, "
                                'e.g. "assignment-1"', path=where)
    return GitHubSettings(prefix.strip() if prefix else None)


def _roster(section: dict[str, Any], path: Path, where: str) -> tuple[tuple[str, ...], Path | None]:
    """The roster's ids, and the roster file when it is a CSV roster (which also gives the LMS exports their ids)."""
    if "roster_file" in section:
        file = path.parent / str(section["roster_file"])
        if file.suffix.casefold() == ".csv":
            try:
                return tuple(entry.student for entry in read_roster(file)), file
            except RosterError as error:
                raise CourseConfigError(f"{where}: class.roster_file: {error}", path=where) from None
        try:
            lines = file.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise CourseConfigError(f"{where}: class.roster_file: cannot read {file}: {error}", path=where) from None
        return tuple(normal_id(line) for line in lines if line.strip() and not line.startswith("#")), None
    roster = section.get("roster", [])
    if not isinstance(roster, list):
        raise CourseConfigError(f"{where}: class.roster: expected a list of student ids", path=where)
    return tuple(normal_id(str(student)) for student in roster), None
