"""LaTeX to presentation MathML, and Markdown prompts with $...$ math to HTML, safe for a report page."""

from __future__ import annotations

import html
import re
from functools import cache, lru_cache
from typing import Any
from xml.etree.ElementTree import Element

from latex2mathml.converter import convert_to_element
from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

# latex2mathml's own convert() un-escapes its whole output, so `\text{<script>}` or
# `\color{red" onload="x}` would come out as live markup. We take its element tree instead and
# write it ourselves: only these elements (else the LaTeX as code) and attributes, all text escaped.
_ELEMENTS = frozenset(
    "math mrow mi mn mo ms mtext mspace msub msup msubsup mfrac msqrt mroot mstyle merror mpadded "
    "mphantom mover munder munderover mtable mtr mtd mlabeledtr menclose mmultiscripts mprescripts "
    "none semantics annotation".split()
)
_ATTRIBUTES = frozenset(
    "xmlns display mathvariant mathcolor mathbackground mathsize stretchy fence separator lspace rspace "
    "width height depth voffset columnalign columnlines columnspacing rowalign rowlines rowspacing "
    "displaystyle scriptlevel accent accentunder movablelimits linethickness notation minsize maxsize "
    "symmetric largeop form frame framespacing equalrows equalcolumns columnspan rowspan".split()
)
# The converter writes symbols as numeric character references (`&#x0003C;`) inside its text;
# those stay, any other `&` is the student's and is escaped. A reference never makes markup.
_BARE_AMPERSAND = re.compile(r"&(?!#(?:x[0-9A-Fa-f]{1,6}|[0-9]{1,7});)")


class _Unsafe(Exception):
    """The converter produced an element outside the allow-list."""


def _escape(text: str, *, quote: bool = False) -> str:
    text = _BARE_AMPERSAND.sub("&amp;", text).replace("<", "&lt;").replace(">", "&gt;")
    return text.replace('"', "&quot;") if quote else text


def _write(element: Element, out: list[str]) -> None:
    if element.tag not in _ELEMENTS:
        raise _Unsafe(element.tag)
    out.append("<" + element.tag)
    for name, value in element.attrib.items():
        if name not in _ATTRIBUTES:  # \href, \style, \class: the math still shows, without them
            continue
        out.append(f' {name}="{_escape(str(value), quote=True)}"')
    out.append(">")
    out.append(_escape(element.text or ""))
    for child in element:
        _write(child, out)
        out.append(_escape(child.tail or ""))
    out.append(f"</{element.tag}>")


# A class's reports show the same keys, prompts and common answers again and again: converting
# each LaTeX string once is most of what rendering a whole class's reports costs.
@lru_cache(maxsize=8192)
def latex_to_mathml(latex: str, *, display: bool = False) -> str:
    """A `<math>` element for `latex`; never raises: unreadable LaTeX comes back as escaped `<code>`."""
    try:
        tree = convert_to_element(latex, display="block" if display else "inline")
        out: list[str] = []
        _write(tree, out)
        return "".join(out)
    except Exception:  # noqa: BLE001 - latex2mathml raises many kinds on odd input; a report must not
        return f'<code class="latex">{html.escape(latex)}</code>'


def _render_math(content: str, options: dict[str, Any]) -> str:
    return latex_to_mathml(content.strip(), display=bool(options.get("display_mode")))


@cache
def _markdown() -> MarkdownIt:
    md = MarkdownIt("commonmark", {"html": False})
    # Images would make the page fetch files: the report must stand alone.
    md.disable("image")
    dollarmath_plugin(md, allow_labels=False, double_inline=True, renderer=_render_math)
    # The plugin puts $$...$$ met inside a paragraph in a <div>, which may not sit in a <p>.
    md.add_render_rule("math_inline_double", _render_display_in_paragraph)
    return md


def _render_display_in_paragraph(self: Any, tokens: list[Any], idx: int, options: Any, env: Any) -> str:
    return f'<span class="math display">{latex_to_mathml(tokens[idx].content.strip(), display=True)}</span>'


@lru_cache(maxsize=2048)
def markdown_to_html(text: str) -> str:
    """HTML for Markdown `text`: raw HTML escaped, $...$ and $$...$$ math as MathML."""
    return _markdown().render(text)


_INLINE_MATH = re.compile(r"\$([^$\n]+)\$")


def text_with_math(text: str) -> str:
    """Plain `text`, escaped, with each $…$ as inline MathML (a lone $ stays a dollar sign)."""
    out, position = [], 0
    for match in _INLINE_MATH.finditer(text):
        out.append(html.escape(text[position:match.start()]))
        out.append(latex_to_mathml(match.group(1).strip()))
        position = match.end()
    out.append(html.escape(text[position:]))
    return "".join(out)
