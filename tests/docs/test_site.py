"""The documentation site as a reader sees it: built strictly by MkDocs, opened in headless Chromium."""

from __future__ import annotations

import functools
import http.server
import json
import os
import subprocess
import sys
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from docpages import ROOT


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The site built by `mkdocs build --strict` into a temporary folder (never inside the checkout)."""
    pytest.importorskip("mkdocs", reason="the site's tests need pip install -e '.[docs]'")
    folder = tmp_path_factory.mktemp("site") / "site"
    # Quiet about Material's notice of MkDocs 2, and no bytecode of the hook left in docs/hooks/.
    environment = {**os.environ, "NO_MKDOCS_2_WARNING": "1", "PYTHONDONTWRITEBYTECODE": "1"}
    built = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet",
                            "-f", str(ROOT / "mkdocs.yml"), "-d", str(folder)],
                           capture_output=True, text=True, env=environment)
    assert built.returncode == 0, built.stdout + built.stderr
    return folder


def _heading(page) -> str:  # noqa: ANN001 - a Playwright Page
    """The page's title as shown, without the permalink mark (¶) beside it."""
    return page.locator("article h1").first.inner_text().strip().removesuffix("¶").strip()


@pytest.mark.slow
def test_a_ta_finds_the_deadline_and_reveal_by_search(site):
    index = json.loads((site / "search" / "search_index.json").read_text(encoding="utf-8"))
    titles = {entry["title"]: entry["location"] for entry in index["docs"]}
    assert any("[deadline]" in title and location.startswith("ta.html") for title, location in titles.items())
    assert any("reveal:" in title and location.startswith("ta.html") for title, location in titles.items())


@pytest.mark.slow
def test_the_generated_references_are_in_the_site(site):
    cli = (site / "cli.html").read_text(encoding="utf-8")
    for command in ("cvgrade submit", "cvgrade grade", "cvgrade review export", "--fail-under"):
        assert command in cli, command  # mkdocs-click wrote every command's options
    assert "Sentinel" not in cli  # as click prints its help: no internal default shown
    fields = (site / "spec-fields.html").read_text(encoding="utf-8")
    assert 'id="field-mistakes"' in fields and 'id="kind-pinhole-projection"' in fields
    assert "<!-- schema-fields -->" not in fields


@pytest.fixture(scope="module")
def served(site) -> Iterator[str]:
    """The site served over HTTP on the loopback address, as `mkdocs serve` or a web host serves it
    (its search runs in a web worker, which a browser does not start for a page opened from disk)."""
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(site))
    handler.log_message = lambda *args: None  # type: ignore[method-assign]  # quiet test output
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


def _visible(locator) -> bool:  # noqa: ANN001 - a Playwright Locator
    """Whether any element the locator finds is shown (Material repeats nav labels for small screens)."""
    return any(item.is_visible() for item in locator.all())


@pytest.mark.slow
@pytest.mark.browser
def test_the_site_shows_its_navigation_and_headings(served, chromium):
    context = chromium.new_context(viewport={"width": 1280, "height": 900})
    errors: list[str] = []
    requests: list[str] = []
    try:
        page = context.new_page()
        page.on("request", lambda request: requests.append(request.url))
        page.on("pageerror", lambda error: errors.append(str(error)))
        page.on("console", lambda message: errors.append(message.text) if message.type == "error" else None)
        for name, heading in (("index.html", "cvgrader"), ("ta.html", "TAs: review, regrade, deadlines")):
            page.goto(served + name, wait_until="load")
            assert _heading(page) == heading
            nav = page.locator("nav.md-nav--primary")
            for link in ("Students", "TAs: review, regrade, deadlines", "Commands", "Spec fields"):
                assert _visible(nav.get_by_text(link, exact=True)), (name, link)
        # the TA page's own table of contents names the deadline section
        assert _visible(page.locator("nav.md-nav--secondary").get_by_text("Late penalties: [deadline]"))
        page.locator("nav.md-nav--primary").get_by_text("Students", exact=True).locator("visible=true").first.click()
        page.wait_for_load_state("load")
        assert page.url.endswith("student.html") and _heading(page) == "Students"
        # a TA who types "deadline" or "reveal" into the search box is led to the TA page
        search = page.locator("input.md-search__input")
        for word in ("deadline", "reveal"):
            search.click()
            search.fill("")
            search.press_sequentially(word)
            results = page.locator(".md-search-result__item")
            results.first.wait_for(state="visible", timeout=10_000)
            assert any("TAs: review, regrade, deadlines" in text for text in results.all_inner_texts()), word
    finally:
        context.close()
    assert errors == []
    assert [url for url in requests if not url.startswith(served)] == []  # no fonts or scripts from elsewhere
