"""The results as a terminal table: id, status, score and one line of feedback per exercise."""

from __future__ import annotations

from rich.console import Console
from rich.table import Table
from rich.text import Text

from .formatting import points
from .results import GradedSubmission, Status

STYLES = {Status.CORRECT: "green", Status.PARTIAL: "yellow", Status.INCORRECT: "red", Status.MISSING: "magenta",
          Status.INVALID: "red", Status.MANUAL: "cyan", Status.UNDECIDED: "blue"}


def print_results(graded: GradedSubmission, console: Console) -> None:
    who = f" for {graded.student}" if graded.student else ""
    table = Table(title=f"{graded.assignment}{who}", title_justify="left", expand=True, show_lines=False)
    table.add_column("id", no_wrap=True)
    table.add_column("status", no_wrap=True)
    table.add_column("score", justify="right", no_wrap=True)
    # One line per exercise, cut to the terminal's width: the whole feedback is in the report.
    table.add_column("feedback", no_wrap=True, overflow="ellipsis", ratio=1)
    for item in graded.items:
        feedback = " ".join(item.feedback.split())
        table.add_row(item.exercise.id, Text(item.status.value, style=STYLES[item.status]),
                      f"{points(item.score)}/{points(item.max_score)}", Text(feedback))
    console.print(table)
    console.print(f"Total: {points(graded.score)} / {points(graded.max_score)}", style="bold", highlight=False)
    for warning in graded.warnings:
        console.print(Text(f"warning: {warning}", style="yellow"))
