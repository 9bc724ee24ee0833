"""The course configuration (cvgrade.toml or cvgrade.yaml): variants and their secret, the roster, extensions."""

from __future__ import annotations

import os
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .paths import display_path
from .yamlio import YamlError, load_file

CONFIG_NAMES = ("cvgrade.toml", "cvgrade.yaml")
_MODULE_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
MIN_SECRET_LENGTH = 16  # a short secret can be brute-forced from one student's sheet


class CourseConfigError(ValueError):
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
    unknown = sorted(set(data) - {"variants", "class", "extensions", "gradescope", "github"})
    if unknown:
        raise CourseConfigError(f"{where}: unknown section {unknown[0]!r}; expected: variants, class, extensions, "
                                "gradescope, github")
    extensions = data.get("extensions", [])
    if not isinstance(extensions, list) or not all(isinstance(name, str) and _MODULE_NAME.match(name)
                                                   for name in extensions):
        raise CourseConfigError(f"{where}: extensions: expected a list of Python module names, "
                                'e.g. extensions = ["course_kinds"]')
    variants = _section(data, "variants", {"enabled", "secret", "secret_env"}, where)
    roster_section = _section(data, "class", {"roster", "roster_file"}, where)
    enabled = variants.get("enabled", False)
    if not isinstance(enabled, bool):
        raise CourseConfigError(f"{where}: variants.enabled: expected true or false")
    secret = variants.get("secret")
    # Messages name the setting the config used, and never the secret's value.
    setting = "variants.secret"
    if "secret_env" in variants:
        variable = str(variants["secret_env"])
        setting = f"variants.secret_env (the environment variable {variable})"
        secret = os.environ.get(variable)
        if enabled and secret is None:
            raise CourseConfigError(f"{where}: variants.secret_env: the environment variable {variable} is not set")
    if secret is not None:
        secret = str(secret)
    if enabled and secret is None:
        raise CourseConfigError(f"{where}: variants are enabled but there is no secret; set variants.secret "
                                "or variants.secret_env")
    if secret is not None and len(secret) < MIN_SECRET_LENGTH:
        state = "is empty" if not secret else "is too short"
        raise CourseConfigError(f"{where}: {setting} {state}; use at least {MIN_SECRET_LENGTH} characters")
    return Course(enabled, secret, _roster(roster_section, path, where), path,
                  tuple(extensions), _gradescope(data, where), _github(data, where))


def _read(path: Path, where: str) -> dict[str, Any]:
    if path.suffix == ".toml":
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
            raise CourseConfigError(f"{where}: {error}") from None
    else:
        try:
            data = load_file(path).data or {}
        except YamlError as error:
            raise CourseConfigError(f"{where}:{error.line}: {error.message}" if error.line else f"{where}: {error.message}") from None
    if not isinstance(data, dict):
        raise CourseConfigError(f"{where}: expected sections such as [variants]")
    return data


def _section(data: dict[str, Any], name: str, keys: set[str], where: str) -> dict[str, Any]:
    section = data.get(name, {})
    if not isinstance(section, dict):
        raise CourseConfigError(f"{where}: {name}: expected a section")
    unknown = sorted(set(section) - keys)
    if unknown:
        raise CourseConfigError(f"{where}: {name}.{unknown[0]}: unknown key; expected one of: {', '.join(sorted(keys))}")
    return section


def _gradescope(data: dict[str, Any], where: str) -> GradescopeSettings:
    section = _section(data, "gradescope", {"visibility", "student"}, where)
    settings = GradescopeSettings(**section)
    if settings.visibility not in VISIBILITIES:
        raise CourseConfigError(f"{where}: gradescope.visibility: expected one of {', '.join(VISIBILITIES)}")
    if settings.student not in GRADESCOPE_ID_FIELDS:
        raise CourseConfigError(f"{where}: gradescope.student: expected one of {', '.join(GRADESCOPE_ID_FIELDS)}")
    return settings


def _github(data: dict[str, Any], where: str) -> GitHubSettings:
    section = _section(data, "github", {"repository_prefix"}, where)
    prefix = section.get("repository_prefix")
    if prefix is not None and (not isinstance(prefix, str) or not prefix.strip()):
        raise CourseConfigError(f"{where}: github.repository_prefix: expected the start of the repository names, "
                                'e.g. "assignment-1"')
    return GitHubSettings(prefix.strip() if prefix else None)


def _roster(section: dict[str, Any], path: Path, where: str) -> tuple[str, ...]:
    if "roster_file" in section:
        file = path.parent / str(section["roster_file"])
        try:
            lines = file.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise CourseConfigError(f"{where}: class.roster_file: cannot read {file}: {error}") from None
        return tuple(line.strip() for line in lines if line.strip() and not line.startswith("#"))
    roster = section.get("roster", [])
    if not isinstance(roster, list):
        raise CourseConfigError(f"{where}: class.roster: expected a list of student ids")
    return tuple(str(student) for student in roster)
