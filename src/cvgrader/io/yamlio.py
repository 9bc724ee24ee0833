"""YAML loading that remembers where every value came from and refuses what it cannot read safely."""

from __future__ import annotations

import codecs
import itertools
import math
import re
from collections.abc import Collection, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from cvgrader.core.errors import CvgraderError

# The C parser is several times faster; fall back quietly where libyaml is missing. Only its
# event stream is used: values are built here, so both parsers give the same data and messages.
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

Path_ = tuple[str | int, ...]

# Specs and course configs are a few kB; more is a mistake (or a file that is not YAML at all).
MAX_FILE_BYTES = 1_000_000
# Aliases let a few lines of YAML expand to billions of values ("billion laughs"); every value,
# an alias counting as a copy of what it refers to, is counted against this budget.
MAX_NODES = 200_000
MAX_DEPTH = 64
# Far more than any answer, spec or config needs, and far below Python's 4,300-digit limit on
# int(), which would otherwise raise ValueError in the middle of loading.
MAX_NUMBER_DIGITS = 1000

_TAG = "tag:yaml.org,2002:"
_STR, _INT, _FLOAT, _BOOL, _NULL = (_TAG + name for name in ("str", "int", "float", "bool", "null"))
_SEQ, _MAP = _TAG + "seq", _TAG + "map"
_SCALAR_TAGS = frozenset({_STR, _INT, _FLOAT, _BOOL, _NULL})

# YAML 1.1 also reads 0123 as octal 83, 1_000 as 1000, 1:30 as 90 and 2001-12-14 as a date: a
# reader of answers and ids would see something other than what was typed. Only these plain
# spellings become numbers; every other one stays the text it was written as.
_DECIMAL_INT = re.compile(r"[-+]?(?:0|[1-9][0-9]*)")
_PLAIN_FLOAT = re.compile(r"[-+]?(?:[0-9]+\.[0-9]*(?:[eE][-+][0-9]+)?|\.[0-9]+(?:[eE][-+][0-9]+)?)")
_INFINITY = re.compile(r"[-+]?\.(?:inf|Inf|INF)")
_NAN = re.compile(r"\.(?:nan|NaN|NAN)")
# The characters YAML allows in a document (as PyYAML's reader checks them, so both parsers agree).
_NOT_YAML = re.compile("[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")
_BOMS = ((codecs.BOM_UTF32_LE, "utf-32-le", "UTF-32"), (codecs.BOM_UTF32_BE, "utf-32-be", "UTF-32"),
         (codecs.BOM_UTF8, "utf-8", "UTF-8"), (codecs.BOM_UTF16_LE, "utf-16-le", "UTF-16"),
         (codecs.BOM_UTF16_BE, "utf-16-be", "UTF-16"))


class YamlError(CvgraderError):
    """A YAML document that cannot be used, with the line it went wrong on (its reader names the file)."""

    def __init__(self, message: str, line: int | None = None):
        super().__init__(message, line=line)


@dataclass(slots=True)
class Located:
    """Plain Python data from a YAML document, with the 1-based line of every path in it.

    A path whose line equals its parent's is not stored (line_of finds it through the parent), and
    nothing inside a copy made by an alias is: its lines are the alias's.
    """

    data: object
    lines: dict[Path_, int] = field(default_factory=dict)

    def line_of(self, path: Path_) -> int | None:
        """The line of `path`, or of its nearest ancestor that has one."""
        for cut in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:cut]))
            if line is not None:
                return line
        return None


def load_text(text: str, *, max_nodes: int = MAX_NODES, as_text: Collection[Path_] = ()) -> Located:
    """Parse one YAML document into str, int, float, bool, None, list and dict values.

    The plain scalars at the paths in `as_text` are returned as the text written (None when YAML
    reads them as null), never as numbers or booleans. Raises YamlError, with a line where there
    is one, for syntax errors, characters YAML does not allow, more than one document, tags other
    than YAML's standard ones, keys that are not names, duplicate and merge keys, aliases that
    refer to themselves, more than `max_nodes` values, nesting deeper than MAX_DEPTH and numbers
    of more than MAX_NUMBER_DIGITS digits.
    """
    bad = _NOT_YAML.search(text)
    if bad is not None:
        line = _line_at(text, bad.start())
        if bad.group() == "\x00":
            raise YamlError("this is not a text file (it holds a NUL byte); save it as UTF-8 text", line)
        raise YamlError(f"the character U+{ord(bad.group()):04X} is not allowed in YAML; remove it", line)
    builder = _Builder(max_nodes, frozenset(as_text))
    events = yaml.parse(text, Loader=_Loader)
    try:
        try:
            for event in events:
                builder.feed(event)
        except _OverBudget:
            raise  # a file this large or deep is not worth reading to its end
        except YamlError:
            # A syntax error later in the file is the first thing to fix, so it is what is reported.
            _parse_on(events, len(builder.stack), max_nodes)
            raise
    except yaml.MarkedYAMLError as error:
        raise YamlError(*_syntax_message(error, text)) from None
    except yaml.YAMLError as error:
        raise YamlError(f"not valid YAML: {error}") from None
    builder.located.lines.setdefault((), 1)  # an empty file: "it is empty" still has a line to point at
    return builder.located


# What YAML says when a bracket or quote is left open, and when a colon in plain text starts a mapping.
_OPENERS = {"flow sequence": "[", "flow mapping": "{", "quoted scalar": "quote"}
_COLON_HINT = ("This usually means a colon followed by a space inside unquoted text (e.g. in feedback): put the "
               "text in quotes, or write it as a block with | or >- on the line above it.")


def _open_or_colon(error: yaml.MarkedYAMLError) -> tuple[str, int] | None:
    """The two syntax errors whose message or line misleads, said at the line where the fault is with
    a sentence on its usual cause; None for any other.

    YAML notices an unclosed bracket or quote only where the document goes on without it, often
    the next line; the fault is where it was opened, which YAML reports as the error's context.
    """
    problem = str(error.problem or error)
    context = error.context or ""
    opened = next((what for what in _OPENERS if context.endswith(what)), None)
    # Within its own line a bracket may be malformed rather than open; only a later line means it ran on.
    later = error.problem_mark is not None and error.context_mark is not None \
        and error.problem_mark.line > error.context_mark.line
    if opened is not None and later:
        line = error.context_mark.line + 1
        if opened == "quoted scalar":
            return f"not valid YAML: a quote opened on this line is never closed ({problem}); add the closing quote", line
        bracket = _OPENERS[opened]
        closer = "]" if bracket == "[" else "}"
        return (f"not valid YAML: the '{bracket}' opened on this line is never closed ({problem}); add '{closer}', or "
                "put the text in quotes if the bracket belongs to it", line)
    if "mapping values are not allowed" in problem and error.problem_mark is not None:
        return f"not valid YAML: {problem}. {_COLON_HINT}", error.problem_mark.line + 1
    return None


# `key: [a, b] * 2`: a value that starts with a bracket is a YAML list (or mapping), and what follows it is an error.
_FLOW_VALUE = re.compile(r"^\s*(?:-\s+)?[^\s:#'\"][^:#]*:\s+([\[{])")


def _flow_value(error: yaml.MarkedYAMLError, lines: list[str]) -> tuple[str, int] | None:
    """The error of an unquoted value that starts with a bracket and goes on past it (a formula such as
    [a, b] * 2), said as that, at its line; None for any other. `lines` are the document's."""
    mark = error.problem_mark
    if mark is None:
        return None
    for number in sorted({mark.line, mark.line - 1}, reverse=True):
        if not 0 <= number < len(lines):
            continue
        found = _FLOW_VALUE.match(lines[number])
        if found is None:
            continue
        value = lines[number][found.start(1):].split(" #")[0].rstrip()
        if _goes_on_after_closing(value):
            bracket = found.group(1)
            return (f"not valid YAML: a value that starts with '{bracket}' is read as a YAML "
                    f"{'list' if bracket == '[' else 'mapping'}, and this one goes on after it; if it is a formula "
                    f"or text, put it in quotes: \"{value}\"", number + 1)
    return None


def _goes_on_after_closing(value: str) -> bool:
    """Whether text follows the bracket that closes `value`'s first one: `[a, b] * 2`, not `[a, [b]]` or `[a, b`."""
    depth = 0
    for index, char in enumerate(value):
        depth += (char in "[{") - (char in "]}")
        if depth == 0:
            return bool(value[index + 1:].strip())
    return False


def _parse_on(events: Iterator[yaml.Event], depth: int, budget: int) -> None:
    # Only as far as the budgets allow: PyYAML's scanner does work proportional to the depth for
    # every token, so a deeply nested remainder would take minutes.
    for event in itertools.islice(events, budget):
        depth += isinstance(event, yaml.CollectionStartEvent) - isinstance(event, yaml.CollectionEndEvent)
        if depth > MAX_DEPTH:
            return


def load_file(path: Path, *, max_bytes: int | None = MAX_FILE_BYTES, max_nodes: int = MAX_NODES,
              as_text: Collection[Path_] = ()) -> Located:
    """Read and parse a YAML file saved as UTF-8 (or UTF-16/32 with a byte-order mark).

    Returns what load_text returns; raises YamlError for a file that cannot be read, is larger
    than `max_bytes`, is not text, and for everything load_text refuses.
    """
    try:
        with path.open("rb") as stream:
            raw = stream.read(max_bytes + 1) if max_bytes is not None else stream.read()
    except OSError as error:
        raise YamlError(f"cannot read the file: {error.strerror or error}") from None
    if max_bytes is not None and len(raw) > max_bytes:
        raise YamlError(f"the file is more than {max_bytes:,} bytes; at most {max_bytes:,} are accepted", 1)
    return load_text(_decode(raw), max_nodes=max_nodes, as_text=as_text)


def _decode(raw: bytes) -> str:
    encoding, name = "utf-8", "UTF-8"
    for bom, codec, label in _BOMS:
        if raw.startswith(bom):
            raw, encoding, name = raw[len(bom):], codec, label
            break
    nul = raw.find(b"\x00") if name == "UTF-8" else -1
    if nul >= 0:  # before decoding: a UTF-16 file without a BOM decodes as UTF-8 with NULs in it
        raise YamlError("this is not a text file (it holds NUL bytes, or it is UTF-16 without a "
                        "byte-order mark); save it as UTF-8 text", raw.count(b"\n", 0, nul) + 1)
    try:
        return raw.decode(encoding)
    except UnicodeDecodeError as error:
        line = raw[: error.start].decode(encoding, errors="replace").count("\n") + 1
        hint = f"byte 0x{raw[error.start]:02x} cannot be decoded" if name == "UTF-8" else "it cannot be decoded"
        raise YamlError(f"not {name}: {hint}; save the file as UTF-8 text", line) from None


def _line_at(text: str, index: int) -> int:
    return text.count("\n", 0, index) + 1


def _syntax_message(error: yaml.MarkedYAMLError, text: str) -> tuple[str, int | None]:
    mark = error.problem_mark or error.context_mark
    if mark is None:
        return f"not valid YAML: {error.problem or error}", None
    rows = text.split("\n")
    found = rows[mark.line][mark.column: mark.column + 1] if mark.line < len(rows) else ""
    if found == "\t":  # the C parser's message does not say which character it found
        return "a tab cannot indent YAML; indent with spaces", mark.line + 1
    if error.problem == "exceeded maximum nesting depth":  # libyaml's own bound, 1,000 levels
        return f"the document is nested more than {MAX_DEPTH} levels deep", mark.line + 1
    return _flow_value(error, rows) or _open_or_colon(error) or (f"not valid YAML: {error.problem or error}",
                                                                  mark.line + 1)


def _shown_tag(tag: str) -> str:
    return "!!" + tag.removeprefix(_TAG) if tag.startswith(_TAG) else tag


def _tag_refused(tag: str, line: int) -> YamlError:
    return YamlError(f"the tag {_shown_tag(tag)} is not allowed here; remove it (only text, numbers, "
                     "true/false, null, lists and mappings are read)", line)


class _OverBudget(YamlError):
    """Too many values or too deep: refused at once, without parsing on."""


_OPEN = object()  # an anchor whose collection is still being read: an alias to it would recurse


@dataclass(slots=True)
class _Anchored:
    value: object
    size: int  # values in it, itself included
    height: int  # levels of nesting below it


@dataclass(slots=True)
class _Frame:
    container: list | dict
    path: Path_
    line: int  # the line line_of gives for `path`
    anchor: str | None
    first_count: int
    height: int = 0
    key: str | None = None  # a mapping's key whose value comes next
    key_line: int = 0


class _Builder:
    """Builds values from parser events without recursion, so nesting costs no stack."""

    def __init__(self, max_nodes: int, as_text: frozenset[Path_]):
        self.located = Located(None)
        self.max_nodes, self.as_text = max_nodes, as_text
        self.count = 0
        self.stack: list[_Frame] = []
        self.anchors: dict[str, object] = {}
        self.documents = 0
        self.aliased = False

    def feed(self, event: yaml.Event) -> None:
        line = event.start_mark.line + 1
        if isinstance(event, yaml.DocumentStartEvent):
            self.documents += 1
            if self.documents > 1:
                raise YamlError("the file holds a second YAML document (after ---); keep only one", line)
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            self._close()
        elif isinstance(event, yaml.NodeEvent):
            top = self.stack[-1] if self.stack else None
            if top is not None and isinstance(top.container, dict) and top.key is None:
                self._key(event, top, line)
            else:
                self._value(event, top, line)

    def _key(self, event: yaml.NodeEvent, frame: _Frame, line: int) -> None:
        if isinstance(event, yaml.AliasEvent):
            raise YamlError(f"an alias (*{event.anchor}) cannot be a key; write the key itself", line)
        if not isinstance(event, yaml.ScalarEvent):
            raise YamlError("a mapping key must be a name, not a list or a mapping", line)
        tag = self._scalar_tag(event, line)
        if tag == _TAG + "merge":
            raise YamlError("merge keys (<<) are not supported", line)
        if tag == _NULL:
            raise YamlError("this key is empty (YAML reads it as null); write a name", line)
        if tag in (_BOOL, _FLOAT):
            kind = "true or false" if tag == _BOOL else "a number"
            raise YamlError(f"the key {event.value!r} is read as {kind} by YAML; put it in quotes "
                            f"('{event.value}':) if it is a name", line)
        if tag != _STR and event.tag is not None and event.tag != "!":
            raise YamlError(f"the tag {_shown_tag(event.tag)} is not allowed on a key; remove it", line)
        key = event.value  # an int key such as 0: keeps its spelling: keys are names here
        if key in frame.container:
            raise YamlError(f"duplicate key '{key}' (YAML would silently keep only the last)", line)
        self._count(line)
        if event.anchor is not None:
            self.anchors[event.anchor] = _Anchored(key, 1, 0)
        frame.key, frame.key_line = key, line

    def _value(self, event: yaml.NodeEvent, parent: _Frame | None, line: int) -> None:
        if parent is None:
            path, line_of_path = (), line
        elif isinstance(parent.container, list):
            path, line_of_path = (*parent.path, len(parent.container)), line
        else:
            # A key's own line is where an editor should jump for anything about its value.
            path, line_of_path = (*parent.path, parent.key), parent.key_line
        if parent is None or line_of_path != parent.line:
            self.located.lines[path] = line_of_path
        if isinstance(event, yaml.AliasEvent):
            value, height = self._alias(event, path, line)
        elif isinstance(event, yaml.ScalarEvent):
            value, height = self._scalar(event, path, line), 0
            self._count(line)
            if event.anchor is not None:
                self.anchors[event.anchor] = _Anchored(value, 1, 0)
        else:
            value, height = self._open(event, path, line_of_path, line), 0  # its items are checked as they come
        if len(path) + height > MAX_DEPTH:
            raise _OverBudget(f"the document is nested more than {MAX_DEPTH} levels deep", line)
        if parent is None:
            self.located.data = value
        elif isinstance(parent.container, list):
            parent.container.append(value)
        else:
            parent.container[parent.key] = value
            parent.key = None
        if parent is not None:
            parent.height = max(parent.height, height + 1)

    def _open(self, event: yaml.NodeEvent, path: Path_, line_of_path: int, line: int) -> list | dict:
        mapping = isinstance(event, yaml.MappingStartEvent)
        if event.tag not in (None, "!", _MAP if mapping else _SEQ):
            raise _tag_refused(event.tag, line)
        self._count(line)
        container: list | dict = {} if mapping else []
        if event.anchor is not None:
            self.anchors[event.anchor] = _OPEN
        self.stack.append(_Frame(container, path, line_of_path, event.anchor, self.count))
        return container

    def _close(self) -> None:
        frame = self.stack.pop()
        if self.stack:
            self.stack[-1].height = max(self.stack[-1].height, frame.height + 1)
        if frame.anchor is not None:
            self.anchors[frame.anchor] = _Anchored(frame.container, self.count - frame.first_count + 1,
                                                   frame.height)

    def _alias(self, event: yaml.AliasEvent, path: Path_, line: int) -> tuple[object, int]:
        anchored = self.anchors.get(event.anchor)
        if anchored is None:
            raise YamlError(f"*{event.anchor} refers to no anchor &{event.anchor} above it", line)
        if anchored is _OPEN:
            raise YamlError(f"*{event.anchor} refers to the value that contains it, which would never "
                            "end; write the value out", line)
        assert isinstance(anchored, _Anchored)
        self.aliased = True
        self._count(line, anchored.size)
        if len(path) + anchored.height > MAX_DEPTH:  # checked before copying anything
            raise _OverBudget(f"the document is nested more than {MAX_DEPTH} levels deep", line)
        return _copy(anchored.value), anchored.height

    def _count(self, line: int, values: int = 1) -> None:
        self.count += values
        if self.count > self.max_nodes:
            aliases = " (an alias counts as a copy of what it refers to)" if self.aliased else ""
            raise _OverBudget(f"the document holds more than {self.max_nodes:,} values{aliases}", line)

    def _scalar_tag(self, event: yaml.ScalarEvent, line: int) -> str:
        """The tag the scalar is read with; raises YamlError for a tag that is not allowed."""
        plain = not event.style  # None from the Python parser, '' from the C one
        if event.tag in (None, "!"):
            if not plain or event.tag == "!":
                return _STR
            return _RESOLVER.resolve(yaml.ScalarNode, event.value, (True, False))
        if event.tag not in _SCALAR_TAGS:
            raise _tag_refused(event.tag, line)
        if event.tag != _STR:
            implied = _RESOLVER.resolve(yaml.ScalarNode, event.value, (True, False))
            fits = implied == event.tag or (event.tag == _FLOAT and implied == _INT)
            if not fits or (implied == _INT and not _DECIMAL_INT.fullmatch(event.value)):
                raise YamlError(f"{event.value!r} is not a plain {_shown_tag(event.tag)[2:]} value, but "
                                f"is tagged {_shown_tag(event.tag)}; remove the tag", line)
        return event.tag

    def _scalar(self, event: yaml.ScalarEvent, path: Path_, line: int) -> object:
        tag = self._scalar_tag(event, line)
        value = event.value
        if path in self.as_text:
            return None if tag == _NULL else value
        if tag == _NULL:
            return None
        if tag == _BOOL:
            return value.lower() in ("yes", "true", "on")
        if tag in (_INT, _FLOAT) and _DECIMAL_INT.fullmatch(value):  # !!float 1 is 1.0
            _check_digits(value, line)
            return float(value) if tag == _FLOAT else int(value)
        if tag == _FLOAT:
            if _INFINITY.fullmatch(value):
                return -math.inf if value.startswith("-") else math.inf
            if _NAN.fullmatch(value):
                return math.nan
            if _PLAIN_FLOAT.fullmatch(value):
                _check_digits(value, line)
                return float(value)
        return value  # text, including 0123, 1_000, 1:30, 2001-12-14, = and << as written


def _check_digits(value: str, line: int) -> None:
    digits = sum(map(value.count, "0123456789")) if len(value) > MAX_NUMBER_DIGITS else 0
    if digits > MAX_NUMBER_DIGITS:
        raise YamlError(f"this number has {digits:,} digits; at most {MAX_NUMBER_DIGITS:,} are read "
                        "(write it in scientific notation, e.g. 1.5e+12)", line)


def _copy(value: object) -> object:
    # Nesting is at most MAX_DEPTH here, so recursion is safe; copies keep a change to one use of
    # an alias from showing in the others.
    if isinstance(value, list):
        return [_copy(item) for item in value]
    if isinstance(value, dict):
        return {key: _copy(item) for key, item in value.items()}
    return value


_RESOLVER = yaml.SafeLoader("")
