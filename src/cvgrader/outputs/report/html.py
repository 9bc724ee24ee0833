"""The HTML feedback report of one graded submission: a self-contained page from a Jinja2 template."""

from __future__ import annotations

import marshal
import pickle
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import CodeType
from typing import Any

from jinja2 import ChoiceLoader, Environment, FileSystemBytecodeCache, FileSystemLoader, StrictUndefined
from jinja2.bccache import Bucket, bc_magic
from markupsafe import Markup

from cvgrader.core.memo import IdentityMemo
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


class ReportRenderer:
    """The report's Jinja2 environment with its memos: made once per run and passed down, so a
    class's reports share one environment, and each graded item, prompt and entry grid that many
    students share is rendered once. The memos are bounded and die with the renderer."""

    PROMPTS_AT_MOST = 4096
    SECTIONS_AT_MOST = 8192  # a section and a summary row for each of 4096 items

    def __init__(self, templates: Path | None = None, answer_types: Registry[AnswerType] = ANSWER_TYPES):
        self.templates = templates
        self.answer_types = answer_types
        self._prompts: IdentityMemo[Any, str] = IdentityMemo(self.PROMPTS_AT_MOST)
        self._grids: IdentityMemo[Any, list[list[Cell]]] = IdentityMemo(self.PROMPTS_AT_MOST)
        self._sections: IdentityMemo[Any, Markup] = IdentityMemo(self.SECTIONS_AT_MOST)
        self.environment = environment(templates)
        self.environment.filters["prompt"] = lambda exercise: self._prompts.get_or_make(exercise, render_prompt)
        self.environment.globals.update(entry_grid=lambda part: self._grids.get_or_make(part, entry_grid),
                                        remembered=self._remembered)

    def render(self, submission: GradedSubmission) -> str:
        """The report page of one graded submission."""
        answer_types = self.answer_types

        def display(part: PartResult) -> str:
            answer_type = answer_types.get(part.settings.type)
            return answer_type.display if answer_type is not None else "math"

        return self.environment.get_template(TEMPLATE).render(
            answer_types=answer_types,
            submission=submission,
            items=submission.items,
            counts={status: sum(item.status is status for item in submission.items) for status in Status},
            Status=Status,
            display=display,
        )

    def _remembered(self, item: Any, macro: Callable[[Any], Markup]) -> Markup:
        """The macro's markup for `item`, made once per item and macro (by name): in a class's batch,
        students who wrote the same answer share one graded item, and one section and summary row."""
        return self._sections.get_or_make(item, lambda shared: Markup(macro(shared)), macro.name)


def render_html(submission: GradedSubmission, *, templates: Path | None = None,
                answer_types: Registry[AnswerType] = ANSWER_TYPES, renderer: ReportRenderer | None = None) -> str:
    """The report page; a course's `templates` folder may override the bundled report.html.j2.
    A run that renders many reports passes one `renderer` for them all."""
    if renderer is None or renderer.templates != templates or renderer.answer_types is not answer_types:
        renderer = ReportRenderer(templates, answer_types)
    return renderer.render(submission)


def environment(templates: Path | None) -> Environment:
    """A new report environment over the course's `templates` (first) and the bundled ones."""
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(
        loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]),
        bytecode_cache=_bytecode_cache(),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters.update(markdown=markdown, math=math, mathtext=mathtext, points=points, prompt=render_prompt,
                       fill=render_label)
    env.globals.update(status_label=status_label, status_icon=status_icon, chosen=chosen, entry_grid=entry_grid,
                       remembered=_unremembered)
    return env


def _unremembered(item: Any, macro: Callable[[Any], Markup]) -> Markup:
    return Markup(macro(item))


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
