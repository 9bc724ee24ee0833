"""The doc-test runner itself: it finds what a page shows but does not run, and a step that does
not hold fails the page."""

from __future__ import annotations

import pytest
from docpages import Reader, scenarios, shown_commands

PAGE = """# A page

<!-- step: run -->
```sh
cvgrade validate exercises
```

Shown but never run:

```sh
cvgrade submit answers.yaml --fail-under 50
python -m cvgrader key
```

```yaml
run: .venv/bin/cvgrade check
```

<!-- setup: a checkout, slow -->
<!-- step: output -->
```text
nothing
```
"""


def test_commands_shown_in_blocks_no_step_takes_are_found(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(PAGE, encoding="utf-8")
    assert [command for _, command in shown_commands(page)] == [
        "cvgrade submit answers.yaml --fail-under 50", "python -m cvgrader key", ".venv/bin/cvgrade check"]


def test_scenarios_follow_the_set_ups(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(PAGE, encoding="utf-8")
    first, second = scenarios(page)
    assert (first.setup, first.slow, [step.kind for step in first.steps]) == ("an empty folder", False, ["run"])
    assert (second.setup, second.slow, [step.kind for step in second.steps]) == ("a checkout", True, ["output"])


def test_a_step_that_does_not_hold_fails(tmp_path, monkeypatch):
    page = tmp_path / "page.md"
    page.write_text("<!-- step: run, exit 0 -->\n```sh\ncvgrade validate missing-folder\n```\n", encoding="utf-8")
    (scenario,) = scenarios(page)
    with pytest.raises(AssertionError, match="missing-folder"):
        Reader.follow(page, scenario, tmp_path / "reader", monkeypatch)


def test_an_output_that_was_not_printed_fails(tmp_path, monkeypatch):
    page = tmp_path / "page.md"
    page.write_text("<!-- step: run -->\n```sh\ncvgrade --help\n```\n\n<!-- step: output -->\n```text\n"
                    "Usage: nothing of the kind\n```\n", encoding="utf-8")
    (scenario,) = scenarios(page)
    with pytest.raises(AssertionError, match="nothing of the kind"):
        Reader.follow(page, scenario, tmp_path / "reader", monkeypatch)


def test_a_step_without_its_block_is_refused(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("<!-- step: run -->\nno block here\n", encoding="utf-8")
    with pytest.raises(ValueError, match="needs a fenced block"):
        scenarios(page)
