"""The LTI routes: OIDC login, the launch (a student signed in as the roster student the LMS names), deep
linking (an instructor places the assignment or one exercise), and the tool's keys at their standard path."""

from __future__ import annotations

import html as html_escape
from typing import TYPE_CHECKING, Any
from urllib.parse import quote, urlsplit

from pylti1p3.deep_link_resource import DeepLinkResource
from pylti1p3.lineitem import LineItem
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, RedirectResponse, Response
from starlette.routing import Route

from cvgrader.server import pages, sessions
from cvgrader.server.lti.adapter import StarletteLtiRequest, StarletteMessageLaunch, StarletteOIDCLogin
from cvgrader.server.lti.config import DEEP_LINK_PATH, JWKS_PATH, LAUNCH_PATH, LOGIN_PATH, jwks
from cvgrader.server.lti.identity import CONTEXT, CUSTOM, is_teacher, launch_ids, match_student
from cvgrader.server.tokens import STUDENT, new_token

if TYPE_CHECKING:
    from cvgrader.server.lti.service import LtiService

DEEP_LINKING = "https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"
REFUSED = "This launch from your course was refused"


def service_of(request: Request) -> LtiService:
    return request.app.state.server.lti


async def _params(request: Request) -> dict[str, str]:
    params = dict(request.query_params)
    if request.method == "POST":
        params.update({key: str(value) for key, value in (await request.form()).items()})
    return params


def refused(request: Request, text: str, *, status: int = 403) -> HTMLResponse:
    return pages.message(request, REFUSED, text, status=status)


async def login(request: Request) -> Response:
    """The platform's third-party login: redirect to its authorization endpoint with a fresh state and nonce."""
    service = service_of(request)
    lti_request = StarletteLtiRequest(request, await _params(request))
    target = str(request.url_for("lti_launch"))
    try:
        return StarletteOIDCLogin(lti_request, service.conf, service.store).redirect(target)
    except Exception as error:  # noqa: BLE001 - a login the tool cannot answer: a page, no traceback
        return refused(request, f"The LMS's sign-in request could not be used ({error}). Open the assignment from "
                                "your course's page again; if this happens again, tell your teacher.", status=400)


async def launch(request: Request) -> Response:
    """Validate the id_token (signature, audience, nonce, expiry, deployment, course), then sign the student in
    or show the instructor what they can place."""
    service = service_of(request)
    lti_request = StarletteLtiRequest(request, await _params(request))
    message = StarletteMessageLaunch(lti_request, service.conf, service.store,
                                     requests_session=service.requests_session)

    def validate() -> dict[str, Any]:
        message.validate()
        message.check_audience()
        return message.get_launch_data()

    try:
        body = await run_in_threadpool(validate)
    except Exception as error:  # noqa: BLE001 - every refusal is a page saying why, never a traceback
        return refused(request, f"The tool could not trust this launch: {_reason(error)}. Open the assignment "
                                "from your course's page again; if this happens again, tell your teacher.")
    context = str((body.get(CONTEXT) or {}).get("id", ""))
    if context not in service.lti.contexts:
        return refused(request, "This LMS course is not one this course server serves. Your teacher needs to add "
                                f"its id ({context or 'none given'}) to lti.contexts in the course config.")
    if message.is_deep_link_launch():
        if not is_teacher(body):
            return refused(request, "Only a course's instructors can place exercises in it.")
        return _deep_link_page(request, message.get_launch_id(), service)
    custom = body.get(CUSTOM) or {}
    assignments = service.bank.assignments
    assignment = str(custom.get("assignment") or (next(iter(assignments)) if len(assignments) == 1 else ""))
    if assignment not in assignments:
        return refused(request, "This LMS item does not name an assignment this server has. Your teacher can "
                                "place it again (Deep Linking) to fix it.", status=404)
    exercise = str(custom.get("exercise") or "")
    if is_teacher(body):
        service.remember_launch(body, student=None, assignment=assignment, exercise=exercise)
        return pages.message(request, "You are signed in to the LMS as an instructor",
                             "Students who open this item land on the assignment signed in. Open the class pages "
                             "with your instructor link.", status=200)
    ids = launch_ids(body)
    student = match_student(ids, match=service.lti.match, settings=service.settings, bank=service.bank)
    if student is None:
        shown = ids.get(service.lti.match) or "none"
        return refused(request, f"You are not on this course's roster: the LMS gave your {service.lti.match} as "
                                f"{shown}, and no student on the roster has it. No account was made. Ask your "
                                "teacher to add you to the roster.")
    service.remember_launch(body, student=student, assignment=assignment, exercise=exercise)
    # A token made for this launch alone, never shown: the session rests on it, and `serve revoke` ends it.
    token = new_token()
    service.store.add_token(token, student=student, role=STUDENT)
    target = f"/a/{quote(assignment)}" + (f"/{quote(exercise)}" if exercise else "")
    response = RedirectResponse(target, status_code=303)
    sessions.sign_in(response, request, service.store, token, secure_always=service.settings.secure_cookies)
    if service.store.checks(student, assignment):  # work done before the LMS was known: its score goes now
        response.background = service.score_changed(student, assignment)
    return response


def _reason(error: Exception) -> str:
    text = str(error) or type(error).__name__
    return {"Invalid Nonce": "it was used before, or it is too old (a replayed or stale sign-in)",
            "State not found": ("it was not started from this browser (its login state is missing; if your course shows the "
                                "item inside its own page, open it in a new window)"),
            "Wrong audience": "it was meant for another tool (wrong audience)",
            "Client id not registered for this issuer": "it was meant for another tool (wrong audience)"}.get(
                text, "it was meant for another tool (wrong audience)" if "not found in settings" in text else
                "its signature has expired" if "expired" in text.casefold() else
                "its signature does not match the LMS's keys" if "signature" in text.casefold() else text)


def _deep_link_page(request: Request, launch_id: str, service: LtiService) -> HTMLResponse:
    """A plain page listing the assignments and their exercises, each a button that places it."""
    rows = []
    for assignment in service.bank.assignments.values():
        rows.append((f"{assignment.id}", f"{assignment.title} (all {len(assignment.exercises)} exercises)"))
        rows.extend((f"{assignment.id}/{exercise.id}", f"{assignment.title}: {exercise.id} — {exercise.title}")
                    for exercise in assignment.exercises)
    buttons = "".join(
        f'<li><button type="submit" name="item" value="{html_escape.escape(value)}">{html_escape.escape(label)}'
        "</button></li>" for value, label in rows)
    body = (f'<main><h1>Place an exercise in your course</h1><p>Choose what the new LMS item opens; its score '
            f'column follows.</p><form method="post" action="{DEEP_LINK_PATH}"><input type="hidden" name="launch_id" '
            f'value="{html_escape.escape(launch_id)}"><ul class="deep-link">{buttons}</ul></form></main>')
    return _plain_page("Place an exercise", body)


async def deep_link_choice(request: Request) -> Response:
    """The instructor's choice, returned to the LMS as a signed LtiDeepLinkingResponse (a form they send on)."""
    service = service_of(request)
    form = await _params(request)
    lti_request = StarletteLtiRequest(request, form)
    message = StarletteMessageLaunch.restore(str(form.get("launch_id", "")), lti_request, service.conf, service.store)
    if message is None or not message.is_deep_link_launch():
        return refused(request, "This choice came too late or from elsewhere: start again from the LMS.", status=400)
    assignment_id, _, exercise_id = str(form.get("item", "")).partition("/")
    assignment = service.bank.assignments.get(assignment_id)
    exercise = assignment.exercise(exercise_id) if assignment and exercise_id else None
    if assignment is None or (exercise_id and exercise is None):
        return refused(request, "That exercise is not on this server; choose one from the list.", status=400)
    title = f"{assignment.title}: {exercise.title}" if exercise else assignment.title
    points = exercise.points if exercise else sum(item.points for item in assignment.exercises)
    custom = {"assignment": assignment.id, **({"exercise": exercise.id} if exercise else {})}
    resource = (DeepLinkResource().set_url(str(request.url_for("lti_launch"))).set_title(title)
                .set_custom_params(custom).set_target("window"))
    if exercise is None:  # the assignment's item holds its score column; an exercise's item only opens it
        resource.set_lineitem(LineItem().set_score_maximum(points).set_label(title).set_resource_id(assignment.id))
    deep_link = message.get_deep_link()
    jwt_value = deep_link.get_response_jwt([resource])
    return_url = message.get_launch_data()[DEEP_LINKING]["deep_link_return_url"]
    body = (f'<main><h1>Add “{html_escape.escape(title)}” to your course</h1><form method="post" '
            f'action="{html_escape.escape(return_url)}"><input type="hidden" name="JWT" '
            f'value="{html_escape.escape(jwt_value)}"><button type="submit">Add to the course</button></form></main>')
    origin = "{0.scheme}://{0.netloc}".format(urlsplit(return_url))
    return _plain_page("Add to the course", body, form_action=origin)


def _plain_page(title: str, body: str, *, form_action: str = "'self'") -> HTMLResponse:
    page = (f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>{html_escape.escape(title)}</title>'
            f'<link rel="stylesheet" href="/static/server.css"></head><body>{body}</body></html>')
    # The deep-linking answer is a form sent to the LMS: this page's policy lets a form go there and nowhere else.
    return HTMLResponse(page, headers={"content-security-policy": (
        f"default-src 'none'; style-src 'self'; form-action 'self' {form_action}; frame-ancestors 'none'; "
        "base-uri 'none'")})


async def keys(request: Request) -> Response:
    return JSONResponse(jwks(service_of(request).lti), headers={"cache-control": "public, max-age=3600"})


def routes() -> list[Route]:
    return [Route(LOGIN_PATH, login, methods=["GET", "POST"]),
            Route(LAUNCH_PATH, launch, methods=["POST"], name="lti_launch"),
            Route(DEEP_LINK_PATH, deep_link_choice, methods=["POST"]),
            Route(JWKS_PATH, keys)]
