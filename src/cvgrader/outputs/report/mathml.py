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
    return _matrix_to_mathml(latex, display) or _tuple_to_mathml(latex, display) or _convert(latex, display)


# SymPy writes a matrix as \left[\begin{matrix}a & b\\c & d\end{matrix}\right] (array, with a
# column spec, past ten columns). With variants on, every student's matrices differ while their
# entries (0, 1, √2/2, the drawn numbers) repeat: converting entries one at a time, each once,
# gives the very markup the whole conversion gives (a test compares them) at a fraction of the cost.
_MATRIX = re.compile(r"\\left\[\\begin\{(matrix|array)\}(\{c+\})?(.*)\\end\{\1\}\\right\]", re.DOTALL)
_NOT_SPLITTABLE = re.compile(r"\\begin|\\end|\\&|\\text")
_MATH_OPEN = '<math xmlns="http://www.w3.org/1998/Math/MathML" display="inline"><mrow>'
_MATH_CLOSE = "</mrow></math>"


def _math_element(display: bool) -> str:
    """The opening <math> tag the converter writes."""
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML" display="{"block" if display else "inline"}">'
_FENCE_OPEN = '<mrow><mrow><mo stretchy="true" fence="true" form="prefix">[</mo><mtable>'
_FENCE_CLOSE = '</mtable><mo stretchy="true" fence="true" form="postfix">]</mo></mrow></mrow>'


def _matrix_to_mathml(latex: str, display: bool) -> str | None:
    """A whole matrix's MathML made from its entries' (see above), or None where that does not apply."""
    found = _MATRIX.fullmatch(latex)
    if found is None:
        return None
    environment, columns, body = found.groups()
    if (environment == "array") != (columns is not None) or _NOT_SPLITTABLE.search(body):
        return None
    rows = [row.split(" & ") for row in body.split("\\\\")] if body else []
    if any("&" in entry for row in rows for entry in row) or (columns and any(len(row) != len(columns) - 2 for row in rows)):
        return None
    cell = '<mtd columnalign="center">' if environment == "array" else "<mtd>"
    out = [_math_element(display),
           _FENCE_OPEN]
    for row in rows:
        out.append("<mtr>")
        for entry in row:
            inner = _entry_mathml(entry.strip())
            if inner is None:
                return None
            out += [cell, inner, "</mtd>"]
        out.append("</mtr>")
    out += [_FENCE_CLOSE, "</math>"]
    return "".join(out)


# A point or vector, \left(a, b\right) (formatting.latex), is converted entry by entry the same way.
_TUPLE = re.compile(r"\\left\((.*)\\right\)", re.DOTALL)
_NOT_A_PLAIN_ENTRY = re.compile(r"\\left|\\right|\\begin|\\end|\\&|\\text|[()\[\],]")
_PAREN_OPEN = '<mrow><mrow><mo stretchy="true" fence="true" form="prefix">&#x00028;</mo>'
_PAREN_CLOSE = '<mo stretchy="true" fence="true" form="postfix">&#x00029;</mo></mrow></mrow>'


def _tuple_to_mathml(latex: str, display: bool) -> str | None:
    """A whole tuple's MathML made from its entries', or None where that does not apply."""
    found = _TUPLE.fullmatch(latex)
    if found is None or not found.group(1).strip():
        return None
    inner = []
    for entry in found.group(1).split(", "):
        if _NOT_A_PLAIN_ENTRY.search(entry) or entry.count("{") != entry.count("}"):
            return None
        made = _entry_mathml(entry.strip())
        if made is None:
            return None
        inner.append(made)
    return (_math_element(display)
            + _PAREN_OPEN + "<mo>&#x0002C;</mo>".join(inner) + _PAREN_CLOSE + "</math>")


@lru_cache(maxsize=8192)
def _entry_mathml(latex: str) -> str | None:
    """The inside of a matrix cell for one entry, or None for one the converter writes otherwise."""
    if not latex:
        return None
    whole = _convert(latex, False)
    if not (whole.startswith(_MATH_OPEN) and whole.endswith(_MATH_CLOSE)):
        return None
    return whole[len(_MATH_OPEN):-len(_MATH_CLOSE)]


def _convert(latex: str, display: bool) -> str:
    """The whole conversion: latex2mathml's element tree written through the allow-list."""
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
