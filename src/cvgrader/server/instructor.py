"""The instructor's pages: the live class table, the batch gradebook and its files, answer groups to grade."""

from __future__ import annotations

from typing import TYPE_CHECKING

from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import FileResponse, RedirectResponse, Response
from starlette.routing import Route

from cvgrader import api
from cvgrader.batch.gradebook import Gradebook
from cvgrader.batch.review import ReviewRow, pending
from cvgrader.server import pages
from cvgrader.server.gradebook import GRADEBOOK_FILE, gradebook_folder, write_gradebook
from cvgrader.server.groups import answer_groups, apply_group_grades
from cvgrader.server.store import Session, counted_check

if TYPE_CHECKING:
    from cvgrader.server.app import ServerState

# The class files an instructor may download from an assignment's gradebook folder, and their types.
DOWNLOADS = {"class-report.html": "text/html", "grades.csv": "text/csv", "canvas.csv": "text/csv",
             "moodle.csv": "text/csv", "blackboard.tsv": "text/tab-separated-values", "review.csv": "text/csv",
             "review.html": "text/html"}


def require_instructor(request: Request) -> Session:
    session = pages.require(request)
    if not session.instructor:
        raise HTTPException(403, "This page is for the course's instructors.")
    return session


async def class_table(request: Request) -> Response:
    """Per assignment, each student's counted score on every item and their total, as they work; the files."""
    session = require_instructor(request)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    by_student: dict[str, dict[str, list]] = {}
    for check in state.store.checks(None, chosen.id):
        by_student.setdefault(check.student, {}).setdefault(check.exercise, []).append(check)
    students = sorted(set(by_student) | set(state.bank.students or ()))
    policy = state.bank.course.attempts.counts
    rows = []
    for student in students:
        counted = {exercise.id: counted_check(by_student.get(student, {}).get(exercise.id, []), policy)
                   for exercise in chosen.exercises}
        rows.append({"student": student, "counted": counted,
                     "total": sum(check.score for check in counted.values() if check is not None)})
    folder = gradebook_folder(state.settings, chosen.id)
    files = [name for name in DOWNLOADS if (folder / name).is_file()]
    return pages.html(request, "class.html.j2", session=session, assignment=chosen, rows=rows, files=files,
                      folder=str(folder), max_total=sum(exercise.points for exercise in chosen.exercises),
                      summary=request.query_params.get("updated"),
                      lti_scores={row["student"]: row for row in state.store.lti_scores(chosen.id)}
                      if state.lti is not None else None)


async def update_gradebook(request: Request) -> Response:
    """Grade every student's counted answers into the batch gradebook, and write its class files and review queue."""
    session = require_instructor(request)
    await pages.checked_form(request, session)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    folder = gradebook_folder(state.settings, chosen.id)

    def update() -> int:
        summary = write_gradebook(store=state.store, bank=state.bank, settings=state.settings, assignment=chosen.id)
        _, _, waiting = api.review_export(db=folder / GRADEBOOK_FILE, out=folder / "review.csv", force=True)
        return summary.graded

    try:
        graded = await run_in_threadpool(update)
    except FileNotFoundError:
        return pages.message(request, "Nothing to grade yet", "No student has checked an answer yet.", status=409,
                             session=session)
    except Exception as error:  # noqa: BLE001 - a gradebook another run holds, a broken export: said, not a traceback
        return pages.message(request, "The gradebook was not updated", str(error), status=409, session=session)
    return RedirectResponse(f"/instructor/{chosen.id}?updated={graded}", status_code=303)


async def download(request: Request) -> Response:
    require_instructor(request)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    name = request.path_params["name"]
    path = gradebook_folder(state.settings, chosen.id) / name
    if name not in DOWNLOADS or not path.is_file():
        raise HTTPException(404)
    return FileResponse(path, media_type=DOWNLOADS[name], filename=name)


async def groups_page(request: Request) -> Response:
    """One question's answers, grouped by how each was read, each group with a score and comment for all its members."""
    session = require_instructor(request)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    exercise = chosen.exercise(request.path_params["exercise"])
    if exercise is None:
        raise HTTPException(404)
    found = answer_groups(state.store, state.bank, chosen.id, exercise.id)
    return pages.html(request, "groups.html.j2", session=session, assignment=chosen, exercise=exercise,
                      groups=found, notice=request.query_params.get("graded"))


async def grade_group(request: Request) -> Response:
    """Give one answer group a score and comment; every member's gradebook entry follows."""
    session = require_instructor(request)
    form = await pages.checked_form(request, session)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    exercise = chosen.exercise(request.path_params["exercise"])
    if exercise is None:
        raise HTTPException(404)
    folder = gradebook_folder(state.settings, chosen.id)
    found = answer_groups(state.store, state.bank, chosen.id, exercise.id)
    group = next((group for group in found if group.id == form.get("group")), None)
    if group is None:
        raise HTTPException(409, "That group has changed since the page was loaded: reload it and grade again.")
    try:
        score = float(str(form.get("score", "")))
    except ValueError:
        score = -1.0
    if not 0 <= score <= group.max_score:
        return pages.message(request, "Score out of range", f"Give a score from 0 to {group.max_score:g} points.",
                             status=400, session=session)
    comment = str(form.get("comment", "")).strip()[:2000]
    state.store.grade_group(chosen.id, exercise.id, group.part, group.reading, score=score, comment=comment)
    # The gradebook, once written, follows at once; before that, the grade waits for its first writing.
    await run_in_threadpool(lambda: apply_group_grades(store=state.store, bank=state.bank, assignment=chosen.id,
                                                       db=folder / GRADEBOOK_FILE, out=folder))
    return RedirectResponse(f"/instructor/{chosen.id}/groups/{exercise.id}?graded={len(group.members)}#group-{group.id}",
                            status_code=303)


async def review_queue(request: Request) -> Response:
    """What waits for a person in the gradebook (free text, undecided answers, grader faults, answers right for
    a classmate's numbers), as `cvgrade review export` lists it, with a link to each question's groups."""
    session = require_instructor(request)
    state: ServerState = request.app.state.server
    chosen = pages.assignment_of(request)
    db = gradebook_folder(state.settings, chosen.id) / GRADEBOOK_FILE

    def read() -> list[ReviewRow] | None:
        try:
            with Gradebook.open(db, write=False, create=False) as book:
                return pending(book, book.meta("policy") or "last")
        except FileNotFoundError:
            return None

    rows = await run_in_threadpool(read)
    return pages.html(request, "review.html.j2", session=session, assignment=chosen, rows=rows)


def routes() -> list[Route]:
    return [Route("/instructor/{assignment}", class_table),
            Route("/instructor/{assignment}/gradebook", update_gradebook, methods=["POST"]),
            Route("/instructor/{assignment}/files/{name}", download),
            Route("/instructor/{assignment}/review", review_queue),
            Route("/instructor/{assignment}/groups/{exercise}", groups_page, methods=["GET"]),
            Route("/instructor/{assignment}/groups/{exercise}", grade_group, methods=["POST"])]
