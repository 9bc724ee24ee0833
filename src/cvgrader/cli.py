"""The `cvgrade` command: argument handling and printing only; the work is done in cvgrader.api."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from . import api, formatting
from .results import Status
from .writers import WRITERS, OutputOptions

_DIR = click.Path(exists=True, file_okay=False, path_type=Path)
_CONFIG = click.option("--config", type=click.Path(exists=True, dir_okay=False, path_type=Path),
                       help="The course config (default: cvgrade.toml or cvgrade.yaml here, if any).")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="cvgrader")
def main() -> None:
    """Grade computer-vision exercises exactly, and say what went wrong."""


@main.command()
@click.argument("directory", required=False, type=_DIR)
@_CONFIG
def validate(directory: Path | None, config: Path | None) -> None:
    """Check every exercise spec in DIRECTORY (default: the bundled bank); exit 1 if any is invalid."""
    try:
        result = api.validate(exercises=directory, config=config)
    except (api.CourseConfigError, api.ExtensionError) as error:
        _fail(error, 1)
    for problem in result.problems:
        click.echo(str(problem), err=True)
    files = len(result.exercises) + len({problem.file for problem in result.problems})
    if result.ok:
        click.echo(f"{len(result.exercises)} exercise specs are valid.")
    else:
        bad = len({problem.file for problem in result.problems})
        click.echo(f"{bad} of {files} spec files have problems ({len(result.problems)} in all).", err=True)
        sys.exit(1)




def _fail(error: Exception, code: int) -> None:
    problems = getattr(error, "problems", None)
    for line in ([str(problem) for problem in problems] if problems else [f"error: {error}"]):
        click.echo(line, err=True)
    sys.exit(code)


@main.command()
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--student", help="Show this student's own parameters and answers (variants).")
@_CONFIG
@click.option("--json", "as_json", is_flag=True, help="Print the key as JSON.")
def key(directory: Path | None, student: str | None, config: Path | None, as_json: bool) -> None:
    """Print each exercise's exact expected answer, with LaTeX and decimal forms."""
    try:
        entries = api.key(exercises=directory, student=student, config=config)
    except (api.SpecError, api.CourseConfigError, api.ExtensionError) as error:
        _fail(error, 1)
    if as_json:
        click.echo(json.dumps([entry.as_dict() for entry in entries], indent=2, ensure_ascii=False))
        return
    for entry in entries:
        click.echo(f"{entry.exercise.id:>4}  {entry.exercise.title}")
        if entry.drawn:
            click.echo("      params: " + ", ".join(f"{name} = {value}" for name, value in entry.drawn.items()))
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


EXIT_GRADED, EXIT_UNUSABLE, EXIT_GRADER_FAULT = 0, 2, 3


class _Destination(click.ParamType):
    """A file path, "-" for standard output, or "none" for no output."""

    name = "PATH|-|none"

    def convert(self, value, param, ctx):  # noqa: ANN001, ANN201 - click's signature
        if isinstance(value, Path) or value is None:
            return value
        if value.lower() == "none":
            return None
        return value if value == "-" else Path(value)


@main.command()
@click.argument("answers", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--report", type=_Destination(), default="report.html", show_default=True,
              help="Where to write the HTML feedback report: a file, - for standard output, or none.")
@click.option("--json", "json_path", type=_Destination(), help="Also write the results as JSON to this file, or - "
              "for standard output.")
@click.option("--templates", type=_DIR, help="A folder of report templates that override the bundled ones.")
@_CONFIG
def submit(answers: Path, directory: Path | None, report: Path | str | None, json_path: Path | str | None,
           templates: Path | None, config: Path | None) -> None:
    """Grade ANSWERS (an answers.yaml) and write a feedback report.

    Exit status: 0 once graded, 2 when the answers file (or the bank, or the course config) is
    unusable, 3 when cvgrader failed to grade some answer (its fault: see the table and the JSON).
    """
    outputs = {name: destination for name, destination in (("html", report), ("json", json_path))
               if destination is not None}
    # The table goes to standard output unless another output does; then to standard error.
    table_stream = sys.stderr if any(str(d) == "-" for d in outputs.values()) else sys.stdout
    try:
        graded = api.submit(answers=answers, exercises=directory, outputs=outputs, templates=templates, config=config)
    except (api.AnswersFileError, api.SpecError, api.CourseConfigError, api.ExtensionError, api.OutputError) as error:
        _fail(error, EXIT_UNUSABLE)
    except OSError as error:
        _fail(error, EXIT_UNUSABLE)
    WRITERS["table"].write(graded, table_stream, OutputOptions())
    if isinstance(report, Path):
        click.echo(f"Report: {report}", err=table_stream is sys.stderr)
    if any(item.status is Status.ERROR for item in graded.items):
        click.echo("error: cvgrader failed to grade some answers (status error); tell your teacher", err=True)
        sys.exit(EXIT_GRADER_FAULT)


@main.command()
@click.option("--student", required=True, help="The student whose assignment to render.")
@click.option("--format", "fmt", type=click.Choice(["md", "html"]), default="md", show_default=True)
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--output", type=click.Path(dir_okay=False, allow_dash=True, path_type=Path),
              help="Where to write the sheet (default: sheet-STUDENT.md or .html; - for standard output).")
@click.option("--answers", "answers_path", type=click.Path(dir_okay=False, path_type=Path), default=Path("answers.yaml"),
              show_default=True, help="Where to write the answers template.")
@click.option("--force", is_flag=True, help="Overwrite an existing answers template.")
@_CONFIG
def sheet(student: str, fmt: str, directory: Path | None, output: Path | None, answers_path: Path, force: bool,
          config: Path | None) -> None:
    """Render a student's personal assignment and write their answers.yaml template."""
    if answers_path.exists() and not force:
        # A filled-in answers file is a student's work: never overwrite it silently.
        click.echo(f"error: {answers_path} exists; pass --force to overwrite it, or --answers PATH", err=True)
        sys.exit(1)
    try:
        made = api.sheet(student=student, exercises=directory, config=config, format=fmt)
    except (api.SpecError, api.CourseConfigError, api.ExtensionError) as error:
        _fail(error, 1)
    output = output or Path(f"sheet-{''.join(c if c.isalnum() or c in '-_.' else '_' for c in student)}.{fmt}")
    if str(output) == "-":
        click.echo(made.text, nl=False)
    else:
        output.write_text(made.text, encoding="utf-8")
        click.echo(f"Sheet: {output}", err=True)
    answers_path.write_text(made.answers_template, encoding="utf-8")
    click.echo(f"Answers template: {answers_path}", err=True)


@main.command("check-variants")
@click.argument("directory", required=False, type=_DIR)
@click.option("--samples", type=click.IntRange(1, 100_000), default=100, show_default=True,
              help="Variants to draw per spec.")
@_CONFIG
def check_variants(directory: Path | None, samples: int, config: Path | None) -> None:
    """Draw variants of every spec and prove each solvable, within its constraints, and each mistake distinguishable."""
    try:
        checks = api.check_variants(exercises=directory, samples=samples, config=config)
    except (api.SpecError, api.CourseConfigError, api.ExtensionError) as error:
        _fail(error, 1)
    bad = [check for check in checks if check.problems]
    for check in bad:
        for problem in check.problems:
            click.echo(f"{check.exercise_id}: {problem}", err=True)
    varying = sum(check.samples > 1 for check in checks)
    click.echo(f"{len(checks)} specs checked, {varying} with variants ({samples} drawn each): "
               f"{'all sound' if not bad else f'{len(bad)} with problems'}.")
    if bad:
        sys.exit(1)


@main.command()
def schema() -> None:
    """Print the JSON Schema of exercise spec files, for editors to validate and complete them."""
    click.echo(api.schema(), nl=False)


# --- a whole class ----------------------------------------------------------------------------------

EXIT_BUSY = 4  # another run holds the gradebook


class _Shard(click.ParamType):
    """i/N: the i-th (1..N) of N shares."""

    name = "i/N"

    def convert(self, value, param, ctx):  # noqa: ANN001, ANN201 - click's signature
        if isinstance(value, tuple):
            return value
        try:
            index, count = (int(part) for part in str(value).split("/"))
        except ValueError:
            self.fail(f"{value!r} is not i/N, e.g. 2/4", param, ctx)
        if not 1 <= index <= count:
            self.fail(f"{value!r}: i must be from 1 to N, e.g. 2/4", param, ctx)
        return index, count


def _batch_errors() -> tuple[type[Exception], ...]:
    from .batch import DiscoveryError, GradebookError  # lazy for start-up time: sqlite3

    return (DiscoveryError, GradebookError, api.SpecError, api.CourseConfigError, api.ExtensionError, api.OutputError,
            FileNotFoundError, ValueError)


def _run_batch(work):  # noqa: ANN001, ANN202 - a thunk of an api call
    """Call `work`, turning the errors a batch command can meet into a message and an exit status."""
    from .batch import GradebookBusy  # lazy for start-up time: sqlite3

    try:
        return work()
    except GradebookBusy as error:
        _fail(error, EXIT_BUSY)
    except _batch_errors() as error:
        _fail(error, EXIT_UNUSABLE)
    except OSError as error:
        _fail(error, EXIT_UNUSABLE)


def _print_summary(summary) -> None:  # noqa: ANN001 - a batch.BatchSummary
    out = click.echo
    mean = "–" if summary.mean is None else f"{formatting.points(round(summary.mean, 2))} / " \
                                           f"{formatting.points(summary.max_score)}"
    out(f"Graded {summary.graded} students ({summary.graded_now} submissions new in this run, "
        f"{summary.found} found); {len(summary.failed)} could not be graded. Mean score: {mean}.")
    if summary.hardest:
        out("Hardest items: " + ", ".join(f"{exercise} ({round(100 * share)}%)" for exercise, share in summary.hardest))
    for student, source, reason in summary.failed:
        out(f"  not graded: {student} ({source}): {reason}", err=True)
    for warning in summary.id_warnings:
        out(f"  warning: {warning}", err=True)
    for note in summary.notes:
        out(f"  note: {note}", err=True)
    if summary.item_errors:
        out(f"error: cvgrader failed to grade {summary.item_errors} answers (status error); see the review export",
            err=True)
    out(f"Reports: {summary.out}/<student>/report.html; gradebook: {summary.db}; class files: "
        + ", ".join(path.name for path in summary.outputs))


@main.command()
@click.argument("submissions", nargs=-1, required=True, type=click.Path(exists=True, path_type=Path))
@click.option("--out", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="The folder for every report, the class files and (by default) the gradebook.")
@click.option("--db", type=click.Path(dir_okay=False, path_type=Path), help="The gradebook (default OUT/gradebook.sqlite).")
@click.option("--workers", type=click.IntRange(1, 256), default=1, show_default=True, help="Processes that grade.")
@click.option("--policy", type=click.Choice(["best", "last", "first"]), default="best", show_default=True,
              help="Which of a student's attempts counts.")
@click.option("--exercises", "directory", type=_DIR, help="An assignment folder of specs (default: Assignment 1).")
@click.option("--templates", type=_DIR, help="A folder of report templates that override the bundled ones.")
@_CONFIG
@click.option("--shard", type=_Shard(), help="Grade only the i-th of N shares (1/4 ... 4/4), for a CI matrix.")
@click.option("--dask", "dask_address", metavar="ADDRESS", help="Send the grading to this Dask scheduler.")
@click.option("--quiet", is_flag=True, help="No progress bar (a CI log).")
def grade(submissions: tuple[Path, ...], out: Path, db: Path | None, workers: int, policy: str,
          directory: Path | None, templates: Path | None, config: Path | None, shard: tuple[int, int] | None,
          dask_address: str | None, quiet: bool) -> None:
    """Grade a class: SUBMISSIONS is a folder of answers files, a folder of per-student folders each
    holding answers.yaml, or answers files. Unchanged submissions already in the gradebook are not
    graded again.

    Exit status: 0 once the class is graded (submissions that could not be read are listed), 2 for
    unusable input, 3 when cvgrader failed on some answer, 4 when another run holds the gradebook.
    """
    from rich.console import Console  # lazy for start-up time: only a terminal's progress bar
    from rich.progress import MofNCompleteColumn, Progress

    # Refreshed by hand, not by a thread of its own: worker processes are forked while it runs.
    bar = None if quiet or not sys.stderr.isatty() else Progress(
        *Progress.get_default_columns(), MofNCompleteColumn(), console=Console(stderr=True), transient=True,
        auto_refresh=False)
    task = bar.add_task("Grading", total=None) if bar is not None else None

    def progress(done: int, total: int) -> None:
        if bar is not None:
            bar.update(task, completed=done, total=total)
            bar.refresh()

    if bar is not None:
        bar.start()
    try:
        summary = _run_batch(lambda: api.grade(
            submissions=list(submissions), out=out, db=db, workers=workers, policy=policy, exercises=directory,
            config=config, templates=templates, shard=shard, dask=dask_address, progress=progress))
    finally:
        if bar is not None:
            bar.stop()
    _print_summary(summary)
    if summary.item_errors or summary.errors:
        sys.exit(EXIT_GRADER_FAULT)


@main.command()
@click.option("--db", required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path), help="The gradebook.")
@click.option("--exercises", "directory", type=_DIR, help="The fixed exercises (default: those that graded it).")
@_CONFIG
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), help="Where the reports are (default: the "
              "gradebook's folder).")
@click.option("--yes", is_flag=True, help="Store the new results; without it, only show what would change.")
def regrade(db: Path, directory: Path | None, config: Path | None, out: Path | None, yes: bool) -> None:
    """Grade every stored answer again (after an exercise is fixed) and show whose score changes and by
    how much; with --yes, store it and rewrite the reports and class files."""
    from .batch.regrade import changes_table  # lazy for start-up time: sqlite3

    result = _run_batch(lambda: api.regrade(db=db, exercises=directory, config=config, write=yes, out=out))
    for line in changes_table(result.changes):
        click.echo(line)
    click.echo(f"{len(result.changes)} of {result.attempts} graded attempts change score.")
    if not yes:
        click.echo("Nothing was written: run again with --yes to store these results." if result.changes else
                   "Nothing to write.")
    elif result.summary is not None:
        _print_summary(result.summary)


@main.group()
def review() -> None:
    """The answers a person should grade or check: export them, fill in scores, import them back."""


@review.command("export")
@click.option("--db", required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path), help="The gradebook.")
@click.option("--out", required=True, type=click.Path(dir_okay=False, path_type=Path), help="The CSV to write "
              "(a readable .html is written beside it).")
def review_export(db: Path, out: Path) -> None:
    """Write the items that need a person (free text, undecided, grader faults, possible copies)."""
    csv_path, page, count = _run_batch(lambda: api.review_export(db=db, out=out))
    click.echo(f"{count} answers to review: {csv_path} (fill in score and comment), {page} (to read).")


@review.command("import")
@click.argument("review_csv", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--db", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="The gradebook (default: gradebook.sqlite beside the CSV).")
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), help="Where the reports are (default: the "
              "gradebook's folder).")
def review_import(review_csv: Path, db: Path | None, out: Path | None) -> None:
    """Bring REVIEW_CSV's scores and comments into the gradebook; totals, reports and exports follow."""
    db = db if db is not None else review_csv.parent / "gradebook.sqlite"
    result = _run_batch(lambda: api.review_import(review=review_csv, db=db, out=out))
    click.echo(f"{result.changed} reviewed answers changed"
               + (f", for {', '.join(result.students)}." if result.students else "."))
    if result.summary is not None:
        _print_summary(result.summary)


@main.command()
@click.argument("shards", nargs=-1, required=True, type=_DIR)
@click.option("--out", required=True, type=click.Path(file_okay=False, path_type=Path), help="The merged folder.")
@click.option("--exercises", "directory", type=_DIR, help="The exercises (default: those that graded the shards).")
@_CONFIG
def merge(shards: tuple[Path, ...], out: Path, directory: Path | None, config: Path | None) -> None:
    """Combine the folders of `cvgrade grade --shard` runs into one gradebook, reports and class files."""
    summary = _run_batch(lambda: api.merge(shards=list(shards), out=out, exercises=directory, config=config))
    _print_summary(summary)
