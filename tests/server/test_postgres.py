"""The server's records in PostgreSQL, for several server processes or machines: a real server started by the test."""

from __future__ import annotations

import glob
import os
import shutil
import socket
import subprocess
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from serverkit import csrf_of, key_text, signed_in

from cvgrader.server import ServerSettings, create_app
from cvgrader.server.store import NoAttemptsLeft, Store


def _binaries() -> tuple[str, str] | None:
    """Debian's initdb and pg_ctl: on the PATH, or in /usr/lib/postgresql/<version>/bin."""
    found = shutil.which("initdb"), shutil.which("pg_ctl")
    if all(found):
        return found  # type: ignore[return-value]
    for folder in sorted(glob.glob("/usr/lib/postgresql/*/bin"), reverse=True):
        if Path(folder, "initdb").exists() and Path(folder, "pg_ctl").exists():
            return f"{folder}/initdb", f"{folder}/pg_ctl"
    return None


@pytest.fixture(scope="module")
def postgres(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """The address of a PostgreSQL server of this test module's own, in its temporary folder."""
    binaries = _binaries()
    if binaries is None:
        pytest.skip("PostgreSQL is not installed (apt-get install -y postgresql gives initdb and pg_ctl)")
    initdb, pg_ctl = binaries
    root = tmp_path_factory.mktemp("postgres")
    data = root / "data"
    prefix: list[str] = []
    if os.geteuid() == 0:
        # PostgreSQL refuses to run as root: it runs as Debian's postgres user, which must be able to
        # reach its folder inside the test's temporary tree (search permission only, no listing).
        if shutil.which("runuser") is None:
            pytest.skip("running as root, and runuser is missing to start PostgreSQL as another user")
        prefix = ["runuser", "-u", "postgres", "--"]
        for folder in [root, *root.parents]:
            if folder == Path("/tmp") or folder == Path("/"):
                break
            folder.chmod(folder.stat().st_mode | 0o001)
        shutil.chown(root, "postgres")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    subprocess.run([*prefix, initdb, "-D", str(data), "-A", "trust", "-U", "postgres", "--no-sync"], check=True,
                   capture_output=True)
    subprocess.run([*prefix, pg_ctl, "-D", str(data), "-l", str(root / "log"), "-w", "-o",
                    f"-p {port} -k {root} -c listen_addresses=127.0.0.1 -c fsync=off", "start"],
                   check=True, capture_output=True)
    try:
        yield f"postgresql://postgres@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run([*prefix, pg_ctl, "-D", str(data), "-m", "immediate", "stop"], capture_output=True)


def test_tokens_sessions_and_answers_are_kept_in_postgresql(postgres: str) -> None:
    store = Store.open(postgres)
    try:
        store.add_token("pg-token-0123456789abcdef", student="p01", role="student")
        assert store.token_owner("pg-token-0123456789abcdef") == ("p01", "student")
        session = store.open_session("session-id-0123456789", "pg-token-0123456789abcdef", "csrf-value")
        assert session is not None and store.session("session-id-0123456789") == session
        store.save_answers("p01", "assignment-1", "1a", {"": "[1, 2]"})
        store.save_answers("p01", "assignment-1", "1a", {"": "[3, 4]"})  # saved as typed: the newest wins
        assert store.answers("p01", "assignment-1") == {"1a": {"": "[3, 4]"}}
        assert store.revoke("p01") == 1 and store.session("session-id-0123456789") is None
    finally:
        store.close()


def test_two_processes_cannot_both_take_the_last_attempt(postgres: str) -> None:
    stores = [Store.open(postgres) for _ in range(4)]  # a connection each, as separate server processes have
    taken: list[int] = []
    refused: list[str] = []

    def check(store: Store) -> None:
        for _ in range(3):
            try:
                taken.append(store.reserve_check("p02", "assignment-1", "1a", {"": "1"}, allowed=3)[0])
            except NoAttemptsLeft:
                refused.append("refused")

    threads = [threading.Thread(target=check, args=(store,)) for store in stores]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    try:
        assert len(taken) == 3 and len(refused) == 9
        assert sorted(check.attempt for check in stores[0].checks("p02", "assignment-1", "1a")) == [1, 2, 3]
    finally:
        for store in stores:
            store.close()


@pytest.mark.slow
def test_the_server_runs_on_postgresql(postgres: str, course: Path) -> None:
    import warnings  # Starlette's note that its TestClient will move from httpx

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from starlette.testclient import TestClient  # only this test serves a second app
    made = create_app(ServerSettings(config=course, db=postgres), inline=True)
    with TestClient(made):
        browser = signed_in(made, "p03")
        token = csrf_of(browser.get("/a/assignment-1/1a").text)
        page = browser.post("/a/assignment-1/1a", data={"csrf": token, "answer:": key_text("p03", course, "1a"),
                                                        "action": "check"}).text
        assert "status-correct" in page and "1 check left." in page
