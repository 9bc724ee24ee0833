"""The README's walk through writing an exercise is run as written: every fenced block of that section is
a file to write, commands to run (with their exit status) or output they must print."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from click.testing import CliRunner

from cvgrader.cli import main
from cvgrader.parsing.formulas import FUNCTION_DOCS, signature

README = Path(__file__).resolve().parents[2] / "README.md"
SECTION = "## Writing an exercise"
# A step is an HTML comment (invisible once rendered), and for most steps the fenced block after it.
STEP = re.compile(r"<!-- walkthrough: (?P<step>.*?) -->\n(?:```\w*\n(?P<block>.*?)```\n)?", re.S)


def section() -> str:
    text = README.read_text(encoding="utf-8")
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    return text[start:end if end >= 0 else None]


def steps() -> list[tuple[str, str | None]]:
    return [(match.group("step"), match.group("block")) for match in STEP.finditer(section())]


def test_every_block_of_the_section_is_a_step():
    blocks = section().count("```") // 2
    assert blocks == sum(block is not None for _, block in steps()) >= 8


def test_the_walkthrough_runs_as_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    runner = CliRunner()
    output = None
    ran = []
    for step, block in steps():
        if step.startswith("file "):
            path = tmp_path / step.removeprefix("file ")
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(block, encoding="utf-8")
        elif step.startswith("replace "):
            name, old, new = shlex.split(step.removeprefix("replace "))
            path = tmp_path / name
            text = path.read_text(encoding="utf-8")
            assert text.count(old) == 1, (step, old)
            path.write_text(text.replace(old, new), encoding="utf-8")
        elif step.startswith("run"):
            wanted = int(step.split("exit")[1]) if "exit" in step else 0
            for line in filter(None, (line.strip() for line in block.splitlines())):
                words = shlex.split(line)
                assert words[0] == "cvgrade", line
                result = runner.invoke(main, words[1:])
                assert result.exit_code == wanted, (line, result.output, result.exception)
                output = result.output
                ran.append(words[1])
        elif step == "output":
            assert output is not None, "an output step follows a command"
            for line in block.splitlines():
                assert line in output, (line, output)
        else:
            pytest.fail(f"unknown walkthrough step {step!r}")
    assert ran == ["new", "preview", "validate", "validate", "check"]
    page = (tmp_path / "preview.html").read_text(encoding="utf-8")
    assert "projected_the_base_point" in page and "Sample variants" in page


def test_the_section_lists_every_function_of_the_formula_language():
    text = section()
    for call, gives in FUNCTION_DOCS:
        row = f"| `{signature(call).replace('; ', '`, `')}` | {gives} |"
        assert row in text, row
