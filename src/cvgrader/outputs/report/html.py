"""The HTML feedback report of one graded submission: a self-contained page from a Jinja2 template."""

from __future__ import annotations

import marshal
import pickle
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import CodeType
from typing import Any, TypeVar

from jinja2 import ChoiceLoader, Environment, FileSystemBytecodeCache, FileSystemLoader, StrictUndefined, pass_context
from jinja2.bccache import Bucket, bc_magic
from jinja2.runtime import Context
from markupsafe import Markup

from cvgrader.io import cachedir
from cvgrader.core import echo
from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.core.registry import Registry
from cvgrader.core.formatting import points
from cvgrader.engine.prompts import render_label, render_prompt
from cvgrader.core.results import GradedSubmission, PartResult, Shown, Status
from cvgrader.outputs.report.mathml import latex_to_mathml, markdown_to_html, text_with_math

TEMPLATE = "report.html.j2"

# Text and symbol beside each colour, so a status never rests on colour alone.
STATUS_LABELS = {
    Status.CORRECT: ("Correct", "✓"),
    Status.PARTIAL: ("Partly correct", "◐"),
    Status.INCORRECT: ("Incorrect", "✗"),
    Status.MISSING: ("Missing", "–"),
    Status.INVALID: ("Unreadable", "!"),
    Status.MANUAL: ("To be graded by hand", "✎"),
    Status.UNDECIDED: ("To be checked by a person", "?"),
    Status.ERROR: ("Not graded (grader fault)", "⚠"),
}


@dataclass(frozen=True, slots=True)
class Cell:
    """One entry of a vector or matrix answer; correct is None where the grader gave no mark."""

    text: str
    correct: bool | None


def render_html(submission: GradedSubmission, *, templates: Path | None = None,
                answer_types: Registry[AnswerType] = ANSWER_TYPES) -> str:
    """The report page; a course's `templates` folder may override the bundled report.html.j2."""

    def display(part: PartResult) -> str:
        answer_type = answer_types.get(part.settings.type)
        return answer_type.display if answer_type is not None else "math"

    return _environment(templates).get_template(TEMPLATE).render(
        answer_types=answer_types,
        submission=submission,
        items=submission.items,
        counts={status: sum(item.status is status for item in submission.items) for status in Status},
        Status=Status,
        display=display,
    )


def _environment(templates: Path | None) -> Environment:
    return _environment_for(templates, cachedir.cache_dir())


# Building the environment (and loading the compiled template) costs as much as rendering a page:
# a class's reports share one. Jinja2 still reloads a template whose file has changed.
@lru_cache(maxsize=16)
def _environment_for(templates: Path | None, _cache: Path | None) -> Environment:
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(
        loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]),
        bytecode_cache=_bytecode_cache(),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters.update(markdown=markdown, math=math, mathtext=mathtext, points=points, prompt=_prompt,
                       fill=render_label)
    env.globals.update(status_label=status_label, status_icon=status_icon, chosen=chosen, entry_grid=_entry_grid,
                       remembered=_remembered)
    return env


class _CheckedBytecodeCache(FileSystemBytecodeCache):
    """Jinja's file cache, reading only the user's own files signed with their cache key (see
    cachedir), and taking a damaged file for a miss."""

    def load_bytecode(self, bucket: Bucket) -> None:
        data = cachedir.read(Path(self._get_cache_filename(bucket)))
        # Jinja would unpickle the checksum from the file; comparing it to the one expected as bytes
        # unpickles nothing, and a file cut short or for another source is a miss.
        header = bc_magic + pickle.dumps(bucket.checksum, 2)
        if data is None or not data.startswith(header):
            return
        try:
            code = marshal.loads(data[len(header):])
        except Exception:  # damaged: compiled again and rewritten
            return
        if isinstance(code, CodeType):
            bucket.code = code

    def dump_bytecode(self, bucket: Bucket) -> None:
        try:
            cachedir.write(Path(self._get_cache_filename(bucket)), bucket.bytecode_to_string())
        except OSError:  # the cache is an optimisation: a report is still written
            pass


def _bytecode_cache() -> FileSystemBytecodeCache | None:
    # Compiling the template costs about as much as rendering it; Jinja2 keys its cache by the
    # template's source, so an edited course template is recompiled.
    directory = cachedir.subfolder("templates")
    return None if directory is None else _CheckedBytecodeCache(str(directory))


# Only the output of our own converters is marked safe; everything else is autoescaped.
def markdown(text: str) -> Markup:
    """Markdown with $…$ math as safe HTML (raw HTML in the text is escaped)."""
    return Markup(markdown_to_html(text))


def mathtext(text: str) -> Markup:
    """Feedback as text with its $…$ math as MathML, like the prompts; everything else escaped, no Markdown
    (feedback quotes answers such as 3*4, which Markdown would read as emphasis)."""
    return Markup(text_with_math(text))


def math(shown: Shown, display: bool = False) -> Markup:
    """A shown value as MathML."""
    return Markup(latex_to_mathml(shown.latex, display=display))


T = TypeVar("T")


def _by_identity(function: Callable[[T], Any], size: int = 4096) -> Callable[[T], Any]:
    """`function` remembered per argument object: exercises and parts are frozen, and in a class's
    batch the same ones (a spec, a common answer's graded part) come back for report after report.
    An entry holds its argument, so an id is not reused while the entry lives."""
    made: dict[int, tuple[T, Any]] = {}

    def remembered(argument: T) -> Any:
        found = made.get(id(argument))
        if found is not None and found[0] is argument:
            return found[1]
        if len(made) >= size:
            made.pop(next(iter(made)))
        result = function(argument)
        made[id(argument)] = (argument, result)
        return result

    return remembered


def status_label(status: Status) -> str:
    """The words a report shows for a status."""
    return STATUS_LABELS[status][0]


def status_icon(status: Status) -> str:
    """The symbol a report shows beside a status, so it never rests on colour alone."""
    return STATUS_LABELS[status][1]


def chosen(part: PartResult, shown: Shown) -> list[tuple[str, str | None]]:
    """(option id, option text) for each option a choice answer names; text None for an unknown id."""
    ids = list(shown.choices)
    return [(option_id, option.text if (option := part.settings.option(option_id)) else None) for option_id in ids]


def entry_grid(part: PartResult) -> list[list[Cell]]:
    """The answer's entries laid out as rows, each marked by its EntryVerdict; [] when none were given."""
    marks = {entry.index: entry.correct for entry in part.verdict.entries}
    if not marks:
        return []
    values = part.answer.entries if part.answer is not None else None
    typed = echo.entry_texts(part.raw)
    if typed is not None and values is not None and [len(row) for row in typed] == [len(row) for row in values]:
        values = typed  # each entry as the student typed it: 0.154, not 77/500
    matrix = any(len(index) == 2 for index in marks)
    if values is not None and not matrix:
        values = values[0]  # a vector's entries are one row
    rows = 1 + max(index[0] for index in marks) if matrix else 1
    cols = 1 + max(index[-1] for index in marks)

    def value(index: tuple[int, ...]) -> str:
        try:  # the shown text may not have the shape the marks have; then the mark stands alone
            found = values
            for i in index:
                found = found[i]  # type: ignore[index]
            return found if isinstance(found, str) else ""
        except (IndexError, TypeError):
            return ""

    return [[Cell(value(index), marks.get(index))
             for col in range(cols) for index in [(row, col) if matrix else (col,)]] for row in range(rows)]


_SECTIONS: dict[tuple[int, str, int, int], tuple[Any, Environment, Markup]] = {}
_SECTIONS_MAX = 8192  # a section and a summary row for each of 4096 items


@pass_context
def _remembered(context: Context, item: Any, macro: Callable[[Any], Markup]) -> Markup:
    """The macro's markup for `item`, made once per item, macro (by name), environment and answer-type
    registry: in a class's batch, students who wrote the same answer share one graded item, and one
    section and summary row."""
    key = (id(item), macro.name, id(context.environment), id(context.get("answer_types")))
    found = _SECTIONS.get(key)
    if found is not None and found[0] is item and found[1] is context.environment:
        return found[2]
    if len(_SECTIONS) >= _SECTIONS_MAX:
        _SECTIONS.pop(next(iter(_SECTIONS)))
    made = Markup(macro(item))
    _SECTIONS[key] = (item, context.environment, made)
    return made


_prompt = _by_identity(render_prompt)
_entry_grid = _by_identity(entry_grid)
