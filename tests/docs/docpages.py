"""The steps a documentation page declares in invisible HTML comments, read from README.md and docs/*.md.

A page is a list of scenarios. `<!-- setup: NAME -->` starts one in a fresh folder that the named
set-up builds (docsetups.SETUPS); steps before the first set-up run in an empty folder, and
`, slow` after the name marks the scenario slow. Each step is a comment, and most take the fenced
block after it:

    <!-- step: file PATH -->            the block is written to PATH
    <!-- step: replace PATH "old" "new" -->   one occurrence of old in PATH becomes new
    <!-- step: run -->                  each line of the block is a command; it must exit 0
    <!-- step: run, exit N -->          ... or exit N
    <!-- step: run cvgrade only -->     of `a && b` lines, only the cvgrade commands run (the set-up
                                        commands around them are what .ci/run itself runs)
    <!-- step: serve -->                as run, but `cvgrade serve` itself starts as a process on a free
                                        loopback port (the page's https://grader.example.edu), and
                                        stays up for the block's later lines; $CVGRADER_TOKEN is the
                                        first student's token in links.csv
    <!-- step: serve ARGS... -->        the block's lines run against `cvgrade serve ARGS` started first
    <!-- step: output -->               each line of the block is in the last command's output
    <!-- step: exists PATH... -->       the commands made these files (no block)
    <!-- step: excerpt PATH -->         each line of the block is a line of the repository's PATH,
                                        whose commands tests elsewhere run (the example repositories'
                                        workflows: tests/ci/test_example_repositories.py)
"""

from __future__ import annotations

import csv
import os
import re
import shlex
import socket
import subprocess
import sys
import time
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from click.testing import CliRunner
from docsetups import SETUPS

from cvgrader.cli import main

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]

COMMENT = re.compile(r"<!-- (?P<what>setup|step): (?P<text>.*?) -->\n")
FENCE = re.compile(r"^(?P<indent>[ \t]*)```[\w-]*\n(?P<body>.*?)^(?P=indent)```[ \t]*\n", re.S | re.M)
TAKES_BLOCK = ("file", "run", "serve", "output", "excerpt")
# The address a page gives the course server; a serve step puts the server it starts there.
SERVER_URL = "https://grader.example.edu"
HEALTH_POLLS = 600  # 0.1 s apart: a server that is not up after a minute has failed to start
# A command a reader would type: cvgrade, its path in a virtual environment, or python -m cvgrader.
COMMAND = re.compile(r"^(?:\$ )?(?:[A-Z_]+=\S+ )*(?:\S*/)?(?:cvgrade|python3? -m cvgrader)\b")


@dataclass
class Step:
    kind: str  # file, replace, run, output, exists, excerpt
    argument: str  # what follows the kind in the comment
    block: str | None  # the fenced block it takes, if any
    line: int  # where the comment is, for messages


@dataclass
class Scenario:
    setup: str
    slow: bool
    line: int
    steps: list[Step] = field(default_factory=list)


def _line(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def scenarios(page: Path) -> list[Scenario]:
    """The page's scenarios, in order; a step comment that wants a block and has none is an error."""
    text = page.read_text(encoding="utf-8")
    found = [Scenario("an empty folder", False, 1)]
    for match in COMMENT.finditer(text):
        line = _line(text, match.start())
        if match.group("what") == "setup":
            name, _, flag = match.group("text").partition(", ")
            if flag not in ("", "slow"):
                raise ValueError(f"{page.name}:{line}: a set-up takes only ', slow' after its name, not {flag!r}")
            found.append(Scenario(name, flag == "slow", line))
            continue
        kind, _, argument = match.group("text").partition(" ")
        kind = kind.rstrip(",")
        if kind == "run" and match.group("text").startswith("run,"):
            argument = match.group("text").removeprefix("run,").strip()
        block = None
        if kind in TAKES_BLOCK:
            fence = FENCE.match(text, match.end())
            if fence is None:
                raise ValueError(f"{page.name}:{line}: a {kind} step needs a fenced block right after it")
            indent = fence.group("indent")
            block = "".join(row.removeprefix(indent) + "\n" for row in fence.group("body").splitlines())
        found[-1].steps.append(Step(kind, argument.strip(), block, line))
    return [scenario for scenario in found if scenario.steps or scenario.setup != "an empty folder"]


def blocks_taken(page: Path) -> set[int]:
    """The offsets of the fenced blocks some step takes."""
    text = page.read_text(encoding="utf-8")
    taken = set()
    for match in COMMENT.finditer(text):
        fence = FENCE.match(text, match.end())
        kind = match.group("text").split(" ")[0].rstrip(",")
        if fence is not None and match.group("what") == "step" and kind in TAKES_BLOCK:
            taken.add(fence.start())
    return taken


def shown_commands(page: Path) -> list[tuple[int, str]]:
    """Every cvgrade command shown in a fenced block that no step takes: (line, command)."""
    text = page.read_text(encoding="utf-8")
    taken = blocks_taken(page)
    shown = []
    for fence in FENCE.finditer(text):
        if fence.start() in taken:
            continue
        for number, row in enumerate(fence.group("body").splitlines()):
            for segment in re.split(r"&&|\|\||;|\|", row):
                segment = segment.strip().removeprefix("- ").removeprefix("run:").strip()
                if COMMAND.match(segment):
                    shown.append((_line(text, fence.start()) + 1 + number, segment))
    return shown


def _command(line: str) -> tuple[dict[str, str], list[str], str | None]:
    """A shown command line as (environment, cvgrade's arguments, the file its standard output goes to)."""
    words = shlex.split(line.removeprefix("$ "))
    environment = {}
    while words and "=" in words[0] and words[0].split("=")[0].isupper():
        name, _, value = words.pop(0).partition("=")
        environment[name] = value
    redirect = None
    if len(words) >= 2 and words[-2] == ">":
        redirect = words[-1]
        words = words[:-2]
    if words[:3] in (["python", "-m", "cvgrader"], ["python3", "-m", "cvgrader"]):
        words = ["cvgrade", *words[3:]]
    assert words and Path(words[0]).name == "cvgrade", f"a run step runs cvgrade commands, not {line!r}"
    return environment, words[1:], redirect


class Reader:
    """One reader following a scenario in its folder: the files they write, the commands they type."""

    def __init__(self, page: Path, folder: Path) -> None:
        self.page, self.folder = page, folder
        self.output: str | None = None
        self.ran: list[str] = []  # the cvgrade subcommands run, in order

    @classmethod
    def follow(cls, page: Path, scenario: Scenario, folder: Path, monkeypatch: pytest.MonkeyPatch) -> Reader:
        """Build the scenario's folder with its set-up, and do each of its steps there."""
        from cvgrader.answers import ANSWER_TYPES
        from cvgrader.engine.kinds import KINDS

        folder.mkdir()
        SETUPS[scenario.setup](folder)
        monkeypatch.chdir(folder)
        # A page's course extension (course_kinds.py) is imported into this process by the commands it
        # runs: it stays with its scenario, so the next page's module of the same name is its own.
        for registry in (KINDS, ANSWER_TYPES):
            monkeypatch.setattr(registry, "_items", dict(registry._items))
        before = set(sys.modules)
        reader = cls(page, folder)
        try:
            for step in scenario.steps:
                reader.do(step)
        finally:
            for name in set(sys.modules) - before:
                if str(getattr(sys.modules[name], "__file__", None) or "").startswith(str(folder)):
                    del sys.modules[name]
        return reader

    def where(self, step: Step) -> str:
        return f"{self.page.name}:{step.line}"

    def do(self, step: Step) -> None:
        action = getattr(self, f"step_{step.kind}", None)
        if action is None:
            pytest.fail(f"{self.where(step)}: unknown step {step.kind!r}")
        action(step)

    def step_file(self, step: Step) -> None:
        path = self.folder / step.argument
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(step.block, encoding="utf-8")

    def step_replace(self, step: Step) -> None:
        name, old, new = shlex.split(step.argument)
        path = self.folder / name
        text = path.read_text(encoding="utf-8")
        assert text.count(old) == 1, (self.where(step), old)
        path.write_text(text.replace(old, new), encoding="utf-8")

    def step_run(self, step: Step) -> None:
        argument = step.argument
        cvgrade_only = argument == "cvgrade only"
        wanted = int(argument.split("exit")[1]) if "exit" in argument else 0
        commands = [segment.strip() for line in step.block.splitlines() for segment in line.split("&&")
                    if segment.strip()]
        if cvgrade_only:
            commands = [command for command in commands if COMMAND.match(command)]
        assert commands, f"{self.where(step)}: a run step with no cvgrade command"
        for command in commands:
            self.invoke(step, command, wanted)

    def invoke(self, step: Step, line: str, wanted: int) -> None:
        environment, arguments, redirect = _command(line)
        result = CliRunner().invoke(main, arguments, env=environment, catch_exceptions=True)
        assert result.exit_code == wanted, (self.where(step), line, result.output, result.exception)
        if redirect is not None:
            (self.folder / redirect).write_text(result.stdout, encoding="utf-8")
        self.output = result.output
        self.ran.append(arguments[0] if arguments else "")

    def step_serve(self, step: Step) -> None:
        servers: list[subprocess.Popen] = []
        url = None
        try:
            if step.argument:
                servers.append(self._start_server(step, shlex.split(step.argument)))
                url = self._wait_for(step, servers[-1])
            for line in (segment.strip() for row in step.block.splitlines() for segment in row.split("&&")):
                if not COMMAND.match(line):
                    continue  # pip install and the like: what .ci/run itself does
                words = shlex.split(line)
                if words[1:2] == ["serve"] and (len(words) == 2 or words[2].startswith("-")):
                    servers.append(self._start_server(step, words[2:]))
                    url = self._wait_for(step, servers[-1])
                    continue
                if url is not None:
                    line = line.replace(SERVER_URL, url)
                if "$CVGRADER_TOKEN" in line:
                    line = line.replace('"$CVGRADER_TOKEN"', self._token()).replace("$CVGRADER_TOKEN", self._token())
                self.invoke(step, line, 0)
        finally:
            for server in servers:
                server.terminate()
                try:
                    server.wait(30)
                except subprocess.TimeoutExpired:
                    server.kill()

    def _start_server(self, step: Step, arguments: list[str]) -> subprocess.Popen:
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        kept = []
        skip = False
        for word in arguments:  # the page's --host and --port give way to a free loopback port
            if skip:
                skip = False
                continue
            if word in ("--port", "--host"):
                skip = True
                continue
            kept.append(word)
        server = subprocess.Popen([sys.executable, "-m", "cvgrader", "serve", *kept, "--host", "127.0.0.1",
                                   "--port", str(port)], cwd=self.folder, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True)
        server.url = f"http://127.0.0.1:{port}"  # type: ignore[attr-defined]
        self.ran.append("serve")
        return server

    def _wait_for(self, step: Step, server: subprocess.Popen) -> str:
        url = server.url  # type: ignore[attr-defined]
        for _ in range(HEALTH_POLLS):
            if server.poll() is not None:
                pytest.fail(f"{self.where(step)}: cvgrade serve stopped: {server.stdout.read() if server.stdout else ''}")
            try:
                with urllib.request.urlopen(f"{url}/healthz", timeout=5) as answer:
                    if answer.status == 200:
                        return url
            except OSError:
                pass
            time.sleep(0.1)
        pytest.fail(f"{self.where(step)}: cvgrade serve did not answer /healthz")

    def _token(self) -> str:
        with (self.folder / "links.csv").open(encoding="utf-8") as rows:
            return next(csv.DictReader(rows))["token"]

    def step_output(self, step: Step) -> None:
        assert self.output is not None, f"{self.where(step)}: an output step follows a command"
        for line in step.block.splitlines():
            assert line in self.output, (self.where(step), line, self.output)

    def step_exists(self, step: Step) -> None:
        for name in shlex.split(step.argument):
            assert (self.folder / name).is_file(), (self.where(step), name, sorted(os.listdir(self.folder)))

    def step_excerpt(self, step: Step) -> None:
        lines = set((ROOT / step.argument).read_text(encoding="utf-8").splitlines())
        for line in filter(str.strip, step.block.splitlines()):
            assert line in lines, (self.where(step), step.argument, line)
