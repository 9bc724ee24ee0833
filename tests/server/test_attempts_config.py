"""The course config's [attempts]: how often each item may be checked on the server, and which check counts."""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.io.course import AttemptSettings, CourseConfigError, load_course


def test_attempts_are_unlimited_and_the_best_counts_by_default(tmp_path: Path) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text("[deadline]\ndue = 2026-03-01T23:59:00+01:00\n")
    assert load_course(config).attempts == AttemptSettings(None, "best")


def test_attempts_are_read(tmp_path: Path) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text('[attempts]\nper_item = 3\ncounts = "last"\n')
    assert load_course(config).attempts == AttemptSettings(3, "last")


@pytest.mark.parametrize("section, said", [
    ("per_item = 0", "attempts.per_item: expected a whole number of checks, at least 1"),
    ("per_item = true", "attempts.per_item: expected a whole number"),
    ("per_item = 2.5", "attempts.per_item: expected a whole number"),
    ('counts = "worst"', "attempts.counts: expected one of best, last, first"),
    ("tries = 3", "attempts.tries: unknown key"),
])
def test_a_bad_attempts_section_says_what_to_write(tmp_path: Path, section: str, said: str) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text(f"[attempts]\n{section}\n")
    with pytest.raises(CourseConfigError, match=said):
        load_course(config)
