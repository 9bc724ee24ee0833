"""Prompts with a student's own numbers: `{{f}}` in a spec's prompt becomes the value of parameter f."""

from __future__ import annotations

import re
from typing import Any

import sympy

from cvgrader.core.formatting import latex, plain
from cvgrader.core.model import Exercise
from cvgrader.core.values import Product

PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")


def placeholders(prompt: str) -> list[str]:
    """The parameter names a prompt's {{name}} placeholders refer to, in order."""
    return PLACEHOLDER.findall(prompt)


def param_latex(value: Any) -> str:
    """A parameter as the prompt's LaTeX shows it: 10, (3, 2, 1), a bmatrix, R(45°) T(1, 2)."""
    if isinstance(value, sympy.MatrixBase):
        rows = r" \\ ".join(" & ".join(sympy.latex(entry) for entry in value.row(i)) for i in range(value.rows))
        return r"\begin{bmatrix} " + rows + r" \end{bmatrix}"
    if isinstance(value, Product):
        return value.latex()
    if isinstance(value, str):
        return value
    return latex(value)


def render_text(text: str, exercise: Exercise, *, as_latex: bool = True) -> str:
    """A prompt (LaTeX) or a label (plain text) with every placeholder replaced by the exercise's
    (possibly drawn) parameter."""
    show = param_latex if as_latex else param_text
    return PLACEHOLDER.sub(lambda match: show(exercise.params[match.group(1)]), text)


def param_text(value: Any) -> str:
    """A parameter as plain text: (3, 2, 1), 45, R(45) T(1, 2)."""
    if isinstance(value, tuple):
        return "(" + ", ".join(sympy.sstr(entry) for entry in value) + ")"
    return plain(value)


def render_label(text: str, exercise: Exercise) -> str:
    """A part's label with the exercise's (possibly drawn) parameters in place, as text."""
    return render_text(text, exercise, as_latex=False)


def render_prompt(exercise: Exercise) -> str:
    """The exercise's prompt with its (possibly drawn) parameters in place, as LaTeX in Markdown."""
    return render_text(exercise.prompt, exercise)
