"""No student reaches another's numbers, answers or results, and no response holds the secret:
every route walked with another student's session and with none; and the limits on what one may ask."""

from __future__ import annotations

import asyncio
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from serverkit import SECRET, client, csrf_of, key_text, signed_in
from starlette.routing import Route

from cvgrader.server import ServerSettings
from cvgrader.server.limits import RateLimit
from cvgrader.server.pool import Busy, GradingPool

MARKER = "[4242, 1717]"  # what the first student types: it must appear on no one else's page

# Every route, as (method, path, body kind); the walk below fails when a route is added without a line here.
WALK = [
    ("GET", "/", None), ("GET", "/healthz", None), ("GET", "/signin", None), ("POST", "/signin", "form"),
    ("POST", "/signout", "form"), ("GET", "/static/server.js", None), ("GET", "/static/server.css", None),
    ("GET", "/a/assignment-1", None), ("GET", "/a/assignment-1/1a", None), ("POST", "/a/assignment-1/1a", "form"),
    ("POST", "/a/assignment-1/1a/preview", "json"), ("POST", "/api/submit", "yaml"),
    ("GET", "/instructor/assignment-1", None), ("POST", "/instructor/assignment-1/gradebook", "form"),
    ("GET", "/instructor/assignment-1/files/grades.csv", None), ("GET", "/instructor/assignment-1/groups/1a", None),
    ("POST", "/instructor/assignment-1/groups/1a", "form"), ("GET", "/instructor/assignment-1/review", None),
]


def _send(browser, method: str, path: str, body: str | None, token: str = ""):
    if body == "form":
        return browser.post(path, data={"csrf": token, "answer:": "[1, 1]", "action": "check", "token": "x"},
                            follow_redirects=False)
    if body == "json":
        return browser.post(path, json={"part": "", "text": "[1, 1]"}, headers={"x-csrf-token": token},
                            follow_redirects=False)
    if body == "yaml":
        return browser.post(path, content=b"answers:\n  1a: [1, 1]\n", follow_redirects=False)
    return browser.request(method, path, follow_redirects=False)


def test_the_walk_covers_every_route(app) -> None:
    served = {(method, route.path) for route in app.routes if isinstance(route, Route)
              for method in (route.methods or set()) - {"HEAD"}}
    walked = {(method, path.replace("/a/assignment-1/1a", "/a/{assignment}/{exercise}")
               .replace("/a/assignment-1", "/a/{assignment}").replace("/instructor/assignment-1", "/instructor/{assignment}")
               .replace("/files/grades.csv", "/files/{name}")
               .replace("/groups/1a", "/groups/{exercise}")
               .replace("/static/server.js", "/static/{name}").replace("/static/server.css", "/static/{name}"))
              for method, path, _ in WALK}
    assert served == walked


@pytest.fixture(scope="module")
def first(app, course: Path):
    """s21 has typed MARKER into 1a, checked it, and checked a right 1b: work no one else may see."""
    browser = signed_in(app, "s21")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": MARKER, "action": "check"})
    browser.post("/a/assignment-1/1a/preview", json={"part": "", "text": MARKER}, headers={"x-csrf-token": token})
    answers = {f"answer:{part}": key_text("s21", course, "1b", part) for part in ("difference", "physical",
                                                                                   "justification")}
    browser.post("/a/assignment-1/1b", data={"csrf": token, **answers, "action": "check"})
    return browser


def _texts_of_first(app, course: Path) -> list[str]:
    """What only s21's own pages hold: their typed marker and their numbers for 1a."""
    from cvgrader import api  # the key of s21, to look for in everyone else's pages

    entry = next(entry for entry in api.key(student="s21", config=course) if entry.exercise.id == "1a")
    return [MARKER, "4242", f"{key_text('s21', course, '1a')}"] + [f"P = {entry.drawn['P']}"]


@pytest.mark.slow
def test_another_student_reaches_nothing_of_the_first(app, first, course: Path) -> None:
    other = signed_in(app, "s22")
    token = csrf_of(other.get("/a/assignment-1").text)
    mine = _texts_of_first(app, course)
    for method, path, body in WALK:
        if path == "/signout":
            continue  # signing out would end the walk; it is walked with no session below
        response = _send(other, method, path, body, token)
        text = response.text
        for secret in mine:
            assert secret not in text, (method, path, secret)
        assert SECRET not in text, (method, path)
    # What s22 did on their walk is theirs: s21's records are unchanged.
    assert [check.answers for check in app.state.server.store.checks("s21", "assignment-1", "1a")] == [{"": MARKER}]


def test_with_no_session_every_route_sends_to_sign_in_or_refuses(app, first) -> None:
    anonymous = client(app)
    public = {"/healthz", "/signin", "/static/server.js", "/static/server.css"}
    for method, path, body in WALK:
        response = _send(anonymous, method, path, body)
        assert MARKER not in response.text and SECRET not in response.text, (method, path)
        if path in public:
            continue
        if path == "/api/submit":
            assert response.status_code == 401
        elif path == "/signin":
            assert response.status_code == 403  # a form without its CSRF cookie
        else:
            assert response.status_code == 303 and response.headers["location"] == "/signin", (method, path)


def test_the_first_students_own_pages_hold_no_secret(app, first) -> None:
    for method, path, body in WALK:
        if path != "/signout":
            assert SECRET not in _send(first, method, path, body, csrf_of(first.get("/a/assignment-1").text)).text


def test_a_student_who_checks_too_fast_is_asked_to_wait(app, monkeypatch) -> None:
    browser = signed_in(app, "s23")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    monkeypatch.setattr(app.state.server, "checks", RateLimit(60, burst=1, clock=lambda: 100.0))
    first = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[1, 1]", "action": "check"})
    second = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "[2, 2]", "action": "check"})
    assert first.status_code == 200 and second.status_code == 429
    assert "Wait a minute, then check again." in second.text
    assert len(app.state.server.store.checks("s23", "assignment-1", "1a")) == 1  # the refused one cost nothing
    assert 'value="[2, 2]"' in second.text  # and its answer was saved


def test_a_rate_limit_refills_with_time_per_student() -> None:
    now = [0.0]
    limit = RateLimit(60, burst=2, clock=lambda: now[0])
    assert limit.allow("a") and limit.allow("a") and not limit.allow("a")
    assert limit.allow("b")  # another student has their own bucket
    now[0] += 1.0
    assert limit.allow("a") and not limit.allow("a")


def test_a_body_over_the_limit_is_refused(app) -> None:
    browser = signed_in(app, "s24")
    token = csrf_of(browser.get("/a/assignment-1/1a").text)
    limit = app.state.server.settings.max_body_bytes
    response = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": "1" * (limit + 10), "action": "save"})
    assert response.status_code == 413 and "larger than" in response.text
    assert app.state.server.store.answers("s24", "assignment-1") == {}


@pytest.mark.slow
def test_grading_processes_grade_and_a_full_queue_says_busy(course: Path, tmp_path: Path) -> None:
    pool = GradingPool(ServerSettings(config=course, db=str(tmp_path / "db.sqlite")), size=1, pending=2)
    try:
        pool.warm()

        async def many() -> list[object]:
            jobs = [pool.run("check_item", assignment="assignment-1", exercise="1a", student="s25",
                             texts={"": "[1, 2]"}) for _ in range(3)]
            return await asyncio.gather(*jobs, return_exceptions=True)

        # In a thread of its own: Playwright's session (the browser tests) keeps an event loop in this one.
        with ThreadPoolExecutor(1) as thread:
            outcomes = thread.submit(asyncio.run, many()).result()
    finally:
        pool.close()
    graded = [outcome for outcome in outcomes if not isinstance(outcome, BaseException)]
    assert [type(outcome) for outcome in outcomes if isinstance(outcome, BaseException)] == [Busy]
    assert len(graded) == 2 and all(outcome.status == "incorrect" for outcome in graded)
