"""Markup and script written as answers, ids and titles stay text in every output: the HTML report (as
text and in Chromium), JSON, JUnit, Gradescope's Markdown, the step summary, annotations, the Classroom
result, the terminal table and the class report."""

from __future__ import annotations

import base64
import json
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import pytest
from markdown_it import MarkdownIt

from cvgrader import api
from cvgrader.core.safetext import terminal_text
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord
from cvgrader.outputs.classwriters import CLASS_WRITERS

from hostile import PAYLOADS, small_bank

OUTPUTS = {"html": "report.html", "json": "results.json", "junit": "junit.xml", "gradescope": "gradescope.json",
           "summary": "summary.md", "annotations": "annotations.txt", "classroom": "classroom.txt",
           "table": "table.txt"}
# Elements and attributes a student's text could only bring by breaking out of its text.
ACTIVE_TAGS = {"script", "img", "svg", "iframe", "object", "embed", "maction", "a", "style", "link", "base",
               "form", "input", "textarea", "details", "x", "meta"}
MARKDOWN = MarkdownIt("commonmark").enable("table")


def answers_with(payload: str) -> dict[str, Any]:
    """An answers file carrying `payload` everywhere a student can write: id, title, every answer, an unknown id."""
    return {"student": payload, "assignment": payload,
            "answers": {"1a": payload, "2a": payload, "3b": payload, "1g": payload,
                        "1b": {"explanation": payload, "physical": payload}, payload: 1}}


class Elements(HTMLParser):
    """Each start tag's name and attributes, as a browser's tokenizer reads them."""

    def __init__(self, page: str) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.text: list[str] = []
        self.feed(page)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def active(page: str) -> list[tuple[str, dict[str, str | None]]]:
    """The elements that could run, load or link: active tags, on* handlers, javascript: or remote URLs."""
    found = []
    for tag, attrs in Elements(page).tags:
        urls = [value or "" for name, value in attrs.items() if name in ("href", "src", "xlink:href", "action")]
        if tag in ACTIVE_TAGS or any(name.startswith("on") for name in attrs) or \
                any(not url.startswith("#") for url in urls):
            found.append((tag, attrs))
    return found


def grade(root: Path, payload: str) -> dict[str, str]:
    bank = root / "bank" if (root / "bank").exists() else small_bank(root)
    answers = root / "answers.yaml"
    answers.write_text(json.dumps(answers_with(payload), ensure_ascii=False), encoding="utf-8")
    for name in OUTPUTS:
        (root / OUTPUTS[name]).unlink(missing_ok=True)  # the append writers would add to the last run's
    graded = api.submit(answers=answers, exercises=bank, outputs={name: root / file for name, file in OUTPUTS.items()})
    results = ClassResults("assignment-1", graded.display_title, tuple(item.exercise for item in graded.items),
                           (SubmissionRecord(payload, GradingStatus.GRADED, graded, "answers.yaml"),))
    CLASS_WRITERS["class-report"].write_to(results, root / "class.html")
    texts = {name: (root / file).read_text(encoding="utf-8") for name, file in OUTPUTS.items()}
    texts["class-report"] = (root / "class.html").read_text(encoding="utf-8")
    return texts


@pytest.fixture(scope="module")
def baseline(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """Every output for harmless text, to tell the pages' own elements from injected ones."""
    return grade(tmp_path_factory.mktemp("baseline"), "plain words")


def markdown_tokens(text: str) -> set[str]:
    tokens = set()
    for token in MARKDOWN.parse(text):
        tokens.add(token.type)
        tokens.update(child.type for child in token.children or ())
    return tokens


@pytest.mark.parametrize("payload", PAYLOADS)
def test_a_payload_stays_text_in_every_output(tmp_path: Path, baseline: dict[str, str], payload: str) -> None:
    texts = grade(tmp_path, payload)

    for page in ("html", "class-report"):
        assert active(texts[page]) == active(baseline[page]), page
        # Shown as the characters typed: escaped, not stripped, and no template evaluated it ({{7*7}}).
        assert payload in "".join(Elements(texts[page]).text), page

    results = json.loads(texts["json"])
    assert results["student"] == payload  # carried as the student wrote it, not mangled
    gradescope = json.loads(texts["gradescope"])
    for markdown in (gradescope["output"], *(test["output"] for test in gradescope["tests"]), texts["summary"]):
        # Links, images and raw HTML are what a Markdown renderer would make of unescaped text.
        assert not markdown_tokens(markdown) & {"link_open", "image", "html_inline", "html_block"}, markdown

    suite = ET.fromstring(texts["junit"].encode())
    student = suite.find(".//property[@name='student']")
    assert student is not None and student.get("value") == payload

    # Each workflow command on a line of its own: no student text starts another, or ends the message.
    lines = texts["annotations"].splitlines()
    assert lines and all(line.startswith(("::error ", "::warning ", "::notice ")) for line in lines), lines
    assert len(lines) == len(baseline["annotations"].splitlines())

    name, _, encoded = texts["classroom"].strip().partition("=")
    assert name == "result"
    assert json.loads(base64.b64decode(encoded))["tests"]

    # The table shows the id and title as written, made safe for a terminal (safetext.terminal_text: a
    # control character or a `::` as its escape): Rich markup is neither read nor dropped.
    table = texts["table"]
    first = terminal_text(payload.splitlines()[0])
    assert first[:40] in table.replace("\n", "") or first[:20] in table, table[:400]
