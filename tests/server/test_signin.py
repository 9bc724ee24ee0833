"""Signing in by personal link: tokens stored as hashes, cookies, revocation, roles, CSRF on every form."""

from __future__ import annotations

import csv
import io
import sqlite3
from pathlib import Path

from click.testing import CliRunner
from serverkit import STUDENTS, client, csrf_of, forms_of, signed_in

from cvgrader.cli import main
from cvgrader.server.store import Store


def test_healthz_answers_once_the_server_is_ready(app) -> None:
    response = client(app).get("/healthz")
    assert response.status_code == 200 and response.text == "ok\n"


def test_a_link_signs_in_with_an_httponly_lax_cookie(app) -> None:
    app.state.server.store.add_token("link-token-s01-abcdefghij", student="s01", role="student")
    browser = client(app)
    response = browser.get("/signin?token=link-token-s01-abcdefghij", follow_redirects=False)
    assert response.status_code == 303 and response.headers["location"] == "/"
    cookie = response.headers["set-cookie"]
    assert "cvgrade_session=" in cookie and "HttpOnly" in cookie and "SameSite=lax" in cookie
    assert "Secure" not in cookie  # plain http: a Secure cookie would never come back
    assert response.headers["referrer-policy"] == "no-referrer"
    page = browser.get("/a/assignment-1").text
    assert "Signed in as <strong>s01</strong>" in page


def test_under_https_the_cookie_is_secure(app) -> None:
    app.state.server.store.add_token("link-token-s02-abcdefghij", student="s02", role="student")
    response = client(app, https=True).get("/signin?token=link-token-s02-abcdefghij", follow_redirects=False)
    assert "Secure" in response.headers["set-cookie"]


def test_a_wrong_token_signs_no_one_in(app) -> None:
    browser = client(app)
    response = browser.get("/signin?token=not-a-token", follow_redirects=False)
    assert response.status_code == 403 and "set-cookie" not in response.headers
    assert "ask them for a new one" in response.text
    assert browser.get("/a/assignment-1", follow_redirects=False).headers["location"] == "/signin"


def test_the_pasted_token_form_carries_its_own_csrf_token(app) -> None:
    app.state.server.store.add_token("pasted-token-s03-abcdefgh", student="s03", role="student")
    browser = client(app)
    page = browser.get("/signin").text
    fields = forms_of(page).forms[0]["fields"]
    refused = browser.post("/signin", data={"token": "pasted-token-s03-abcdefgh", "csrf": "forged"},
                           follow_redirects=False)
    assert refused.status_code == 403
    accepted = browser.post("/signin", data={"token": "pasted-token-s03-abcdefgh", "csrf": fields["csrf"]},
                            follow_redirects=False)
    assert accepted.status_code == 303 and "cvgrade_session=" in accepted.headers["set-cookie"]


def test_revoking_ends_the_session_and_the_link(app) -> None:
    browser = signed_in(app, "s04")
    assert browser.get("/a/assignment-1", follow_redirects=False).status_code == 200
    assert app.state.server.store.revoke("s04") == 1
    assert browser.get("/a/assignment-1", follow_redirects=False).headers["location"] == "/signin"
    again = client(app).get("/signin?token=token-for-s04-student-0123456789", follow_redirects=False)
    assert again.status_code == 403


def test_only_hashes_of_tokens_are_stored(app, server_db: Path) -> None:
    signed_in(app, "s05")
    with sqlite3.connect(server_db) as db:
        stored = " ".join(str(row) for table in ("server_tokens", "server_sessions")
                          for row in db.execute(f"SELECT * FROM {table}"))
    assert "token-for-s05-student-0123456789" not in stored
    assert "s05" in stored  # the rows are there, under the hash


def test_every_form_carries_the_sessions_csrf_token_and_a_forged_one_is_refused(app) -> None:
    browser = signed_in(app, "s06")
    for address in ("/a/assignment-1", "/a/assignment-1/1a", "/a/assignment-1/2b"):
        page = browser.get(address).text
        token = csrf_of(page)
        posted = [form for form in forms_of(page).forms if form["method"] == "post"]
        assert posted, address
        assert all(form["fields"].get("csrf") == token for form in posted), address
    forged = browser.post("/a/assignment-1/1a", data={"csrf": "forged", "answer:": "[1, 2]", "action": "check"})
    assert forged.status_code == 403
    assert app.state.server.store.checks("s06", "assignment-1", "1a") == []
    preview = browser.post("/a/assignment-1/1a/preview", json={"part": "", "text": "[1, 2]"})
    assert preview.status_code == 403
    assert browser.post("/signout", data={"csrf": "forged"}).status_code == 403


def test_signing_out_ends_the_session(app) -> None:
    browser = signed_in(app, "s07")
    token = csrf_of(browser.get("/a/assignment-1").text)
    assert browser.post("/signout", data={"csrf": token}, follow_redirects=False).status_code == 303
    assert browser.get("/a/assignment-1", follow_redirects=False).headers["location"] == "/signin"


def test_the_instructor_role_opens_the_class_page_and_a_student_is_refused(app) -> None:
    assert signed_in(app, "s08").get("/instructor/assignment-1").status_code == 403
    page = signed_in(app, "ta", role="instructor").get("/instructor/assignment-1")
    assert page.status_code == 200 and "Class: Assignment 1" in page.text


def test_serve_tokens_writes_one_working_link_per_roster_student(tmp_path: Path, course: Path) -> None:
    db = tmp_path / "links.sqlite"
    result = CliRunner().invoke(main, ["serve", "tokens", "--config", str(course), "--db", str(db),
                                       "--base-url", "https://grader.example.edu/"])
    assert result.exit_code == 0, result.output
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert [row["student"] for row in rows] == sorted(STUDENTS)
    assert len({row["token"] for row in rows}) == len(rows)
    store = Store.open(str(db))
    try:
        for row in rows:
            assert row["link"] == f"https://grader.example.edu/signin?token={row['token']}"
            assert store.token_owner(row["token"]) == (row["student"], "student")
    finally:
        store.close()
    instructor = CliRunner().invoke(main, ["serve", "tokens", "--db", str(db), "--base-url", "http://x",
                                           "--instructor", "prof"])
    token = next(csv.DictReader(io.StringIO(instructor.stdout)))["token"]
    revoked = CliRunner().invoke(main, ["serve", "revoke", "--db", str(db), "prof"])
    assert revoked.exit_code == 0 and "prof: 1 token revoked." in revoked.output
    store = Store.open(str(db))
    try:
        assert store.token_owner(token) is None
    finally:
        store.close()
