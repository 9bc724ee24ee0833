"""LaTeX to MathML and Markdown prompts to HTML: laid out as math, never raising, never letting markup through."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cvgrader.api import key
from cvgrader.outputs.report.mathml import latex_to_mathml, markdown_to_html

MATHML = {"math", "mrow", "mi", "mn", "mo", "ms", "mtext", "mspace", "msub", "msup", "msubsup", "mfrac", "msqrt",
          "mroot", "mstyle", "merror", "mpadded", "mphantom", "mover", "munder", "munderover", "mtable", "mtr",
          "mtd", "mlabeledtr", "menclose", "mmultiscripts", "mprescripts", "none", "semantics", "annotation"}


def test_inline_and_display(parse) -> None:
    inline = parse(latex_to_mathml(r"x^{2} + \frac{1}{3}"))
    assert inline.elements[0] == ("math", {"xmlns": "http://www.w3.org/1998/Math/MathML", "display": "inline"})
    assert {"msup", "mfrac", "mn", "mi", "mo"} <= inline.names()
    assert parse(latex_to_mathml("x", display=True)).elements[0][1]["display"] == "block"


def test_symbols_come_out_as_characters(parse) -> None:
    assert "".join(parse(latex_to_mathml(r"\alpha \le x < y")).text) == "α≤x<y"


def test_matrix_is_a_table(parse) -> None:
    page = parse(latex_to_mathml(r"\left[\begin{matrix}\frac{1}{3} & 0\\0 & 1\end{matrix}\right]"))
    assert [name for name, _ in page.elements].count("mtd") == 4


@pytest.mark.parametrize("latex", [r"\frac{", "^", "", r"\begin{bmatrix}", r"\begin{<b>}x\end{<b>}", "{" * 3000])
def test_unreadable_latex_becomes_escaped_code(latex: str, parse) -> None:
    out = latex_to_mathml(latex)
    page = parse(out)
    assert out.startswith('<code class="latex">') and page.names() == {"code"}
    assert "".join(page.text) == latex


def test_text_arguments_are_escaped(parse) -> None:
    # latex2mathml's own convert() returns `<mtext><script>alert(1)</script></mtext>` here.
    page = parse(latex_to_mathml(r"\text{<script>alert(1)</script> & <b>}"))
    assert page.names() == {"math", "mrow", "mtext"}
    assert "".join(page.text).replace("\xa0", " ") == "<script>alert(1)</script> & <b>"


@pytest.mark.parametrize("latex", [r'\color{red" onload="alert(1)}{x}', r'\textcolor{red" onclick="alert(1)}{x}',
                                   r"\style{background:url(http://example.com/x)}{x}", r"\class{evil}{x}",
                                   r"\href{javascript:alert(1)}{x}"])
def test_attribute_values_cannot_add_attributes(latex: str, parse) -> None:
    page = parse(latex_to_mathml(latex))
    assert page.names() <= MATHML and "mi" in page.names()
    assert not [name for name in page.attributes() if name.startswith("on") or name in {"style", "class", "href"}]


PIECES = [*"\\{}[]()^_&$<>\"'=x1 ", "\\text{", "\\frac", "\\color{", "\\begin{matrix}", "\\end{matrix}", "<script>",
          "\\\\", "&amp;", "&#x3C;"]


@given(st.lists(st.sampled_from(PIECES), max_size=25).map("".join))
def test_any_input_gives_only_math_or_code(latex: str) -> None:
    from html.parser import HTMLParser

    seen: list[tuple[str, list]] = []
    parser = HTMLParser()
    parser.handle_starttag = lambda tag, attrs: seen.append((tag, attrs))  # type: ignore[method-assign]
    parser.feed(latex_to_mathml(latex))
    tags = {tag for tag, _ in seen}
    assert tags <= MATHML or tags == {"code"}
    assert not any(name.startswith("on") or name in {"style", "href", "src"} for _, attrs in seen for name, _ in attrs)


def test_every_expected_answer_of_assignment_1_converts() -> None:
    for entry in key():
        answer = entry.as_dict()["answer"]
        for forms in answer["parts"].values() if "parts" in answer else [answer]:
            assert latex_to_mathml(forms["latex"]).startswith("<math"), (entry.exercise.id, forms["latex"])


def test_markdown_math_inline_and_display(parse) -> None:
    page = parse(markdown_to_html("Let $f = 10$ be\n\n$$\n\\frac{a}{b}\n$$\n\nand $$x^2$$ too."))
    maths = [attrs["display"] for name, attrs in page.elements if name == "math"]
    assert maths == ["inline", "block", "block"]
    # $$...$$ inside a paragraph must not put a <div> in the <p>.
    assert "div" not in [name for name, _ in page.elements][-4:]


def test_markdown_escapes_raw_html_and_drops_images(parse) -> None:
    page = parse(markdown_to_html('Hi <script>alert(1)</script> <img src=x onerror=alert(1)> ![a](http://x/a.png)'))
    assert page.names() == {"p", "a"}  # the image's link text stays, the image does not load
    assert "<script>alert(1)</script>" in "".join(page.text)


def test_every_prompt_of_assignment_1_renders_its_math(exercises, parse) -> None:
    from cvgrader.engine.prompts import render_prompt

    for exercise in exercises.values():
        out = markdown_to_html(render_prompt(exercise))
        assert 'class="latex"' not in out and "$" not in "".join(parse(out).text), exercise.id
        assert "{{" not in out, exercise.id
    assert "mtable" in parse(markdown_to_html(render_prompt(exercises["2h"]))).names()
