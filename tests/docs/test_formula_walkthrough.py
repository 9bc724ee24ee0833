"""The authors' walk-through of the formula kind (docs/formula.md): the commands it runs, the page
its preview makes, and the table of every function of the formula language."""

from __future__ import annotations

import pytest
from docpages import ROOT, Reader, scenarios

from cvgrader.parsing.formulas import FUNCTION_DOCS, signature

PAGE = ROOT / "docs" / "formula.md"


def test_the_walkthrough_has_every_step():
    (scenario,) = scenarios(PAGE)
    kinds = [step.kind for step in scenario.steps]
    assert kinds.count("run") == 5 and kinds.count("file") == 2 and kinds.count("output") == 3
    assert sum(step.block is not None for step in scenario.steps) == PAGE.read_text().count("```") // 2


@pytest.mark.slow
def test_the_walkthrough_goes_from_new_to_check(tmp_path, monkeypatch):
    (scenario,) = scenarios(PAGE)
    reader = Reader.follow(PAGE, scenario, tmp_path / "author", monkeypatch)
    assert reader.ran == ["new", "preview", "validate", "validate", "check"]
    page = (reader.folder / "preview.html").read_text(encoding="utf-8")
    assert "projected_the_base_point" in page and "Sample variants" in page


def test_the_page_lists_every_function_of_the_formula_language():
    text = PAGE.read_text(encoding="utf-8")
    for call, gives in FUNCTION_DOCS:
        row = f"| `{signature(call).replace('; ', '`, `')}` | {gives} |"
        assert row in text, row
