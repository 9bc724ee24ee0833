"""The `cvgrade` command: argument handling and printing only; the work is done in cvgrader.api."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from . import api, formatting

_DIR = click.Path(exists=True, file_okay=False, path_type=Path)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="cvgrader")
def main() -> None:
    """Grade computer-vision exercises exactly, and say what went wrong."""


@main.command()
@click.argument("directory", required=False, type=_DIR)
def validate(directory: Path | None) -> None:
    """Check every exercise spec in DIRECTORY (default: the bundled bank); exit 1 if any is invalid."""
    result = api.validate(exercises=directory)
    for problem in result.problems:
        click.echo(str(problem), err=True)
    files = len(result.exercises) + len({problem.file for problem in result.problems})
    if result.ok:
        click.echo(f"{len(result.exercises)} exercise specs are valid.")
    else:
        bad = len({problem.file for problem in result.problems})
        click.echo(f"{bad} of {files} spec files have problems ({len(result.problems)} in all).", err=True)
        sys.exit(1)


@main.command()
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--json", "as_json", is_flag=True, help="Print the key as JSON.")
def key(directory: Path | None, as_json: bool) -> None:
    """Print each exercise's exact expected answer, with LaTeX and decimal forms."""
    try:
        entries = api.key(exercises=directory)
    except api.SpecError as error:
        for problem in error.problems:
            click.echo(str(problem), err=True)
        sys.exit(1)
    if as_json:
        click.echo(json.dumps([entry.as_dict() for entry in entries], indent=2, ensure_ascii=False))
        return
    for entry in entries:
        click.echo(f"{entry.exercise.id:>4}  {entry.exercise.title}")
        for name, forms in formatting.describe_solution(entry.exercise, entry.expected).items():
            label = f"{name}: " if name is not None else ""
            line = f"      {label}{forms['text']}"
            if forms["decimal"] is not None and forms["decimal"] != forms["text"]:
                line += f"  ≈ {forms['decimal']}"
            if forms.get("options"):
                line += "  (" + "; ".join(forms["options"].values()) + ")"
            click.echo(line)
            if forms["latex"] != forms["text"] and "options" not in forms:
                click.echo(f"      {' ' * len(label)}LaTeX: {forms['latex']}")


@main.command()
@click.argument("answers", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--report", type=click.Path(dir_okay=False, path_type=Path), default=Path("report.html"),
              show_default=True, help="Where to write the HTML feedback report.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False, allow_dash=True, path_type=Path),
              help="Also write the results as JSON to this file, or - for standard output.")
@click.option("--templates", type=_DIR, help="A folder of report templates that override the bundled ones.")
def submit(answers: Path, directory: Path | None, report: Path, json_path: Path | None, templates: Path | None) -> None:
    """Grade ANSWERS (an answers.yaml) and write a feedback report."""
    from rich.console import Console

    from .terminal import print_results

    try:
        graded = api.submit(answers=answers, exercises=directory, report=report, json_path=json_path,
                            templates=templates)
    except api.AnswersFileError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    except api.SpecError as error:
        for problem in error.problems:
            click.echo(str(problem), err=True)
        sys.exit(2)
    # With JSON on standard output, the table goes to standard error so the JSON stays parseable.
    print_results(graded, Console(stderr=str(json_path) == "-", highlight=False))
    click.echo(f"Report: {report}", err=str(json_path) == "-")


@main.command()
def schema() -> None:
    """Print the JSON Schema of exercise spec files, for editors to validate and complete them."""
    click.echo(api.schema(), nl=False)
