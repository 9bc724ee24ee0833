"""Helpers of the server tests: a course with variants and attempts, clients signed in as a student, forms read from pages."""

from __future__ import annotations

import re
from collections.abc import Iterator
from contextlib import contextmanager
import warnings
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

from cvgrader import api
from cvgrader.core import formatting

SECRET = "server-tests-secret-0123456789"
STUDENTS = tuple(f"s{number:02d}" for number in range(1, 31))


def write_course(folder: Path, *, per_item: int = 2, counts: str = "best", deadline: str | None = None) -> Path:
    """A course config with variants on, a roster of STUDENTS and an attempt policy; returns its path."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "roster.txt").write_text("\n".join(STUDENTS) + "\n")
    config = folder / "cvgrade.toml"
    text = (f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster_file = "roster.txt"\n'
            f'[attempts]\nper_item = {per_item}\ncounts = "{counts}"\n')
    if deadline:
        text += f"[deadline]\ndue = {deadline}\n"
    config.write_text(text)
    return config


def client(app: Any, *, https: bool = False) -> Any:
    """A test client of `app` with its own cookie jar (no lifespan: the session fixture ran it)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # Starlette's note that its TestClient will move from httpx
        from starlette.testclient import TestClient  # lazy for start-up time: only the server tests need it
    return TestClient(app, base_url="https://testserver" if https else "http://testserver")


def signed_in(app: Any, student: str, *, role: str = "student") -> Any:
    """A client signed in as `student` through a fresh personal link."""
    token = f"token-for-{student}-{role}-0123456789"
    store = app.state.server.store
    if store.token_owner(token) is None:
        store.add_token(token, student=student, role=role)
    browser = client(app)
    response = browser.get(f"/signin?token={token}", follow_redirects=False)
    assert response.status_code == 303, response.text
    return browser


def csrf_of(page: str) -> str:
    found = re.search(r'<meta name="csrf-token" content="([^"]+)">', page)
    assert found, "the page carries no CSRF token"
    return found.group(1)


def key_text(student: str, config: Path, exercise: str, part: str | None = None) -> str:
    """The right answer of one item (or part) for `student`, as text a student could type."""
    entry = next(entry for entry in api.key(student=student, config=config) if entry.exercise.id == exercise)
    return formatting.describe_solution(entry.exercise, entry.expected)[part]["text"]


class Forms(HTMLParser):
    """Every form of a page: its method, action and fields (name -> value), and every label's target."""

    def __init__(self) -> None:
        super().__init__()
        self.forms: list[dict[str, Any]] = []
        self.labels: set[str] = set()
        self.controls: list[dict[str, str]] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = {name: value or "" for name, value in attrs}
        if tag == "form":
            self.forms.append({"method": values.get("method", "get").lower(), "action": values.get("action", ""),
                               "fields": {}})
        elif tag in ("input", "textarea", "select", "button") and self.forms:
            if values.get("name"):
                self.forms[-1]["fields"].setdefault(values["name"], values.get("value", ""))
            if tag in ("input", "textarea") and values.get("type") != "hidden":
                self.controls.append(values)
        elif tag == "label" and values.get("for"):
            self.labels.add(values["for"])


def forms_of(page: str) -> Forms:
    parser = Forms()
    parser.feed(page)
    return parser


@contextmanager
def served(config: Path, db: Path, folder: Path) -> Iterator[str]:
    """`cvgrade serve` in its own process, grading in its own pool, until the block ends: its address."""
    import os
    import socket
    import subprocess
    import sys
    import time

    import httpx

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    process = subprocess.Popen([sys.executable, "-m", "cvgrader", "serve", "--config", str(config), "--db", str(db),
                                "--port", str(port), "--graders", "1"], cwd=folder, env=os.environ.copy(),
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    address = f"http://127.0.0.1:{port}"
    try:
        for _ in range(600):  # counted tries: loading the bank and starting a grader takes seconds
            if process.poll() is not None:
                raise AssertionError(process.stdout.read().decode() if process.stdout else "the server stopped")
            try:
                if httpx.get(f"{address}/healthz", timeout=2).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            time.sleep(0.1)
        else:
            raise AssertionError("the server did not become ready")
        yield address
    finally:
        process.terminate()
        try:
            process.wait(15)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
