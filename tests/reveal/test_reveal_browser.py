"""The report with a course's config, in Debian's Chromium: no expected answer before the deadline, each one after."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest

from cvgrader import api

from browser import look_at

pytestmark = [pytest.mark.browser, pytest.mark.slow]

DUE = datetime(2026, 3, 1, 23, 59, tzinfo=timezone(timedelta(hours=1)))


def test_the_report_shows_the_key_only_after_the_deadline(chromium, tmp_path: Path) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text(f"[deadline]\ndue = {DUE.isoformat()}\n", encoding="utf-8")
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  1a: [1, 2]\n  3b: R (P - T)\n", encoding="utf-8")
    seen = {}
    for name, now in (("before", DUE - timedelta(seconds=1)), ("after", DUE)):
        report = tmp_path / f"{name}.html"
        api.submit(answers=answers, config=config, now=now, outputs={"html": report})
        seen[name] = look_at(chromium, report, tmp_path / f"{name}.png")
        assert seen[name]["errors"] == [] and seen[name]["requests"] == [seen[name]["url"]]
    before, after = seen["before"]["text"], seen["after"]["text"]
    assert "Expected:" not in before and "Rᵀ(P − T)" not in before
    assert "The expected answers are not shown yet" in before
    assert after.count("Expected:") >= 30 and "Rᵀ(P − T)" in after
    assert "not shown yet" not in after
