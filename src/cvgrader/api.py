"""The operations cvgrader offers, as keyword-only functions; the CLI is a thin layer over these."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from . import bankcache, formatting, paths
from .answers_file import AnswersFileError, read_answers
from .copies import note_other_variants
from .course import Course, CourseConfigError, load_course
from .engine import solve
from .extensions import ExtensionError, load_extensions
from .grading import grade_submission
from .model import Exercise
from .paths import display_path
from .results import GradedSubmission
from .soundness import VariantCheck, check_spec
from .spec import Problem, SpecError, load_exercises, schema_json
from .variants import Variant, for_student
from .writers import STDOUT, WRITERS, OutputError, OutputOptions, Writer
from .registry import Registry

if TYPE_CHECKING:
    from .batch import BatchSummary
    from .batch.regrade import RegradeResult
    from .batch.review import ImportResult

__all__ = ["AnswersFileError", "CourseConfigError", "ExtensionError", "KeyEntry", "OutputError", "Sheet", "SpecError",
           "ValidationResult", "VariantCheck", "check_variants", "exercise_sets", "grade", "key", "load_assignment",
           "merge", "regrade", "review_export", "review_import", "schema", "sheet", "student_variants", "submit",
           "validate", "write_outputs"]


@dataclass(frozen=True, slots=True)
class ValidationResult:
    exercises: list[Exercise]
    problems: list[Problem]

    @property
    def ok(self) -> bool:
        return not self.problems


def exercise_sets(directory: Path | None = None) -> list[Path]:
    """The exercise folders under `directory`: itself if it holds specs, else each subfolder that does."""
    root = directory if directory is not None else paths.bundled("exercises")
    if any(root.glob("*.yaml")):
        return [root]
    if not root.is_dir():
        return [root]  # load_exercises reports that it holds no specs
    return sorted(folder for folder in root.iterdir() if folder.is_dir() and any(folder.glob("*.yaml")))


def validate(*, exercises: Path | None = None, config: Path | None = None) -> ValidationResult:
    """Load every spec under `exercises` (default: the bundled bank) and collect every problem.

    Raises CourseConfigError or ExtensionError when the course config or its extensions are unusable.
    """
    load_extensions(load_course(config))
    loaded: list[Exercise] = []
    problems: list[Problem] = []
    for folder in exercise_sets(exercises):
        found, trouble = load_exercises(folder)
        loaded += found
        problems += trouble
    return ValidationResult(loaded, problems)


def load_assignment(*, exercises: Path | None = None, course: Course | None = None) -> list[Exercise]:
    """The exercises of one assignment folder (default: the bundled Assignment 1), with the course's
    extensions loaded first. Raises SpecError for a broken bank, ExtensionError for a broken extension."""
    load_extensions(course if course is not None else Course())
    folder = exercises if exercises is not None else paths.assignment_dir()
    cached = bankcache.load(folder)
    if cached is not None:
        return cached
    found, problems = load_exercises(folder)
    if problems:
        raise SpecError(problems)
    bankcache.store(folder, found)
    return found


@dataclass(frozen=True, slots=True)
class KeyEntry:
    exercise: Exercise
    expected: Any  # exact value, or part name -> exact value
    drawn: dict[str, Any] = dataclasses.field(default_factory=dict)  # a student's drawn parameters, as written

    def as_dict(self) -> dict[str, Any]:
        entry = {
            "id": self.exercise.id,
            "title": self.exercise.title,
            "kind": self.exercise.kind.name,
            "points": self.exercise.points,
            "answer": _single_or_parts(formatting.describe_solution(self.exercise, self.expected)),
        }
        if self.drawn:
            entry["params"] = _json_ready(self.drawn)
        return entry


def _json_ready(value: Any) -> Any:
    """Drawn parameters for JSON: exact fractions as text ("3/10"), lists and mappings kept."""
    if isinstance(value, dict):
        return {name: _json_ready(entry) for name, entry in value.items()}
    if isinstance(value, list):
        return [_json_ready(entry) for entry in value]
    return value if isinstance(value, (int, float, str)) else str(value)


def _single_or_parts(described: dict[str | None, Any]) -> dict[str, Any]:
    return described[None] if None in described else {"parts": described}


def key(*, exercises: Path | None = None, student: str | None = None, config: Path | None = None) -> list[KeyEntry]:
    """Each exercise's exact expected answer; with `student`, for that student's own numbers."""
    course = load_course(config)
    bank = load_assignment(exercises=exercises, course=course)
    if student is None:
        return [KeyEntry(exercise, solve(exercise).expected) for exercise in bank]
    return [KeyEntry(v.exercise, v.solution.expected, v.drawn)
            for v in student_variants(bank, student=student, course=course)]


@dataclass(frozen=True, slots=True)
class Sheet:
    text: str  # the personal assignment, in the format asked for
    answers_template: str  # an answers.yaml with every id and part name


def sheet(*, student: str, exercises: Path | None = None, config: Path | None = None, format: str = "md") -> Sheet:
    """A student's personal assignment (their numbers in every prompt) and their answers.yaml template."""
    from .sheets import answers_template, sheet_html, sheet_markdown  # lazy for start-up: Markdown and MathML

    folder = exercises if exercises is not None else paths.assignment_dir()
    course = load_course(config)
    mine = [v.exercise for v in student_variants(load_assignment(exercises=folder, course=course), student=student,
                                                  course=course)]
    render = sheet_html if format == "html" else sheet_markdown
    return Sheet(render(mine, student=student, assignment=folder.name), answers_template(mine, student=student))


def check_variants(*, exercises: Path | None = None, samples: int = 100, secret: str = "check-variants",
                   config: Path | None = None) -> list[VariantCheck]:
    """Draw `samples` variants of every spec: each must solve, meet its constraints, and keep every
    mistake distinguishable from the right answer. Returns one check per spec; raises SpecError
    when a spec does not even load (or a folder holds none)."""
    load_extensions(load_course(config))
    checks = []
    for folder in exercise_sets(exercises):
        found, problems = load_exercises(folder)
        if problems:
            raise SpecError(problems)
        checks += [check_spec(exercise, samples=samples, secret=secret) for exercise in found]
    return checks


def submit(*, answers: Path, exercises: Path | None = None, outputs: Mapping[str, Path | str] | None = None,
           templates: Path | None = None, config: Path | None = None,
           writers: Registry[Writer] = WRITERS) -> GradedSubmission:
    """Grade an answers file against an assignment and write each output asked for.

    `outputs` maps a writer's name (html, json, table, or a course's own) to a destination: a
    path, or "-" for standard output. With a course config that turns variants on, each answer
    is graded against the student's own numbers. Returns the graded submission (an item cvgrader
    failed to grade has status error). Raises AnswersFileError for an unusable answers file,
    SpecError for a broken bank, CourseConfigError for a broken course config, ExtensionError for
    a broken extension, OutputError for a destination that would overwrite the answers or go
    through a symlink.
    """
    answers_file = read_answers(answers)
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    outputs = dict(outputs or {})
    _check_destinations(outputs, answers, writers)
    if course.variants and not answers_file.student:
        raise AnswersFileError(display_path(answers), None, "this course gives every student their own numbers: "
                               "add your student id to the answers file, e.g. student: jdoe")
    bank = load_assignment(exercises=folder, course=course)
    mine = student_variants(bank, student=answers_file.student, course=course)
    graded = grade_submission([v.exercise for v in mine], answers_file.answers, student=answers_file.student,
                              assignment=answers_file.assignment or folder.name,
                              solutions={v.exercise.id: v.solution for v in mine})
    if course.variants and course.roster:
        assert course.secret is not None
        graded = note_other_variants(graded, answers_file.answers, bank, roster=course.roster, secret=course.secret)
        if answers_file.student not in course.roster:
            # A mistyped id draws someone else's numbers: every answer would look wrong.
            graded = dataclasses.replace(graded, warnings=(*graded.warnings, (
                f"The student id {answers_file.student!r} is not on the class roster, so these numbers may not "
                "be the ones on your sheet; check the student: line of your answers file.")))
    write_outputs(graded, outputs, OutputOptions(templates=templates, answers_path=answers, lines=answers_file.lines),
                  writers=writers)
    return graded


def write_outputs(graded: GradedSubmission, outputs: Mapping[str, Path | str], options: OutputOptions | None = None,
                  *, writers: Registry[Writer] = WRITERS) -> None:
    """Write `graded` with each named writer to its destination ("-": standard output).

    Raises RegistryError for an unknown output format, OutputError for a refused destination,
    OSError when a file cannot be written.
    """
    for name, destination in outputs.items():
        writers[name].write_to(graded, destination, options)


def _check_destinations(outputs: Mapping[str, Path | str], answers: Path, writers: Registry[Writer]) -> None:
    """Refuse, before grading, what could only fail or destroy work afterwards."""
    to_stdout = [name for name, destination in outputs.items() if str(destination) == STDOUT]
    if len(to_stdout) > 1:
        raise OutputError(f"only one output can go to standard output, not {' and '.join(to_stdout)}")
    for name, destination in outputs.items():
        writers[name]  # an unknown format is refused before any work
        if str(destination) == STDOUT:
            continue
        path = Path(destination)
        if path.exists() and answers.exists() and path.resolve() == answers.resolve():
            raise OutputError(f"the {name} output {display_path(path)} is the answers file being graded; "
                              "choose another file")
        if path.is_symlink():
            raise OutputError(f"{display_path(path)} is a symbolic link; cvgrader does not write through links")


def student_variants(exercises: list[Exercise], *, student: str | None, course: Course) -> list[Variant]:
    """Each exercise as `student` gets it: their own numbers where the course turns variants on."""
    secret = course.secret if course.variants else None
    return [for_student(exercise, student, secret) for exercise in exercises]


def schema() -> str:
    """The JSON Schema of exercise spec files, as JSON text."""
    return schema_json()


# --- a whole class (cvgrader.batch) ---------------------------------------------------------------

def grade(*, submissions: list[Path], out: Path, db: Path | None = None, workers: int = 1, policy: str = "best",
          exercises: Path | None = None, config: Path | None = None, templates: Path | None = None,
          shard: tuple[int, int] | None = None, dask: str | None = None,
          progress: Callable[[int, int], None] | None = None) -> BatchSummary:
    """Grade a class's submissions into a gradebook (default OUT/gradebook.sqlite), each student's
    report.html and results.json under OUT/<id>/, and the class files (grades.csv, ...).

    `workers` processes grade (the parent alone writes); `dask` names a Dask scheduler to send
    chunks to instead; `shard` (i, N) grades the i-th of N shares. Returns the run's BatchSummary.
    Raises DiscoveryError for a missing input, SpecError, CourseConfigError or ExtensionError for an
    unusable bank or course, GradebookBusy when another run holds the gradebook, OutputError.
    """
    from .batch import grade_class  # lazy for start-up time: sqlite3 and multiprocessing

    return grade_class(submissions=submissions, out=out, db=db, workers=workers, policy=policy,
                       exercises=exercises if exercises is not None else paths.assignment_dir(), config=config,
                       templates=templates, shard=shard, dask=dask, progress=progress)


def regrade(*, db: Path, exercises: Path | None = None, config: Path | None = None, write: bool = False,
            out: Path | None = None) -> RegradeResult:
    """Grade every stored answer again; returns a RegradeResult (whose score changes, by how much).
    Only with `write` are the results stored and the reports rewritten. Raises GradebookBusy,
    GradebookError, FileNotFoundError, SpecError, CourseConfigError."""
    from .batch.regrade import regrade as run  # lazy for start-up time: sqlite3 and multiprocessing

    return run(db=db, exercises=exercises, config=config, write=write, out=out)


def review_export(*, db: Path, out: Path) -> tuple[Path, Path, int]:
    """Write the review CSV (and a readable .html beside it) of the items that need a person.
    Returns both paths and the number of rows. Raises GradebookError, FileNotFoundError."""
    from .batch.review import export  # lazy for start-up time: sqlite3

    return export(db=db, out=out)


def review_import(*, review: Path, db: Path, out: Path | None = None, exercises: Path | None = None,
                  config: Path | None = None) -> ImportResult:
    """Bring a filled-in review CSV back: returns an ImportResult; totals, reports and class files
    follow. Raises ReviewError (every problem, nothing changed), GradebookBusy, GradebookError."""
    from .batch.review import import_reviews  # lazy for start-up time: sqlite3

    return import_reviews(review=review, db=db, out=out, exercises=exercises, config=config)


def merge(*, shards: list[Path], out: Path, exercises: Path | None = None,
          config: Path | None = None) -> BatchSummary:
    """Combine shards' gradebooks and reports into OUT, check copies across them and write the class
    files; returns a BatchSummary. Raises GradebookError, GradebookBusy, OutputError."""
    from .batch.merge import merge as run  # lazy for start-up time: sqlite3 and multiprocessing

    return run(shards=shards, out=out, exercises=exercises, config=config)
