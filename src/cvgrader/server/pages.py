"""The student's pages: sign-in by link, the overview, an exercise page with its Save and Check, the live preview.

Every handler takes the student from the session, never from the address: an address names an
assignment and an exercise, which every student has, so no address reaches another's work.
"""

from __future__ import annotations

from datetime import datetime, timezone
from typing import TYPE_CHECKING, Any
from urllib.parse import quote

from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, RedirectResponse, Response
from starlette.routing import Route

from cvgrader.io import paths
from cvgrader.server import render, sessions
from cvgrader.server.grader import Assignment, LastCheck
from cvgrader.server.pool import Busy, GraderFailed
from cvgrader.server.store import GRADING, Check, NoAttemptsLeft, Session, counted_check
from cvgrader.server.typed import MAX_TYPED_CHARACTERS, SINGLE
from cvgrader.server.visibility import Attempts

if TYPE_CHECKING:
    from cvgrader.server.app import ServerState

FIELD_PREFIX = "answer:"  # a part's input is named answer:<part> (answer: for a single answer)
STATIC_FILES = {"server.js": "text/javascript", "server.css": "text/css"}


def state_of(request: Request) -> ServerState:
    return request.app.state.server


def html(request: Request, name: str, *, status: int = 200, session: Session | None = None, **values: Any) -> HTMLResponse:
    state = state_of(request)
    body = render.page(name, templates=state.settings.templates, session=session, csrf=session.csrf if session else "",
                       assignments=state.bank.assignments, **values)
    return HTMLResponse(body, status_code=status)


def message(request: Request, title: str, text: str, *, status: int, session: Session | None = None) -> HTMLResponse:
    return html(request, "message.html.j2", status=status, session=session, title=title, text=text)


def require(request: Request) -> Session:
    """The request's session; raises a redirect to the sign-in page when there is none."""
    session = sessions.current(request, state_of(request).store)
    if session is None:
        raise HTTPException(303, headers={"location": "/signin"})
    return session


def assignment_of(request: Request) -> Assignment:
    found = state_of(request).bank.assignments.get(request.path_params["assignment"])
    if found is None:
        raise HTTPException(404)
    return found


async def checked_form(request: Request, session: Session) -> Any:
    form = await request.form()
    if not sessions.csrf_ok(session, form.get(sessions.CSRF_FIELD)):
        raise HTTPException(403, "This form has expired: reload the page and send it again.")
    return form


# --- signing in ----------------------------------------------------------------------------

async def signin(request: Request) -> Response:
    state = state_of(request)
    token = request.query_params.get("token")
    if token:
        return _signed_in(request, token)
    presign = sessions.new_secret()
    response = html(request, "signin.html.j2", presign=presign, failed=False)
    sessions.set_cookie(response, request, sessions.PRESIGN_COOKIE, presign, max_age=3600,
                        secure_always=state.settings.secure_cookies)
    return response


async def signin_form(request: Request) -> Response:
    form = await request.form()
    cookie = request.cookies.get(sessions.PRESIGN_COOKIE, "")
    if not cookie or not sessions.same(cookie, str(form.get(sessions.CSRF_FIELD, ""))):
        raise HTTPException(403, "This form has expired: reload the page and send it again.")
    return _signed_in(request, str(form.get("token", "")).strip())


def _signed_in(request: Request, token: str) -> Response:
    state = state_of(request)
    response = RedirectResponse("/", status_code=303)
    if sessions.sign_in(response, request, state.store, token, secure_always=state.settings.secure_cookies) is None:
        return message(request, "This sign-in link does not work",
                       "The link is mistyped, or it was replaced by a new one. Use the newest link your teacher "
                       "sent you, or ask them for a new one.", status=403)
    return response


async def signout(request: Request) -> Response:
    session = require(request)
    await checked_form(request, session)
    response = RedirectResponse("/signin", status_code=303)
    sessions.sign_out(response, request, state_of(request).store)
    return response


# --- the overview --------------------------------------------------------------------------

async def home(request: Request) -> Response:
    session = require(request)
    assignments = state_of(request).bank.assignments
    if len(assignments) == 1:
        return RedirectResponse(f"/a/{quote(next(iter(assignments)))}", status_code=303)
    return html(request, "home.html.j2", session=session)


async def overview(request: Request) -> Response:
    session = require(request)
    state = state_of(request)
    chosen = assignment_of(request)
    policy = state.bank.course.attempts
    by_item: dict[str, list[Any]] = {}
    for check in state.store.checks(session.student, chosen.id):
        by_item.setdefault(check.exercise, []).append(check)
    rows = []
    for exercise in chosen.exercises:
        mine = by_item.get(exercise.id, [])
        counted = counted_check(mine, policy.counts)
        rows.append({"exercise": exercise, "checks": len(mine), "counted": counted,
                     "attempts": Attempts(len(mine), policy.per_item)})
    total = sum(row["counted"].score for row in rows if row["counted"] is not None)
    return html(request, "overview.html.j2", session=session, assignment=chosen, rows=rows, total=total,
                max_total=sum(exercise.points for exercise in chosen.exercises), policy=policy)


# --- an exercise -----------------------------------------------------------------------------

def _part_keys(chosen: Assignment, exercise_id: str) -> list[str]:
    exercise = chosen.exercise(exercise_id)
    if exercise is None:
        raise HTTPException(404)
    return [SINGLE if name is None else name for name in exercise.answer_settings()]


async def exercise_page(request: Request, *, notice: str | None = None, status: int = 200) -> Response:
    session = require(request)
    state = state_of(request)
    chosen = assignment_of(request)
    exercise_id = request.path_params["exercise"]
    _part_keys(chosen, exercise_id)
    checks = state.store.checks(session.student, chosen.id, exercise_id)
    done = [check for check in checks if check.status != GRADING]
    attempts = Attempts(len(checks), state.bank.course.attempts.per_item)
    try:
        view = await state.pool.run(
            "view_exercise", assignment=chosen.id, exercise=exercise_id, student=session.student,
            texts=state.store.answers(session.student, chosen.id, exercise_id).get(exercise_id, {}),
            checked=_last(done[-1]) if done else None, attempts=attempts, now=datetime.now(timezone.utc))
    except Busy:
        return _busy(request, session)
    except GraderFailed:
        return _grader_failed(request, session)
    position = [exercise.id for exercise in chosen.exercises].index(exercise_id)
    neighbours = (chosen.exercises[position - 1] if position > 0 else None,
                  chosen.exercises[position + 1] if position + 1 < len(chosen.exercises) else None)
    return html(request, "exercise.html.j2", status=status, session=session, assignment=chosen, view=view,
                attempts=attempts, counted=counted_check(checks, state.bank.course.attempts.counts),
                last=done[-1] if done else None, notice=notice, neighbours=neighbours, prefix=FIELD_PREFIX,
                policy=state.bank.course.attempts)


def _last(check: Check) -> LastCheck:
    previews = {SINGLE if part["name"] is None else part["name"]: part["preview"]
                for part in check.parts if part.get("preview")}
    return LastCheck(check.answers, check.feedback, check.revealed, previews)


async def exercise_post(request: Request) -> Response:
    """Save the typed answers, and with Check, grade the item (one attempt)."""
    session = require(request)
    state = state_of(request)
    chosen = assignment_of(request)
    exercise_id = request.path_params["exercise"]
    keys = _part_keys(chosen, exercise_id)
    form = await checked_form(request, session)
    texts = {key: str(form.get(FIELD_PREFIX + key, "")) for key in keys}
    if any(len(text) > MAX_TYPED_CHARACTERS for text in texts.values()):
        return await exercise_page(request, status=413, notice=(
            f"An answer may be at most {MAX_TYPED_CHARACTERS:,} characters long; shorten it and send it again."))
    state.store.save_answers(session.student, chosen.id, exercise_id, texts)
    if form.get("action") != "check":
        return RedirectResponse(f"/a/{quote(chosen.id)}/{quote(exercise_id)}?saved=1", status_code=303)
    if not state.checks.allow(session.student):
        return await exercise_page(request, status=429, notice=(
            "You have checked many answers in a short time; your answers are saved. Wait a minute, then check again."))
    try:
        check_id, attempt = state.store.reserve_check(session.student, chosen.id, exercise_id, texts,
                                                      allowed=state.bank.course.attempts.per_item)
    except NoAttemptsLeft:
        return await exercise_page(request, status=409, notice=(
            "You have used every check of this exercise; your answer is saved, and the check that counts is shown."))
    try:
        outcome = await state.pool.run("check_item", assignment=chosen.id, exercise=exercise_id,
                                       student=session.student, texts=texts, now=datetime.now(timezone.utc),
                                       attempts=Attempts(attempt, state.bank.course.attempts.per_item))
    except BaseException:
        state.store.drop_check(check_id)  # not graded: the attempt is given back
        raise
    state.store.finish_check(check_id, status=outcome.status, score=outcome.score, max_score=outcome.max_score,
                             parts=outcome.parts, feedback=outcome.feedback, revealed=outcome.revealed)
    response = RedirectResponse(f"/a/{quote(chosen.id)}/{quote(exercise_id)}?checked=1#feedback", status_code=303)
    if state.lti is not None:  # the LMS's gradebook follows as the student works, once their page has gone
        response.background = state.lti.score_changed(session.student, chosen.id)
    return response


async def preview(request: Request) -> Response:
    """The live preview of one part (JSON), which also saves what was typed."""
    session = require(request)
    state = state_of(request)
    chosen = assignment_of(request)
    exercise_id = request.path_params["exercise"]
    keys = _part_keys(chosen, exercise_id)
    if not sessions.csrf_ok(session, request.headers.get(sessions.CSRF_HEADER)):
        return JSONResponse({"error": "This page has expired: reload it."}, status_code=403)
    try:
        data = await request.json()
    except ValueError:
        return JSONResponse({"error": "Send JSON: {\"part\": ..., \"text\": ...}."}, status_code=400)
    part, text = (data.get("part"), data.get("text")) if isinstance(data, dict) else (None, None)
    if part not in keys or not isinstance(text, str):
        return JSONResponse({"error": "Unknown part."}, status_code=400)
    if len(text) > MAX_TYPED_CHARACTERS:
        return JSONResponse({"error": f"An answer may be at most {MAX_TYPED_CHARACTERS:,} characters long."},
                            status_code=413)
    if not state.previews.allow(session.student):
        return JSONResponse({"error": "Too many previews at once; wait a moment."}, status_code=429,
                            headers={"retry-after": str(state.previews.retry_after())})
    state.store.save_answers(session.student, chosen.id, exercise_id, {part: text})
    try:
        shown = await state.pool.run("preview_part", assignment=chosen.id, exercise=exercise_id,
                                     student=session.student, part=part, text=text)
    except Busy:
        return JSONResponse({"error": "The server is busy; your answer is saved.", "saved": True}, status_code=503,
                            headers={"retry-after": "2"})
    return JSONResponse({**shown.as_dict(), "saved": True})


def _busy(request: Request, session: Session | None) -> HTMLResponse:
    response = message(request, "The server is busy", "Many answers are being graded right now. Your answers are "
                       "saved; try again in a few seconds.", status=503, session=session)
    response.headers["retry-after"] = "2"
    return response


def _grader_failed(request: Request, session: Session | None) -> HTMLResponse:
    return message(request, "The grader failed", "The grader stopped through a fault of its own, not of your "
                   "answers; that check was not counted. Try again; if it happens again, tell your teacher.",
                   status=500, session=session)


async def static(request: Request) -> Response:
    name = request.path_params["name"]
    if name not in STATIC_FILES:
        raise HTTPException(404)
    body = (paths.bundled("templates") / "server" / name).read_bytes()
    return Response(body, media_type=STATIC_FILES[name], headers={"cache-control": "public, max-age=3600"})


def routes() -> list[Route]:
    return [
        Route("/", home),
        Route("/signin", signin, methods=["GET"]),
        Route("/signin", signin_form, methods=["POST"]),
        Route("/signout", signout, methods=["POST"]),
        Route("/static/{name}", static),
        Route("/a/{assignment}", overview),
        Route("/a/{assignment}/{exercise}", exercise_page, methods=["GET"]),
        Route("/a/{assignment}/{exercise}", exercise_post, methods=["POST"]),
        Route("/a/{assignment}/{exercise}/preview", preview, methods=["POST"]),
    ]


def exception_handlers() -> dict[Any, Any]:
    async def http_error(request: Request, error: HTTPException) -> Response:
        if error.status_code in (301, 302, 303, 307):
            return RedirectResponse(error.headers["location"], status_code=error.status_code)
        if request.url.path.startswith("/api/") or request.url.path.endswith("/preview"):
            return JSONResponse({"error": error.detail}, status_code=error.status_code)
        titles = {403: "Not allowed", 404: "Not found", 405: "Not allowed"}
        text = error.detail if error.detail and error.detail not in ("Not Found", "Forbidden", "Method Not Allowed") \
            else "There is nothing for you at this address. Go back to your assignment."
        return message(request, titles.get(error.status_code, "Something went wrong"), text, status=error.status_code)

    async def busy(request: Request, error: Busy) -> Response:
        return _busy(request, None)

    async def failed(request: Request, error: GraderFailed) -> Response:
        return _grader_failed(request, None)

    return {HTTPException: http_error, Busy: busy, GraderFailed: failed}
