"""The options several `cvgrade` commands share, each declared once, and the parameter types they use."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import click

from cvgrader.io.lms import LMS_SETTINGS, LmsSettings, Setting
from cvgrader.outputs import classwriters  # noqa: F401 - importing the exports declares their settings

F = TypeVar("F", bound=Callable[..., Any])

DIR = click.Path(exists=True, file_okay=False, path_type=Path)
ASSIGNMENT_HELP = "An assignment folder of specs (default: Assignment 1)."


def exercises_option(help: str = ASSIGNMENT_HELP) -> Callable[[F], F]:
    """--exercises DIR, passed as `directory`: the assignment folder a command works on."""
    return click.option("--exercises", "directory", type=DIR, help=help)


config_option = click.option(
    "--config", type=click.Path(exists=True, dir_okay=False, path_type=Path),
    help="The course config (default: cvgrade.toml or cvgrade.yaml here, if any).")


def force_option(help: str) -> Callable[[F], F]:
    """--force: let the command's outputs overwrite what the help says (see cvgrader.outputs.safety)."""
    return click.option("--force", is_flag=True, help=help)


templates_option = click.option("--templates", type=DIR,
                                help="A folder of report templates that override the bundled ones.")


def gradebook_option(*, required: bool, help: str = "The gradebook.") -> Callable[[F], F]:
    """--db FILE: an existing gradebook."""
    return click.option("--db", required=required, type=click.Path(exists=True, dir_okay=False, path_type=Path),
                        help=help)


class Destination(click.ParamType):
    """A file path, "-" for standard output, or "none" for no output."""

    name = "PATH|-|none"

    def convert(self, value, param, ctx):  # noqa: ANN001, ANN201 - click's signature
        if isinstance(value, Path) or value is None:
            return value
        if value.lower() == "none":
            return None
        return value if value == "-" else Path(value)


class Shard(click.ParamType):
    """i/N: the i-th (1..N) of N shares."""

    name = "i/N"

    def convert(self, value, param, ctx):  # noqa: ANN001, ANN201 - click's signature
        if isinstance(value, tuple):
            return value
        try:
            index, count = (int(part) for part in str(value).split("/"))
        except ValueError:
            self.fail(f"{value!r} is not i/N, e.g. 2/4", param, ctx)
        if not 1 <= index <= count:
            self.fail(f"{value!r}: i must be from 1 to N, e.g. 2/4", param, ctx)
        return index, count


def _lms_option(setting: Setting) -> Callable[[F], F]:
    """The command-line option of one declared LMS setting; an empty value ("") drops a remembered one."""
    if setting.many:
        return click.option(setting.option, setting.name, metavar=setting.metavar, multiple=True, help=setting.help)
    kind = click.Choice([*setting.choices, ""]) if setting.choices else None
    return click.option(setting.option, setting.name, type=kind, metavar=setting.metavar, help=setting.help)


def export_options(command: F) -> F:
    """The options of the commands that write a class's LMS exports: the roster and each export's declared
    settings (cvgrader.io.lms). Each is remembered by the gradebook for the commands after it; an empty
    value ("") drops one."""
    options = [
        click.option("--roster", type=click.Path(exists=True, dir_okay=False, path_type=Path),
                     help="The class roster CSV (student, name, canvas_id, sis_user_id, sis_login_id, section, "
                          "username, idnumber, email, excused): whom the LMS exports list and how they name them."),
        *(_lms_option(setting) for setting in LMS_SETTINGS),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def lms_settings(given: dict[str, Any]) -> LmsSettings:
    """The LMS settings a command line gave (its declared options' values, by name); None is one not given."""
    chosen: dict[str, Any] = {}
    for setting in LMS_SETTINGS:
        value = given.get(setting.name)
        if setting.many:
            named = tuple(student for student in value or () if student.strip())
            chosen[setting.name] = named if value else None
        else:
            chosen[setting.name] = value
    return LmsSettings(**chosen)
