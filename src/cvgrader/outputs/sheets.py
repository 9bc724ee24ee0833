"""A student's personal assignment sheet (Markdown or HTML) and the answers.yaml template to fill in."""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from html import escape
from pathlib import Path

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.core.formatting import points
from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.engine.prompts import render_label, render_prompt
from cvgrader.core.registry import Registry
from cvgrader.outputs.report.mathml import markdown_to_html

# How a later `cvgrade sheet` knows a file is a sheet it may overwrite (see outputs.safety.made_by_cvgrader).
MARKDOWN_MARK = "<!-- generator: cvgrader -->"
HTML_MARK = '<meta name="generator" content="cvgrader">'
MAX_NAME_CHARACTERS = 100  # of the student id in a default file name; file systems allow 255 bytes


def sheet_file_name(student: str, fmt: str) -> str:
    """The default file name of a student's sheet, sheet-<id>.<fmt>, that stays in the folder it is written to.

    Every character but letters, digits, -, _ and . becomes _ (so no /, \\, NUL or drive letter
    survives, and behind "sheet-" a dot cannot climb a folder), and a long id is cut.
    """
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in student[:MAX_NAME_CHARACTERS])
    return f"sheet-{safe or '_'}.{fmt}"


def sheet_document(exercises: Sequence[Exercise], *, student: str, assignment: str, fmt: str) -> str:
    """The sheet as a file: HTML, or Markdown with the generator mark on its first line."""
    return sheet_documents(exercises, student=student, assignment=assignment, formats=(fmt,))[fmt]


def sheet_documents(exercises: Sequence[Exercise], *, student: str, assignment: str,
                    formats: Sequence[str] = ("md", "html")) -> dict[str, str]:
    """The sheet in each of `formats` (md, html), from one Markdown text."""
    markdown = sheet_markdown(exercises, student=student, assignment=assignment)
    made = {}
    for fmt in formats:
        made[fmt] = _html_page(markdown, student=student, assignment=assignment) if fmt == "html" else \
            f"{MARKDOWN_MARK}\n{markdown}"
    return made


def sheet_markdown(exercises: Sequence[Exercise], *, student: str, assignment: str) -> str:
    """The student's assignment as Markdown: each exercise's title, points, prompt, parts and options in their order."""
    lines = [f"# {assignment}", "", f"Student: {student}", ""]
    for exercise in exercises:
        worth = points(exercise.points)
        lines += [f"## {exercise.id}. {exercise.title} ({worth} {'point' if worth == '1' else 'points'})", "",
                  render_prompt(exercise).strip(), ""]
        for name, settings in exercise.answer_settings().items():
            if name is not None:
                lines.append(f"- **{name}**: {render_label(settings.label or name, exercise)}")
            lines += [f"  - `{option.id}`: {option.text}" if name is not None else f"- `{option.id}`: {option.text}"
                      for option in settings.options]
        lines.append("")
    return "\n".join(lines)


def sheet_html(exercises: Sequence[Exercise], *, student: str, assignment: str) -> str:
    """The student's assignment as one self-contained HTML page, its math as MathML."""
    return _html_page(sheet_markdown(exercises, student=student, assignment=assignment), student=student,
                      assignment=assignment)


def _sections(markdown: str) -> list[str]:
    """The sheet's Markdown cut before each exercise's heading: blocks that end there, so each renders alone."""
    cuts = [0, *(match.start() + 1 for match in re.finditer(r"\n## ", markdown)), len(markdown)]
    return [markdown[start:end] for start, end in zip(cuts, cuts[1:])]


def _html_page(markdown: str, *, student: str, assignment: str) -> str:
    # Rendered section by section: a class's sheets share most exercises' sections (the fixed
    # ones, and options in the same order), which markdown_to_html then makes once for all of them.
    body = "".join(markdown_to_html(section) for section in _sections(markdown))
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">{HTML_MARK}<title>{escape(assignment)}: '
            f'{escape(student)}</title><style>body{{font-family:system-ui,sans-serif;max-width:48rem;margin:2rem auto;'
            'padding:0 1rem;line-height:1.5}math{font-family:"Latin Modern Math","STIX Two Math",'
            '"DejaVu Math TeX Gyre",math}code{background:#f3f4f6;padding:0 .2em}</style></head>'
            f"<body>\n{body}</body></html>\n")


def answers_template(exercises: Sequence[Exercise], *, student: str,
                     answer_types: Registry[AnswerType] = ANSWER_TYPES) -> str:
    """Every exercise id and part name, each with a comment saying what to write (from its answer type)."""
    lines = [f"student: {json.dumps(student, ensure_ascii=False)}", "answers:"]
    for exercise in exercises:
        parts = exercise.answer_settings()
        if None in parts:
            lines.append(f"  {_key(exercise.id)}:   # {_hint(parts[None], answer_types)}")
        else:
            lines.append(f"  {_key(exercise.id)}:")
            lines += [f"    {_key(name)}:   # {_hint(settings, answer_types)}" for name, settings in parts.items()]
    return "\n".join(lines) + "\n"


def _key(name: str) -> str:
    # Quote keys YAML would read as something other than text (0, 1e, yes).
    return json.dumps(name) if not name[:1].isalpha() or name.lower() in ("yes", "no", "on", "off", "true", "false", "null") else name


def _hint(settings: AnswerSettings, answer_types: Registry[AnswerType]) -> str:
    return answer_types[settings.type].template_hint(settings)


def is_blank_template(path: Path) -> bool:
    """Whether `path` is an answers template as answers_template writes it, not filled in (or is empty): a
    later run may replace it, where a file with answers is a student's work and is kept."""
    try:
        with path.open("rb") as stream:
            text = stream.read(1024 * 1024).decode("utf-8")
    except (OSError, UnicodeDecodeError):
        return False
    lines = [line.split("#", 1)[0].rstrip() for line in text.splitlines()]
    lines = [line for line in lines if line.strip()]
    if not lines:
        return True
    return (lines[0].startswith("student:") and len(lines) > 1 and lines[1] == "answers:"
            and all(line.endswith(":") for line in lines[2:]))
