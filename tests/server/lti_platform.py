"""A simulated LMS for the LTI tests: its own RSA keys and JWKS, signed id_tokens, an OAuth2 token endpoint,
Names and Role Provisioning, and an Assignment and Grade Services endpoint that records every score posted.

It listens on a loopback port (the tool reaches it with real HTTP requests, as it would reach Canvas).
"""

from __future__ import annotations

import html
import json
import threading
import time
import uuid
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, urlsplit

import jwt
from cryptography.hazmat.primitives import serialization
from cryptography.hazmat.primitives.asymmetric import rsa

CLIENT_ID = "10000000000042"
DEPLOYMENT = "1:deployment"
CONTEXT = "course-cv-2026"
KID = "platform-key-1"
LTI = "https://purl.imsglobal.org/spec/lti/claim/"
LEARNER = "http://purl.imsglobal.org/vocab/lis/v2/membership#Learner"
INSTRUCTOR = "http://purl.imsglobal.org/vocab/lis/v2/membership#Instructor"


def new_key() -> rsa.RSAPrivateKey:
    return rsa.generate_private_key(public_exponent=65537, key_size=2048)


def pem(key: rsa.RSAPrivateKey) -> str:
    return key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                             serialization.NoEncryption()).decode()


@dataclass
class Platform:
    """The LMS's state: its keys, the scores it was sent, its members, and posts it is told to refuse."""

    key: rsa.RSAPrivateKey = field(default_factory=new_key)
    tool_public_pem: str = ""
    scores: list[dict[str, Any]] = field(default_factory=list)  # every score accepted, in order
    members: list[dict[str, Any]] = field(default_factory=list)
    refuse_scores: int = 0  # the next N score posts get 503
    refused: int = 0
    tokens: set[str] = field(default_factory=set)
    url: str = ""

    @property
    def issuer(self) -> str:
        return self.url

    def jwks(self) -> dict[str, Any]:
        public = jwt.algorithms.RSAAlgorithm.to_jwk(self.key.public_key(), as_dict=True)
        return {"keys": [{**public, "kid": KID, "alg": "RS256", "use": "sig"}]}

    def lineitem(self, assignment: str) -> str:
        return f"{self.url}/lineitems/{assignment}"

    def latest(self) -> dict[tuple[str, str], float]:
        """The LMS gradebook: the newest score of each (line item, user)."""
        found: dict[tuple[str, str], float] = {}
        for score in self.scores:
            found[(score["lineitem"], score["userId"])] = score["scoreGiven"]
        return found

    def id_token(self, *, nonce: str, user: str, assignment: str | None = "assignment-1", exercise: str | None = None,
                 roles: tuple[str, ...] = (LEARNER,), username: str = "", email: str = "", context: str = CONTEXT,
                 audience: Any = CLIENT_ID, expires_in: int = 300, key: rsa.RSAPrivateKey | None = None,
                 deep_link_return: str | None = None) -> str:
        now = int(time.time())
        custom = {"username": username, "canvas_user_id": "$Canvas.user.id"}
        if assignment:
            custom["assignment"] = assignment
        if exercise:
            custom["exercise"] = exercise
        body: dict[str, Any] = {
            "iss": self.issuer, "aud": audience, "sub": user, "iat": now - 5, "exp": now + expires_in, "nonce": nonce,
            "email": email, "name": f"Student {user}",
            LTI + "deployment_id": DEPLOYMENT, LTI + "version": "1.3.0", LTI + "roles": list(roles),
            LTI + "context": {"id": context, "label": "CV", "title": "Computer Vision"},
            LTI + "custom": custom,
            "https://purl.imsglobal.org/spec/lti-nrps/claim/namesroleservice": {
                "context_memberships_url": f"{self.url}/memberships", "service_versions": ["2.0"]},
        }
        if deep_link_return:
            body[LTI + "message_type"] = "LtiDeepLinkingRequest"
            body["https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"] = {
                "deep_link_return_url": deep_link_return, "accept_types": ["ltiResourceLink"],
                "accept_presentation_document_targets": ["window", "iframe"], "data": "opaque-42"}
        else:
            body[LTI + "message_type"] = "LtiResourceLinkRequest"
            body[LTI + "resource_link"] = {"id": f"link-{assignment}"}
            body["https://purl.imsglobal.org/spec/lti-ags/claim/endpoint"] = {
                "scope": ["https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
                          "https://purl.imsglobal.org/spec/lti-ags/scope/score"],
                "lineitems": f"{self.url}/lineitems", "lineitem": self.lineitem(assignment or "none")}
        return jwt.encode(body, key or self.key, algorithm="RS256", headers={"kid": KID})


def _handler(platform: Platform) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args: Any) -> None:
            pass

        def _send(self, status: int, body: Any, content_type: str = "application/json") -> None:
            data = body.encode() if isinstance(body, str) else json.dumps(body).encode()
            self.send_response(status)
            self.send_header("content-type", content_type)
            self.send_header("content-length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def _authorized(self) -> bool:
            given = self.headers.get("authorization", "")
            return given.startswith("Bearer ") and given[7:] in platform.tokens

        def do_GET(self) -> None:  # noqa: N802 - http.server's name
            url = urlsplit(self.path)
            if url.path == "/jwks":
                self._send(200, platform.jwks())
            elif url.path == "/auth":  # the OIDC authorization endpoint: the launch form the browser posts
                params = {key: values[0] for key, values in parse_qs(url.query).items()}
                hint = json.loads(params["login_hint"])
                token = platform.id_token(nonce=params["nonce"], **hint)
                self._send(200, f'<!doctype html><title>LMS</title><form method="post" action="'
                                f'{html.escape(params["redirect_uri"])}"><input type="hidden" name="id_token" value="'
                                f'{token}"><input type="hidden" name="state" value="{html.escape(params["state"])}">'
                                '<button type="submit">Open the assignment</button></form>', "text/html")
            elif url.path == "/memberships" and self._authorized():
                self._send(200, {"id": f"{platform.url}/memberships", "context": {"id": CONTEXT},
                                 "members": platform.members}, "application/vnd.ims.lti-nrps.v2.membershipcontainer+json")
            else:
                self._send(404, {"error": "not found"})

        def do_POST(self) -> None:  # noqa: N802
            length = int(self.headers.get("content-length", "0"))
            raw = self.rfile.read(length).decode()
            url = urlsplit(self.path)
            if url.path == "/token":
                form = {key: values[0] for key, values in parse_qs(raw).items()}
                try:  # the tool proves itself with a JWT its own key signed
                    jwt.decode(form["client_assertion"], platform.tool_public_pem, algorithms=["RS256"],
                               audience=f"{platform.url}/token")
                except (jwt.InvalidTokenError, KeyError) as error:
                    self._send(401, {"error": "invalid_client", "detail": str(error)})
                    return
                token = uuid.uuid4().hex
                platform.tokens.add(token)
                self._send(200, {"access_token": token, "token_type": "Bearer", "expires_in": 3600,
                                 "scope": form.get("scope", "")})
            elif url.path.startswith("/lineitems/") and url.path.endswith("/scores"):
                if not self._authorized():
                    self._send(401, {"error": "no token"})
                    return
                if platform.refuse_scores > 0:
                    platform.refuse_scores -= 1
                    platform.refused += 1
                    self._send(503, {"error": "the LMS is down for maintenance"})
                    return
                score = json.loads(raw)
                platform.scores.append({**score, "lineitem": f"{platform.url}{url.path[:-len('/scores')]}"})
                self._send(200, {})
            else:
                self._send(404, {"error": "not found"})

    return Handler


class Running:
    """The platform on a loopback port, in a thread, as a context manager."""

    def __init__(self, platform: Platform):
        self.platform = platform
        self.server = ThreadingHTTPServer(("127.0.0.1", 0), _handler(platform))
        platform.url = f"http://127.0.0.1:{self.server.server_address[1]}"
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def __enter__(self) -> Platform:
        self.thread.start()
        return self.platform

    def __exit__(self, *exc: object) -> None:
        self.server.shutdown()
        self.server.server_close()


def write_lti_course(folder: Path, platform: Platform, tool_key: rsa.RSAPrivateKey, *, students: int = 20,
                     match: str = "username") -> Path:
    """A course config with [lti] naming the platform, and a CSV roster s01.. with usernames and emails."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "tool-key.pem").write_text(pem(tool_key))
    platform.tool_public_pem = tool_key.public_key().public_bytes(
        serialization.Encoding.PEM, serialization.PublicFormat.SubjectPublicKeyInfo).decode()
    rows = ["student,name,username,email"] + [f"s{n:02d},Student {n},user{n:02d},s{n:02d}@uni.example"
                                              for n in range(1, students + 1)]
    (folder / "roster.csv").write_text("\n".join(rows) + "\n")
    config = folder / "cvgrade.toml"
    config.write_text(
        '[class]\nroster_file = "roster.csv"\n[attempts]\ncounts = "last"\n'
        f'[lti]\nissuer = "{platform.issuer}"\nclient_id = "{CLIENT_ID}"\ndeployment_ids = ["{DEPLOYMENT}"]\n'
        f'auth_login_url = "{platform.url}/auth"\nauth_token_url = "{platform.url}/token"\n'
        f'key_set_url = "{platform.url}/jwks"\nprivate_key_file = "tool-key.pem"\ncontexts = ["{CONTEXT}"]\n'
        f'match = "{match}"\n')
    return config
