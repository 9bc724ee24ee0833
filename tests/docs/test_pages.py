"""Every documentation page runs as written: README.md and docs/*.md declare their commands, files and
outputs in invisible steps (docpages), and no page shows a cvgrade command that no step runs."""

from __future__ import annotations

from pathlib import Path

import pytest
from docpages import PAGES, Reader, Scenario, scenarios, shown_commands
from docsetups import SETUPS


def _cases():
    for page in PAGES:
        for scenario in scenarios(page):
            marks = [pytest.mark.slow] if scenario.slow else []
            yield pytest.param(page, scenario, marks=marks,
                               id=f"{page.name}:{scenario.line}:{scenario.setup.replace(' ', '-')}")


@pytest.mark.parametrize(("page", "scenario"), list(_cases()))
def test_the_page_runs_as_written(page: Path, scenario: Scenario, tmp_path, monkeypatch):
    Reader.follow(page, scenario, tmp_path / "reader", monkeypatch)


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_command_a_page_shows_is_run(page: Path):
    assert shown_commands(page) == [], "show these commands under a run step (or as an excerpt of a tested file)"


@pytest.mark.parametrize("page", PAGES, ids=lambda page: page.name)
def test_every_set_up_a_page_names_exists(page: Path):
    for scenario in scenarios(page):
        assert scenario.setup in SETUPS, f"{page.name}:{scenario.line}: no set-up named {scenario.setup!r}"
