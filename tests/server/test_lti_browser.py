"""LTI in Debian's Chromium: the LMS's launch form posts, the student lands on their assignment signed in, answers,
and the simulated LMS records their score."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from urllib.parse import urlencode

import pytest
from lti_platform import CLIENT_ID, Platform, Running, new_key, write_lti_course
from serverkit import key_text, served

from cvgrader.server.store import Store

pytestmark = [pytest.mark.browser, pytest.mark.slow]


@pytest.fixture(scope="module")
def lms_and_tool(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Platform, str, Path, Path]]:
    """The simulated LMS in this process, and `cvgrade serve` with its [lti] in its own: (LMS, tool address, config)."""
    folder = tmp_path_factory.mktemp("lti-live")
    with Running(Platform()) as platform:
        config = write_lti_course(folder, platform, new_key(), students=3)
        with served(config, folder / "live.sqlite", folder) as address:
            yield platform, address, config, folder / "live.sqlite"


def test_a_student_launched_from_the_lms_answers_and_the_lms_records_the_score(chromium, lms_and_tool) -> None:
    platform, address, config, db = lms_and_tool
    context = chromium.new_context(viewport={"width": 1000, "height": 900})
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        # The LMS starts the third-party login; the login hint carries who the LMS says is launching.
        hint = json.dumps({"user": "lms-user-2", "username": "user02", "email": "s02@uni.example"})
        page.goto(f"{address}/lti/login?" + urlencode({"iss": platform.issuer, "login_hint": hint,
                                                       "target_link_uri": f"{address}/lti/launch",
                                                       "client_id": CLIENT_ID}))
        page.get_by_role("button", name="Open the assignment").click()  # the LMS's launch form posts
        page.wait_for_url(f"{address}/a/assignment-1")  # the assignment the LMS item names
        assert "Signed in as s02" in page.inner_text("header")
        page.get_by_role("link", name="1a Projecting a point with a pinhole camera").click()
        page.get_by_label("Your answer").fill(key_text("s02", config, "1a"))
        page.get_by_role("button", name="Check").click()
        page.locator("#feedback").wait_for()
        assert "Correct" in page.inner_text("#feedback")
        for _ in range(200):  # counted waits: the score goes once the student's page has been answered
            if platform.scores:
                break
            time.sleep(0.05)
        assert [(score["userId"], score["scoreGiven"]) for score in platform.scores] == [("lms-user-2", 2.0)]
        assert platform.scores[0]["lineitem"] == platform.lineitem("assignment-1")
        assert errors == []
        # The instructor's class page says what the LMS has.
        store = Store.open(str(db))
        try:
            store.add_token("lti-browser-instructor-0123456789", student="prof", role="instructor")
        finally:
            store.close()
        page.goto(f"{address}/signin?token=lti-browser-instructor-0123456789")
        page.goto(f"{address}/instructor/assignment-1")
        assert "LMS gradebook: 1 score sent, 0 waiting" in page.inner_text(".lti-summary")
        row = page.get_by_role("row", name="s02")
        assert "sent 2" in row.inner_text()
    finally:
        context.close()
