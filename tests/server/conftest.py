"""One course server for the server tests (grading in-process), made once: loading Assignment 1 takes seconds."""

from __future__ import annotations

import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from serverkit import served, write_course

from cvgrader.server import ServerSettings, create_app


@pytest.fixture(scope="session")
def course(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The course config: variants on, two checks per item, the best counting."""
    return write_course(tmp_path_factory.mktemp("course"))


@pytest.fixture(scope="session")
def server_db(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("server") / "server.sqlite"


@pytest.fixture(scope="session")
def app(course: Path, server_db: Path) -> Iterator[Any]:
    """The app, started (its lifespan run) for the whole session; each test signs in its own students."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from starlette.testclient import TestClient  # lazy for start-up time: only the server tests need it
    made = create_app(ServerSettings(config=course, db=str(server_db)), inline=True)
    with TestClient(made):
        yield made


@pytest.fixture(scope="session")
def live_server(tmp_path_factory: pytest.TempPathFactory, course: Path) -> Iterator[tuple[str, Path]]:
    """`cvgrade serve` in its own process, grading in its own pool: (address, its database)."""
    folder = tmp_path_factory.mktemp("live")
    db = folder / "live.sqlite"
    with served(course, db, folder) as address:
        yield address, db
