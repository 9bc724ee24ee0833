"""Helpers of the CI-output tests: running cvgrade as CI does, hostile student text, and the decoding
GitHub's runner and the Classroom reporter do."""

from __future__ import annotations

import base64
import json
import os
import subprocess
import sys
from pathlib import Path

from cvgrader import api

SRC = Path(api.__file__).resolve().parents[2]
REPO = SRC.parent
FIXTURES = REPO / "tests" / "fixtures"
EXAMPLES = REPO / "examples"
# A CI run on GitHub must not leak its own identity or files into the runs these tests simulate.
_PLATFORM_PREFIXES = ("GITHUB_", "GITLAB_", "CI_", "RUNNER_", "CVGRADER_AUTOGRADER_ROOT", "CVGRADER_PYTHON")

# Student text that each output format must carry without letting it act: workflow-command
# characters, Markdown table borders and links, HTML, XML's CDATA end and a control character.
HOSTILE = "50% <script>alert(1)</script> | [x](http://e.x) ]]> a:b,c \x01 ::error::x"


def clean_environment(**extra: str) -> dict[str, str]:
    """The test's environment (cache folder and HOME kept), without any CI platform's variables."""
    env = {key: value for key, value in os.environ.items() if not key.startswith(_PLATFORM_PREFIXES)}
    env["PYTHONPATH"] = str(SRC)
    env.update(extra)
    return env


def cvgrade(args: list[str], *, cwd: Path, **extra: str) -> subprocess.CompletedProcess[str]:
    """Run `cvgrade ARGS` as a new process, as a CI step would."""
    return subprocess.run([sys.executable, "-m", "cvgrader", *args], cwd=cwd, capture_output=True, text=True,
                          env=clean_environment(**extra), check=False)


def github_outputs(path: Path) -> dict[str, str]:
    """Step outputs from a $GITHUB_OUTPUT file, read as the runner reads it (name=value, or a heredoc)."""
    outputs: dict[str, str] = {}
    lines = iter(path.read_text(encoding="utf-8").splitlines())
    for line in lines:
        if "<<" in line and ("=" not in line or line.index("<<") < line.index("=")):
            name, delimiter = line.split("<<", 1)
            outputs[name] = "\n".join(iter(lambda: next(lines), delimiter))
        elif "=" in line:
            name, value = line.split("=", 1)
            outputs[name] = value
    return outputs


def reporter_decode(encoded: str) -> dict:
    """What autograding-grading-reporter does with a runner's result: base64, then JSON."""
    return json.loads(base64.b64decode(encoded).decode("utf-8"))


def unescape_command(text: str) -> str:
    """A workflow command's text as the runner reads it back (the inverse of the escaping rules)."""
    for encoded, plain in (("%0D", "\r"), ("%0A", "\n"), ("%3A", ":"), ("%2C", ","), ("%25", "%")):
        text = text.replace(encoded, plain)
    return text


def parse_command(line: str) -> tuple[str, dict[str, str], str]:
    """(kind, properties, message) of a `::kind k=v,k=v::message` line, each part unescaped."""
    assert line.startswith("::"), line
    head, message = line[2:].split("::", 1)
    kind, _, props = head.partition(" ")
    properties = dict(pair.split("=", 1) for pair in props.split(",")) if props else {}
    return kind, {key: unescape_command(value) for key, value in properties.items()}, unescape_command(message)


def workflow(path: Path) -> dict:
    """A CI workflow file, checked to be a workflow: jobs, and the events it runs on."""
    import yaml  # the example repositories' tests only

    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    assert isinstance(data, dict) and "jobs" in data
    assert data.get("on", data.get(True))  # PyYAML reads the key `on` as true
    return data


def steps(data: dict) -> list[dict]:
    return [step for job in data["jobs"].values() for step in job["steps"]]


def cvgrade_commands(lines: list[str]) -> list[list[str]]:
    """The arguments of each cvgrade invocation among a CI file's shell lines."""
    import shlex

    return [words[1:] for words in map(shlex.split, lines) if words and words[0] == "cvgrade"]
