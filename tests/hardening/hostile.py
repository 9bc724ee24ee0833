"""Hostile student text for the hardening tests, and a small bank to grade it against quickly."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from cvgrader import api
from cvgrader.io import paths

SRC = Path(api.__file__).resolve().parents[2]
FIXTURES = Path(__file__).resolve().parent.parent / "fixtures"
# Numbers, a surd, a product of matrix symbols, a choice, and free text (the fixture's 1b).
SPECS = ("1a", "2a", "3b", "1g")

# Markup and script, each a way some output could let student text act: HTML and its attributes,
# SVG and MathML, template engines, Markdown links and images, LaTeX links, CSS, Rich's markup,
# workflow commands and XML's CDATA end.
PAYLOADS = (
    "<script>alert(1)</script>",
    "<img src=x onerror=alert(1)>",
    '"><svg onload=alert(1)>',
    "'><iframe src=javascript:alert(1)>",
    "javascript:alert(1)",
    "[click](javascript:alert(1))",
    "{{7*7}}",
    "${7*7}",
    "{% print 7*7 %}",
    "</textarea><script>alert(1)</script>",
    "</style><script>alert(1)</script>",
    "<style>body{background:url(http://evil.example/x)}</style>",
    "![x](http://evil.example/x.png)",
    "[x](http://evil.example)",
    "<math><maction actiontype=statusline xlink:href=javascript:alert(1)>x</maction></math>",
    "\\href{javascript:alert(1)}{x}",
    "<a href=http://evil.example>x</a>",
    "[/] [reverse blink]x[/reverse blink] [link=http://evil.example]y[/link]",
    "::error::pwned%0A::warning::x",
    "]]><x/><![CDATA[",
    "| a | b | <details open ontoggle=alert(1)>",
)


def small_bank(root: Path) -> Path:
    """A bank of SPECS and the free-text 1b under root/bank."""
    folder = root / "bank"
    folder.mkdir()
    for spec in SPECS:
        shutil.copy(paths.assignment_dir() / f"{spec}.yaml", folder)
    shutil.copy(FIXTURES / "free-text" / "1b.yaml", folder)
    return folder


def environment(**extra: str) -> dict[str, str]:
    """The test's environment (its cache folder and HOME) with this tree's source, and no CI platform."""
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("GITHUB_", "GITLAB_", "CI_", "RUNNER_"))}
    return {**env, "PYTHONPATH": str(SRC), "COLUMNS": "200", **extra}


def cvgrade(args: list[str], *, cwd: Path, **extra: str) -> subprocess.CompletedProcess[str]:
    """`cvgrade ARGS` in a new process, as a student runs it."""
    return subprocess.run([sys.executable, "-m", "cvgrader", *args], cwd=cwd, capture_output=True, text=True,
                          env=environment(**extra), check=False)
