"""The server's Jinja2 pages: its own templates (templates/server/) beside the report's, whose macros they reuse."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

from jinja2 import ChoiceLoader, Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES
from cvgrader.core.formatting import points
from cvgrader.engine.prompts import render_label, render_prompt
from cvgrader.outputs.report.html import chosen, entry_grid, markdown, math, mathtext, status_icon, status_label
from cvgrader.core.results import GradedSubmission, ItemResult, PartResult, Status


@lru_cache(maxsize=4)
def environment(templates: Path | None) -> Environment:
    """Autoescaped, strict pages; a course's `templates` folder first, then the bundled one (report.html.j2
    and server/*.html.j2)."""
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]), autoescape=True,
                      undefined=StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters.update(markdown=markdown, math=math, mathtext=mathtext, points=points, fill=render_label,
                       prompt=lambda exercise: render_prompt(exercise))
    env.globals.update(status_label=status_label, status_icon=status_icon, chosen=chosen, entry_grid=entry_grid,
                       remembered=lambda item, macro: Markup(macro(item)), Status=Status)
    return env


def page(name: str, *, templates: Path | None = None, **values: Any) -> str:
    """A whole page from templates/server/NAME."""
    return environment(templates).get_template(f"server/{name}").render(**values)


def display(part: PartResult) -> str:
    """How the report shows a part's answer type: math, entries, choices or text."""
    answer_type = ANSWER_TYPES.get(part.settings.type)
    return answer_type.display if answer_type is not None else "math"


def feedback(item: ItemResult, *, student: str | None, templates: Path | None = None) -> str:
    """One checked item's feedback, with the report's own macros (badges, answers as read, carets, feedback)."""
    # The report's template is imported with a context that makes its page body render nothing.
    submission = GradedSubmission(student, "", (item,))
    return environment(templates).get_template("server/feedback.html.j2").render(
        item=item, submission=submission, items=(), counts={}, display=display, answer_types=ANSWER_TYPES)
