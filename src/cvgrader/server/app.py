"""The ASGI application: `create_app(settings)` builds it; uvicorn serves it (`cvgrade serve`)."""

from __future__ import annotations

import contextlib
from collections.abc import AsyncIterator
from dataclasses import dataclass
from typing import Any

from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.requests import Request
from starlette.responses import PlainTextResponse, Response
from starlette.routing import Route
from starlette.types import ASGIApp, Receive, Scope, Send

from cvgrader.server import instructor, pages, remote
from cvgrader.server.grader import ServedCourse, load_course_for
from cvgrader.server.limits import BodyLimit, RateLimit
from cvgrader.server.pool import GradingPool, InlinePool
from cvgrader.server.settings import ServerSettings
from cvgrader.server.store import Store


@dataclass
class ServerState:
    """Everything a request handler needs, made once per server process and passed down through the app."""

    settings: ServerSettings
    bank: ServedCourse  # the assignments' structure (ids, titles, parts); variants are drawn in the graders
    store: Store
    pool: GradingPool | InlinePool
    checks: RateLimit
    previews: RateLimit
    ready: bool = False
    lti: Any = None  # cvgrader.server.lti.service.LtiService when the course config has [lti]


def create_app(settings: ServerSettings, *, inline: bool = False) -> Starlette:
    """The course server. With `inline`, grading runs in the request's own process (tests only).

    Raises what load_course_for raises for a course or bank that cannot be served, and StoreError for a database
    that cannot be used: a server that cannot grade must not start.
    """
    bank = load_course_for(settings)
    store = Store.open(settings.db)
    pool: GradingPool | InlinePool = InlinePool(bank) if inline else GradingPool(
        settings, size=settings.graders, pending=settings.pending_per_grader)
    state = ServerState(settings, bank, store, pool, RateLimit(settings.checks_per_minute),
                        RateLimit(settings.previews_per_minute))
    lti_routes = []
    if bank.course.lti.enabled:
        # Lazy for start-up time, and so a course without [lti] runs without the LTI libraries.
        from cvgrader.server.lti import launch
        from cvgrader.server.lti.service import LtiService

        state.lti = LtiService(lti=bank.course.lti, settings=settings, bank=bank, store=store,
                               retry_seconds=settings.extra.get("lti_retry_seconds", 60))
        lti_routes = launch.routes()

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        state.pool.warm()
        if state.lti is not None:
            state.lti.start()
        state.ready = True
        try:
            yield
        finally:
            if state.lti is not None:
                await state.lti.stop()
            state.pool.close()
            state.store.close()

    async def healthz(request: Request) -> Response:
        return PlainTextResponse("ok\n" if state.ready else "starting\n", status_code=200 if state.ready else 503)

    routes = [Route("/healthz", healthz), *pages.routes(), *remote.routes(), *instructor.routes(), *lti_routes]
    app = Starlette(routes=routes, lifespan=lifespan,
                    middleware=[Middleware(SecurityHeaders), Middleware(BodyLimit, limit=settings.max_body_bytes)],
                    exception_handlers=pages.exception_handlers())
    app.state.server = state
    return app


def app_from_environment() -> Starlette:
    """The app of one uvicorn worker process under `--workers N`, from the settings `cvgrade serve` left in
    its environment (uvicorn's factory)."""
    return create_app(ServerSettings.from_environment())


_HEADERS = [
    # Pages run only the server's own script; the report's styles are inline.
    (b"content-security-policy", b"default-src 'none'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
                                 b"img-src 'self' data:; connect-src 'self'; form-action 'self'; "
                                 b"frame-ancestors 'none'; base-uri 'none'"),
    (b"referrer-policy", b"no-referrer"),  # a sign-in link in the address bar must not travel on
    (b"x-content-type-options", b"nosniff"),
    (b"cache-control", b"no-store"),  # a shared computer's back button must not show another's answers
]


class SecurityHeaders:
    """ASGI middleware adding the same safety headers to every response."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def with_headers(message: Any) -> None:
            if message["type"] == "http.response.start":
                names = {name for name, _ in message.get("headers", [])}
                message["headers"] = [*message.get("headers", []),
                                      *[(name, value) for name, value in _HEADERS if name not in names]]
            await send(message)

        await self.app(scope, receive, with_headers)
