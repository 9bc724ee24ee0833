"""The results as a terminal table: id, status, score and the feedback of each exercise.

Student text (ids, answers quoted in feedback, answer keys in warnings) is printed literally, never
read as Rich markup, and made safe for a terminal or a CI log first (safetext.terminal_text): no
control character, and no line that could start a GitHub workflow command, wherever a line wraps.
"""

from __future__ import annotations

import re
from typing import TextIO

from rich.console import Console
from rich.table import Table
from rich.text import Text

from cvgrader.core.formatting import points
from cvgrader.core.results import GradedSubmission, Status
from cvgrader.core.safetext import terminal_text
from cvgrader.outputs.writers.base import OutputOptions, writer
from cvgrader.outputs.writers.feedback import feedback_lines

STYLES = {Status.CORRECT: "green", Status.PARTIAL: "yellow", Status.INCORRECT: "red", Status.MISSING: "magenta",
          Status.INVALID: "red", Status.MANUAL: "cyan", Status.UNDECIDED: "cyan", Status.ERROR: "bold red"}


# The table's header row, as print_results draws it (Rich's heavy box): how a saved table is known.
_HEADER = re.compile(r"^┏━[━┳]*┓\n┃ id +┃ status +┃ +score ┃ feedback +┃$", re.MULTILINE)


@writer("table", recognises=lambda head: _HEADER.search(head) is not None, noun="results table")
def write_table(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The terminal table and the total, wrapped to the terminal's width (80 columns in a log)."""
    print_results(graded, Console(file=out, highlight=False))


def total_line(graded: GradedSubmission) -> str:
    """The total as a student should read it: free text nobody has graded yet is not points lost."""
    line = f"Total: {points(graded.final_score)} / {points(graded.max_score)}"
    if graded.pending_max_score:
        waiting = points(graded.pending_max_score)
        line = (f"Total so far: {points(graded.final_score)} / {points(graded.graded_max_score)} auto-graded; "
                f"{waiting} more {'point' if waiting == '1' else 'points'} to be graded by a person")
    return line + penalty_note(graded)


def penalty_note(graded: GradedSubmission) -> str:
    """Beside a total after a late penalty: what it was before, and the penalty."""
    if not graded.penalty:
        return ""
    days = graded.late_days
    return (f" (after the late penalty of {round(100 * graded.penalty)}% for {days} day{'s' if days != 1 else ''} "
            f"late; {points(graded.score)} before it)")


def print_results(graded: GradedSubmission, console: Console) -> None:
    """The table of items and the total on `console`; student text printed literally."""
    who = f" for {graded.student}" if graded.student else ""
    table = Table(title=Text(terminal_text(f"{graded.display_title}{who}")), title_justify="left", expand=True, show_lines=False)
    table.add_column("id", no_wrap=True)
    table.add_column("status", no_wrap=True)
    table.add_column("score", justify="right", no_wrap=True)
    # Feedback wraps rather than being cut: in an 80-column CI log the sentence is the point.
    table.add_column("feedback", overflow="fold", ratio=1)
    for item in graded.items:
        # Every part that is not right, each with its own feedback and what was typed: a student
        # fixes all of them in one go, not the first one per run.
        feedback = " ".join(item.feedback.split()) if item.status in (Status.CORRECT, Status.MISSING) else \
            "\n".join(feedback_lines(item, with_expected=False))
        table.add_row(Text(terminal_text(item.exercise.id)), Text(item.status.value, style=STYLES[item.status]),
                      f"{points(item.score)}/{points(item.max_score)}", Text(terminal_text(feedback, keep_newlines=True)))
    console.print(table)
    console.print(Text(total_line(graded), style="bold"))
    for warning in graded.warnings:
        console.print(Text(terminal_text(f"warning: {warning}"), style="yellow"))
