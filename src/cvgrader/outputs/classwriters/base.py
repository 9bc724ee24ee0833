"""What a class-level writer is, the registry of them, where their output goes, and safe spreadsheet cells."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.grading.class_results import ClassResults
from cvgrader.core.registry import Registry
# The one neutralising function of every spreadsheet cell lives in safetext, so that the fallback
# grades.csv and review.csv, outside this package, use the same; the writers import it from here.
from cvgrader.core.safetext import FORMULA_STARTS, cell_value, starts_like_a_formula, text_cell  # noqa: F401
from cvgrader.outputs.writers.base import STDOUT, OutputError, write_text

Destination = Path | str
Notes = tuple[str, ...]  # what the instructor should know about a written file: students left out, and why


class ClassOutputError(OutputError):
    """Settings a class-level writer cannot use (a Canvas assignment id that is not a number, say)."""


@dataclass(frozen=True, slots=True)
class ClassOutputOptions:
    """What class-level writers may need beyond the class's results; each reads only its own."""

    templates: Path | None = None  # a course's template folder, overriding the bundled class-report template
    answer_types: Registry[AnswerType] = ANSWER_TYPES
    extra: Mapping[str, Any] = field(default_factory=dict)  # a course's own class writers' settings


ClassWriteFunction = Callable[[ClassResults, TextIO, ClassOutputOptions], Notes]


@dataclass(frozen=True, slots=True)
class ClassWriter:
    """A class-level output: a name, the file it writes into an output folder, and the function writing it."""

    name: str
    filename: str
    write: ClassWriteFunction
    description: str = ""

    def write_to(self, results: ClassResults, destination: Destination,
                 options: ClassOutputOptions | None = None) -> Notes:
        """Write the class's output into a folder (as `filename`), to a file (atomically, never through a
        symlink), or, for "-", to standard output. Returns the notes for the instructor.

        Raises ClassOutputError for settings the writer cannot use, OutputError for a refused
        destination, OSError when the file cannot be written.
        """
        options = options or ClassOutputOptions()
        path = Path(destination)
        if str(destination) != STDOUT and path.is_dir() and not path.is_symlink():
            destination = path / self.filename
        return write_text(destination, lambda stream: self.write(results, stream, options))


CLASS_WRITERS: Registry[ClassWriter] = Registry("class output")


def class_writer(name: str, filename: str, *, description: str = "",
                 registry: Registry[ClassWriter] = CLASS_WRITERS) -> Callable[[ClassWriteFunction], ClassWriteFunction]:
    """Register the decorated function as the class writer `name`, writing `filename` in an output folder."""

    def register(write: ClassWriteFunction) -> ClassWriteFunction:
        summary = description or (write.__doc__ or "").strip().splitlines()[0]
        registry.add(name, ClassWriter(name, filename, write, summary))
        return write

    return register


def identifier_cell(value: str) -> str | None:
    """An id an LMS matches on, verbatim; None when it starts like a formula, since neutralising it would
    stop the LMS from matching it: the writer leaves that student out and says so."""
    return None if starts_like_a_formula(value) else value


def number_cell(value: float, decimals: int = 4) -> str:
    """A score as a spreadsheet and an LMS read it: a dot for decimals, at most `decimals` of them, no exponent."""
    text = f"{value:.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def setting(results: ClassResults, name: str, kind: type, default: Any = None) -> Any:
    """The class setting `name` (ClassResults.settings) as `kind`; `default` when unset.

    Raises ClassOutputError when it is set to something of another kind.
    """
    value = results.settings.get(name, default)
    if value is None or isinstance(value, kind) and not (kind is int and isinstance(value, bool)):
        return value
    if kind is str and isinstance(value, int) and not isinstance(value, bool):
        return str(value)  # an LMS id written as a number in TOML or YAML
    raise ClassOutputError(f"the setting {name} must be {'text' if kind is str else kind.__name__}, "
                           f"not {value!r}")
