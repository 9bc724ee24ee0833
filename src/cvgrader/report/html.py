"""The HTML feedback report of one graded submission: a self-contained page from a Jinja2 template."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from jinja2 import ChoiceLoader, Environment, FileSystemBytecodeCache, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from .. import bankcache, paths
from ..formatting import points
from ..prompts import render_label, render_prompt
from ..results import GradedSubmission, PartResult, Shown, Status
from .mathml import latex_to_mathml, markdown_to_html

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
}


@dataclass(frozen=True, slots=True)
class Cell:
    """One entry of a vector or matrix answer; correct is None where the grader gave no mark."""

    text: str
    correct: bool | None


def render_html(submission: GradedSubmission, *, templates: Path | None = None) -> str:
    """The report page; a course's `templates` folder may override the bundled report.html.j2."""
    return _environment(templates).get_template(TEMPLATE).render(
        submission=submission,
        items=submission.items,
        counts={status: sum(item.status is status for item in submission.items) for status in Status},
        Status=Status,
    )


def _environment(templates: Path | None) -> Environment:
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(
        loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]),
        bytecode_cache=_bytecode_cache(),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters.update(markdown=markdown, math=math, points=points, prompt=render_prompt, fill=render_label)
    env.globals.update(status_label=status_label, status_icon=status_icon, chosen=chosen, entry_grid=entry_grid)
    return env


def _bytecode_cache() -> FileSystemBytecodeCache | None:
    # Compiling the template costs about as much as rendering it; Jinja2 keys its cache by the
    # template's source, so an edited course template is recompiled.
    directory = bankcache.cache_dir()
    if directory is None:
        return None
    try:
        (directory / "templates").mkdir(parents=True, exist_ok=True, mode=0o700)
    except OSError:
        return None
    return FileSystemBytecodeCache(str(directory / "templates"))


# Only the output of our own converters is marked safe; everything else is autoescaped.
def markdown(text: str) -> Markup:
    return Markup(markdown_to_html(text))


def math(shown: Shown, display: bool = False) -> Markup:
    return Markup(latex_to_mathml(shown.latex, display=display))


def status_label(status: Status) -> str:
    return STATUS_LABELS[status][0]


def status_icon(status: Status) -> str:
    return STATUS_LABELS[status][1]


def chosen(part: PartResult, shown: Shown) -> list[tuple[str, str | None]]:
    """(option id, option text) for each option a choice answer names; text None for an unknown id."""
    ids = list(shown.choices)
    return [(option_id, option.text if (option := part.spec.option(option_id)) else None) for option_id in ids]


def entry_grid(part: PartResult) -> list[list[Cell]]:
    """The answer's entries laid out as rows, each marked by its EntryVerdict; [] when none were given."""
    marks = {entry.index: entry.correct for entry in part.verdict.entries}
    if not marks:
        return []
    values = part.answer.entries if part.answer is not None else None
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

