"""`cvgrade submit --server`: send an answers file to a course server and bring back its outputs.

The standard library's HTTP client, so a student's CI needs nothing beyond cvgrader to be graded
where the key is. Every failure is a RemoteError saying what happened; a reply that is not the
server's own never becomes a score.
"""

from __future__ import annotations

import json
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cvgrader.core.errors import CvgraderError

from cvgrader.io.answers_file import MAX_BYTES
from cvgrader.io.paths import display_path

API_VERSION = 1  # the server's cvgrader.server.remote.API_VERSION this client reads
NETWORK_TIMEOUT = 120.0  # seconds to wait for the server: a dead network, not a slow answer (graded by counts)


class RemoteError(CvgraderError):
    """The answers could not be graded by the server (network, server, or the server refused them)."""


@dataclass(frozen=True, slots=True)
class RemoteResult:
    student: str
    score: float
    max_score: float
    faulted: bool  # some item has status error (the grader's fault)
    outputs: dict[str, str]  # table, json, html, junit: the texts a local run writes

    def below(self, percent: float) -> bool:
        return self.max_score > 0 and self.score * 100 < percent * self.max_score


def submit_remote(*, answers: Path, server: str, token: str, assignment: str | None = None,
                  timeout: float = NETWORK_TIMEOUT) -> RemoteResult:
    """POST `answers` to SERVER/api/submit with `token`; returns what the server graded. Raises RemoteError."""
    address = urllib.parse.urlsplit(server)
    if address.scheme not in ("http", "https") or not address.netloc:
        raise RemoteError(f"--server {server!r} is not a web address; give it as https://grader.example.edu")
    try:
        body = answers.read_bytes()
    except OSError as error:
        raise RemoteError(f"cannot read {display_path(answers)}: {error.strerror}") from None
    if len(body) > MAX_BYTES:
        raise RemoteError(f"{display_path(answers)} is larger than {MAX_BYTES:,} bytes; an answers file is far smaller")
    query = f"?{urllib.parse.urlencode({'assignment': assignment})}" if assignment else ""
    request = urllib.request.Request(f"{server.rstrip('/')}/api/submit{query}", data=body, method="POST", headers={
        "authorization": f"Bearer {token}", "content-type": "application/yaml; charset=utf-8",
        "accept": "application/json"})
    try:
        with urllib.request.urlopen(request, timeout=timeout) as response:  # noqa: S310 - http(s) checked above
            reply = _json(response.read())
    except urllib.error.HTTPError as error:
        found = _json(error.read(), quiet=True)
        said = found.get("error") if isinstance(found, dict) else None
        raise RemoteError(f"the server refused the answers ({error.code}): {said}" if said else
                          f"the server answered {error.code} {error.reason}; try again later, or tell your teacher") from None
    except (urllib.error.URLError, OSError) as error:
        reason = getattr(error, "reason", error)
        raise RemoteError(f"cannot reach the server at {server}: {reason}; check the address and your network, "
                          "then submit again") from None
    return _result(reply)


def _json(data: bytes, *, quiet: bool = False) -> Any:
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        if quiet:
            return None
        raise RemoteError("the server's reply is not cvgrader's (is --server the course server's address?)") from None


def _result(reply: Any) -> RemoteResult:
    if not isinstance(reply, dict) or reply.get("version") != API_VERSION:
        raise RemoteError("the server's reply is not one this cvgrader reads: update cvgrader, or check --server")
    outputs = reply.get("outputs")
    try:
        if not isinstance(outputs, dict) or not all(isinstance(text, str) for text in outputs.values()):
            raise TypeError
        return RemoteResult(str(reply["student"]), float(reply["score"]), float(reply["max_score"]),
                            bool(reply["faulted"]), dict(outputs))
    except (KeyError, TypeError, ValueError):
        raise RemoteError("the server's reply is incomplete; submit again, or tell your teacher") from None
