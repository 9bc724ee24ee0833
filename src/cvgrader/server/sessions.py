"""Session cookies and CSRF: who a request is from, and that a form was posted from the server's own page."""

from __future__ import annotations

import secrets

from starlette.requests import Request
from starlette.responses import Response

from cvgrader.server.store import Session, Store
from cvgrader.server.tokens import same

COOKIE = "cvgrade_session"
PRESIGN_COOKIE = "cvgrade_signin"  # the sign-in form's own CSRF token, before there is a session
CSRF_FIELD = "csrf"
CSRF_HEADER = "x-csrf-token"
SESSION_SECONDS = 60 * 60 * 24 * 120  # a term: the link is the student's key, the cookie saves typing it


def new_secret() -> str:
    return secrets.token_urlsafe(32)


def current(request: Request, store: Store) -> Session | None:
    """The session of the request's cookie, or None (no cookie, an ended session, a revoked token)."""
    value = request.cookies.get(COOKIE)
    return store.session(value) if value else None


def set_cookie(response: Response, request: Request, name: str, value: str, *, max_age: int | None,
               secure_always: bool) -> None:
    """A cookie scripts cannot read (HttpOnly), sent only over TLS when the page came over it, and not
    on other sites' requests (SameSite=Lax)."""
    response.set_cookie(name, value, max_age=max_age, httponly=True, samesite="lax", path="/",
                        secure=secure_always or request.url.scheme == "https")


def sign_in(response: Response, request: Request, store: Store, token: str, *, secure_always: bool) -> Session | None:
    """Open a session for the owner of `token` and set its cookie on `response`; None when the token does not work."""
    session_id = new_secret()
    session = store.open_session(session_id, token, new_secret())
    if session is not None:
        set_cookie(response, request, COOKIE, session_id, max_age=SESSION_SECONDS, secure_always=secure_always)
    return session


def sign_out(response: Response, request: Request, store: Store) -> None:
    value = request.cookies.get(COOKIE)
    if value:
        store.close_session(value)
    response.delete_cookie(COOKIE, path="/")


def csrf_ok(session: Session, sent: str | None) -> bool:
    return bool(sent) and same(session.csrf, sent or "")
