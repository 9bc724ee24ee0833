"""Output writers: a graded submission as an HTML report, JSON or a terminal table; importing registers them.

A new output format is a new writer, registered under its name, not a new keyword of `submit`.
"""

from cvgrader.outputs.writers import github, gradescope, html, json, junit, terminal  # noqa: F401
from cvgrader.outputs.writers.base import STDOUT, WRITERS, OutputError, OutputOptions, Writer, atomic_text, write_text, writer

__all__ = ["STDOUT", "WRITERS", "OutputError", "OutputOptions", "Writer", "atomic_text", "write_text", "writer"]
