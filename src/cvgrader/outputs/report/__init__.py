"""The HTML feedback report: a graded submission as a self-contained page, its math as MathML."""

from cvgrader.outputs.report.html import render_html
from cvgrader.outputs.report.mathml import latex_to_mathml, markdown_to_html

__all__ = ["latex_to_mathml", "markdown_to_html", "render_html"]
