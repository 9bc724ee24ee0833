"""Grading a class: discover, skip what the gradebook has, grade the rest (in processes or on a Dask cluster),
store each submission in one transaction, check copies, and write every report and class file."""

from __future__ import annotations

import dataclasses
import itertools
import json
import multiprocessing
import sys
import threading
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from cvgrader import __version__
from cvgrader.io.answers_file import AnswersFileError, read_answers
from cvgrader.grading.copies import explained_by_mistakes, right_for
from cvgrader.io.course import LmsSettings
from cvgrader.core.results import Status
from cvgrader.outputs.writers import OutputError, OutputOptions
from cvgrader.batch import copyindex
from cvgrader.batch.cluster import DaskSettings, check_trust, checked, guarded, open_client
from cvgrader.batch.classexport import (check_class_outputs, class_files, class_output_notes, class_results, write_class_outputs,
                          write_if_changed)
from cvgrader.batch.discovery import Submission, discover, in_shard, one_spelling
from cvgrader.batch.gradebook import Attempt, Gradebook, choose
from cvgrader.batch.grader import GRADED, Grader, Outcome, Setup, inputs_hash, item_rows, render, varies, with_lateness, with_reviews_and_matches
from cvgrader.batch.misnamed import misnamed, unknown_exercises
from cvgrader.batch.times import describe_label
from cvgrader.batch.settings import ClassExport, Options, class_export, memory, memory_at, remembered_lms, settings_for

Progress = Callable[[int, int], None]
REPORT, RESULTS = "report.html", "results.json"


@dataclass(frozen=True, slots=True)
class BatchSummary:
    """What a run did, for the closing summary."""

    out: Path
    db: Path
    found: int  # submissions found (in this shard)
    graded_now: int  # graded in this run; the rest the gradebook had
    graded: int  # students whose counted attempt is graded
    failed: tuple[tuple[str, str, str], ...]  # (student, source, reason) of students with nothing gradable
    mean: float | None  # of the counted scores, after late penalties (what the LMS exports hold)
    max_score: float
    hardest: tuple[tuple[str, float], ...]  # (exercise, mean fraction of its points), hardest first
    outputs: tuple[Path, ...]  # the class-level files
    id_warnings: tuple[str, ...] = ()
    item_errors: int = 0  # items cvgrader failed to grade (status error), in counted attempts
    errors: int = 0  # students whose submission cvgrader failed on as a whole (status error)
    notes: tuple[str, ...] = ()
    memo: tuple[int, int] = (0, 0)  # item results remembered, graded: hits and misses in this process
    off_roster: tuple[str, ...] = ()  # students with a submission whom the roster does not list: in no LMS export
    absent: tuple[str, ...] = ()  # roster students with no submission: a blank grade in the LMS exports
    mean_before_penalties: float | None = None
    lateness: Lateness | None = None  # what the deadline did to the counted grades; None without a deadline
    misnamed: tuple[str, ...] = ()  # answers under part names their questions lack, e.g. "ann 1b 'diference' (did you mean…)"
    unknown_exercises: tuple[str, ...] = ()  # students with answers to exercises the assignment does not have


@dataclass(frozen=True, slots=True)
class Lateness:
    """What a deadline did to a class's counted grades, and where the times that decided it came from."""

    due: str  # the deadline as written for people
    late: tuple[tuple[str, int, float], ...]  # (student, days late, penalty) of counted attempts, latest first
    sources: tuple[str, ...]  # the sources of the late students' times, in words
    untimed: tuple[str, ...]  # graded students whose time no named source gives: nothing is taken off them
    named: bool  # whether the run named a source of times at all


def chunked(items: Sequence[Any], size: int) -> list[list[Any]]:
    return [list(items[start:start + size]) for start in range(0, len(items), size)]


# --- grading in other processes: one Grader per process, made once --------------------------------

_GRADER: Grader | None = None


def _grader_for(setup: Setup) -> Grader:
    """This process's grader for `setup`, made again when the specs or the course config have changed."""
    global _GRADER
    if _GRADER is None or _GRADER.setup != setup or _GRADER.inputs != inputs_hash(setup):
        _GRADER = Grader(setup)
    return _GRADER


# A Dask worker may run tasks in threads of one process: they share the grader's memory of the class.
_GRADING = threading.Lock()


def grade_chunk(setup: Setup, chunk: list[Submission]) -> list[Outcome]:
    """Grade a chunk of submissions in this process (a pool's worker, or a Dask worker)."""
    with _GRADING:
        grader = _grader_for(setup)
        return [grader.grade(submission) for submission in chunk]


def _pool_chunk(arguments: tuple[Setup, list[Submission]]) -> list[Outcome]:
    return grade_chunk(*arguments)


def _serial(grader: Grader, todo: Sequence[Submission]) -> Iterator[list[Outcome]]:
    for submission in todo:
        yield [grader.grade(submission)]


def _windowed(submit: Callable[[list[Submission]], Any], result: Callable[[Any], list[Outcome]],
              chunks: list[list[Submission]], window: int) -> Iterator[list[Outcome]]:
    """Each chunk's outcomes, in order, with at most `window` chunks sent ahead: the parent stores
    more slowly than the workers grade, and their reports would pile up in its memory."""
    pending: deque[Any] = deque()
    ahead = iter(chunks)
    for chunk in itertools.islice(ahead, window):
        pending.append(submit(chunk))
    while pending:
        done = result(pending.popleft())
        chunk = next(ahead, None)
        if chunk is not None:
            pending.append(submit(chunk))
        yield done


def _can_fork() -> bool:
    """Whether worker processes may be forked (and so inherit what this one has loaded): not on
    macOS, where forking a process that has started threads is unsafe."""
    return "fork" in multiprocessing.get_all_start_methods() and sys.platform != "darwin"


def _pool(setup: Setup, todo: Sequence[Submission], workers: int) -> Iterator[list[Outcome]]:
    # Forked workers start with the parent's loaded bank and solved keys; elsewhere they load their own.
    method = "fork" if _can_fork() else "spawn"
    size = max(1, min(32, len(todo) // (workers * 4) or 1))
    with multiprocessing.get_context(method).Pool(workers) as pool:
        # In order, so the gradebook's rows come out the same whatever the number of workers.
        yield from _windowed(lambda chunk: pool.apply_async(_pool_chunk, ((setup, chunk),)),
                             lambda pending: pending.get(), chunked(todo, size), 3 * workers)


def _dask(setup: Setup, todo: Sequence[Submission], settings: DaskSettings) -> Iterator[list[Outcome]]:
    def batches() -> Iterator[list[Outcome]]:
        with open_client(settings) as client:
            workers = max(1, len(client.scheduler_info().get("workers", {})))
            size = max(1, min(64, len(todo) // (workers * 4) or 1))

            def send(chunk: list[Submission]) -> Any:
                return chunk, client.submit(grade_chunk, setup, chunk, pure=False)

            def collect(pending: Any) -> list[Outcome]:
                chunk, future = pending
                outcomes = future.result()
                future.release()
                return checked(chunk, outcomes, settings)

            yield from _windowed(send, collect, chunked(todo, size), 3 * workers)

    return guarded(settings, batches)


# --- the run ----------------------------------------------------------------------------------------

def grade_class(*, submissions: Sequence[Path], out: Path, exercises: Path | None = None, db: Path | None = None,
                workers: int = 1, policy: str = "best", config: Path | None = None, templates: Path | None = None,
                shard: tuple[int, int] | None = None, dask: str | DaskSettings | None = None,
                progress: Progress | None = None,
                roster: Path | None = None, lms: LmsSettings | None = None,
                default_exercises: Path | None = None, ids: str = "name",
                now: datetime | None = None, times: Path | None = None,
                times_from: str | None = None) -> BatchSummary:
    """Grade every submission under `submissions` into the gradebook and `out` (see the module).

    The students' reports show what the course's reveal policy lets them see at `now` (default:
    when the run starts); the grades never depend on it. `times` (a CSV of student,submitted, as
    an LMS download lists them) or `times_from` (one of times.FROM) names where submission times
    come from; without either (nor one remembered), no work is late, and the summary says why.

    `exercises`, `config`, `roster` (a roster CSV) and `lms` (the exports' settings) not given are
    those this gradebook remembers of its last run, else `default_exercises` and the working
    directory's course config; what is used is remembered for the next run, and the summary's
    notes say what was taken from the gradebook.

    Raises DiscoveryError for a missing input, SpecError, CourseConfigError or ExtensionError for
    an unusable bank or course, RosterError for an unusable roster, ClassOutputError for settings
    an export cannot use, GradebookBusy when another run holds the gradebook, OutputError for an
    output behind a link, ValueError when there are no exercises to grade with, DaskError for a
    Dask cluster refused by the trust policy, unreachable or failing (cluster.DaskSettings).
    """
    db = db if db is not None else out / "gradebook.sqlite"
    remembered = memory_at(db)
    chosen = settings_for(remembered, Options(exercises, config, templates, roster, lms or LmsSettings(), times,
                                              times_from), default_exercises=default_exercises)
    if ids not in ("name", "file"):
        raise ValueError(f"ids must be 'name' or 'file', not {ids!r}")
    setup = dataclasses.replace(chosen.setup, ids=ids, shown_at=now or chosen.setup.shown_at)
    grader = _grader_for(setup)
    export = class_export(grader, chosen.lms)
    check_class_outputs(export.results(grader, ()))
    if dask:
        check_trust(dask if isinstance(dask, DaskSettings) else DaskSettings(dask))  # before anything is graded
    found = discover(submissions, exclude=(out, db.parent))
    found = one_spelling(found, export.roster.entries if export.roster is not None else ())
    if shard is not None:
        found = [submission for submission in found if in_shard(submission, *shard)]
    out.mkdir(parents=True, exist_ok=True)
    notes: list[str] = list(chosen.notes)
    with Gradebook.open(db) as book:
        previous = book.meta("spec_hash")
        if previous is not None and previous != grader.spec_hash and not chosen.moved:
            notes.append("the exercises changed since this gradebook's last run: earlier attempts were graded with "
                         "the old ones; run cvgrade regrade to grade them again")
        book.set_meta(assignment=grader.assignment, spec_hash=grader.spec_hash, policy=policy,
                      **chosen.to_remember(), **({"shard": f"{shard[0]}/{shard[1]}"} if shard else {}))
        known = book.known()
        todo = []
        for submission in found:
            key = (submission.name, submission.key())
            if key not in known:  # nor twice in one run, where a file is named twice
                known.add(key)
                todo.append(submission)
        if dask:
            batches: Iterable[list[Outcome]] = _dask(setup, todo, dask if isinstance(dask, DaskSettings)
                                                     else DaskSettings(dask))
        elif workers > 1 and len(todo) > 1:
            batches = _pool(setup, todo, workers)
        else:
            batches = _serial(grader, todo)
        done = 0
        if progress:
            progress(0, len(todo))
        for batch in batches:
            for outcome in batch:
                store(book, outcome, out, policy)
            done += len(batch)
            if progress:
                progress(done, len(todo))
        retimed = retime(book, grader, found, out, policy)
        marked = check_copies(book, grader, policy, workers=1 if dask else workers)
        refreshed = list(retimed)
        for attempt in book.counted(policy).values():
            if attempt.status != GRADED:
                continue
            if not _has_reports(out, attempt.student):
                refresh(book, grader, attempt, out)
                refreshed.append(attempt)
            elif attempt.id in marked:  # new copy-check marks: the gradebook has them, the class files follow
                refreshed.append(attempt)
        # Nothing new: the class files stand as they are (a second run changes nothing, not even a file's
        # time), unless the exports' roster or settings changed.
        unchanged = not todo and not refreshed and all(path.is_file() for path in class_files(out)) \
            and remembered.get("exports") == export.key
        summary = summarise(book, grader, out, db, policy, len(found), len(todo), notes, write=not unchanged,
                            export=export)
    return summary


def retime(book: Gradebook, grader: Grader, found: Sequence[Submission], out: Path, policy: str) -> list[Attempt]:
    """Give every attempt the time, days late and penalty the run's source of times says, where they differ
    from what the gradebook holds (a times file given or changed since, a source named or dropped): a
    student's grade follows the source the instructor names now. Returns the attempts changed; the
    counted ones' reports are written again. An attempt whose file is not among `found` keeps its time
    unless the source needs no file (a times file, or none); the run's clock retimes nothing."""
    source = grader.times
    if source.kind == "clock":
        return []  # this run's clock says when the work it grades now arrived, nothing of earlier attempts
    by_key: dict[tuple[str, str], Submission] | None = None  # made when needed: it reads every file again
    changed = []
    counted = {attempt.id for attempt in book.counted(policy).values()}
    for attempt in book.attempts():
        if source.kind in ("file", "none"):
            submission = Submission(attempt.name, Path(attempt.source), attempt.source)
        elif attempt.submitted_from == source.label:
            continue  # graded by this source: its time stands (a clock's, a commit's, a field's)
        else:
            if by_key is None:
                by_key = {(submission.name, submission.key()): submission for submission in found}
            submission = by_key.get((attempt.name, attempt.file_hash))
            if submission is None:
                continue
        declared = None
        if source.kind == "field" and attempt.status == GRADED:
            try:
                declared = read_answers(submission.answers).submitted
            except AnswersFileError:
                declared = None
        when, how, late, penalty = grader.lateness(attempt.student, submission, declared)
        if how == "none" and attempt.submitted_from == "none":
            continue  # nothing said then, nothing now: its ordering time stands
        if how == "none":
            when = attempt.submitted  # keeps the order of attempts it had
        if (how, late, penalty) == (attempt.submitted_from, attempt.late_days, attempt.penalty) \
                and (source.kind != "file" or when == attempt.submitted):
            continue
        with book.transaction() as db:
            db.execute("UPDATE attempts SET submitted = ?, submitted_from = ?, late_days = ?, penalty = ?, score = ? "
                       "WHERE id = ?", (when.isoformat(), how, late, penalty, attempt.raw_score * (1 - penalty),
                                        attempt.id))
        updated = book.attempt(attempt.id)
        assert updated is not None
        changed.append(updated)
    now_counted = book.counted(policy)
    for attempt in changed:
        if attempt.status == GRADED and (attempt.id in counted or now_counted.get(attempt.student) == attempt):
            refresh(book, grader, attempt, out)
    return changed


def store(book: Gradebook, outcome: Outcome, out: Path, policy: str) -> None:
    """One submission into the gradebook, in one transaction; its reports are written inside it when
    it is the student's counted attempt, so a run killed in between grades it again next time."""
    with book.transaction() as db:
        attempt_id = book.insert(db, outcome.stored)
        counted = choose(book.attempts(outcome.stored.student), policy)
        if counted.id == attempt_id and outcome.html is not None and outcome.json is not None:
            write_reports(out, outcome.stored.student, outcome.html, outcome.json)


def student_folder(out: Path, student: str) -> Path:
    folder = out / student
    if folder.is_symlink():
        raise OutputError(f"{folder} is a symbolic link; cvgrader does not write through links")
    folder.mkdir(exist_ok=True)
    return folder


def write_reports(out: Path, student: str, html: str, json_text: str) -> None:
    folder = student_folder(out, student)
    write_if_changed(folder / REPORT, html)
    write_if_changed(folder / RESULTS, json_text)


def _has_reports(out: Path, student: str) -> bool:
    return (out / student / REPORT).is_file() and (out / student / RESULTS).is_file()


def stored_answers(book: Gradebook, attempt_id: int) -> dict[str, Any]:
    """The raw answers of an attempt, as the answers file held them."""
    return {exercise: json.loads(raw) for exercise, raw in
            book.db.execute("SELECT exercise, raw FROM items WHERE attempt = ?", (attempt_id,)) if raw != "null"}


def regraded(book: Gradebook, grader: Grader, attempt: Attempt) -> tuple[Any, dict[str, Any]]:
    """An attempt graded again from its stored answers, with its reviews and copy-check notes applied."""
    answers = stored_answers(book, attempt.id)
    graded = grader.grade_answers(answers, student=attempt.drawn_for, assignment=None)
    matches = {exercise: tuple(json.loads(found)) for exercise, found in
               book.db.execute("SELECT exercise, matches FROM items WHERE attempt = ?", (attempt.id,))}
    graded = with_reviews_and_matches(graded, book.reviews(attempt.id), matches)
    return dataclasses.replace(graded, warnings=attempt.warnings), answers


def refresh(book: Gradebook, grader: Grader, attempt: Attempt, out: Path | None, *, stamp: bool = False,
            done: tuple[Any, dict[str, Any]] | None = None) -> float:
    """Grade an attempt again from the gradebook (or take `done`, what `regraded` returned), store its
    results and, with `out`, rewrite its reports. Returns its new score (after any late penalty).
    With `stamp`, the attempt is marked as graded by this cvgrader and these specs (a regrade)."""
    graded, answers = done if done is not None else regraded(book, grader, attempt)
    score = graded.score * (1 - attempt.penalty)
    with book.transaction() as db:
        book.replace_results(db, attempt.id, item_rows(graded, answers), grader.part_rows(graded))
        db.execute("UPDATE attempts SET raw_score = ?, score = ? WHERE id = ?", (graded.score, score, attempt.id))
        if stamp:
            db.execute("UPDATE attempts SET spec_hash = ?, cvgrader_version = ? WHERE id = ?",
                       (grader.spec_hash, __version__, attempt.id))
        if out is not None:
            shown = with_lateness(graded, attempt.late_days, attempt.penalty)
            html, json_text = render(grader.shown(shown), OutputOptions(templates=grader.setup.templates, renderer=grader.renderer))
            write_reports(out, attempt.student, html, json_text)
    return score


# --- copy checks ------------------------------------------------------------------------------------

def class_index(book: Gradebook, grader: Grader) -> copyindex.ClassIndex:
    """The fingerprints of the class's right answers: every student graded, and the roster's others
    (computed once, then kept in the gradebook)."""
    index = copyindex.ClassIndex()
    have = set()
    for student, exercise, part, found in book.db.execute(
            "SELECT student, exercise, part, points FROM fingerprints WHERE spec_hash = ?", (grader.spec_hash,)):
        index.add(student, exercise, part, json.loads(found))
        have.add(student)
    drawn = {row[0] for row in book.db.execute("SELECT DISTINCT drawn_for FROM attempts WHERE status = ?", (GRADED,))}
    missing = sorted((drawn | set(grader.roster)) - have)
    if missing:
        with book.transaction() as db:
            for student in missing:
                rows = grader.fingerprint_rows(student)
                book.store_fingerprints(db, student, grader.spec_hash, rows)
                for exercise, part, found in rows:
                    index.add(student, exercise, part, json.loads(found))
                index.students.add(student)
    return index


@dataclass(frozen=True, slots=True)
class _CopyWork:
    """One counted attempt's wrong answers to varying exercises, as the gradebook holds them."""

    attempt: int
    drawn_for: str
    items: tuple[tuple[str, Any, str], ...]  # (exercise, raw answer, matches stored before)
    probes: Mapping[str, Mapping[str, Any]]  # exercise -> part -> the answer's cell ranges


def check_copies(book: Gradebook, grader: Grader, policy: str, *, workers: int = 1) -> set[int]:
    """Mark each counted wrong answer that is right for a classmate's numbers. Returns the attempts
    whose marks changed. Exercises whose answers have no numbers (products, formulas) are not checked,
    nor answers a recognised mistake explains or that are right for the student's own numbers.

    With `workers` > 1 (where processes fork), the exact checks of the index's candidates, which
    cost as much as a tenth of the class's grading, run in that many processes."""
    if not grader.secret:
        return set()
    index = class_index(book, grader)
    specs = {exercise.id: exercise for exercise in grader.bank if varies(exercise)}
    work = [found for attempt in book.counted(policy).values() if attempt.status == GRADED
            for found in [_copy_work(book, attempt, specs)] if found.items]
    found: list[tuple[str, int, str]] = []
    if workers > 1 and len(work) > workers and _can_fork():
        global _COPY_CHECK
        _COPY_CHECK = (grader, index, specs)  # inherited by the forked workers, not pickled
        try:
            with multiprocessing.get_context("fork").Pool(workers) as pool:
                for updates in pool.imap(_copy_updates_of, chunked(work, max(1, len(work) // (workers * 4)))):
                    found += updates
        finally:
            _COPY_CHECK = None
    else:
        found = _copy_updates(grader, index, specs, work)
    if found:
        with book.transaction() as db:
            db.executemany("UPDATE items SET matches = ? WHERE attempt = ? AND exercise = ?", found)
    return {attempt_id for _, attempt_id, _ in found}


_COPY_CHECK: tuple[Grader, copyindex.ClassIndex, dict[str, Any]] | None = None


def _copy_work(book: Gradebook, attempt: Attempt, specs: Mapping[str, Any]) -> _CopyWork:
    probes: dict[str, dict[str, Any]] = {}
    verdicts: dict[str, list[tuple[Status, str | None]]] = {}
    for exercise, part, probe, status, diagnosis in book.db.execute(
            "SELECT exercise, part, probe, status, diagnosis FROM parts WHERE attempt = ?", (attempt.id,)):
        if exercise in specs:
            probes.setdefault(exercise, {})[part] = None if probe is None else tuple(map(tuple, json.loads(probe)))
            verdicts.setdefault(exercise, []).append((Status(status), diagnosis))
    items = tuple((exercise, json.loads(raw) if status != Status.CORRECT.value
                   and not explained_by_mistakes(verdicts.get(exercise, ())) else None, old)
                  for exercise, raw, status, old in book.db.execute(
                      "SELECT exercise, raw, status, matches FROM items WHERE attempt = ?", (attempt.id,)).fetchall()
                  if exercise in specs)
    return _CopyWork(attempt.id, attempt.drawn_for, items, probes)


def _copy_updates_of(work: list[_CopyWork]) -> list[tuple[str, int, str]]:
    assert _COPY_CHECK is not None
    return _copy_updates(*_COPY_CHECK, work)


def _copy_updates(grader: Grader, index: copyindex.ClassIndex, specs: Mapping[str, Any],
                  work: Iterable[_CopyWork]) -> list[tuple[str, int, str]]:
    """(matches as JSON, attempt, exercise) for each item whose classmates' matches changed."""
    theirs: dict[tuple[str, str], Any] = {}

    def variant_of(student: str, exercise: str) -> Any:
        if (student, exercise) not in theirs:
            theirs[student, exercise] = grader.bank.variant(specs[exercise], student, grader.secret)
        return theirs[student, exercise]

    updates = []
    for attempt in work:
        for exercise, answer, old in attempt.items:
            matched: tuple[str, ...] = ()
            if answer is not None:  # a right answer, a recognised mistake, or none, is nobody's copy
                others = (index.candidates(exercise, attempt.probes.get(exercise, {})) or set()) - {attempt.drawn_for}
                own = variant_of(attempt.drawn_for, exercise) if others else None
                if own is not None and not right_for(own.exercise, answer, own.solution, grader.answer_types):
                    matched = tuple(sorted(other for other in others
                                           if right_for(variant_of(other, exercise).exercise, answer,
                                                        variant_of(other, exercise).solution, grader.answer_types)))
            if list(matched) != json.loads(old):
                updates.append((json.dumps(list(matched)), attempt.attempt, exercise))
    return updates


# --- the closing summary ----------------------------------------------------------------------------

def _lateness(grader: Grader, graded: Sequence[Any], attempts: Mapping[str, Attempt]) -> Lateness | None:
    deadline = grader.course.deadline
    if deadline is None:
        return None
    counted = [attempts[record.student] for record in graded if record.student in attempts]
    late = sorted((attempt for attempt in counted if attempt.late_days), key=lambda a: (-a.late_days, a.student))
    return Lateness(
        due=f"{deadline.due:%Y-%m-%d %H:%M %z}", late=tuple((a.student, a.late_days, a.penalty) for a in late),
        sources=tuple(dict.fromkeys(describe_label(attempt.submitted_from) for attempt in late)),
        untimed=tuple(attempt.student for attempt in counted if attempt.submitted_from == "none"),
        # A merged or regraded gradebook's run names no source itself: its attempts say whether one was named.
        named=grader.times.named or any(attempt.submitted_from != "none" for attempt in counted))


HARDEST = 5


def summarise(book: Gradebook, grader: Grader, out: Path, db: Path, policy: str, found: int, graded_now: int,
              notes: Sequence[str] = (), *, write: bool = True, export: ClassExport | None = None) -> BatchSummary:
    """Write the class-level files from the gradebook (unless `write` is off) and sum the run up. The
    exports go with `export`'s roster and settings, by default those the gradebook remembers."""
    export = export if export is not None else class_export(grader, remembered_lms(memory(book)))
    results = class_results(book, grader.bank, policy=policy, assignment=grader.assignment,
                            settings=export.settings, roster=export.roster, title=export.title)
    if write:
        outputs, written_notes = write_class_outputs(results, out, templates=grader.setup.templates)
        notes = (*notes, *written_notes)
        book.set_meta(exports=export.key)
    else:
        outputs = class_files(out)
        notes = (*notes, *class_output_notes(results, templates=grader.setup.templates))
    on_roster = results.roster.entries if results.roster is not None else None
    attempts = book.counted(policy)
    handed_in = {record.student for record in results.records}
    graded = [record for record in results.records if record.graded is not None]
    facility: dict[str, list[float]] = {}
    for record in graded:
        assert record.graded is not None
        for item in record.graded.items:
            if item.max_score:
                facility.setdefault(item.exercise.id, []).append(item.score / item.max_score)
    # Only items someone lost points on: one that the whole class got right is nobody's hardest.
    hardest = sorted(((exercise, sum(values) / len(values)) for exercise, values in facility.items()
                      if sum(values) < len(values)), key=lambda pair: (pair[1], pair[0]))[:HARDEST]
    return BatchSummary(
        lateness=_lateness(grader, graded, attempts),
        misnamed=tuple(entry.describe() for entry in misnamed(book, attempts.values())),
        unknown_exercises=tuple(unknown_exercises(attempts.values())), out=out, db=db, found=found, graded_now=graded_now, graded=len(graded),
        failed=tuple((record.student, record.source, record.reason or record.status.value)
                     for record in results.records if record.graded is None),
        mean=sum(record.score for record in graded) / len(graded) if graded else None,
        mean_before_penalties=sum(record.graded.score for record in graded) / len(graded) if graded else None,
        max_score=results.max_score, hardest=tuple(hardest), outputs=tuple(outputs),
        id_warnings=tuple(f"{record.student}: {record.id_warning}" for record in results.records if record.id_warning),
        item_errors=sum(item.status is Status.ERROR for record in graded for item in record.graded.items),
        errors=sum(record.status.value == "error" for record in results.records),
        notes=tuple(notes), memo=(grader.memo.hits, grader.memo.misses),
        off_roster=tuple(record.student for record in results.records if on_roster is not None
                         and record.student not in on_roster),
        absent=tuple(student for student in on_roster or () if student not in handed_in))
