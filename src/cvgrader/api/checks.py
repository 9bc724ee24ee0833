"""`cvgrade check`: what an exercise repository's CI proves before students see a set.

Every spec loads; every set's solutions file scores full marks (the kinds have no examples of
their own, so each set's worked key is the example that must behave); every mistake differs from
the right answer for sampled variants; every prompt, label and sheet renders, its LaTeX included;
and the right option of the single-answer choice questions does not sit at one position, nor is
it always the longest, across a set.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.io.answers_file import AnswersFileError, read_answers
from cvgrader.engine.solve import solve
from cvgrader.grading.submission import grade_submission
from cvgrader.core.model import Exercise
from cvgrader.io.paths import display_path
from cvgrader.engine.prompts import render_label, render_prompt
from cvgrader.core.registry import Registry
from cvgrader.outputs.report.mathml import markdown_to_html
from cvgrader.core.results import Status
from cvgrader.outputs.sheets import sheet_html, sheet_markdown
from cvgrader.spec.soundness import DRAWS, check_spec, prove_draws
from cvgrader.spec import load_exercises
from cvgrader.engine.variants import for_student
from cvgrader.io.yamlio import Located, YamlError, load_file

SEVERITIES = ("info", "minor", "major", "critical", "blocker")  # GitLab Code Quality's words
MIN_CHOICE_QUESTIONS = 3  # fewer single-answer choice questions say nothing about a habit
_FAILED_LATEX = '<code class="latex">'  # what markdown_to_html writes for LaTeX it cannot convert
_RENDER_STUDENT = "cvgrade-check"


@dataclass(frozen=True, slots=True)
class Finding:
    """One problem `cvgrade check` found, located as `file:line: message`."""

    file: str
    line: int | None
    check: str  # spec, solution, variants, render, choice-position, choice-length
    message: str
    severity: str = "major"

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.message}" if self.line else f"{self.file}: {self.message}"


@dataclass(frozen=True, slots=True)
class CheckReport:
    findings: tuple[Finding, ...]
    checked: tuple[str, ...]  # one sentence per check, saying what it covered

    @property
    def ok(self) -> bool:
        return not self.findings


@dataclass
class _Lines:
    """Lines of paths in spec files, read once per file (a loaded Exercise keeps no line numbers)."""

    files: dict[Path, Located | None] = field(default_factory=dict)

    def of(self, exercise: Exercise, *path: str | int) -> int | None:
        if exercise.source is None:
            return None
        if exercise.source not in self.files:
            try:
                self.files[exercise.source] = load_file(exercise.source)
            except YamlError:
                self.files[exercise.source] = None
        located = self.files[exercise.source]
        return located.line_of(path) if located is not None else None


def check_sets(folders: Sequence[Path], *, solutions: Path, samples: int, secret: str, draws: int = DRAWS,
               answer_types: Registry[AnswerType] = ANSWER_TYPES) -> CheckReport:
    """Run every check on each exercise set in `folders`, with keys in `solutions`/<set>.yaml.

    Returns the findings and what was checked; never raises for a broken spec or key.
    """
    findings: list[Finding] = []
    lines = _Lines()
    counts = {"specs": 0, "solutions": 0, "graded": 0, "mistakes": 0, "variants": 0, "rendered": 0, "choices": 0,
              "varying": 0, "drawn": 0, "distinct": 0, "redrawn": 0}
    for folder in folders:
        exercises, problems = load_exercises(folder)
        counts["specs"] += len(exercises) + len({problem.file for problem in problems})
        findings += [Finding(problem.file, problem.line, "spec",
                             f"{problem.path}: {problem.message}" if problem.path else problem.message)
                     for problem in problems]
        broken = frozenset(Path(problem.file).stem for problem in problems)  # their own problems are listed
        findings += _check_solutions(folder, exercises, solutions / f"{folder.name}.yaml", counts, answer_types,
                                     broken=broken)
        findings += _check_variants(exercises, samples, secret, lines, counts, answer_types)
        findings += _check_draws(exercises, draws, secret, lines, counts)
        findings += _check_rendering(folder, exercises, secret, lines, counts)
        findings += _check_choice_positions(folder, exercises, lines, counts)
    checked = (
        f"{counts['specs']} spec files in {len(folders)} sets loaded and validated",
        f"{counts['solutions']} solutions files graded ({counts['graded']} answers): the kinds have no examples of "
        "their own, so each set's solutions file is the example that must score full marks",
        f"{counts['mistakes']} mistakes compared with the right answer over {counts['variants']} drawn variants "
        f"(up to {samples} a spec)",
        f"{counts['drawn']} students' variants drawn ({draws} for each of {counts['varying']} varying specs, "
        f"{counts['distinct']} distinct draws): each accepted, with no declared mistake within tolerance of its key "
        f"({counts['redrawn']} drawn again for that or a constraint)",
        f"{counts['rendered']} prompts and labels rendered, their LaTeX converted to MathML, and each set's sheet",
        f"{counts['choices']} single-answer choice questions checked for the right option's position and length",
    )
    return CheckReport(tuple(findings), checked)


def _check_solutions(folder: Path, exercises: list[Exercise], key: Path, counts: dict[str, int],
                     answer_types: Registry[AnswerType], *, broken: frozenset[str] = frozenset()) -> list[Finding]:
    if not key.is_file():
        return [Finding(display_path(folder), None, "solution",
                        f"no solutions file {display_path(key)}: add the set's answers in the answers-file format, "
                        "so that this check can prove each spec gives its own key full marks")]
    try:
        answers_file = read_answers(key)
    except AnswersFileError as error:
        return [Finding(error.file, error.line, "solution", error.message)]
    counts["solutions"] += 1
    file = display_path(key)
    # The key is for the printed numbers: no student, no variants. The answers of specs that failed to
    # load are left out: their spec's problems say why, not "an exercise this assignment does not have".
    answers = {key: value for key, value in answers_file.answers.items() if key not in broken}
    graded = grade_submission(exercises, answers, student=None, assignment=folder.name, answer_types=answer_types)
    found = [Finding(file, None, "solution", warning) for warning in graded.warnings]
    for item in graded.items:
        line = answers_file.lines.get(item.exercise.id)
        if item.status is Status.MISSING:
            found.append(Finding(file, None, "solution", f"{item.exercise.id}: the solutions file has no answer"))
            continue
        counts["graded"] += 1
        if item.status not in (Status.CORRECT, Status.MANUAL):
            detail = f" ({item.error})" if item.error else ""
            expected = "; ".join(f"{part.name + ': ' if part.name else ''}{part.expected.text}" for part in item.parts
                                 if part.expected is not None and part.verdict.status is not Status.CORRECT)
            wanted = f"; the spec expects {expected}" if expected else ""
            found.append(Finding(file, line, "solution", f"{item.exercise.id}: the solution scores "
                                 f"{item.score:g}/{item.max_score:g} ({item.status.value}): {item.feedback}{detail}"
                                 f"{wanted}"))
    return found


def _check_variants(exercises: list[Exercise], samples: int, secret: str, lines: _Lines, counts: dict[str, int],
                    answer_types: Registry[AnswerType]) -> list[Finding]:
    found = []
    for exercise in exercises:
        counts["mistakes"] += len(exercise.mistakes)
        result = check_spec(exercise, samples=samples, secret=secret, answer_types=answer_types)
        counts["variants"] += result.samples
        for problem in result.problems:
            found.append(Finding(_file(exercise), _problem_line(exercise, problem, lines), "variants",
                                 f"{exercise.id}: {problem}"))
    return found


def _check_draws(exercises: list[Exercise], draws: int, secret: str, lines: _Lines,
                 counts: dict[str, int]) -> list[Finding]:
    """Every one of `draws` students gets a variant that tests its skill (soundness.prove_draws)."""
    found = []
    for exercise in exercises if draws else ():
        proof = prove_draws(exercise, draws=draws, secret=secret)
        if proof.draws:
            counts["varying"] += 1
        counts["drawn"] += proof.draws
        counts["distinct"] += proof.distinct
        counts["redrawn"] += proof.redrawn
        found += [Finding(_file(exercise), lines.of(exercise, "variants"), "variants", f"{exercise.id}: {problem}")
                  for problem in proof.problems]
    return found


def _problem_line(exercise: Exercise, problem: str, lines: _Lines) -> int | None:
    named = re.search(r"mistake (\S+)", problem)
    if named:
        index = next((i for i, mistake in enumerate(exercise.mistakes) if mistake.name == named.group(1)), None)
        if index is not None:
            return lines.of(exercise, "mistakes", index)
    return lines.of(exercise, "variants") or lines.of(exercise, "params")


def _check_rendering(folder: Path, exercises: list[Exercise], secret: str, lines: _Lines,
                     counts: dict[str, int]) -> list[Finding]:
    found = []
    drawn = []
    for exercise in exercises:
        versions = [exercise]
        if exercise.variants is not None and exercise.variants.varies:
            try:
                versions.append(for_student(exercise, _RENDER_STUDENT, secret).exercise)
            except Exception:  # noqa: BLE001 - the variants check reports why a draw fails
                pass
        for version in versions:
            found += _render_one(version, lines, counts)
        drawn.append(versions[-1])
    for render in (sheet_markdown, sheet_html):
        try:
            render(drawn, student=_RENDER_STUDENT, assignment=folder.name)
        except Exception as error:  # noqa: BLE001 - any fault of a sheet is the finding itself
            found.append(Finding(display_path(folder), None, "render",
                                 f"the {render.__name__.removeprefix('sheet_')} sheet does not render: "
                                 f"{type(error).__name__}: {error}"))
    return found


def _render_one(exercise: Exercise, lines: _Lines, counts: dict[str, int]) -> list[Finding]:
    found = []
    texts: list[tuple[tuple[str, ...], Any]] = [(("prompt",), lambda: render_prompt(exercise))]
    for name, settings in exercise.answer_settings().items():
        if name is not None and settings.label:
            texts.append((("answer", "parts", name, "label"), lambda label=settings.label: render_label(label, exercise)))
    for path, render in texts:
        counts["rendered"] += 1
        where = lines.of(exercise, *path)
        try:
            html = markdown_to_html(render())
        except Exception as error:  # noqa: BLE001 - any fault of a prompt is the finding itself
            found.append(Finding(_file(exercise), where, "render", f"{exercise.id}: {'.'.join(path)} does not render: "
                                 f"{type(error).__name__}: {error}"))
            continue
        if _FAILED_LATEX in html:
            bad = html.split(_FAILED_LATEX, 1)[1].split("</code>", 1)[0]
            found.append(Finding(_file(exercise), where, "render", f"{exercise.id}: {'.'.join(path)}: the LaTeX "
                                 f"{bad[:120]!r} does not convert to MathML"))
    return found


def _check_choice_positions(folder: Path, exercises: list[Exercise], lines: _Lines,
                            counts: dict[str, int]) -> list[Finding]:
    positions: list[tuple[Exercise, int, bool]] = []  # (exercise, index of the right option, is it the longest)
    for exercise in exercises:
        for name, settings in exercise.answer_settings().items():
            if settings.type != "choice" or settings.select != "one" or len(settings.options) < 2:
                continue
            right = _right_options(exercise, name, settings)
            if len(right) != 1:
                continue
            ids = [option.id for option in settings.options]
            index = ids.index(next(iter(right)))
            lengths = [len(option.text) for option in settings.options]
            longest = lengths[index] == max(lengths) and lengths.count(max(lengths)) == 1
            positions.append((exercise, index, longest))
    counts["choices"] += len(positions)
    if len(positions) < MIN_CHOICE_QUESTIONS:
        return []
    first = positions[0][0]
    where = (_file(first), lines.of(first, "answer"))
    found = []
    if len({index for _, index, _ in positions}) == 1:
        found.append(Finding(*where, "choice-position", f"{folder.name}: the right option is option "
                             f"{positions[0][1] + 1} in all {len(positions)} single-answer choice questions; "
                             "vary its position, so that a student cannot score by always picking it"))
    if all(longest for _, _, longest in positions):
        found.append(Finding(*where, "choice-length", f"{folder.name}: the right option is the longest in all "
                             f"{len(positions)} single-answer choice questions; vary the lengths, so that length "
                             "does not give the answer away", "minor"))
    return found


def _right_options(exercise: Exercise, part: str | None, settings: Any) -> frozenset[str]:
    if any(option.correct is not None for option in settings.options):
        return frozenset(option.id for option in settings.options if option.correct)
    try:
        value = solve(exercise).part(part)
    except Exception:  # noqa: BLE001 - the spec check reports an unsolvable spec
        return frozenset()
    return frozenset({value}) if isinstance(value, str) else frozenset(value) if isinstance(value, (set, frozenset)) \
        else frozenset()


def _file(exercise: Exercise) -> str:
    return display_path(exercise.source) if exercise.source is not None else exercise.id


def codequality(findings: Iterable[Finding]) -> list[dict[str, Any]]:
    """GitLab Code Quality issues, one per finding, each with a fingerprint unique in the report and
    stable when lines move (it hashes the check, file and message, not the line)."""
    issues = []
    seen: set[str] = set()
    for finding in findings:
        digest = hashlib.sha256(f"{finding.check}\0{finding.file}\0{finding.message}".encode()).hexdigest()
        fingerprint, copy = digest, 1
        while fingerprint in seen:
            copy += 1
            fingerprint = hashlib.sha256(f"{digest}\0{copy}".encode()).hexdigest()
        seen.add(fingerprint)
        issues.append({
            "description": finding.message,
            "check_name": f"cvgrade-{finding.check}",
            "fingerprint": fingerprint,
            "severity": finding.severity if finding.severity in SEVERITIES else "major",
            "location": {"path": finding.file, "lines": {"begin": finding.line or 1}},
        })
    return issues
