"""The LMS exports' settings, each declared once by the export that reads it; the course config's [lms], the
command-line options and the docs' table are all made from these declarations.

An export declares its settings where it is written (`declare(Setting(...))` in
cvgrader/outputs/classwriters/canvas.py, say), so adding an LMS export touches that one module. The
declarations are made when cvgrader.outputs.classwriters is imported, as its writers are
registered; cvgrader.api, cvgrader.batch and the command line import it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from cvgrader.core.registry import Registry

SECTION = "lms"  # the course config's table of these settings


@dataclass(frozen=True, slots=True)
class Setting:
    """One setting an LMS export reads: its key in [lms] and in the exports' settings, its option, its type."""

    name: str  # the key in the course config's [lms], and in the settings the exports read
    help: str  # one sentence for --help and the docs
    example: str  # a value, for messages and the docs
    export: str  # the export that reads it (canvas, moodle, ...), or "all"
    choices: tuple[str, ...] = ()  # the values allowed, where there is a fixed list
    many: bool = False  # a list of student ids (the option is repeated)
    metavar: str | None = None

    @property
    def option(self) -> str:
        return "--" + self.name.replace("_", "-")

    @property
    def config_key(self) -> str:
        return f"{SECTION}.{self.name}"

    @property
    def type_name(self) -> str:
        if self.many:
            return "list of student ids"
        return "one of " + ", ".join(self.choices) if self.choices else "text"

    def parse(self, raw: Any) -> str | tuple[str, ...]:
        """The value of `raw` as a course config writes it. Raises ValueError saying what is expected."""
        if self.many:
            if not isinstance(raw, list) or not all(isinstance(student, str) and student.strip() for student in raw):
                raise ValueError(f"expected a list of student ids, e.g. {self.name} = [\"{self.example}\"]")
            return tuple(student.strip() for student in raw)
        if isinstance(raw, bool) or not isinstance(raw, (str, int)) or not str(raw).strip():
            raise ValueError(f"expected text, e.g. {self.name} = \"{self.example}\"")
        value = str(raw).strip()  # an LMS id written as a number is still an id
        if self.choices and value not in self.choices:
            raise ValueError(f"expected one of {', '.join(self.choices)}")
        return value


class Settings:
    """The declared settings, in the order they were declared; declaring a name twice is an error."""

    def __init__(self) -> None:
        self._by_name: dict[str, Setting] = {}
        self._names = Registry[Setting]("LMS setting")  # refuses a second declaration of a name

    def declare(self, setting: Setting) -> Setting:
        self._by_name[self._names.add(setting.name, setting).name] = setting
        return setting

    def get(self, name: str) -> Setting | None:
        return self._by_name.get(name)

    def __iter__(self) -> Iterator[Setting]:
        return iter(self._by_name.values())

    def __contains__(self, name: object) -> bool:
        return name in self._by_name


LMS_SETTINGS = Settings()


def declare(setting: Setting, *, settings: Settings = LMS_SETTINGS) -> Setting:
    """Declare a setting an LMS export reads; returns it."""
    return settings.declare(setting)


class LmsSettings:
    """How a class's LMS exports name the assignment and whom they excuse: the course config's [lms], or
    command-line options, by setting name. None is a setting not given; the exports' writers check
    each value. Immutable and hashable."""

    __slots__ = ("_values",)

    def __init__(self, **values: str | tuple[str, ...] | None):
        object.__setattr__(self, "_values", tuple((name, value) for name, value in values.items() if value is not None))

    def get(self, name: str) -> str | tuple[str, ...] | None:
        return dict(self._values).get(name)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        return self.get(name)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("LmsSettings is immutable")

    def __eq__(self, other: object) -> bool:
        return isinstance(other, LmsSettings) and dict(self._values) == dict(other._values)

    def __hash__(self) -> int:
        return hash(frozenset(self._values))

    def __repr__(self) -> str:
        return "LmsSettings(" + ", ".join(f"{name}={value!r}" for name, value in self._values) + ")"

    def over(self, base: LmsSettings) -> LmsSettings:
        """These settings where given, `base`'s elsewhere; an empty value ("" or no ids) takes one back
        to unset, so that a command line can drop a value an earlier one gave."""
        mine, theirs = dict(self._values), dict(base._values)
        return LmsSettings(**{name: theirs.get(name) if name not in mine else mine[name] or None
                              for name in {**theirs, **mine}})

    def given(self) -> dict[str, str | list[str]]:
        """The settings given, by name (a list of ids as a list): what a gradebook remembers of a command line."""
        return {name: list(value) if isinstance(value, tuple) else value for name, value in self._values}


def parse_section(section: dict[str, Any], *, settings: Settings = LMS_SETTINGS) -> LmsSettings:
    """The [lms] table of a course config. Raises ValueError with `key: message` for an unknown key or a bad value."""
    unknown = sorted(name for name in section if name not in settings)
    if unknown:
        raise ValueError(f"{SECTION}.{unknown[0]}: unknown key; expected one of: "
                         f"{', '.join(sorted(setting.name for setting in settings))}")
    values: dict[str, Any] = {}
    for setting in settings:
        if section.get(setting.name) is not None:
            try:
                values[setting.name] = setting.parse(section[setting.name])
            except ValueError as error:
                raise ValueError(f"{setting.config_key}: {error}") from None
    return LmsSettings(**values)


def settings_table(*, settings: Settings = LMS_SETTINGS) -> str:
    """The declared settings as a Markdown table, for the docs (tests check the docs hold this table)."""
    rows = ["| Option | Config key | Export | Type | What it sets |", "| --- | --- | --- | --- | --- |"]
    rows += [f"| `{setting.option}` | `{setting.config_key}` | {setting.export} | {setting.type_name} | "
             f"{_cell(setting.help)} |" for setting in settings]
    return "\n".join(rows) + "\n"


def _cell(text: str) -> str:
    """Text in a Markdown table cell: a | would end the cell, a < open an HTML tag."""
    return text.replace("|", "\\|").replace("<", "&lt;")
