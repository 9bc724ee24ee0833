"""The operations cvgrader offers, as keyword-only functions; the CLI is a thin layer over these."""

from __future__ import annotations

import json
import sys
import tempfile
import traceback
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING, Any

from cvgrader.core.errors import CvgraderError, ExitCode
from cvgrader.outputs import gradescope_package as gradescope
from cvgrader.grading import identity
from cvgrader.io import paths
from cvgrader.io.answers_file import AnswersFile, AnswersFileError, read_answers
from cvgrader.api.checks import CheckReport, check_sets, codequality
from cvgrader.spec.soundness import DRAWS
from cvgrader.io.course import Course, CourseConfigError, LmsSettings, load_course
from cvgrader.spec.extensions import ExtensionError, load_extensions
from cvgrader.spec.bank import Bank, load_bank
from cvgrader.api.assignment import Assignment, AnswersError, KeyEntry, Sheet
from cvgrader.grading.submission import unusable_submission

from cvgrader.core.model import Exercise
from cvgrader.io.paths import assignment_title, display_path
from cvgrader.core.results import GradedSubmission
from cvgrader.grading.reveal import apply_reveal
from cvgrader.spec.soundness import VariantCheck, check_spec
from cvgrader.spec import Problem, SpecError, load_exercise, load_exercises, schema_json
from cvgrader.outputs import platforms, safety
from cvgrader.outputs.writers import STDOUT, WRITERS, OutputError, OutputOptions, Writer
from cvgrader.core.registry import Registry
from cvgrader.io.roster import RosterError, read_roster
from cvgrader.spec.skeleton import SkeletonError, write_skeleton
from cvgrader.outputs.gradescope_package import GradescopeError
from cvgrader.core.safetext import terminal_text

if TYPE_CHECKING:
    from cvgrader.batch import BatchSummary
    from cvgrader.batch.cluster import DaskSettings
    from cvgrader.batch.regrade import RegradeResult
    from cvgrader.batch.review import ImportResult
    from cvgrader.outputs.kit import KitCheck
    from cvgrader.outputs.preview import SpecPreview

__all__ = ["AnswersError", "AnswersFileError", "Assignment", "CheckReport", "CourseConfigError", "CvgraderError",
           "ExitCode", "ExtensionError", "GradescopeError", "KeyEntry", "LmsSettings", "NewSpec", "OutputError",
           "Release", "RosterError", "RosterSheets", "Sheet", "SkeletonError", "SpecError", "ValidationResult",
           "VariantCheck", "answers_schema", "below", "check", "check_variants", "codequality_json", "exercise_sets",
           "grade", "graded_student", "gradescope_build", "gradescope_run", "key", "kit_check", "load_assignment",
           "merge", "new_spec", "platform_failure", "preview", "preview_pages", "regrade", "release",
           "review_export", "review_import", "roster_ids", "roster_sheets", "schema", "sheet", "submit", "validate",
           "write_outputs"]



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
    if any(root.glob("*.yaml")) or not root.is_dir():
        return [root]
    # A folder with no specs, in it or below it, is reported as such by load_exercises: a CI gate
    # on a mistyped path must fail, not pass on nothing.
    return sorted(folder for folder in root.iterdir() if folder.is_dir() and any(folder.glob("*.yaml"))) or [root]


def validate(*, exercises: Path | None = None, config: Path | None = None) -> ValidationResult:
    """Load every spec under `exercises` (default: the bundled bank) and collect every problem.

    Where the course's reveal policy hides the key (or a spec's own `reveal: feedback` does), feedback
    that writes out the key without being marked `reveals_key: true` is a problem too.

    Raises CourseConfigError or ExtensionError when the course config or its extensions are unusable.
    """
    from cvgrader.spec.leaks import key_leaks  # lazy for start-up: it solves every spec

    course = load_course(config)
    load_extensions(course)
    loaded: list[Exercise] = []
    problems: list[Problem] = []
    hides = course.reveal.expected != "always"
    for folder in exercise_sets(exercises):
        found, trouble = load_exercises(folder)
        loaded += found
        problems += trouble
        for exercise in found:
            problems += key_leaks(exercise, course_hides_key=hides)
    return ValidationResult(loaded, problems)


def load_assignment(*, exercises: Path | None = None, course: Course | None = None,
                    templates: Path | None = None) -> Bank:
    """The Bank of one assignment folder (default: the bundled Assignment 1), with the course's
    extensions loaded first. Raises SpecError for a broken bank, ExtensionError for a broken extension."""
    return load_bank(exercises, course, templates=templates)


def key(*, exercises: Path | None = None, student: str | None = None, config: Path | None = None) -> list[KeyEntry]:
    """Each exercise's exact expected answer; with `student`, for that student's own numbers."""
    return Assignment.load(exercises=exercises, config=config).key(student)


def sheet(*, student: str, exercises: Path | None = None, config: Path | None = None, format: str = "md") -> Sheet:
    """A student's personal assignment (their numbers in every prompt) and their answers.yaml template."""
    return Assignment.load(exercises=exercises, config=config).sheet(student, format=format)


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
           writers: Registry[Writer] = WRITERS, student: str | None = None,
           environ: Mapping[str, str] | None = None, extra: Mapping[str, Any] | None = None,
           force: bool = False, instructor: bool = False, now: datetime | None = None,
           attempts_used: int | None = None) -> GradedSubmission:
    """Grade an answers file against an assignment and write each output asked for.

    `outputs` maps a writer's name (html, json, table, junit, gradescope, summary, annotations,
    classroom, or a course's own) to a destination: a path, or "-" for standard output. With a
    course config that turns variants on, each answer is graded against the student's own
    numbers. Who is graded: `student` when given, else the platform identity found in `environ`
    (GitHub Actions), else the answers file's `student:`. `extra` reaches the writers (e.g.
    Gradescope notes). With `instructor` (an instructor's own run, never one whose outputs a student
    sees), the JSON also names the classmates whose numbers a wrong answer is right for; the
    returned submission always holds them (ItemResult.matches_variant_of).

    What the outputs show of the key follows the course's reveal policy at `now` (default: the
    real clock) for a student who has used `attempts_used` attempts (cvgrader.grading.reveal.apply_reveal),
    except in an `instructor` run; the returned submission is what the outputs show.

    Returns the graded submission (an item cvgrader failed to grade has status error). Raises
    AnswersFileError for an unusable answers file or one whose `student:` is not the student
    graded, SpecError for a broken bank, CourseConfigError for a broken course config,
    ExtensionError for a broken extension, OutputError for a destination that would overwrite the
    answers or go through a symlink, or over (or onto the end of) a file that output's writer does
    not recognise as its own earlier output (unless `force`; the platform's own step files are
    always added to).
    """
    outputs = dict(outputs or {})
    safety.check_destinations(outputs, answers, writers, force=force, platform_files=safety.platform_files(environ or {}))
    answers_file = read_answers(answers)
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    who = graded_student(answers_file, student=student, environ=environ, course=course)
    if course.variants and not who:
        raise AnswersFileError(display_path(answers), None, "this course gives every student their own numbers: "
                               "add your student id to the answers file, e.g. student: jdoe")
    assignment = Assignment.load(exercises=folder, course=course, templates=templates)
    timings: dict[str, float] = {}
    graded = assignment.grade(answers_file.answers, student=who, assignment=answers_file.assignment, timings=timings)
    settings = {"timings": timings, "gradescope": {"visibility": course.gradescope.visibility},
                "annotation_path": platforms.workspace_path(answers, environ or {}), "instructor": instructor,
                **(extra or {})}
    if not instructor:
        graded = apply_reveal(graded, course.reveal, now=now or datetime.now(timezone.utc),
                              attempts_used=attempts_used)
    write_outputs(graded, outputs, OutputOptions(templates=templates, answers_path=answers, lines=answers_file.lines,
                                                 extra=settings), writers=writers)
    return graded


def write_outputs(graded: GradedSubmission, outputs: Mapping[str, Path | str], options: OutputOptions | None = None,
                  *, writers: Registry[Writer] = WRITERS) -> None:
    """Write `graded` with each named writer to its destination ("-": standard output).

    Raises RegistryError for an unknown output format, OutputError for a refused destination,
    OSError when a file cannot be written.
    """
    for name, destination in outputs.items():
        writers[name].write_to(graded, destination, options)




def schema() -> str:
    """The JSON Schema of exercise spec files, as JSON text."""
    return schema_json()


@dataclass(frozen=True, slots=True)
class NewSpec:
    path: Path  # the skeleton written
    problems: list[Problem]  # what validating it found: none for the built-in kinds


def new_spec(*, exercise_id: str, kind: str = "formula", folder: Path = Path("."), force: bool = False,
             config: Path | None = None) -> NewSpec:
    """Write the skeleton of a new spec, FOLDER/ID.yaml, with every field its kind needs, and validate it.

    Raises SkeletonError for an id or kind that cannot be, or an existing file (without `force`),
    CourseConfigError or ExtensionError for a broken course config.
    """
    load_extensions(load_course(config))  # a course's own kinds can have skeletons too
    path = write_skeleton(exercise_id, kind, folder, force=force)
    try:
        load_exercise(path)
    except SpecError as error:
        return NewSpec(path, list(error.problems))
    return NewSpec(path, [])


def preview(*, specs: list[Path], student: str | None = None, config: Path | None = None) -> list[SpecPreview]:
    """Each spec (a folder: each spec in it) as the preview page shows it: the prompt as `student` (or
    every student) sees it, the key, each mistake's value and feedback, the generic detectors that
    apply, three sample variants. A spec that does not load comes back with its problems.

    Raises CourseConfigError or ExtensionError for a broken course config.
    """
    from cvgrader.outputs.preview import preview_spec  # lazy for start-up: Jinja2 and MathML

    course = load_course(config)
    load_extensions(course)
    secret = course.secret if course.variants else None
    files = [file for spec in specs for file in (sorted(spec.glob("*.yaml")) if spec.is_dir() else [spec])]
    return [preview_spec(file, student=student, secret=secret) for file in files]


def preview_pages(previews: list[SpecPreview], output: Path | str) -> dict[str, str]:
    """The pages to write: one page with every spec at `output` (a file, or "-"), or, when `output` is a
    folder, one page per spec in it (ID.html). Returns destination -> HTML."""
    from cvgrader.outputs.preview import render_preview  # lazy for start-up: Jinja2 and MathML

    if str(output) != STDOUT and Path(output).is_dir():
        return {str(Path(output) / f"{item.exercise.id if item.exercise else Path(item.file).stem}.html"):
                render_preview([item]) for item in previews}
    return {str(output): render_preview(previews)}


# --- who is graded ------------------------------------------------------------------------------

def graded_student(answers_file: AnswersFile, *, student: str | None = None, environ: Mapping[str, str] | None = None,
                   course: Course | None = None) -> str | None:
    """The id graded: `student` when the caller binds one, else the platform's (GitHub Actions, from
    `environ`), else the file's `student:`. A file's `student:` never picks the numbers when an
    identity is bound: one that disagrees raises AnswersFileError, since its numbers are another's."""
    course = course or Course()
    who = identity.bound(student) if student else identity.from_github(
        environ or {}, repository_prefix=course.github.repository_prefix)
    if who is None:
        return answers_file.student
    if answers_file.student is not None and answers_file.student != who.student:
        raise AnswersFileError(display_path(answers_file.path), None, (
            f"this answers file says student: {answers_file.student}, but you are graded as {who.student} "
            f"(from {who.source}). Write student: {who.student}, or delete the student: line; if your sheet "
            f"was made for {answers_file.student}, ask your teacher for the sheet of {who.student}."))
    return who.student


# The CI formats that must say something even when nothing could be graded: a platform that finds no
# file (JUnit, the step summary) or a result out of 0 points (Classroom) records nothing for that push.
FAILURE_OUTPUTS = ("junit", "gradescope", "summary", "classroom")


def platform_failure(error: AnswersFileError, *, outputs: Mapping[str, Path | str], answers: Path,
                     exercises: Path | None = None, config: Path | None = None, student: str | None = None,
                     environ: Mapping[str, str] | None = None, force: bool = False,
                     writers: Registry[Writer] = WRITERS) -> list[str]:
    """When an answers file cannot be graded: each CI output asked for (FAILURE_OUTPUTS among `outputs`)
    says why, every exercise unread and 0 of the assignment's points; returns the error annotation to
    print under GitHub Actions. The HTML report, the JSON and the table are not written. Raises
    OutputError for a destination refused as `submit` refuses it, OSError when a file cannot be written."""
    from cvgrader.outputs.writers import github  # lazy for start-up time: only a failed run in CI needs it

    environ = environ or {}
    chosen = {name: destination for name, destination in outputs.items() if name in FAILURE_OUTPUTS}
    folder = exercises if exercises is not None else paths.assignment_dir()
    course = Course()
    bank: list[Exercise] = []
    try:
        course = load_course(config)
        bank = load_assignment(exercises=folder, course=course)
    except (SpecError, CourseConfigError, ExtensionError, OSError):
        pass  # the answers file is the problem reported; its outputs say so out of the points known
    platform = identity.from_github(environ, repository_prefix=course.github.repository_prefix)
    who = identity.bound(student).student if student else platform.student if platform else None
    graded = unusable_submission(bank, str(error), student=who, assignment=folder.name,
                                 title=assignment_title(folder.name))
    safety.check_destinations(chosen, answers, writers, force=force, platform_files=safety.platform_files(environ))
    settings = {"gradescope": {"visibility": course.gradescope.visibility},
                "annotation_path": platforms.workspace_path(answers, environ)}
    write_outputs(graded, chosen, OutputOptions(answers_path=answers, extra=settings), writers=writers)
    if environ.get("GITHUB_ACTIONS") != "true":
        return []
    return [github.command("error", error.message, {"file": Path(error.file).as_posix(), "line": error.line,
                                                    "title": "cvgrade: the answers file cannot be graded"})]


def below(graded: GradedSubmission, percent: float) -> bool:
    """Whether the score is below `percent` of the points (an empty assignment is at 100 %)."""
    return graded.max_score > 0 and graded.score * 100 < percent * graded.max_score


# --- for students' editors, and for exercise repositories ------------------------------------

def answers_schema(*, exercises: Path | None = None, config: Path | None = None) -> str:
    """The JSON Schema of an answers file for one assignment (its ids, part names, value shapes), as JSON text.

    Raises SpecError for a broken bank, CourseConfigError or ExtensionError for a broken course.
    """
    from cvgrader.outputs.answers_schema import answers_schema as build  # lazy for start-up time: only this command needs it

    folder = exercises if exercises is not None else paths.assignment_dir()
    bank = load_assignment(exercises=folder, course=load_course(config))
    return json.dumps(build(bank, assignment=folder.name), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


def check(*, directory: Path | None = None, solutions: Path | None = None, samples: int = 20,
          draws: int = DRAWS, config: Path | None = None) -> CheckReport:
    """Every check an exercise repository's CI runs (see cvgrader.api.checks) on the sets under `directory`
    (default: ./exercises where there is one, else the bundled bank), with keys in `solutions`
    (default: the solutions folder beside the exercises folder, e.g. exercises/../solutions).
    Returns the findings; raises CourseConfigError or ExtensionError for a broken course."""
    load_extensions(load_course(config))
    top = directory if directory is not None else (
        Path("exercises") if Path("exercises").is_dir() else paths.bundled("exercises"))
    folders = exercise_sets(top)
    if solutions is None:
        exercises_root = top.parent if folders == [top] else top
        solutions = exercises_root.parent / "solutions"
    return check_sets(folders, solutions=solutions, samples=samples, draws=draws, secret="cvgrade-check")


def codequality_json(report: CheckReport) -> str:
    """The findings as GitLab Code Quality JSON text."""
    return json.dumps(codequality(report.findings), indent=2, ensure_ascii=False, allow_nan=False) + "\n"


# --- Gradescope -------------------------------------------------------------------------------

def gradescope_build(*, output: Path, exercises: Path | None = None, config: Path | None = None,
                     wheel: Path | None = None, dependencies: Path | None = None, force: bool = False) -> list[str]:
    """Write the Gradescope autograder zip for one assignment folder; returns notes for the instructor.

    The zip carries a cvgrader wheel (`wheel`, or one built from this checkout), the set, and the
    course config with its secret and roster written in; `dependencies`, a folder of wheels, makes
    setup.sh install without a package index. Raises SpecError for a broken set, CourseConfigError
    or ExtensionError for a broken course, GradescopeError when no wheel can be had, OutputError for
    an `output` that is a link or a file other than an autograder zip (unless `force`), OSError when
    a file cannot be read or written.
    """
    safety.check_overwrite(output, what="autograder zip", force=force, recognises=gradescope.is_autograder_zip)
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    load_assignment(exercises=folder, course=course)  # a set that does not load must not reach students
    extra = sorted(dependencies.glob("*.whl")) if dependencies is not None else []
    notes = []
    with tempfile.TemporaryDirectory() as scratch:
        built = wheel if wheel is not None else gradescope.build_wheel(Path(scratch))
        gradescope.build_zip(output, exercises=folder, course=course, wheels=[built, *extra], offline=bool(extra))
    if not extra:
        notes.append("setup.sh installs cvgrader's dependencies from the package index; pass --dependencies DIR "
                     "(pip download -d DIR cvgrader's wheel) to carry them in the zip")
    if course.variants:
        notes.append("the zip holds the variants secret: upload it to Gradescope and share it with no one else")
    if course.gradescope.visibility == "hidden":
        notes.append("gradescope.visibility is hidden: students see no test, and no total, until you change it")
    return notes


# What is true on Gradescope: nothing alerts anyone, but the instructors see this run's output and its cause.
GRADESCOPE_TELL_TEACHER = ("Please tell your teacher: they can see what went wrong in the autograder "
                           "output of this submission. Your submission is kept; you do not need to submit again.")


def gradescope_run(*, root: Path) -> dict[str, Any]:
    """Grade a Gradescope submission: root/submission/answers.yaml into root/results/results.json.

    The student and due date come from root/submission_metadata.json. Returns the results written;
    never raises for a submission: a missing or unusable one gets a results file that says what to do.
    Raises OSError only when results.json itself cannot be written.
    """
    results = root / "results" / "results.json"
    visibility = "visible"
    try:
        package = gradescope.load_package(root)
        course = load_course(package.config)
        visibility = course.gradescope.visibility
        metadata = identity.read_gradescope_metadata(root / "submission_metadata.json",
                                                     field=course.gradescope.student)
        try:
            answers = gradescope.find_answers(root / "submission")
        except gradescope.UnsafeSubmission as refused:
            written = gradescope.failure_results(str(refused), visibility=visibility)
            gradescope.write_results(results, written)
            return written
        if answers is None:
            written = gradescope.failure_results(
                f"Your submission has no {gradescope.ANSWERS_NAME} (or has several): upload your answers file, "
                f"named {gradescope.ANSWERS_NAME}, and submit again.", visibility=visibility)
            gradescope.write_results(results, written)
            return written
        notes = []
        if metadata.late:
            notes.append(f"You submitted after the due date ({metadata.due_date:%Y-%m-%d %H:%M %Z}); cvgrader "
                         "applies no late penalty itself: your course's policy does.")
        if len(metadata.group) > 1:
            notes.append(f"A group submission: graded with the numbers of {metadata.group[0]}.")
        # The platform's own results file: whatever an earlier step left there is replaced.
        submit(answers=answers, exercises=package.exercises, config=package.config, outputs={"gradescope": results},
               student=metadata.student.student, extra={"gradescope": {"visibility": visibility, "notes": notes}},
               force=True)
        return json.loads(results.read_text(encoding="utf-8"))
    except AnswersFileError as error:
        message = f"Your answers file could not be graded: {str(error).rstrip('.')}. Fix it and submit again."
    except (CvgraderError, OSError) as error:  # the package's or the platform's fault, not the student's
        print(terminal_text(f"cvgrader: the autograder is misconfigured: {error}", keep_newlines=True), file=sys.stderr)
        message = ("The autograder could not grade your submission because of its own setup, not because of "
                   f"your answers. {GRADESCOPE_TELL_TEACHER}")
    except Exception:  # noqa: BLE001 - a student must get a results file, never a traceback
        # Gradescope shows standard error to instructors only; the cause may quote a submission.
        print(terminal_text(traceback.format_exc(), keep_newlines=True), file=sys.stderr)
        message = ("The autograder failed while grading, through a fault of its own, not of your answers. "
                   f"{GRADESCOPE_TELL_TEACHER}")
    written = gradescope.failure_results(message, visibility=visibility)
    gradescope.write_results(results, written)
    return written


# --- a whole class (cvgrader.batch) ---------------------------------------------------------------

def grade(*, submissions: list[Path], out: Path, db: Path | None = None, workers: int = 1, policy: str = "best",
          exercises: Path | None = None, config: Path | None = None, templates: Path | None = None,
          shard: tuple[int, int] | None = None, dask: str | DaskSettings | None = None,
          progress: Callable[[int, int], None] | None = None, roster: Path | None = None,
          lms: LmsSettings | None = None, ids: str = "name", now: datetime | None = None, times: Path | None = None,
          times_from: str | None = None) -> BatchSummary:
    """Grade a class's submissions into a gradebook (default OUT/gradebook.sqlite), each student's
    report.html and results.json under OUT/<id>/, and the class files (grades.csv, the LMS exports
    and the class report).

    `workers` processes grade (the parent alone writes); `dask` names a Dask scheduler to send
    chunks to instead (an address, or batch.cluster.DaskSettings with TLS certificates: plain TCP
    only to this machine unless `insecure`, see docs/security.md); `shard` (i, N) grades the i-th of N shares; `roster` (a roster CSV) and
    `lms` (over the course config's [lms]) go to the exports. `ids` says who each submission is:
    "name", its folder's or file's name (a `student:` that disagrees is graded as the name, with
    the name's numbers, and reported), or "file", its `student:`. The reports show what the course's
    reveal policy lets a student see at `now` (default: when the run starts). `times` (a CSV of student,submitted
    with time zones, as an LMS download lists them) or `times_from` (mtime, commit, field, clock; none
    drops a remembered source) says when work was handed in; without either, no work is late and
    the summary says why. The exercises, config, roster and
    settings not given are those the gradebook remembers of its last run (else the bundled
    Assignment 1); the summary's notes say so. Returns the run's BatchSummary. Raises
    DiscoveryError for a missing input, SpecError, CourseConfigError or ExtensionError for an
    unusable bank or course, RosterError, GradebookBusy when another run holds the gradebook,
    OutputError (ClassOutputError: settings an export cannot use), ValueError, DaskError.
    """
    from cvgrader.batch import grade_class  # lazy for start-up time: sqlite3 and multiprocessing

    return grade_class(submissions=submissions, out=out, db=db, workers=workers, policy=policy, exercises=exercises,
                       config=config, templates=templates, shard=shard, dask=dask, progress=progress, roster=roster,
                       lms=lms, default_exercises=paths.assignment_dir(), ids=ids, now=now, times=times,
                       times_from=times_from)


def regrade(*, db: Path, exercises: Path | None = None, config: Path | None = None, write: bool = False,
            out: Path | None = None, roster: Path | None = None, lms: LmsSettings | None = None) -> RegradeResult:
    """Grade every stored answer again (with the exercises the gradebook remembers, unless others are
    given); returns a RegradeResult (whose score changes, by how much, and notes on the exercises
    used). Only with `write` are the results stored and the reports and class files rewritten.
    Raises GradebookBusy, GradebookError, SpecError, CourseConfigError,
    RosterError, OutputError."""
    from cvgrader.batch.regrade import regrade as run  # lazy for start-up time: sqlite3 and multiprocessing

    return run(db=db, exercises=exercises, config=config, write=write, out=out, roster=roster, lms=lms)


def review_export(*, db: Path, out: Path, force: bool = False) -> tuple[Path, Path, int]:
    """Write the review CSV (and a readable .html beside it) of the items that need a person.
    Returns both paths and the number of rows. Raises GradebookError, and
    OutputError for a file at either place that is not an earlier review (unless `force`)."""
    from cvgrader.batch.review import COLUMNS, REVIEW_PAGE_MARK, export  # lazy for start-up time: sqlite3

    header, mark = ",".join(COLUMNS).encode(), REVIEW_PAGE_MARK.encode()
    safety.check_overwrite(out, what="review CSV", force=force,
                           recognises=lambda path: (head := safety.head(path)).startswith(header) or not head)
    safety.check_overwrite(out.with_suffix(".html"), what="review page", force=force,
                           recognises=lambda path: mark in (head := safety.head(path)) or not head)
    return export(db=db, out=out)


def review_import(*, review: Path, db: Path, out: Path | None = None, exercises: Path | None = None,
                  config: Path | None = None, roster: Path | None = None,
                  lms: LmsSettings | None = None) -> ImportResult:
    """Bring a filled-in review CSV back: returns an ImportResult; totals, reports and class files
    follow (with the exercises, roster and exports' settings the gradebook remembers, unless others
    are given). Raises ReviewError (every problem, nothing changed), GradebookBusy, GradebookError,
    RosterError, OutputError."""
    from cvgrader.batch.review import import_reviews  # lazy for start-up time: sqlite3

    return import_reviews(review=review, db=db, out=out, exercises=exercises, config=config, roster=roster, lms=lms)


def merge(*, shards: list[Path], out: Path, exercises: Path | None = None, config: Path | None = None,
          roster: Path | None = None, lms: LmsSettings | None = None) -> BatchSummary:
    """Combine shards' gradebooks and reports into OUT, check copies across them and write the class
    files (with `roster` and `lms`, else those remembered); returns a BatchSummary. Raises
    GradebookError, GradebookBusy, OutputError, RosterError."""
    from cvgrader.batch.merge import merge as run  # lazy for start-up time: sqlite3 and multiprocessing

    return run(shards=shards, out=out, exercises=exercises, config=config, roster=roster, lms=lms)


# --- a roster's sheets and the student kit (cvgrader.outputs.kit) ------------------------------------------

@dataclass(frozen=True, slots=True)
class RosterSheets:
    students: tuple[str, ...]  # in roster order
    folders: dict[str, str]  # student id -> the folder name their files are in (made safe)


def roster_ids(path: Path) -> list[str]:
    """The student ids of a roster: a roster CSV (its `student` column), or a text file with one id a line
    (# starts a comment). Raises RosterError for a roster that cannot be read or names someone twice."""
    if path.suffix.casefold() == ".csv":
        return [entry.student for entry in read_roster(path)]
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise RosterError(f"{display_path(path)}: cannot read the roster: {error}") from None
    ids: list[str] = []
    for number, line in enumerate(lines, 1):
        student = line.strip()
        if student and not student.startswith("#"):
            if student in ids:
                raise RosterError(f"{display_path(path)}:{number}: {student} is listed twice; list each student once")
            ids.append(student)
    if not ids:
        raise RosterError(f"{display_path(path)}: the roster names no student; write one id a line")
    return ids


def roster_sheets(*, roster: Path, out: Path, exercises: Path | None = None, config: Path | None = None,
                  formats: tuple[str, ...] = ("md", "html"), answers_template: bool = True,
                  force: bool = False) -> RosterSheets:
    """Every roster student's sheet (OUT/<id>/sheet.md and sheet.html) and answers.yaml template, in one run:
    the bank is loaded and solved once, each student's numbers substituted into it.

    Raises RosterError, SpecError, CourseConfigError, ExtensionError, OutputError (a file there that
    cvgrader did not write, without `force`; a link), OSError.
    """
    # lazy for start-up time: sheets bring Markdown and MathML, the batch package sqlite3
    from cvgrader.batch.discovery import safe_id
    from cvgrader.outputs.sheets import answers_template as template, sheet_documents
    from cvgrader.outputs.writers.base import atomic_text  # lazy, as above

    students = roster_ids(roster)
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    assignment = Assignment.load(exercises=folder, course=course)
    folders = {student: safe_id(student) for student in students}
    for student in students:
        mine = [v.exercise for v in assignment.variants(student)]
        where = out / folders[student]
        where.mkdir(parents=True, exist_ok=True)
        documents = sheet_documents(mine, student=student, assignment=folder.name, formats=formats)
        for fmt, text in documents.items():
            path = where / f"sheet.{fmt}"
            safety.check_overwrite(path, what="sheet", force=force)
            with atomic_text(path) as stream:
                stream.write(text)
        if answers_template:
            path = where / "answers.yaml"
            safety.check_overwrite(path, what="answers template", force=force, recognises=_is_template)
            with atomic_text(path) as stream:
                stream.write(template(mine, student=student))
    return RosterSheets(tuple(students), folders)


def _is_template(path: Path) -> bool:
    """Whether `path` is still a blank answers template (a filled-in file is a student's work)."""
    from cvgrader.outputs.sheets import is_blank_template  # lazy for start-up time: Markdown and MathML

    return is_blank_template(path)


@dataclass(frozen=True, slots=True)
class Release:
    out: Path
    students: tuple[str, ...]
    folders: dict[str, str]
    bank: Path  # the kit's key-less bank file


def release(*, out: Path, roster: Path, exercises: Path | None = None, config: Path | None = None,
            force: bool = False) -> Release:
    """The student kit: per roster student OUT/<id>/sheet.md, sheet.html and answers.yaml, and OUT/exercises/,
    a key-less bank (ids, titles, part names, answer types and shapes, option ids) with which
    `cvgrade submit --exercises OUT/exercises` checks that an answers file can be read, but never
    whether it is right. Nothing in the kit holds a formula, a mistake, a solution, a key value or
    the course secret.

    Raises RosterError, SpecError, CourseConfigError, ExtensionError, OutputError, OSError.
    """
    # lazy for start-up time: only release needs these
    from cvgrader.batch.discovery import safe_id
    from cvgrader.outputs.kit import kit_bank, write_kit_bank

    if any(safe_id(student) == "exercises" for student in roster_ids(roster)):
        raise OutputError("a student's id is 'exercises', the name of the kit's bank folder; give that student "
                          "another id in the roster")
    course = load_course(config)
    folder = exercises if exercises is not None else paths.assignment_dir()
    made = roster_sheets(roster=roster, out=out, exercises=folder, config=config, force=force)
    assignment = Assignment.load(exercises=folder, course=course)
    # Shapes, part names and option ids are everyone's: the first student's variant stands for all.
    mine = assignment.variants(made.students[0])
    data = kit_bank([(v.exercise, v.solution) for v in mine], assignment=folder.name, title=assignment.title)
    return Release(out, made.students, made.folders, write_kit_bank(out / "exercises", data))


def kit_check(*, answers: Path, exercises: Path) -> KitCheck:
    """Check an answers file against a kit's key-less bank: whether every answer can be read and has the
    right shape and part names (cvgrader.outputs.kit.KitCheck); it cannot tell right from wrong. Raises
    AnswersFileError for an unusable answers file, KitError for an unusable kit."""
    from cvgrader.outputs.kit import check_answers, load_kit  # lazy for start-up time: only a kit's check needs it

    return check_answers(load_kit(exercises), read_answers(answers))
