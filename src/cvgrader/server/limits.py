"""Per-student rate limits and the request body limit: what one student (or one client) may ask of the server."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from starlette.types import ASGIApp, Message, Receive, Scope, Send


@dataclass
class RateLimit:
    """A token bucket per student: `per_minute` requests a minute, in bursts of up to `burst`.

    Each server process keeps its own buckets (with --workers N a student may get N times the
    rate); the limit protects the server, and a grade never depends on it.
    """

    per_minute: int
    burst: int | None = None
    clock: Callable[[], float] = time.monotonic
    _buckets: dict[str, tuple[float, float]] = field(default_factory=dict)

    def allow(self, student: str) -> bool:
        """Take one request from `student`'s bucket; False when it is empty."""
        capacity = float(self.burst or max(1, self.per_minute // 2))
        rate = self.per_minute / 60.0
        stamp = self.clock()
        tokens, last = self._buckets.get(student, (capacity, stamp))
        tokens = min(capacity, tokens + (stamp - last) * rate)
        if tokens < 1:
            self._buckets[student] = (tokens, stamp)
            return False
        self._buckets[student] = (tokens - 1, stamp)
        return True

    def retry_after(self) -> int:
        """Seconds until one more request is allowed."""
        return max(1, round(60 / max(1, self.per_minute)))


class BodyLimit:
    """ASGI middleware refusing a request body over `limit` bytes with 413, whether or not it says its length."""

    def __init__(self, app: ASGIApp, limit: int):
        self.app = app
        self.limit = limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.limit):
            await _too_large(send, self.limit)
            return
        seen = 0
        refused = False

        async def counted() -> Message:
            nonlocal seen, refused
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.limit:
                    refused = True
                    raise _TooLarge()
            return message

        try:
            await self.app(scope, counted, send)
        except _TooLarge:
            if refused:
                await _too_large(send, self.limit)


class _TooLarge(Exception):
    pass


async def _too_large(send: Send, limit: int) -> None:
    body = (f"The request is larger than {limit:,} bytes, which this server accepts at most. "
            "Send a smaller answers file.\n").encode()
    await send({"type": "http.response.start", "status": 413,
                "headers": [(b"content-type", b"text/plain; charset=utf-8"), (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})
