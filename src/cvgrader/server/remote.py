"""`cvgrade submit --server`: a whole answers file posted with a token, graded here, every output sent back."""

from __future__ import annotations

from datetime import datetime, timezone
from typing import TYPE_CHECKING

from starlette.requests import Request
from starlette.responses import JSONResponse, Response
from starlette.routing import Route

from cvgrader.server.grader import UnusableFile
from cvgrader.server.pool import Busy, GraderFailed
from cvgrader.server.store import NoAttemptsLeft
from cvgrader.server.visibility import Attempts

if TYPE_CHECKING:
    from cvgrader.server.app import ServerState

API_VERSION = 1  # what a CLI and a server must agree on; a CLI refuses a reply of another version


def _error(text: str, status: int, **headers: str) -> JSONResponse:
    return JSONResponse({"version": API_VERSION, "error": text}, status_code=status, headers=headers)


async def submit(request: Request) -> Response:
    state: ServerState = request.app.state.server
    scheme, _, token = request.headers.get("authorization", "").partition(" ")
    owner = state.store.token_owner(token.strip()) if scheme.lower() == "bearer" and token.strip() else None
    if owner is None:
        return _error("The server does not know this token: check --token (or the secret your CI passes it "
                      "from), or ask your teacher for a new one.", 401)
    student = owner[0]
    assignments = state.bank.assignments
    chosen = request.query_params.get("assignment") or (next(iter(assignments)) if len(assignments) == 1 else "")
    if chosen not in assignments:
        return _error(f"Name the assignment to grade (--assignment): one of {', '.join(assignments)}.", 400)
    if not state.checks.allow(student):
        return _error("You have submitted many times in a short time; wait a minute, then submit again.", 429,
                      **{"retry-after": str(state.checks.retry_after())})
    try:
        text = (await request.body()).decode("utf-8")
    except UnicodeDecodeError:
        return _error("The answers file is not UTF-8 text; save it as UTF-8 and submit again.", 400)
    policy = state.bank.course.attempts
    used: dict[str, int] = {}
    for check in state.store.checks(student, chosen):
        used[check.exercise] = used.get(check.exercise, 0) + 1
    attempts = {exercise.id: Attempts(used.get(exercise.id, 0), policy.per_item)
                for exercise in assignments[chosen].exercises}
    try:
        outcome = await state.pool.run("grade_file", assignment=chosen, student=student, text=text,
                                       attempts=attempts, now=datetime.now(timezone.utc))
    except UnusableFile as error:
        return _error(f"Your answers file cannot be graded: {error}", 422)
    except Busy:
        return _error("The server is busy; submit again in a few seconds.", 503, **{"retry-after": "2"})
    except GraderFailed:
        return _error("The server's grader failed through a fault of its own; submit again, and tell your "
                      "teacher if it happens again.", 500)
    answered = [item for item in outcome.items if item["answers"]]
    spent = [item["exercise"] for item in answered if attempts[item["exercise"]].exhausted]
    if spent:
        return _error(f"You have used every check of {', '.join(spent)}: remove those answers from the file "
                      "(the check that counts is kept) and submit again.", 409)
    for item in answered:  # each answered item is one check of it, as in the browser
        try:
            check_id, _ = state.store.reserve_check(student, chosen, item["exercise"], item["answers"],
                                                    allowed=policy.per_item)
        except NoAttemptsLeft:
            continue  # used up by a check sent at the same moment: that one counts
        state.store.finish_check(check_id, status=item["status"], score=item["score"], max_score=item["max_score"],
                                 parts=item["parts"])
    return JSONResponse({"version": API_VERSION, "student": student, "assignment": chosen,
                         "score": outcome.score, "max_score": outcome.max_score, "faulted": outcome.faulted,
                         "outputs": outcome.outputs})


def routes() -> list[Route]:
    return [Route("/api/submit", submit, methods=["POST"])]
