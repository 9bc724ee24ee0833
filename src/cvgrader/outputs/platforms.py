"""What the CI platforms ask of a run: GitHub's step summary, annotations and Classroom result, found from the environment."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from cvgrader.io.answers_file import AnswersFileError
from cvgrader.io.paths import display_path
from cvgrader.outputs.writers.base import STDOUT, OutputError


def in_github_actions(environ: Mapping[str, str]) -> bool:
    return environ.get("GITHUB_ACTIONS") == "true"


def platform_outputs(environ: Mapping[str, str], *, classroom: bool, stdout_free: bool) -> dict[str, str]:
    """The outputs a CI platform asks for, from its environment: under GitHub Actions the step summary
    and annotations (on standard output, when free); with `classroom`, the Classroom result in
    $GITHUB_OUTPUT (or on standard output outside GitHub Actions). Raises OutputError when the
    Classroom result has nowhere to go."""
    outputs: dict[str, str] = {}
    in_actions = in_github_actions(environ)
    if in_actions and environ.get("GITHUB_STEP_SUMMARY"):
        outputs["summary"] = environ["GITHUB_STEP_SUMMARY"]
    if classroom:
        if environ.get("GITHUB_OUTPUT"):
            outputs["classroom"] = environ["GITHUB_OUTPUT"]
        elif stdout_free:
            outputs["classroom"] = STDOUT
            stdout_free = False
        else:
            raise OutputError("--classroom writes to $GITHUB_OUTPUT, which is not set, and standard output is taken")
    if in_actions and stdout_free:
        outputs["annotations"] = STDOUT
    return outputs


def workspace_path(answers: Path, environ: Mapping[str, str]) -> str:
    """The answers file as GitHub annotations name it: relative to the workspace, where it lies inside."""
    workspace = environ.get("GITHUB_WORKSPACE")
    if workspace:
        try:
            return answers.resolve().relative_to(Path(workspace).resolve()).as_posix()
        except ValueError:
            pass
    return Path(display_path(answers)).as_posix()


def platform_failure(error: AnswersFileError, *, environ: Mapping[str, str], classroom: bool) -> list[str]:
    """When an answers file cannot be graded: append a Classroom result saying why (with `classroom`),
    and return the error annotation to print under GitHub Actions. Raises OSError when
    $GITHUB_OUTPUT cannot be written."""
    from cvgrader.outputs.writers import github  # lazy for start-up time: only a failed run in CI needs it

    if classroom and environ.get("GITHUB_OUTPUT"):
        with Path(environ["GITHUB_OUTPUT"]).open("a", encoding="utf-8") as stream:
            stream.write(github.output_line("result", github.classroom_failure(str(error), Path(error.file).name)))
    if not in_github_actions(environ):
        return []
    return [github.command("error", error.message, {"file": Path(error.file).as_posix(), "line": error.line,
                                                    "title": "cvgrade: the answers file cannot be graded"})]


def check_annotations(findings: Iterable[Any], environ: Mapping[str, str]) -> list[str]:
    """`cvgrade check`'s findings (each with severity, file, line, message and check) as GitHub
    annotations at their files and lines; none outside GitHub Actions."""
    from cvgrader.outputs.writers import github  # lazy for start-up time: only a check in CI needs it

    if not in_github_actions(environ):
        return []
    kinds = {"info": "notice", "minor": "warning"}
    entries = [(kinds.get(finding.severity, "error"), f"{finding.file}:{finding.line or ''}", finding.message,
                {"file": finding.file, "line": finding.line, "title": f"cvgrade check: {finding.check}"})
               for finding in findings]
    return github.capped(entries, lambda kind, names: github.command(
        kind, f"{len(names)} more problems: {', '.join(names)}. The log lists each.", {"title": "cvgrade check"}))
