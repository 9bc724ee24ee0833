"""`cvgrade serve` itself: a process that answers /healthz once ready and grades in its own pool."""

from __future__ import annotations

import re
from pathlib import Path

import httpx
import pytest
from serverkit import key_text

from cvgrader.server.store import Store


@pytest.mark.slow
def test_cvgrade_serve_signs_in_and_grades_in_its_pool(live_server: tuple[str, Path], course: Path) -> None:
    address, db = live_server
    store = Store.open(str(db))
    try:
        store.add_token("live-token-s30-0123456789", student="s30", role="student")
    finally:
        store.close()
    with httpx.Client(base_url=address, follow_redirects=True) as browser:
        assert browser.get("/healthz").text == "ok\n"
        page = browser.get("/signin", params={"token": "live-token-s30-0123456789"})
        assert page.status_code == 200 and "Signed in as <strong>s30</strong>" in page.text
        token = re.search(r'name="csrf-token" content="([^"]+)"', browser.get("/a/assignment-1/1a").text).group(1)
        checked = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": key_text("s30", course, "1a"),
                                                           "action": "check"})
        assert checked.status_code == 200 and "status-correct" in checked.text
        assert checked.headers["content-security-policy"].startswith("default-src 'none'")


def test_serve_refuses_a_broken_course_with_its_message(tmp_path: Path) -> None:
    from click.testing import CliRunner

    from cvgrader.cli import main

    broken = tmp_path / "cvgrade.toml"
    broken.write_text("[variants]\nenabled = true\n")
    result = CliRunner().invoke(main, ["serve", "--config", str(broken), "--db", str(tmp_path / "x.sqlite")])
    assert result.exit_code == 2 and "no secret" in result.output
