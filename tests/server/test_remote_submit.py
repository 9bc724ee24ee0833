"""`cvgrade submit --server`: the server grades the file and the CLI prints what a local run prints;
a network or server failure exits 2 with a clear message, never a score."""

from __future__ import annotations

import json
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from click.testing import CliRunner
from serverkit import key_text

from cvgrader.cli import main

TOKEN = "remote-token-s26-0123456789abc"


@pytest.fixture(scope="module")
def server(app) -> Iterator[str]:
    """The session's app served over real HTTP by uvicorn, in a thread of this process."""
    import uvicorn  # only these tests serve over a socket

    app.state.server.store.add_token(TOKEN, student="s26", role="student")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    served = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", lifespan="off"))
    thread = threading.Thread(target=served.run, daemon=True)
    thread.start()
    for _ in range(200):  # counted tries, not a deadline: the thread binds the port within a few
        if served.started:
            break
        time.sleep(0.05)
    assert served.started
    yield f"http://127.0.0.1:{port}"
    served.should_exit = True
    thread.join(10)


def _answers(folder: Path, course: Path) -> Path:
    right = key_text("s26", course, "1a")
    path = folder / "answers.yaml"
    path.write_text(f"student: s26\nanswers:\n  1a: {right}\n  2a: [1, 2]\n  1c: nonsense\n")
    return path


@pytest.mark.slow
def test_a_remote_run_prints_the_table_and_json_of_a_local_run(server: str, course: Path, tmp_path: Path,
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    answers = _answers(tmp_path, course)
    local = CliRunner().invoke(main, ["submit", str(answers), "--config", str(course), "--report", "local.html",
                                      "--json", "local.json"])
    remote = CliRunner().invoke(main, ["submit", str(answers), "--server", server, "--token", TOKEN,
                                       "--report", "remote.html", "--json", "remote.json"])
    assert remote.exit_code == local.exit_code == 0, remote.output
    assert remote.stdout.replace("remote.html", "local.html") == local.stdout
    assert json.loads(Path("remote.json").read_text()) == json.loads(Path("local.json").read_text())
    remote_html = Path("remote.html").read_text()
    assert "Total: " in local.stdout and "1a" in remote_html
    # Before the deadline the course's reveal policy hides the key from a student's run, local or remote;
    # only an instructor's own run shows it.
    assert "Expected:" not in remote_html and "Expected:" not in Path("local.html").read_text()
    instructor = CliRunner().invoke(main, ["submit", str(answers), "--config", str(course), "--report", "key.html",
                                           "--instructor"])
    assert instructor.exit_code == 0, instructor.output
    assert "Expected:" in Path("key.html").read_text()


def test_a_remote_submission_counts_as_a_check_of_each_answered_item(server: str, app, course: Path,
                                                                      tmp_path: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text("answers:\n  3a: [1, 2]\n")
    result = CliRunner().invoke(main, ["submit", str(answers), "--server", server, "--token", TOKEN,
                                       "--report", "none"])
    assert result.exit_code == 0, result.output
    checks = app.state.server.store.checks("s26", "assignment-1", "3a")
    assert [check.answers for check in checks] == [{"": "[1, 2]"}]


def test_an_unreachable_server_exits_2_without_a_score(tmp_path: Path, course: Path) -> None:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]  # closed again: nothing listens there
    result = CliRunner().invoke(main, ["submit", str(_answers(tmp_path, course)), "--server",
                                       f"http://127.0.0.1:{port}", "--token", TOKEN, "--report", "none"])
    assert result.exit_code == 2
    assert "cannot reach the server" in result.output and "Total" not in result.output


def test_a_wrong_token_is_refused_with_what_to_do(server: str, tmp_path: Path, course: Path) -> None:
    result = CliRunner().invoke(main, ["submit", str(_answers(tmp_path, course)), "--server", server,
                                       "--token", "not-my-token", "--report", "none"])
    assert result.exit_code == 2 and "(401)" in result.output and "ask your teacher" in result.output
    assert "Total" not in result.output


def test_a_reply_that_is_not_the_servers_exits_2(server: str, tmp_path: Path, course: Path) -> None:
    # /healthz answers 200 with text: a --server pointing at something else must not give a score.
    result = CliRunner().invoke(main, ["submit", str(_answers(tmp_path, course)), "--server", f"{server}/healthz#",
                                       "--token", TOKEN, "--report", "none"])
    assert result.exit_code == 2 and "Total" not in result.output


def test_a_file_for_another_student_is_refused(server: str, tmp_path: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text("student: s27\nanswers:\n  1a: [1, 2]\n")
    result = CliRunner().invoke(main, ["submit", str(answers), "--server", server, "--token", TOKEN,
                                       "--report", "none"])
    assert result.exit_code == 2 and "says student: s27" in result.output


def test_without_a_token_it_says_how_to_give_one(tmp_path: Path, course: Path) -> None:
    result = CliRunner().invoke(main, ["submit", str(_answers(tmp_path, course)), "--server", "http://127.0.0.1:9"],
                                env={"CVGRADER_TOKEN": ""})
    assert result.exit_code == 2 and "CVGRADER_TOKEN" in result.output


def test_an_unusable_file_gets_the_message_a_local_run_gives(server: str, tmp_path: Path, course: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text("student: s26\nanswer:\n  1a: [1, 2]\n")
    local = CliRunner().invoke(main, ["submit", str(answers), "--config", str(course), "--report", "none"])
    remote = CliRunner().invoke(main, ["submit", str(answers), "--server", server, "--token", TOKEN,
                                       "--report", "none"])
    assert local.exit_code == remote.exit_code == 2
    said = local.output.split(": ", 2)[-1].strip()  # after "error: <file>:<line>:"
    assert "unknown top-level key 'answer'" in said and said in remote.output
