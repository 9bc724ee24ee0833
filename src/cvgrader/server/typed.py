"""An answer as a student types it in the browser, read as the same line of answers.yaml would be."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from cvgrader.io.yamlio import YamlError, load_text

MAX_TYPED_CHARACTERS = 20_000  # one part's answer; a whole answers file may hold 1 MB
MAX_TYPED_VALUES = 2_000  # YAML values in one typed answer (a 40 x 40 matrix is 1,640)
SINGLE = ""  # the part name stored for a single-answer exercise


def raw_answer(text: str) -> Any:
    """The value `text` is in answers.yaml after `1a: `: [3, 4] a list, 3/4 text, 2.5 a number; None when empty.

    Text YAML cannot read as a plain value (a colon followed by a space, an open bracket) is kept as
    the text written, so the answer's reader says what is wrong with it, as for any other answer.
    """
    text = text.strip()
    if not text:
        return None
    if len(text) > MAX_TYPED_CHARACTERS:
        return text  # the reader refuses it, saying how long an answer may be
    try:
        value = load_text(text, max_nodes=MAX_TYPED_VALUES).data
    except YamlError:
        return text
    return text if isinstance(value, Mapping) else value


def raw_item(texts: Mapping[str, str], parts: list[str | None]) -> Any:
    """The raw answer of a whole exercise from its parts' typed texts (None: nothing typed at all)."""
    if parts == [None]:
        return raw_answer(texts.get(SINGLE, ""))
    given = {name: value for name in parts if name is not None
             and (value := raw_answer(texts.get(name, ""))) is not None}
    return given or None
