"""What an output may overwrite: a file cvgrader wrote before, never a person's work or a link; the one place that decides."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path

from cvgrader.core.registry import Registry
from cvgrader.io.paths import display_path
from cvgrader.outputs.writers.base import STDOUT, OutputError, Writer

GENERATOR_MARKS = (b'<meta name="generator" content="cvgrader">', b"<!-- generator: cvgrader -->")
MARK_WINDOW = 4096  # bytes at the start of a file where the mark is looked for
# The files a CI platform makes for each step to add to: what other commands wrote there belongs there too.
PLATFORM_FILE_VARIABLES = ("GITHUB_STEP_SUMMARY", "GITHUB_OUTPUT")


def head(path: Path) -> bytes:
    """The start of a file, where an output's own mark or header is; empty when it cannot be read."""
    try:
        with path.open("rb") as stream:
            return stream.read(MARK_WINDOW)
    except OSError:
        return b""


def made_by_cvgrader(path: Path) -> bool:
    """Whether `path` starts like a report, sheet or preview cvgrader wrote (the generator mark in its head)."""
    start = head(path)
    return any(mark in start for mark in GENERATOR_MARKS)


def is_codequality_report(path: Path) -> bool:
    """Whether `path` is Code Quality JSON as `cvgrade check --codequality` writes it: a list of cvgrade-* issues.
    Raises nothing."""
    text = head(path).decode("utf-8", "replace")
    return text.strip() == "[]" or (text.startswith('[\n  {\n    "description": ')
                                    and '\n    "check_name": "cvgrade-' in text)


def check_overwrite(path: Path, *, what: str, force: bool = False,
                    recognises: Callable[[Path], bool] = made_by_cvgrader) -> None:
    """Refuse to write `what` to `path` through a symbolic link, or over a file that `recognises`
    (default: the generator mark of reports, sheets and previews) does not take for cvgrader's own
    earlier `what`, unless `force`. Raises OutputError saying what to do."""
    if path.is_symlink():
        raise OutputError(f"{display_path(path)} is a symbolic link; cvgrader does not write through links",
                          path=display_path(path))
    if path.exists() and not force and not recognises(path):
        raise OutputError(f"{display_path(path)} exists and is not {_a(what)} cvgrader wrote; choose another file, "
                          "or pass --force to overwrite it", path=display_path(path))


def check_sheet(output: Path | str, answers: Path, *, force: bool = False) -> None:
    """Refuse, before any work, a sheet and answers template that would overwrite a student's work:
    an existing answers file (a filled-in one is a student's), a link, a sheet file cvgrader did not
    write, or both at one path. Raises OutputError."""
    if answers.is_symlink():
        raise OutputError(f"{answers} is a symbolic link; cvgrader does not write through links", path=str(answers))
    if answers.exists() and not force:
        raise OutputError(f"{answers} exists; pass --force to overwrite it, or --answers PATH", path=str(answers))
    if str(output) == STDOUT:
        return
    output = Path(output)
    if output.absolute() == answers.absolute():
        raise OutputError(f"--output and --answers are both {output}; give them different files")
    check_overwrite(output, what="sheet", force=force)


def platform_files(environ: Mapping[str, str]) -> frozenset[str]:
    """The files a CI platform makes for each step to add to ($GITHUB_STEP_SUMMARY, $GITHUB_OUTPUT)."""
    return frozenset(environ[name] for name in PLATFORM_FILE_VARIABLES if environ.get(name))


def check_destinations(outputs: Mapping[str, Path | str], answers: Path, writers: Registry[Writer], *,
                       force: bool = False, platform_files: frozenset[str] = frozenset()) -> None:
    """Refuse, before grading, what could only fail or destroy work afterwards: two outputs on standard
    output, an unknown format, the answers file itself, a link, or a file an output's writer does not
    recognise as its own (unless `force`; the platform's own step files are always added to)."""
    to_stdout = [name for name, destination in outputs.items() if str(destination) == STDOUT]
    if len(to_stdout) > 1:
        raise OutputError(f"only one output can go to standard output, not {' and '.join(to_stdout)}")
    for name, destination in outputs.items():
        writers[name]  # an unknown format is refused before any work
        if str(destination) == STDOUT:
            continue
        path = Path(destination)
        shown = display_path(path)
        if path.exists() and answers.exists() and path.resolve() == answers.resolve():
            raise OutputError(f"the {name} output {shown} is the answers file being graded; choose another file",
                              path=shown)
        if path.is_symlink():
            raise OutputError(f"{shown} is a symbolic link; cvgrader does not write through links", path=shown)
        output = writers[name]
        if not force and str(destination) not in platform_files and not output.may_overwrite(path):
            verb = "add to" if output.append else "overwrite"
            raise OutputError(f"{shown} exists and is not {_a(output.noun or f'{name} output')} "
                              f"cvgrader wrote; choose another file, or pass --force to {verb} it", path=shown)


def _a(noun: str) -> str:
    return f"{'an' if noun[:1].lower() in 'aeiou' else 'a'} {noun}"
