"""User text made safe to quote: on a terminal or in a CI log (no control character, no workflow command), in a spreadsheet cell (no formula), and as an id (one form per person)."""

from __future__ import annotations

import re
import unicodedata

# Unicode categories a terminal or a log viewer acts on instead of showing: controls (C0, DEL, C1),
# format characters (bidirectional overrides, zero-width joiners), line and paragraph separators,
# and what has no character at all (surrogates, unassigned code points).
_HIDDEN = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs", "Cn", "Co"})
_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}
# GitHub's runner reads `::name ...::` at the start of a line (after any blanks) as a workflow command,
# and the older `##[name ...]` anywhere in a line. A line that wraps may start at any blank, so each
# `::` and `##[` is written escaped wherever it is; a wrap breaks at blanks, never inside either.
_COMMAND_MARKS = re.compile(r"::|##\[")


def _escaped(char: str) -> str:
    if char in _NAMED:
        return _NAMED[char]
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def terminal_text(text: object, *, keep_newlines: bool = False) -> str:
    """`text` as a terminal or a log shows it literally: every control, format or separator character
    written as its escape (`\\n`, `\\x1b`, `\\u202e`), and no `::` or `##[` left that could start a
    GitHub workflow command, even where the line wraps.

    With `keep_newlines`, a message of several lines keeps them (each line made safe as above), for
    text cvgrader writes itself; user text quoted inside it never brings a line break of its own
    when it was made safe first.
    """
    if keep_newlines:
        return "\n".join(terminal_text(line) for line in str(text).split("\n"))
    shown = "".join(_escaped(char) if unicodedata.category(char) in _HIDDEN else char for char in str(text))
    return _COMMAND_MARKS.sub(lambda mark: ":\\x3a" if mark.group() == "::" else "#\\x23[", shown)


def normal_id(raw: str) -> str:
    """A person's id in one form: Unicode NFC (as macOS file names are NFD and a roster typed on
    Windows is NFC), surrounding blanks removed. Case is kept: see docs/security.md for why two ids
    that differ only in case are refused as one class's names."""
    return unicodedata.normalize("NFC", raw).strip()


# --- spreadsheet cells -------------------------------------------------------------------------

# A spreadsheet reads a cell starting with one of these as a formula (OWASP's CSV injection list), and
# some read the full-width forms of the first four the same way, or after blanks and line breaks.
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r", "\n", "\uff1d", "\uff0b", "\uff0d", "\uff20")
_BLANKS = " \t\r\n\u00a0\u3000"


def starts_like_a_formula(text: str) -> bool:
    """Whether a spreadsheet could read `text` as a formula: it starts (after any blanks) with a formula character."""
    return text.startswith(FORMULA_STARTS) or text.lstrip(_BLANKS).startswith(FORMULA_STARTS)


def text_cell(value: object) -> str:
    """Text for a spreadsheet cell (CSV or TSV), neutralised: one that could start a formula gets a leading
    apostrophe, which spreadsheets show as text. For every cell of student or author text that cvgrader
    writes (ids, answers, feedback quoting them, spec ids, titles); `cell_value` reads it back."""
    text = "" if value is None else str(value)
    # Apostrophes already before a formula get one more, so that reading the cell back is exact.
    return "'" + text if starts_like_a_formula(text.lstrip("'")) else text


def cell_value(cell: str) -> str:
    """What `text_cell` was given, from the cell it wrote (a file read back, as review import reads review.csv)."""
    return cell[1:] if cell.startswith("'") and starts_like_a_formula(cell.lstrip("'")) else cell
