"""The self-contained HTML feedback report, as an output writer."""

from __future__ import annotations

from typing import TextIO

from cvgrader.outputs.report.html import render_html
from cvgrader.core.results import GradedSubmission
from cvgrader.outputs.writers.base import OutputOptions, writer


REPORT_MARK = '<meta name="generator" content="cvgrader">'  # in the head of every report (report.html.j2)


@writer("html", recognises=lambda head: REPORT_MARK in head, noun="report")
def write_html(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The feedback report: one self-contained page, its math as MathML."""
    out.write(render_html(graded, templates=options.templates, answer_types=options.answer_types,
                          renderer=options.renderer))
