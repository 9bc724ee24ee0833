"""The HTML report of hostile answers, opened in headless Chromium: no script runs, no element is
injected, no request leaves the page."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from browser import look_at
from hostile import PAYLOADS
from test_payloads import grade

pytestmark = [pytest.mark.browser, pytest.mark.slow]

# Set before any of the page's own code: every way a payload could show it ran is recorded.
WATCH = """
window.__ran = [];
window.onerror = (message) => { window.__ran.push('error: ' + message); };
for (const name of ['alert', 'confirm', 'prompt', 'print', 'open']) {
  window[name] = (...args) => { window.__ran.push(name + ': ' + args.join(' ')); };
}
"""
COUNT = """() => ({
  active: document.querySelectorAll('script, img, svg, iframe, object, embed, maction, details, style, link, '
                                    + 'form, input, textarea, x, a[href]:not([href^="#"])').length,
  handlers: [...document.querySelectorAll('*')].filter(e => [...e.attributes].some(a => a.name.startsWith('on'))).length,
  ran: window.__ran,
})"""


def visit(browser: Any, page_file: Path) -> dict[str, Any]:
    """Load the page with every request but its own blocked; what was blocked, what ran, and what the DOM holds."""
    url = page_file.as_uri()
    blocked: list[str] = []
    dialogs: list[str] = []
    context = browser.new_context()
    try:
        context.add_init_script(WATCH)

        def route(request_route: Any) -> None:
            if request_route.request.url == url:
                request_route.continue_()
            else:
                blocked.append(request_route.request.url)
                request_route.abort()

        context.route("**/*", route)
        page = context.new_page()
        page.on("dialog", lambda dialog: (dialogs.append(dialog.message), dialog.dismiss()))
        page.goto(url, wait_until="load")
        # Hover and focus everything: onmouseover, onfocus and maction fire only on a person's action.
        for element in page.query_selector_all("body *")[:400]:
            try:
                element.dispatch_event("mouseover")
                element.dispatch_event("focus")
            except Exception:  # noqa: BLE001 - an element that went away has nothing left to fire
                pass
        seen = page.evaluate(COUNT)
    finally:
        context.close()
    return {**seen, "blocked": blocked, "dialogs": dialogs}


@pytest.fixture(scope="module")
def baseline_page(chromium: Any, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("baseline")
    grade(folder, "plain words")
    return visit(chromium, folder / "report.html")


@pytest.mark.parametrize("payload", PAYLOADS)
def test_a_payload_in_the_report_does_nothing_in_chromium(chromium: Any, baseline_page: dict[str, Any],
                                                          tmp_path: Path, payload: str) -> None:
    grade(tmp_path, payload)
    page_file = tmp_path / "report.html"
    seen = visit(chromium, page_file)
    assert seen["ran"] == [] and seen["dialogs"] == []
    assert seen["blocked"] == []
    assert (seen["active"], seen["handlers"]) == (baseline_page["active"], baseline_page["handlers"])

    looked = look_at(chromium, page_file, tmp_path / "report.png")
    assert looked["errors"] == [] and looked["requests"] == [looked["url"]]
    assert payload in looked["text"]  # the student sees what they wrote


def test_the_watch_catches_a_script_that_does_run(chromium: Any, tmp_path: Path) -> None:
    """The instruments work: a page that does run an injected script is caught by each of them."""
    page_file = tmp_path / "broken.html"
    page_file.write_text('<!DOCTYPE html><body><img src="http://evil.example/x.png" onerror="alert(1)">'
                         "<script>alert(2)</script></body>", encoding="utf-8")
    seen = visit(chromium, page_file)
    assert "alert: 2" in seen["ran"] and "alert: 1" in seen["ran"]
    assert seen["blocked"] == ["http://evil.example/x.png"]
    assert seen["active"] == 2 and seen["handlers"] == 1
