"""The README is a start page: short, the two set-up commands first, one example per role, links
into docs/ that lead somewhere."""

from __future__ import annotations

import re

from docpages import FENCE, ROOT, scenarios

README = ROOT / "README.md"
LINK = re.compile(r"\]\((?P<target>[^)#\s]+)(?:#[^)\s]*)?\)")


def test_the_readme_is_at_most_250_lines():
    assert len(README.read_text(encoding="utf-8").splitlines()) <= 250


def test_the_first_block_is_install_and_grade_then_the_tests():
    first = FENCE.search(README.read_text(encoding="utf-8")).group("body").splitlines()
    assert first == ["python3 -m venv .venv && .venv/bin/pip install -e '.[test]' && "
                     ".venv/bin/cvgrade submit solutions/assignment-1.yaml",
                     ".venv/bin/python -m pytest"]


def test_there_is_an_example_for_every_role():
    text = README.read_text(encoding="utf-8")
    roles = re.findall(r"^### (.+)$", text, re.M)
    assert roles == ["A student", "An instructor", "A TA", "An author of exercises", "CI", "An extender"]
    # each role's example is steps that the doc tests run
    sections = re.split(r"^### .+$", text, flags=re.M)[1:]
    assert all("<!-- step: " in section for section in sections)
    assert len(scenarios(README)) >= len(roles)


def test_every_link_leads_to_a_file_and_every_page_is_linked():
    text = README.read_text(encoding="utf-8")
    targets = {match.group("target") for match in LINK.finditer(text) if "://" not in match.group("target")}
    for target in targets:
        assert (ROOT / target).exists(), target
    # a page is reached from the README, or from the site's start page the README links to
    index = (ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    targets |= {f"docs/{match.group('target')}" for match in LINK.finditer(index)}
    pages = {f"docs/{page.name}" for page in (ROOT / "docs").glob("*.md")}
    assert "docs/index.md" in targets and pages <= targets, sorted(pages - targets)
