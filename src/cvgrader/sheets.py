"""A student's personal assignment sheet (Markdown or HTML) and the answers.yaml template to fill in."""

from __future__ import annotations

import json
from collections.abc import Sequence
from html import escape

from .model import AnswerSpec, Exercise
from .prompts import render_label, render_prompt

_TEMPLATE_HINTS = {
    "number": "a number, e.g. 0.177 or 34/29",
    "vector": "a vector, e.g. [3, 4]",
    "matrix": "a list of rows, e.g. [[1, 0], [0, 1]]",
    "homogeneous": "homogeneous coordinates, e.g. [2, 4, 2]",
    "direction": "a direction, e.g. [-3, 1]",
    "expression": "an expression, e.g. L*pi/4",
    "transform_product": "a product such as T(1, 2) R(45)",
    "choice": "an option id",
    "dimensions": "rows x columns, e.g. 3x4",
    "text": "your explanation",
}


def sheet_markdown(exercises: Sequence[Exercise], *, student: str, assignment: str) -> str:
    lines = [f"# {assignment}", "", f"Student: {student}", ""]
    for exercise in exercises:
        lines += [f"## {exercise.id}. {exercise.title}", "", render_prompt(exercise).strip(), ""]
        for name, spec in exercise.answer_specs().items():
            if name is not None:
                lines.append(f"- **{name}**: {render_label(spec.label or name, exercise)}")
            lines += [f"  - `{option.id}`: {option.text}" if name is not None else f"- `{option.id}`: {option.text}"
                      for option in spec.options]
        lines.append("")
    return "\n".join(lines)


def sheet_html(exercises: Sequence[Exercise], *, student: str, assignment: str) -> str:
    from .report.mathml import markdown_to_html  # the report's converter: MathML, raw HTML escaped

    body = markdown_to_html(sheet_markdown(exercises, student=student, assignment=assignment))
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{escape(assignment)}: '
            f'{escape(student)}</title><style>body{{font-family:system-ui,sans-serif;max-width:48rem;margin:2rem auto;'
            'padding:0 1rem;line-height:1.5}math{font-family:"Latin Modern Math","STIX Two Math",'
            '"DejaVu Math TeX Gyre",math}code{background:#f3f4f6;padding:0 .2em}</style></head>'
            f"<body>\n{body}</body></html>\n")


def answers_template(exercises: Sequence[Exercise], *, student: str) -> str:
    """Every exercise id and part name, each with a comment saying what to write."""
    lines = [f"student: {json.dumps(student)}", "answers:"]
    for exercise in exercises:
        specs = exercise.answer_specs()
        if None in specs:
            lines.append(f"  {_key(exercise.id)}:   # {_hint(specs[None])}")
        else:
            lines.append(f"  {_key(exercise.id)}:")
            lines += [f"    {_key(name)}:   # {_hint(spec)}" for name, spec in specs.items()]
    return "\n".join(lines) + "\n"


def _key(name: str) -> str:
    # Quote keys YAML would read as something other than text (0, 1e, yes).
    return json.dumps(name) if not name[:1].isalpha() or name.lower() in ("yes", "no", "on", "off", "true", "false", "null") else name


def _hint(spec: AnswerSpec) -> str:
    hint = _TEMPLATE_HINTS[spec.type]
    if spec.type == "choice":
        ids = ", ".join(option.id for option in spec.options)
        hint = ("a list of the option ids that apply: " if spec.select == "all" else "one of: ") + ids
    return hint
