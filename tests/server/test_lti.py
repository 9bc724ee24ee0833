"""LTI 1.3 against a simulated LMS: launches sign in the roster student, refusals say why, deep linking places an
item, the roster comes from the LMS, and each score reaches the LMS's line item once, retried when it fails."""

from __future__ import annotations

import json
import shutil
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, urlsplit

import jwt
import pytest
from lti_platform import CLIENT_ID, INSTRUCTOR, Platform, Running, new_key, write_lti_course
from serverkit import client, csrf_of, forms_of, key_text

from cvgrader import api
from cvgrader.io import paths
from cvgrader.io.roster import read_roster
from cvgrader.server import ServerSettings, create_app
from cvgrader.server.gradebook import GRADEBOOK_FILE, gradebook_folder, write_gradebook


@pytest.fixture(scope="module")
def platform() -> Iterator[Platform]:
    with Running(Platform()) as running:
        yield running


@pytest.fixture(scope="module")
def tool_key() -> Any:
    return new_key()


@pytest.fixture(scope="module")
def course(tmp_path_factory: pytest.TempPathFactory, platform: Platform, tool_key: Any) -> Path:
    return write_lti_course(tmp_path_factory.mktemp("lti-course"), platform, tool_key)


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory, course: Path) -> Iterator[Any]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from starlette.testclient import TestClient
    db = tmp_path_factory.mktemp("lti-server") / "server.sqlite"
    made = create_app(ServerSettings(config=course, db=str(db), extra={"lti_retry_seconds": 3600}), inline=True)
    with TestClient(made):
        yield made


def login(browser: Any, platform: Platform) -> tuple[str, str]:
    """The LMS's third-party login: the tool redirects to the LMS's authorization endpoint; (state, nonce)."""
    response = browser.get("/lti/login", params={"iss": platform.issuer, "login_hint": "opaque",
                                                 "target_link_uri": "http://testserver/lti/launch",
                                                 "client_id": CLIENT_ID}, follow_redirects=False)
    assert response.status_code == 302, response.text
    location = urlsplit(response.headers["location"])
    assert f"{location.scheme}://{location.netloc}{location.path}" == f"{platform.url}/auth"
    params = {key: values[0] for key, values in parse_qs(location.query).items()}
    assert params["client_id"] == CLIENT_ID and params["redirect_uri"] == "http://testserver/lti/launch"
    return params["state"], params["nonce"]


def launch(app: Any, platform: Platform, *, browser: Any = None, **claims: Any) -> tuple[Any, Any]:
    """A whole launch in a fresh browser: login, then the LMS's form posting its id_token; (browser, response)."""
    browser = browser or client(app)
    state, nonce = login(browser, platform)
    token = platform.id_token(nonce=nonce, **claims)
    return browser, browser.post("/lti/launch", data={"id_token": token, "state": state}, follow_redirects=False)


def student_launch(app: Any, platform: Platform, number: int, **claims: Any) -> tuple[Any, Any]:
    return launch(app, platform, user=f"lms-user-{number}", username=f"user{number:02d}",
                  email=f"s{number:02d}@uni.example", **claims)


def check(browser: Any, exercise: str, answer: str) -> None:
    page = browser.get(f"/a/assignment-1/{exercise}")
    assert page.status_code == 200, page.text
    sent = browser.post(f"/a/assignment-1/{exercise}", data={"csrf": csrf_of(page.text), "answer:": answer,
                                                            "action": "check"}, follow_redirects=False)
    assert sent.status_code == 303, sent.text


def lms_scores(platform: Platform) -> dict[str, float]:
    """The LMS gradebook of assignment-1, by LMS user id."""
    return {user: score for (item, user), score in platform.latest().items() if item == platform.lineitem("assignment-1")}


def test_a_launch_signs_the_roster_student_in_and_lands_on_their_assignment(app, platform: Platform) -> None:
    browser, response = student_launch(app, platform, 3, exercise="1a")
    assert response.status_code == 303 and response.headers["location"] == "/a/assignment-1/1a"
    page = browser.get("/a/assignment-1/1a")
    assert page.status_code == 200 and "s03" in page.text
    assert "lti1p3-state" in " ".join(browser.cookies.keys())  # the login's state cookie went with the form


def test_the_tools_keys_are_served_at_the_standard_path(app, tool_key: Any) -> None:
    keys = client(app).get("/.well-known/jwks.json").json()["keys"]
    public = jwt.algorithms.RSAAlgorithm.from_jwk(json.dumps(keys[0]))
    assert public.public_numbers() == tool_key.public_key().public_numbers()
    assert keys[0]["kid"] and keys[0]["alg"] == "RS256"


def test_an_unknown_user_gets_a_page_and_no_account(app, platform: Platform) -> None:
    _, response = launch(app, platform, user="lms-stranger", username="stranger", email="x@elsewhere.example")
    assert response.status_code == 403
    assert "You are not on this course&#39;s roster" in response.text and "stranger" in response.text
    store = app.state.server.store
    assert store.lti_get("user:stranger") is None
    assert not any(check.student == "stranger" for check in store.checks(None, "assignment-1"))


@pytest.mark.parametrize(("claims", "said"), [
    ({"key": "other"}, "signature does not match"),
    ({"audience": "another-tool"}, "meant for another tool"),
    ({"expires_in": -120}, "signature has expired"),
    ({"context": "another-course"}, "is not one this course server serves"),
])
def test_a_launch_that_cannot_be_trusted_is_refused_with_a_page(app, platform: Platform, claims: dict[str, Any],
                                                                 said: str) -> None:
    if claims.get("key") == "other":
        claims = {"key": new_key()}
    browser, response = student_launch(app, platform, 4, **claims)
    assert response.status_code == 403, response.text
    assert "This launch from your course was refused" in response.text and said in response.text
    assert browser.get("/a/assignment-1", follow_redirects=False).status_code == 303  # not signed in


def test_a_replayed_id_token_is_refused(app, platform: Platform) -> None:
    browser = client(app)
    state, nonce = login(browser, platform)
    token = platform.id_token(nonce=nonce, user="lms-user-5", username="user05")
    first = browser.post("/lti/launch", data={"id_token": token, "state": state}, follow_redirects=False)
    assert first.status_code == 303
    again = client(app)
    again.cookies.update({name: value for name, value in browser.cookies.items() if name.startswith("lti1p3")})
    replay = again.post("/lti/launch", data={"id_token": token, "state": state}, follow_redirects=False)
    assert replay.status_code == 403 and "used before" in replay.text


def test_deep_linking_places_one_exercise_with_its_score_column(app, platform: Platform, tool_key: Any) -> None:
    browser, response = launch(app, platform, user="lms-prof", roles=(INSTRUCTOR,), assignment=None,
                               deep_link_return=f"{platform.url}/deep-link-return")
    assert response.status_code == 200, response.text
    choice = forms_of(response.text).forms[0]
    sent = browser.post(choice["action"], data={"launch_id": choice["fields"]["launch_id"], "item": "assignment-1/2a"})
    assert sent.status_code == 200, sent.text
    back = forms_of(sent.text).forms[0]
    assert back["action"] == f"{platform.url}/deep-link-return"
    assert f"form-action 'self' {platform.url}" in sent.headers["content-security-policy"]
    message = jwt.decode(back["fields"]["JWT"], tool_key.public_key(), algorithms=["RS256"], audience=platform.issuer)
    assert message["iss"] == CLIENT_ID
    assert message["https://purl.imsglobal.org/spec/lti/claim/message_type"] == "LtiDeepLinkingResponse"
    assert message["https://purl.imsglobal.org/spec/lti-dl/claim/data"] == "opaque-42"
    (item,) = message["https://purl.imsglobal.org/spec/lti-dl/claim/content_items"]
    assert item["custom"] == {"assignment": "assignment-1", "exercise": "2a"}
    assert item["url"] == "http://testserver/lti/launch" and "lineItem" not in item  # scores go to the assignment's
    # The whole assignment, placed, gets its score column of all its points.
    browser, response = launch(app, platform, user="lms-prof", roles=(INSTRUCTOR,), assignment=None,
                               deep_link_return=f"{platform.url}/deep-link-return")
    choice = forms_of(response.text).forms[0]
    sent = browser.post(choice["action"], data={"launch_id": choice["fields"]["launch_id"], "item": "assignment-1"})
    message = jwt.decode(forms_of(sent.text).forms[0]["fields"]["JWT"], tool_key.public_key(), algorithms=["RS256"],
                         audience=platform.issuer)
    (whole,) = message["https://purl.imsglobal.org/spec/lti-dl/claim/content_items"]
    assert whole["custom"] == {"assignment": "assignment-1"}
    assert whole["lineItem"]["scoreMaximum"] == sum(e.points for e in app.state.server.bank.assignments["assignment-1"].exercises)
    # A student's launch of that item lands on the exercise.
    _, landed = student_launch(app, platform, 6, exercise="2a")
    assert landed.headers["location"] == "/a/assignment-1/2a"


def test_a_student_may_not_deep_link(app, platform: Platform) -> None:
    _, response = student_launch(app, platform, 7, deep_link_return=f"{platform.url}/deep-link-return")
    assert response.status_code == 403 and "Only a course&#39;s instructors" in response.text


def test_the_roster_comes_from_the_lms(app, platform: Platform, tmp_path: Path) -> None:
    student_launch(app, platform, 8)  # a launch tells the tool where the class list is
    platform.members[:] = [
        {"user_id": "lms-user-8", "name": "Student 8", "email": "s08@uni.example", "ext_user_username": "user08",
         "roles": ["http://purl.imsglobal.org/vocab/lis/v2/membership#Learner"], "status": "Active"},
        {"user_id": "lms-new", "name": "Nora New", "given_name": "Nora", "family_name": "New",
         "email": "nora@uni.example", "ext_user_username": "nnew", "roles": ["Learner"], "status": "Active"},
        {"user_id": "lms-prof", "name": "Prof", "roles": [INSTRUCTOR], "status": "Active"}]
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name,username,email\ns08,Student 8,user08,\n")
    from cvgrader.server.lti.roster_sync import sync_roster

    service = app.state.server.lti
    learners, new = sync_roster(lti=service.lti, store=service.store, out=roster)
    assert (learners, new) == (2, 1)
    entries = {entry.student: entry for entry in read_roster(roster)}
    assert set(entries) == {"s08", "nnew"}  # the instructor is not a student
    assert entries["s08"].email == "s08@uni.example" and entries["nnew"].name == "Nora New"
    assert service.store.lti_get("user:nnew") == "lms-new"  # their scores can go back before they launch


def test_each_score_reaches_the_lms_once_and_a_failed_post_waits_and_is_retried(app, platform: Platform,
                                                                              course: Path) -> None:
    browser, _ = student_launch(app, platform, 9)
    before = len(platform.scores)
    check(browser, "1a", key_text("s09", course, "1a"))
    posted = [score for score in platform.scores[before:] if score["userId"] == "lms-user-9"]
    assert len(posted) == 1 and posted[0]["scoreGiven"] == 2.0 and posted[0]["gradingProgress"] == "FullyGraded"
    service = app.state.server.lti
    assert service.sync() == (0, 0)  # nothing new: nothing posted again
    assert len([score for score in platform.scores if score["userId"] == "lms-user-9"]) == 1

    platform.refuse_scores = 1  # the LMS is down for the next post
    check(browser, "2a", "[1, 2]")  # wrong: the score stays 2, nothing new to send
    check(browser, "1e", key_text("s09", course, "1e"))
    waiting = {row["student"]: row for row in service.store.lti_scores("assignment-1", waiting=True)}
    assert waiting["s09"]["tries"] == 1 and "503" in waiting["s09"]["error"]
    instructor_page = _instructor(app).get("/instructor/assignment-1").text
    assert "waits: " in instructor_page and "1 failed try" in instructor_page
    assert service.sync() == (1, 0)  # the retry
    assert lms_scores(platform)["lms-user-9"] == service.live_score("s09", "assignment-1")[0] > 2.0
    assert "sent " in _instructor(app).get("/instructor/assignment-1").text


def _instructor(app: Any) -> Any:
    from serverkit import signed_in

    return signed_in(app, "prof", role="instructor")


@pytest.mark.slow
def test_the_lms_holds_the_gradebooks_scores_for_a_class_of_20_after_grading_a_regrade_and_a_review(
        app, platform: Platform, course: Path, tmp_path: Path) -> None:
    answers = ["1a", "1e", "2a"]
    for number in range(1, 21):
        browser, response = student_launch(app, platform, number)
        assert response.status_code == 303
        for position, exercise in enumerate(answers):  # each student right on a different share of the items
            right = (number + position) % 3 != 0
            check(browser, exercise, key_text(f"s{number:02d}", course, exercise) if right else "[0, 0]")
    state = app.state.server
    service = state.lti
    service.sync()
    users = {f"s{number:02d}": f"lms-user-{number}" for number in range(1, 21)}

    def gradebook() -> dict[str, float]:
        from cvgrader.batch.gradebook import Gradebook

        with Gradebook.open(db, write=False, create=False) as book:
            return {users[student]: attempt.score for student, attempt in book.counted("last").items()
                    if student in users}

    def lms() -> dict[str, float]:
        return {user: score for user, score in lms_scores(platform).items() if user in users.values()}

    assert lms() == {users[s]: service.live_score(s, "assignment-1")[0] for s in users}  # as they worked
    write_gradebook(store=state.store, bank=state.bank, settings=state.settings, assignment="assignment-1")
    db = gradebook_folder(state.settings, "assignment-1") / GRADEBOOK_FILE
    service.sync()
    assert lms() == gradebook() and len(set(lms().values())) > 1

    # A regrade that changes scores: the teacher doubles 1a's points.
    bank = Path(shutil.copytree(paths.assignment_dir(), tmp_path / "assignment-1"))
    (bank / "1a.yaml").write_text((bank / "1a.yaml").read_text().replace("points: 2", "points: 4"))
    regraded = api.regrade(db=db, exercises=bank, write=True)
    assert len(regraded.changes) > 10
    before = len(platform.scores)
    service.sync()
    assert lms() == gradebook() and len(platform.scores) - before == len(regraded.changes)

    # A person's review: s01's 1a marked down to half a point.
    from cvgrader.batch.gradebook import Gradebook

    with Gradebook.open(db, write=False, create=False) as book:
        attempt = book.counted("last")["s01"].id
    review = tmp_path / "review.csv"
    review.write_text(f"student,attempt,exercise,part,score,comment\ns01,{attempt},1a,,0.5,Half: the sign is wrong.\n")
    assert api.review_import(review=review, db=db).changed == 1
    before = len(platform.scores)
    service.sync()
    assert lms() == gradebook()
    assert lms()[users["s01"]] < service.live_score("s01", "assignment-1")[0]  # the person's grade went
    assert len(platform.scores) - before == 1  # only the changed score was posted again


def test_the_score_sent_is_after_the_late_penalty(app, platform: Platform, course: Path) -> None:
    import dataclasses
    from datetime import datetime, timedelta, timezone

    from cvgrader.io.course import Deadline
    from cvgrader.server.lti.service import LtiService

    browser, _ = student_launch(app, platform, 10)
    check(browser, "1a", key_text("s10", course, "1a"))
    state = app.state.server
    on_time, max_score = state.lti.live_score("s10", "assignment-1")
    assert on_time >= 2.0  # 1a right, and whatever else s10 checked before
    # The same work with a deadline two and a half days before it: three days late at 10% a day.
    late_course = dataclasses.replace(state.bank.course, deadline=Deadline(
        datetime.now(timezone.utc) - timedelta(days=2, hours=12), 0.1))
    late = LtiService(lti=state.bank.course.lti, settings=state.settings, store=state.store,
                      bank=dataclasses.replace(state.bank, course=late_course))
    assert late.live_score("s10", "assignment-1") == (pytest.approx(on_time * 0.7), max_score)


def test_the_servers_retry_loop_sends_a_waiting_score_by_itself(app, platform: Platform) -> None:
    import asyncio
    import threading

    from cvgrader.server.lti.service import LtiService

    state = app.state.server
    state.store.lti_put("user:s11", "lms-user-11")
    state.store.lti_put("lineitem:assignment-1", {"lineitem": platform.lineitem("assignment-1"),
                                                  "scope": ["https://purl.imsglobal.org/spec/lti-ags/scope/score"]})
    state.store.queue_score("assignment-1", "s11", 4.25, 60.0)
    loop_service = LtiService(lti=state.bank.course.lti, settings=state.settings, bank=state.bank, store=state.store,
                              retry_seconds=0.01)

    def waiting_for(student: str) -> bool:
        return any(row["student"] == student for row in state.store.lti_scores("assignment-1", waiting=True))

    async def run() -> None:
        loop_service.start()
        for _ in range(500):  # counted rounds of waiting, not a time limit
            if not waiting_for("s11"):
                break
            await asyncio.sleep(0.01)
        await loop_service.stop()

    # In a thread of its own: Playwright's sync API may hold this thread's event loop (the browser tests).
    worker = threading.Thread(target=lambda: asyncio.run(run()))
    worker.start()
    worker.join()
    assert lms_scores(platform)["lms-user-11"] == 4.25
    assert not waiting_for("s11")


def test_a_launch_without_its_login_state_suggests_a_new_window(app, platform: Platform) -> None:
    _, nonce = login(client(app), platform)  # the login happened in another browser (or a frame without cookies)
    token = platform.id_token(nonce=nonce, user="lms-user-12", username="user12")
    response = client(app).post("/lti/launch", data={"id_token": token, "state": "state-elsewhere"})
    assert response.status_code == 403 and "open it in a new window" in response.text
