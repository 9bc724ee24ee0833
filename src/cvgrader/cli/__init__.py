"""The `cvgrade` command: argument handling and printing only; the work is done in cvgrader.api."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import click

from cvgrader import api
from cvgrader.cli.faults import CvgradeGroup, traceback_beside
from cvgrader.cli.options import (DIR, Destination, Shard, config_option, exercises_option, export_options,
                                  force_option, gradebook_option, lms_settings, templates_option)
from cvgrader.core import formatting
from cvgrader.core.errors import CvgraderError, ExitCode
from cvgrader.core.results import Status
from cvgrader.core.safetext import terminal_text
from cvgrader.io.paths import display_path
from cvgrader.outputs import platforms, safety
from cvgrader.outputs.writers import WRITERS, OutputOptions
from cvgrader.outputs.writers.base import atomic_text




def _echo(message: object = "", *, err: bool = False, nl: bool = True) -> None:
    """A message on the terminal or in a CI log: whatever user text it quotes (a key, an id, a path, a
    spec's field) cannot move the cursor, recolour the log or start a GitHub workflow command."""
    click.echo(terminal_text(message, keep_newlines=True), err=err, nl=nl)


@click.group(cls=CvgradeGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="cvgrader")
def main() -> None:
    """Grade computer-vision exercises exactly, and say what went wrong.

    \b
    Exit status, the same in every command (docs/exit-codes.md):
      0  done
      1  what the command checks failed (invalid specs, problems, below --fail-under)
      2  unusable input: the message says what to fix
      3  cvgrader's own fault: the message says where its traceback is saved
      4  another run holds the gradebook
    """


@main.command()
@click.argument("directory", required=False, type=DIR)
@config_option
def validate(directory: Path | None, config: Path | None) -> None:
    """Check every exercise spec in DIRECTORY (default: the bundled bank); exit 1 if any is invalid."""
    result = api.validate(exercises=directory, config=config)
    for problem in result.problems:
        _echo(str(problem), err=True)
    files = len(result.exercises) + len({problem.file for problem in result.problems})
    if result.ok:
        _echo(f"{len(result.exercises)} exercise specs are valid.")
    else:
        bad = len({problem.file for problem in result.problems})
        # A spec that loads can still have problems (feedback that gives its key away): count each file once.
        files = len({display_path(e.source) for e in result.exercises if e.source} | {p.file for p in result.problems})
        _echo(f"{bad} of {files} spec files have problems ({len(result.problems)} in all).", err=True)
        sys.exit(ExitCode.FAILED)


@main.command()
@exercises_option()
@click.option("--student", help="Show this student's own parameters and answers (variants).")
@config_option
@click.option("--json", "as_json", is_flag=True, help="Print the key as JSON.")
def key(directory: Path | None, student: str | None, config: Path | None, as_json: bool) -> None:
    """Print each exercise's exact expected answer, with LaTeX and decimal forms."""
    entries = api.key(exercises=directory, student=student, config=config)
    if as_json:
        click.echo(json.dumps([entry.as_dict() for entry in entries], indent=2, ensure_ascii=False, allow_nan=False))
        return
    for entry in entries:
        _echo(f"{entry.exercise.id:>4}  {entry.exercise.title}")
        if entry.drawn:
            _echo("      params: " + ", ".join(f"{name} = {value}" for name, value in entry.drawn.items()))
        for name, forms in formatting.describe_solution(entry.exercise, entry.expected).items():
            label = f"{name}: " if name is not None else ""
            line = f"      {label}{forms['text']}"
            if forms["decimal"] is not None and forms["decimal"] != forms["text"]:
                line += f"  ≈ {forms['decimal']}"
            if forms.get("options"):
                line += "  (" + "; ".join(forms["options"].values()) + ")"
            _echo(line)
            if forms["latex"] != forms["text"] and "options" not in forms:
                _echo(f"      {' ' * len(label)}LaTeX: {forms['latex']}")


@main.command()
@click.argument("answers", type=click.Path(dir_okay=False, path_type=Path))
@exercises_option()
@click.option("--report", type=Destination(), default="report.html", show_default=True,
              help="Where to write the HTML feedback report: a file, - for standard output, or none.")
@click.option("--json", "json_path", type=Destination(), help="Also write the results as JSON to this file, or - "
              "for standard output.")
@click.option("--junit", "junit_path", type=Destination(), help="Also write JUnit XML (GitLab, GitHub reporters).")
@click.option("--gradescope", "gradescope_path", type=Destination(), help="Also write Gradescope's results.json.")
@click.option("--classroom", is_flag=True, help="Write the GitHub Classroom grader result (`result`) to "
              "$GITHUB_OUTPUT, or to standard output where that is not set.")
@click.option("--fail-under", type=click.FloatRange(0, 100), metavar="PCT",
              help="Exit 1 when the score is below PCT percent of the points (a CI gate).")
@click.option("--student", help="Grade as this student id; a different student: in the file is an error.")
@templates_option
@force_option("Let each output overwrite (or add to) a file that is not that output as cvgrader wrote it before.")
@click.option("--instructor", is_flag=True, help="Name in the JSON the classmates whose numbers a wrong answer is "
              "right for (copy checks). For your own runs only: never for a file a student sees.")
@click.option("--server", metavar="URL", help="Grade on the course server at URL (where the key is), not here.")
@click.option("--token", envvar="CVGRADER_TOKEN", metavar="TOKEN", help="With --server: your personal token "
              "(default: $CVGRADER_TOKEN).")
@click.option("--assignment", help="With --server: the assignment to grade, where the server has several.")
@config_option
def submit(answers: Path, directory: Path | None, report: Path | str | None, json_path: Path | str | None,
           junit_path: Path | str | None, gradescope_path: Path | str | None, classroom: bool,
           fail_under: float | None, student: str | None, templates: Path | None, force: bool, instructor: bool,
           server: str | None, token: str | None, assignment: str | None, config: Path | None) -> None:
    """Grade ANSWERS (an answers.yaml) and write a feedback report.

    \b
    Who is graded: --student, else under GitHub Actions the student of the repository
    (<assignment>-<login>, see docs/ci.md) or the account that started the run, else the
    answers file's student:. A student: that disagrees with the first two is an error.
    Under GitHub Actions a summary goes to $GITHUB_STEP_SUMMARY and annotations to the log.

    \b
    Exit status:
      0  graded (at or above --fail-under, when given)
      1  graded, but the score is below --fail-under
      2  the answers file (or the bank, or the course config) is unusable
      3  cvgrader failed to grade some answer (its fault: see the table and the JSON)
    """
    from cvgrader.outputs.kit import is_kit  # lazy for start-up time, like the API's own imports

    if is_kit(directory):
        assert directory is not None
        given = [option for option, value in (("--json", json_path), ("--junit", junit_path),
                                              ("--gradescope", gradescope_path), ("--classroom", classroom),
                                              ("--fail-under", fail_under), ("--instructor", instructor))
                 if value not in (None, False)]
        if click.get_current_context().get_parameter_source("report") is not click.core.ParameterSource.DEFAULT:
            given.append("--report")
        if given:
            raise api.OutputError(f"{directory} is a student kit's bank, which has no key: it checks that your answers "
                                  f"can be read, and writes no grades ({', '.join(given)}); leave "
                                  f"{'that option' if len(given) == 1 else 'those options'} out")
        _kit_check(answers, directory)
        return
    outputs = {name: destination for name, destination in (("html", report), ("json", json_path),
                                                           ("junit", junit_path), ("gradescope", gradescope_path))
               if destination is not None}
    if server is not None:
        _submit_remote(answers, server=server, token=token, assignment=assignment, outputs=outputs,
                       fail_under=fail_under, force=force)
        return
    # The table goes to standard output unless another output does; then to standard error.
    table_stream = sys.stderr if any(str(d) == "-" for d in outputs.values()) else sys.stdout
    outputs |= platforms.platform_outputs(os.environ, classroom=classroom,
                                          stdout_free=not any(str(d) == "-" for d in outputs.values()))
    try:
        graded = api.submit(answers=answers, exercises=directory, outputs=outputs, templates=templates, config=config,
                            student=student, environ=os.environ, force=force, instructor=instructor)
    except api.AnswersFileError as error:
        try:  # the CI outputs asked for say why, scored 0 of the assignment's points
            lines = api.platform_failure(error, outputs=outputs, answers=answers, exercises=directory, config=config,
                                         student=student, environ=os.environ, force=force)
        except (api.OutputError, OSError) as refused:
            _echo(f"error: {refused}", err=True)
            lines = []
        for line in lines:
            click.echo(line)  # a workflow command, every part escaped by its writer
        raise  # the exit is the errors' one place (cli.faults)
    if outputs.get("classroom") == "-":
        table_stream = sys.stderr
    WRITERS["table"].write(graded, table_stream, OutputOptions())
    if isinstance(report, Path):
        _echo(f"Report: {report}", err=table_stream is sys.stderr)
    if any(item.status is Status.ERROR for item in graded.items):
        _echo("error: cvgrader failed to grade some answers (status error); tell your teacher", err=True)
        sys.exit(ExitCode.FAULT)
    if fail_under is not None and api.below(graded, fail_under):
        _echo(f"Below the pass mark: {formatting.points(graded.score)} of {formatting.points(graded.max_score)} "
                   f"points is under {fail_under:g} %.", err=True)
        sys.exit(ExitCode.FAILED)


def _submit_remote(answers: Path, *, server: str, token: str | None, assignment: str | None,
                   outputs: dict[str, Path | str], fail_under: float | None, force: bool) -> None:
    """Grade on the course server and write what it sends back where a local run writes it; exit 2, with
    no score, when the server cannot be reached or refuses the file."""
    from cvgrader.api.remote import RemoteError, submit_remote  # lazy for start-up time: only --server needs it

    if not token:
        raise api.OutputError("--server needs your token: --token TOKEN, or set CVGRADER_TOKEN")
    if "gradescope" in outputs:
        raise api.OutputError("--gradescope is for Gradescope's own autograder, not for --server")
    for name, destination in outputs.items():
        if str(destination) != "-":
            writer = WRITERS[name]
            if not force and not writer.may_overwrite(Path(destination)):
                raise api.OutputError(f"{destination} exists and is not a {writer.noun} cvgrader wrote; choose "
                                      "another file, or pass --force to overwrite it")
    result = submit_remote(answers=answers, server=server, token=token.strip(), assignment=assignment)
    table_stream = sys.stderr if any(str(d) == "-" for d in outputs.values()) else sys.stdout
    for name, destination in outputs.items():
        text = result.outputs.get(name)
        if text is None:
            raise RemoteError(f"the server sent no {name} output; update the server's cvgrader")
        if str(destination) == "-":
            click.echo(text, nl=False)
        else:
            with atomic_text(Path(destination)) as stream:
                stream.write(text)
    click.echo(result.outputs.get("table", ""), nl=False, file=table_stream)
    if isinstance(outputs.get("html"), Path):
        click.echo(f"Report: {outputs['html']}", err=table_stream is sys.stderr)
    if result.faulted:
        click.echo("error: cvgrader failed to grade some answers (status error); tell your teacher", err=True)
        sys.exit(ExitCode.FAULT)
    if fail_under is not None and result.below(fail_under):
        click.echo(f"Below the pass mark: {formatting.points(result.score)} of {formatting.points(result.max_score)} "
                   f"points is under {fail_under:g} %.", err=True)
        sys.exit(ExitCode.FAILED)


def _kit_check(answers: Path, directory: Path) -> None:
    """cvgrade submit against a kit's key-less bank: whether every answer can be read, never whether it is right."""
    # lazy for start-up time: only a kit's check needs these
    from cvgrader.outputs.writers import github

    try:
        found = api.kit_check(answers=answers, exercises=directory)
    except api.AnswersFileError as error:
        for line in api.platform_failure(error, outputs={}, answers=answers, environ=os.environ):
            click.echo(line)  # under GitHub Actions, the error annotation at its line
        raise
    shown = display_path(answers)
    in_actions = os.environ.get("GITHUB_ACTIONS") == "true"
    for problem in found.problems:
        where = f"{problem.exercise}.{problem.part}" if problem.part else problem.exercise
        click.echo(f"{shown}:{problem.line or ''}: {where}: {problem.message}".replace(":: ", ": "))
        if in_actions:
            click.echo(github.command("error", problem.message, {"file": Path(shown).as_posix(), "line": problem.line,
                                                                  "title": f"cvgrade: {where} cannot be read"}))
    for warning in found.warnings:
        click.echo(f"warning: {warning}", err=True)
    if found.missing:
        click.echo(f"Not answered yet: {', '.join(found.missing)}.")
    if not found.readable:
        click.echo(f"{len(found.problems)} of your answers cannot be read as written: fix "
                   f"{'it' if len(found.problems) == 1 else 'each'} as the message says, then run this again. "
                   "This check cannot tell whether an answer is right.", err=True)
        sys.exit(ExitCode.FAILED)
    what = (f"each of its {found.answered} answers can be read and has the shape asked for" if found.answered
            else "it holds no answer yet")
    click.echo(f"{shown} is readable: {what}. It will be graded when you hand it in; this check cannot tell "
               "whether an answer is right.")


@main.command()
@click.option("--roster", required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="The students: a roster CSV, or one id a line.")
@click.option("--out", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="The kit's folder: OUT/<id>/ for each student, OUT/exercises/ for the key-less bank.")
@exercises_option()
@force_option("Overwrite files there that cvgrader did not write (a filled-in answers file).")
@config_option
def release(roster: Path, out: Path, directory: Path | None, force: bool, config: Path | None) -> None:
    """Write the student kit: each student's sheet and answers template, and a bank without the key.

    \b
    OUT/<id>/sheet.md, sheet.html  the student's own numbers in every prompt
    OUT/<id>/answers.yaml          the template to fill in
    OUT/exercises/                 the key-less bank: with it, `cvgrade submit
                                   --exercises OUT/exercises` checks that answers
                                   can be read, never whether they are right
    """
    made = api.release(out=out, roster=roster, exercises=directory, config=config, force=force)
    count = f"{len(made.students)} student{'' if len(made.students) == 1 else 's'}"
    click.echo(f"Kit for {count}: {out}/<id>/ (sheet.md, sheet.html, answers.yaml) and the key-less bank "
               f"{display_path(made.bank.parent)}/.")


@main.command()
@click.option("--student", help="The student whose assignment to render.")
@click.option("--roster", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="Render every student of this roster (a roster CSV, or one id a line) into --out, in one run.")
@click.option("--out", type=click.Path(file_okay=False, path_type=Path),
              help="With --roster: the folder to write OUT/<id>/sheet.<format> and OUT/<id>/answers.yaml into.")
@click.option("--format", "fmt", type=click.Choice(["md", "html"]), default="md", show_default=True)
@exercises_option()
@click.option("--output", type=click.Path(dir_okay=False, allow_dash=True, path_type=Path),
              help="Where to write the sheet (default: sheet-STUDENT.md or .html; - for standard output).")
@click.option("--answers", "answers_path", type=click.Path(dir_okay=False, path_type=Path), default=Path("answers.yaml"),
              show_default=True, help="Where to write the answers template.")
@force_option("Overwrite an existing answers template, and a sheet file cvgrader did not write.")
@config_option
def sheet(student: str | None, roster: Path | None, out: Path | None, fmt: str, directory: Path | None,
          output: Path | None, answers_path: Path, force: bool, config: Path | None) -> None:
    """Render a student's personal assignment and write their answers.yaml template (with --roster and
    --out: every roster student's, into OUT/<id>/)."""
    from cvgrader.outputs.sheets import sheet_file_name  # lazy for start-up: it brings Markdown and MathML

    if roster is not None or out is not None:
        if roster is None or out is None or student is not None:
            raise click.UsageError("give --roster FILE and --out DIR together, without --student")
        made = api.roster_sheets(roster=roster, out=out, exercises=directory, config=config, formats=(fmt,),
                                 force=force)
        click.echo(f"Sheets of {len(made.students)} students: {out}/<id>/sheet.{fmt} and answers.yaml", err=True)
        return
    if student is None:
        raise click.UsageError("give --student ID, or --roster FILE with --out DIR")

    # The default name is built from the id, which may hold / or ..: it must stay in this folder.
    output = output or Path(sheet_file_name(student, fmt))
    safety.check_sheet(output, answers_path, force=force)
    made = api.sheet(student=student, exercises=directory, config=config, format=fmt)
    if str(output) == "-":
        click.echo(made.text, nl=False)
    else:
        with atomic_text(output) as stream:
            stream.write(made.text)
        _echo(f"Sheet: {output}", err=True)
    with atomic_text(answers_path) as stream:
        stream.write(made.answers_template)
    _echo(f"Answers template: {answers_path}", err=True)


@main.command("check-variants")
@click.argument("directory", required=False, type=DIR)
@click.option("--samples", type=click.IntRange(1, 100_000), default=100, show_default=True,
              help="Variants to draw per spec.")
@config_option
def check_variants(directory: Path | None, samples: int, config: Path | None) -> None:
    """Draw variants of every spec and prove each solvable, within its constraints, and each mistake distinguishable."""
    checks = api.check_variants(exercises=directory, samples=samples, config=config)
    bad = [check for check in checks if check.problems]
    for check in bad:
        for problem in check.problems:
            _echo(f"{check.exercise_id}: {problem}", err=True)
    varying = sum(check.samples > 1 for check in checks)
    _echo(f"{len(checks)} specs checked, {varying} with variants ({samples} drawn each): "
               f"{'all sound' if not bad else f'{len(bad)} with problems'}.")
    if bad:
        sys.exit(ExitCode.FAILED)


@main.command()
@click.option("--answers", "for_answers", is_flag=True,
              help="Print the JSON Schema of an assignment's answers file instead (its ids, parts and value shapes).")
@exercises_option("With --answers: the assignment folder (default: Assignment 1).")
@config_option
def schema(for_answers: bool, directory: Path | None, config: Path | None) -> None:
    """Print the JSON Schema of exercise spec files (or, with --answers, of an answers file), for editors."""
    if not for_answers:
        click.echo(api.schema(), nl=False)
        return
    click.echo(api.answers_schema(exercises=directory, config=config), nl=False)


@main.command()
@click.argument("directory", required=False, type=DIR)
@click.option("--solutions", type=DIR, help="The folder of keys, <set>.yaml (default: solutions/ beside the "
              "exercises folder).")
@click.option("--samples", type=click.IntRange(1, 10_000), default=20, show_default=True,
              help="Variants to draw per spec when comparing mistakes with the right answer.")
@click.option("--draws", type=click.IntRange(0, 1_000_000), default=10_000, show_default=True,
              help="Students' variants to draw per spec, proving each is accepted and tests its skill (0: skip).")
@click.option("--codequality", "codequality_path", type=click.Path(dir_okay=False, path_type=Path),
              help="Also write the problems as GitLab Code Quality JSON to this file.")
@force_option("Let --codequality overwrite a file that is not a Code Quality report cvgrader wrote.")
@config_option
def check(directory: Path | None, solutions: Path | None, samples: int, draws: int, codequality_path: Path | None,
          force: bool, config: Path | None) -> None:
    """Check an exercise repository: specs, solutions, mistakes, rendering, choice bias; exit 1 on any problem.

    DIRECTORY is the exercises folder (default: ./exercises if there is one, else the bundled bank).
    Each problem is printed as file:line: message, and as an annotation under GitHub Actions.

    Checking a pull request imports the course extensions its course config names: Python that
    runs with the job's rights. Check an untrusted pull request only where that is harmless (a job
    without secrets, on `pull_request`, not `pull_request_target`); see docs/security.md.
    """
    if codequality_path is not None:  # before the checks, which take a while
        safety.check_overwrite(codequality_path, what="Code Quality report", force=force,
                               recognises=safety.is_codequality_report)
    report = api.check(directory=directory, solutions=solutions, samples=samples, draws=draws, config=config)
    for line in platforms.check_annotations(report.findings, os.environ):
        click.echo(line)  # a workflow command, every part escaped by its writer
    for finding in report.findings:
        _echo(str(finding), err=True)
    for sentence in report.checked:
        _echo(f"checked: {sentence}")
    if codequality_path is not None:
        with atomic_text(codequality_path) as stream:
            stream.write(api.codequality_json(report))
    if report.findings:
        _echo(f"{len(report.findings)} problems found.", err=True)
        sys.exit(ExitCode.FAILED)
    _echo("No problems found.")


@main.group()
def gradescope() -> None:
    """Package an assignment as a Gradescope autograder, and run it there."""


@gradescope.command("build")
@exercises_option("The assignment folder (default: Assignment 1).")
@config_option
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path), default=Path("autograder.zip"),
              show_default=True, help="The zip to upload to Gradescope.")
@click.option("--wheel", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="A cvgrader wheel to carry (default: one built from this checkout).")
@click.option("--dependencies", type=DIR, help="A folder of dependency wheels to carry, so setup.sh needs no index.")
@force_option("Overwrite a file that is not an autograder zip cvgrader built.")
def gradescope_build(directory: Path | None, config: Path | None, output: Path, wheel: Path | None,
                     dependencies: Path | None, force: bool) -> None:
    """Write autograder.zip: setup.sh and run_autograder, a cvgrader wheel, the set and the course config."""
    notes = api.gradescope_build(output=output, exercises=directory, config=config, wheel=wheel,
                                 dependencies=dependencies, force=force)
    for note in notes:
        _echo(f"note: {note}", err=True)
    _echo(f"Autograder: {output}")


@gradescope.command("run")
@click.option("--root", type=click.Path(file_okay=False, path_type=Path),
              default=lambda: Path(os.environ.get("CVGRADER_AUTOGRADER_ROOT", "/autograder")),
              help="The autograder tree (default: $CVGRADER_AUTOGRADER_ROOT or /autograder).")
def gradescope_run(root: Path) -> None:
    """Grade root/submission/answers.yaml into root/results/results.json (what run_autograder calls)."""
    results = api.gradescope_run(root=root)
    _echo(f"score: {results.get('score')}; results: {root / 'results' / 'results.json'}")


@main.command()
@click.argument("exercise_id", metavar="ID")
@click.option("--kind", default="formula", show_default=True,
              help="The exercise kind (cvgrade schema lists them); formula writes the answer as formulas.")
@click.option("--set", "folder", type=click.Path(file_okay=False, path_type=Path), default=Path("."),
              show_default=True, help="The exercise set's folder to write ID.yaml into (made if missing).")
@force_option("Overwrite an existing ID.yaml.")
@config_option
def new(exercise_id: str, kind: str, folder: Path, force: bool, config: Path | None) -> None:
    """Write the skeleton of a new exercise spec, every field its kind needs, commented."""
    made = api.new_spec(exercise_id=exercise_id, kind=kind, folder=folder, force=force, config=config)
    for problem in made.problems:
        _echo(str(problem), err=True)
    _echo(f"Wrote {made.path}; see it as a student will with: cvgrade preview {made.path}")
    if made.problems:
        sys.exit(ExitCode.FAILED)


@main.command()
@click.argument("specs", nargs=-1, required=True, type=click.Path(exists=True, path_type=Path))
@click.option("--student", help="Show the prompt and key as this student gets them (their own numbers, with "
              "a course config that turns variants on).")
@click.option("--output", type=click.Path(allow_dash=True, path_type=Path), default=Path("preview.html"),
              show_default=True, help="The page to write (- for standard output), or an existing folder for "
              "one page per spec.")
@force_option("Overwrite a file that is not a preview cvgrader wrote.")
@config_option
def preview(specs: tuple[Path, ...], student: str | None, output: Path, force: bool, config: Path | None) -> None:
    """Write a page showing each SPEC (a file or a folder of them) as its author needs to see it: the prompt
    a student sees, the key, every mistake's value and feedback, the generic detectors, three sample
    variants. Exit 1 when a spec does not load (the page shows why)."""
    previews = api.preview(specs=list(specs), student=student, config=config)
    pages = api.preview_pages(previews, output)
    for destination in pages:
        if destination != "-":
            safety.check_overwrite(Path(destination), what="preview", force=force)
    for destination, page in pages.items():
        if destination == "-":
            click.echo(page, nl=False)
        else:
            with atomic_text(Path(destination)) as stream:
                stream.write(page)
            _echo(f"Preview: {destination}", err=True)
    broken = [item for item in previews if not item.ok]
    for item in broken:
        for problem in item.problems:
            _echo(str(problem), err=True)
    if broken:
        sys.exit(ExitCode.FAILED)


# --- a whole class ----------------------------------------------------------------------------------

def _counted(names: tuple[str, ...], noun: str) -> str:
    return f"{len(names)} {noun}{'' if len(names) == 1 else 's'}"


def _named(names: tuple[str, ...], shown: int = 20) -> str:
    return ", ".join(names[:shown]) + (f" and {len(names) - shown} more" if len(names) > shown else "")


def _print_lateness(lateness) -> None:  # noqa: ANN001 - a batch.Lateness or None
    """What the deadline did to the grades, in words: who lost points and by whose clock, or why nobody did."""
    if lateness is None:
        return
    out = click.echo
    if not lateness.named:
        out(f"Late work: no late penalty was applied. The course config sets a deadline ({lateness.due}), but no "
            "source of submission times was named, and a student's own submitted: line is not believed unless you "
            "say so. Give cvgrade grade --times FILE (student,submitted with time zones, as your LMS's download lists "
            "them) or --times-from mtime|commit|field|clock.")
        return
    if lateness.late:
        shown = ", ".join(f"{student} ({days} day{'s' if days != 1 else ''}, −{round(100 * penalty)}%)"
                          for student, days, penalty in lateness.late[:20])
        more = f" and {len(lateness.late) - 20} more" if len(lateness.late) > 20 else ""
        out(f"Late work: {_counted(tuple(s for s, _, _ in lateness.late), 'student')} handed in after the deadline "
            f"({lateness.due}), by {' and '.join(lateness.sources)}; the penalty is taken off their score: "
            f"{shown}{more}.")
    else:
        out(f"Late work: nobody handed in after the deadline ({lateness.due}).")
    if lateness.untimed:
        out(f"  note: {_counted(lateness.untimed, 'student')} ha{'s' if len(lateness.untimed) == 1 else 've'} no "
            f"submission time from the source named, so no penalty: {_named(lateness.untimed)}", err=True)


def _print_summary(summary) -> None:  # noqa: ANN001 - a batch.BatchSummary
    out = _echo
    mean = "–" if summary.mean is None else f"{formatting.points(round(summary.mean, 2))} / " \
                                           f"{formatting.points(summary.max_score)}"
    if summary.mean is not None and summary.mean_before_penalties is not None \
            and round(summary.mean_before_penalties, 2) != round(summary.mean, 2):
        mean += f" ({formatting.points(round(summary.mean_before_penalties, 2))} before them)"
    out(f"Graded {summary.graded} students ({summary.graded_now} submissions new in this run, "
        f"{summary.found} found); {len(summary.failed)} could not be graded. Mean score after late penalties "
        f"(what the LMS exports hold): {mean}.")
    if summary.hardest:
        out("Hardest items: " + ", ".join(f"{exercise} ({round(100 * share)}%)" for exercise, share in summary.hardest))
    _print_lateness(summary.lateness)
    if summary.misnamed:
        many = len(summary.misnamed) != 1
        out(f"Part names: {len(summary.misnamed)} answer{'s were' if many else ' was'} written under a part name the "
            f"question does not have, and scored 0 (the student{'s were' if many else ' was'} told): "
            f"{_named(summary.misnamed)}. cvgrade review export lists {'them' if many else 'it'} for a person to score.")
    if summary.unknown_exercises:
        out(f"Exercise ids: {_counted(summary.unknown_exercises, 'student')} answered exercises this assignment does "
            f"not have (not graded; see their reports): {_named(summary.unknown_exercises)}.")
    for student, source, reason in summary.failed:
        out(f"  not graded: {student} ({source}): {reason}", err=True)
    for warning in summary.id_warnings:
        out(f"  warning: {warning}", err=True)
    for note in summary.notes:
        out(f"  note: {note}", err=True)
    if summary.off_roster:
        out(f"  note: {_counted(summary.off_roster, 'submission')} of students not on the roster, so in no LMS "
            f"export: {_named(summary.off_roster)}; add them to the roster, or correct the student: line of their "
            "answers file", err=True)
    if summary.absent:
        out(f"  note: {_counted(summary.absent, 'student')} on the roster handed nothing in (a blank grade in the LMS "
            f"exports, EX in Canvas's for the excused): {_named(summary.absent)}", err=True)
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
@exercises_option("An assignment folder of specs (default: the one this gradebook remembers, else Assignment 1).")
@templates_option
@config_option
@click.option("--shard", type=Shard(), help="Grade only the i-th of N shares (1/4 ... 4/4), for a CI matrix.")
@click.option("--dask", "dask_address", metavar="ADDRESS", help="Send the grading to this Dask scheduler: "
              "tls://host:port with certificates, or tcp://127.0.0.1:port on this machine (see docs/security.md).")
@click.option("--dask-tls-ca", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="The CA certificate (PEM) the scheduler's certificate is checked against.")
@click.option("--dask-tls-cert", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="This client's certificate (PEM), which the scheduler checks.")
@click.option("--dask-tls-key", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="This client's private key (PEM), when it is not in --dask-tls-cert.")
@click.option("--dask-insecure", is_flag=True, help="Allow plain tcp:// to another machine: only on a network "
              "nobody else can use, since anyone on it could forge grades.")
@click.option("--quiet", is_flag=True, help="No progress bar (a CI log).")
@click.option("--ids", type=click.Choice(["name", "file"]), default="name", show_default=True,
              help="Who a submission is: its folder's or file's name (a student: line that disagrees is reported, "
                   "not believed), or the file's student: line, where the names say nothing.")
@click.option("--times", "times", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="When each student handed in: a CSV with the columns student and submitted (a time with its "
                   "time zone), as an LMS's download lists them. Without --times or --times-from no work is late.")
@click.option("--times-from", type=click.Choice(["mtime", "commit", "field", "clock", "none"]),
              help="Or take the times from the files' modification times, the repositories' last commits, the "
                   "students' own submitted: lines, or this run's clock (none: drop a remembered source).")
@export_options
def grade(submissions: tuple[Path, ...], out: Path, db: Path | None, workers: int, policy: str,
          directory: Path | None, templates: Path | None, config: Path | None, shard: tuple[int, int] | None,
          dask_address: str | None, dask_tls_ca: Path | None, dask_tls_cert: Path | None, dask_tls_key: Path | None,
          dask_insecure: bool, quiet: bool, ids: str, times: Path | None, times_from: str | None,
          roster: Path | None, **lms: str | tuple[str, ...] | None) -> None:
    """Grade a class: SUBMISSIONS is a folder of answers files, a folder of per-student folders each
    holding answers.yaml, or answers files. Unchanged submissions already in the gradebook are not
    graded again. --exercises, --config, --roster and the LMS options not given are those the
    gradebook remembers of its last run.

    Exit status: 0 once the class is graded (submissions that could not be read are listed), 2 for
    unusable input, 3 when cvgrader failed on some answer, 4 when another run holds the gradebook.
    """
    from rich.console import Console  # lazy for start-up time: only a terminal's progress bar
    from rich.progress import MofNCompleteColumn, Progress

    from cvgrader.batch.cluster import DaskSettings  # lazy for start-up time, as the lines above

    dask = DaskSettings(dask_address, dask_tls_ca, dask_tls_cert, dask_tls_key, dask_insecure) if dask_address else None

    # Refreshed by hand, not by a thread of its own: worker processes are forked while it runs.
    bar = None if quiet or not sys.stderr.isatty() else Progress(
        *Progress.get_default_columns(), MofNCompleteColumn(), console=Console(stderr=True), transient=True,
        auto_refresh=False)
    task = bar.add_task("Grading", total=None) if bar is not None else None

    def progress(done: int, total: int) -> None:
        if bar is not None:
            bar.update(task, completed=done, total=total)
            bar.refresh()

    traceback_beside(out)
    if bar is not None:
        bar.start()
    try:
        summary = api.grade(
            submissions=list(submissions), out=out, db=db, workers=workers, policy=policy, exercises=directory,
            config=config, templates=templates, shard=shard, dask=dask, progress=progress, roster=roster,
            lms=lms_settings(lms), ids=ids, times=times, times_from=times_from)
    finally:
        if bar is not None:
            bar.stop()
    _print_summary(summary)
    if summary.item_errors or summary.errors:
        sys.exit(ExitCode.FAULT)


@main.command()
@gradebook_option(required=True)
@exercises_option("The fixed exercises (default: those that graded it).")
@config_option
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), help="Where the reports are (default: the "
              "gradebook's folder).")
@click.option("--yes", is_flag=True, help="Store the new results; without it, only show what would change.")
@export_options
def regrade(db: Path, directory: Path | None, config: Path | None, out: Path | None, yes: bool, roster: Path | None,
            **lms: str | tuple[str, ...] | None) -> None:
    """Grade every stored answer again (after an exercise is fixed) and show whose score changes and by
    how much; with --yes, store it and rewrite the reports and class files."""
    from cvgrader.batch.regrade import changes_table  # lazy for start-up time: sqlite3

    traceback_beside(out if out is not None else db.parent)
    result = api.regrade(db=db, exercises=directory, config=config, write=yes, out=out, roster=roster, lms=lms_settings(lms))
    if not yes:
        for note in result.notes:
            _echo(f"  note: {note}", err=True)
    for line in changes_table(result.changes):
        _echo(line)
    _echo(f"{len(result.changes)} of {result.attempts} graded attempts change score.")
    if not yes:
        _echo("Nothing was written: run again with --yes to store these results." if result.changes else
                   "Nothing to write.")
    elif result.summary is not None:
        _print_summary(result.summary)


@main.group()
def review() -> None:
    """The answers a person should grade or check: export them, fill in scores, import them back."""


@review.command("export")
@gradebook_option(required=True)
@click.option("--out", required=True, type=click.Path(dir_okay=False, path_type=Path), help="The CSV to write "
              "(a readable .html is written beside it).")
@force_option("Overwrite files there that are not an earlier review export.")
def review_export(db: Path, out: Path, force: bool) -> None:
    """Write the items that need a person (free text, undecided, grader faults, possible copies)."""
    traceback_beside(db.parent)
    csv_path, page, count = api.review_export(db=db, out=out, force=force)
    _echo(f"{count} answers to review: {csv_path} (fill in score and comment), {page} (to read).")


@review.command("import")
@click.argument("review_csv", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@gradebook_option(required=False, help="The gradebook (default: gradebook.sqlite beside the CSV).")
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), help="Where the reports are (default: the "
              "gradebook's folder).")
@exercises_option("The exercises (default: those that graded it).")
@config_option
@export_options
def review_import(review_csv: Path, db: Path | None, out: Path | None, directory: Path | None, config: Path | None,
                  roster: Path | None, **lms: str | tuple[str, ...] | None) -> None:
    """Bring REVIEW_CSV's scores and comments into the gradebook; totals, reports and exports follow."""
    db = db if db is not None else review_csv.parent / "gradebook.sqlite"
    traceback_beside(db.parent)
    result = api.review_import(review=review_csv, db=db, out=out, exercises=directory, config=config, roster=roster,
                               lms=lms_settings(lms))
    _echo(f"{result.changed} reviewed answers changed"
               + (f", for {', '.join(result.students)}." if result.students else "."))
    if result.summary is not None:
        _print_summary(result.summary)


@main.command()
@click.argument("shards", nargs=-1, required=True, type=DIR)
@click.option("--out", required=True, type=click.Path(file_okay=False, path_type=Path), help="The merged folder.")
@exercises_option("The exercises (default: those that graded the shards).")
@config_option
@export_options
def merge(shards: tuple[Path, ...], out: Path, directory: Path | None, config: Path | None, roster: Path | None,
          **lms: str | tuple[str, ...] | None) -> None:
    """Combine the folders of `cvgrade grade --shard` runs into one gradebook, reports and class files."""
    traceback_beside(out)
    summary = api.merge(shards=list(shards), out=out, exercises=directory, config=config, roster=roster,
                        lms=lms_settings(lms))
    _print_summary(summary)


# --- the course server (cvgrader.server) ----------------------------------------------------------

_DB = click.option("--db", default="cvgrade-server.sqlite", show_default=True, metavar="PATH|URL",
                   help="The server's database: a SQLite file, or postgresql://… for several processes or machines.")


@main.group(invoke_without_command=True)
@click.option("--exercises", "directories", multiple=True, type=DIR,
              help="An assignment folder to serve (repeat for several; default: Assignment 1).")
@config_option
@click.option("--roster", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="The class roster (CSV, or ids one a line; default: the course config's).")
@_DB
@click.option("--host", default="127.0.0.1", show_default=True, help="The address to listen on.")
@click.option("--port", type=click.IntRange(1, 65535), default=8000, show_default=True)
@click.option("--workers", type=click.IntRange(1, 64), default=1, show_default=True,
              help="Server processes (each with its own graders); more than one needs PostgreSQL or a local SQLite file.")
@click.option("--graders", type=click.IntRange(1, 64), help="Grading processes per server process "
              "(default: the CPUs shared out among the workers).")
@click.option("--templates", type=DIR, help="A folder of templates that override the bundled ones.")
@click.option("--proxy-headers/--no-proxy-headers", default=False, show_default=True,
              help="Trust X-Forwarded-Proto/For from the reverse proxy in front (TLS ends there).")
@click.pass_context
def serve(ctx: click.Context, directories: tuple[Path, ...], config: Path | None, roster: Path | None, db: str,
          host: str, port: int, workers: int, graders: int | None, templates: Path | None, proxy_headers: bool) -> None:
    """Run the course server: students answer in the browser and are graded where the key is."""
    if ctx.invoked_subcommand is not None:
        return
    try:
        from cvgrader.server import cli_support  # lazy for start-up time: Starlette, uvicorn and the bank
    except ImportError as error:
        raise CvgraderError(f"the course server needs its extra: pip install 'cvgrader[server]' ({error})") from None

    cpus = os.cpu_count() or 1
    settings = cli_support.settings(exercises=directories, config=config, roster=roster, db=db,
                                    graders=graders or max(1, cpus // workers), templates=templates,
                                    secure_cookies=proxy_headers)
    cli_support.check(settings)  # a course that cannot be served raises a CvgraderError, said in one place
    click.echo(f"Serving on http://{host}:{port} ({workers} {'process' if workers == 1 else 'processes'}); "
               "stop with Ctrl-C.", err=True)
    cli_support.run(settings, host=host, port=port, workers=workers, proxy_headers=proxy_headers)


@serve.command("tokens")
@click.option("--roster", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="Who gets a link (CSV, or ids one a line; default: the course config's roster).")
@click.option("--base-url", required=True, metavar="URL", help="The server's address as students open it, "
              "e.g. https://grader.example.edu.")
@_DB
@config_option
@click.option("--instructor", "instructors", multiple=True, metavar="NAME",
              help="Issue an instructor's link for NAME instead (repeat for several).")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), help="Write the CSV here (default: "
              "standard output). It holds every student's key to their work: keep it private.")
def serve_tokens(roster: Path | None, base_url: str, db: str, config: Path | None, instructors: tuple[str, ...],
                 out: Path | None) -> None:
    """Issue each student a personal sign-in link: a CSV of student,token,link (the server keeps only hashes)."""
    from cvgrader.server import admin  # lazy for start-up time: the server package

    students = list(instructors) if instructors else admin.roster_students(roster, config)
    issued = admin.issue_tokens(db=db, students=students, base_url=base_url,
                                role="instructor" if instructors else "student")
    text = admin.tokens_csv(issued)
    if out is None:
        click.echo(text, nl=False)
    else:
        with atomic_text(out) as stream:
            stream.write(text)
    click.echo(f"{len(issued)} {'link' if len(issued) == 1 else 'links'} issued"
               + (f" into {out}" if out else "") + ".", err=True)


@serve.command("revoke")
@click.argument("students", nargs=-1, required=True)
@_DB
def serve_revoke(students: tuple[str, ...], db: str) -> None:
    """Revoke every token of each STUDENT (or instructor) and sign them out; issue new links with `tokens`."""
    from cvgrader.server import admin  # lazy for start-up time: the server package

    for student in students:
        count = admin.revoke(db=db, student=student)
        click.echo(f"{student}: {count} {'token' if count == 1 else 'tokens'} revoked.")


@serve.command("roster")
@click.option("--from-lms", "from_lms", is_flag=True, required=True,
              help="Read the class list from the LMS (LTI Names and Role Provisioning).")
@click.option("--out", type=click.Path(dir_okay=False, path_type=Path), required=True,
              help="The roster CSV to fill: kept, and added to, when it exists.")
@click.option("--url", metavar="URL", help="The course's memberships address (default: the one the LMS sent "
              "with its last launch).")
@_DB
@config_option
def serve_roster(from_lms: bool, out: Path, url: str | None, db: str, config: Path | None) -> None:
    """Fill the roster from the LMS's class list: each learner's name, username and email, and their LMS id."""
    try:
        from cvgrader.io.course import load_course  # lazy for start-up time: the server package and the LTI libraries
        from cvgrader.server.lti.roster_sync import sync_roster  # lazy, as above
        from cvgrader.server.store import Store  # lazy, as above

        lti = load_course(config).lti
        if not lti.enabled:
            raise ValueError("the course config has no [lti] section: see docs/lti.md")
        store = Store.open(db)
        try:
            learners, new = sync_roster(lti=lti, store=store, out=out, url=url)
        finally:
            store.close()
    except (ValueError, OSError) as error:  # a config, LMS or database problem: unusable, not a bug
        raise CvgraderError(str(error)) from error
    click.echo(f"{out}: {learners} {'learner' if learners == 1 else 'learners'} from the LMS, {new} new on the roster.")


@serve.command("lti-config")
@click.option("--base-url", required=True, metavar="URL", help="The server's address, e.g. https://grader.example.edu.")
def serve_lti_config(base_url: str) -> None:
    """Print the JSON a Canvas developer key takes and the values Moodle's external tool form asks for."""
    from cvgrader.server.lti.config import tool_configuration_text  # lazy for start-up time

    if not base_url.startswith(("https://", "http://")):
        raise click.BadParameter("give the full address, e.g. https://grader.example.edu", param_hint="--base-url")
    click.echo(tool_configuration_text(base_url), nl=False)


@serve.command("lti-sync")
@click.option("--exercises", "directories", multiple=True, type=DIR,
              help="The assignment folders the server serves (default: Assignment 1).")
@config_option
@_DB
def serve_lti_sync(directories: tuple[Path, ...], config: Path | None, db: str) -> None:
    """Send the LMS every score a regrade or review import changed, and every score still waiting, now
    (the running server does the same every minute)."""
    try:
        from cvgrader.server import cli_support  # lazy for start-up time: the server package
        from cvgrader.server.grader import load_course_for  # lazy, as above
        from cvgrader.server.lti.service import LtiService  # lazy, as above: the LTI libraries
        from cvgrader.server.store import Store  # lazy, as above

        settings = cli_support.settings(exercises=directories, config=config, roster=None, db=db, graders=1,
                                        templates=None, secure_cookies=False)
        bank = load_course_for(settings)
        if not bank.course.lti.enabled:
            raise ValueError("the course config has no [lti] section: see docs/lti.md")
        store = Store.open(settings.db)
        try:
            sent, waiting = LtiService(lti=bank.course.lti, settings=settings, bank=bank, store=store).sync()
        finally:
            store.close()
    except (ValueError, OSError) as error:  # a config, LMS or database problem: unusable, not a bug
        raise CvgraderError(str(error)) from error
    click.echo(f"{sent} {'score' if sent == 1 else 'scores'} sent to the LMS; {waiting} still waiting.")
    if waiting:
        sys.exit(1)
