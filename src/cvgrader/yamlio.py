"""YAML loading that remembers where every value came from and refuses duplicate keys."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import yaml

# The C loader is several times faster; fall back quietly where libyaml is missing.
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

Path_ = tuple[str | int, ...]


class YamlError(Exception):
    """A YAML document that cannot be used, with the line it went wrong on."""

    def __init__(self, message: str, line: int | None = None):
        super().__init__(message)
        self.message = message
        self.line = line


@dataclass(slots=True)
class Located:
    """Plain Python data from a YAML document, with the 1-based line of every path in it."""

    data: object
    lines: dict[Path_, int] = field(default_factory=dict)

    def line_of(self, path: Path_) -> int | None:
        """The line of `path`, or of its nearest ancestor that has one."""
        for cut in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:cut]))
            if line is not None:
                return line
        return None


def load_text(text: str) -> Located:
    """Parse one YAML document; raises YamlError for syntax errors and duplicate keys."""
    try:
        node = yaml.compose(text, Loader=_Loader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = mark.line + 1 if mark is not None else None
        raise YamlError(f"not valid YAML: {error.problem or error}", line) from None
    except yaml.YAMLError as error:
        raise YamlError(f"not valid YAML: {error}") from None
    located = Located(None)
    if node is None:
        return located
    try:
        located.data = _convert(node, (), located.lines, [MAX_NODES])
    finally:
        # The constructor remembers every node it built, for YAML anchors within one document; kept
        # across documents, that is every scalar of every file a class's batch reads.
        _constructor.constructed_objects.clear()
        _constructor.recursive_objects.clear()
    return located


def load_file(path: Path, *, max_bytes: int | None = None) -> Located:
    """Read and parse a UTF-8 YAML file; raises YamlError for anything that makes it unusable."""
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise YamlError(f"cannot read the file: {error.strerror}") from None
    if max_bytes is not None and len(raw) > max_bytes:
        raise YamlError(f"the file is {len(raw):,} bytes; at most {max_bytes:,} are accepted")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise YamlError(f"not UTF-8: byte 0x{raw[error.start]:02x} cannot be decoded", line) from None
    return load_text(text.removeprefix("\ufeff"))


_constructor = yaml.SafeLoader("")

# Aliases let a few lines of YAML expand to billions of values ("billion laughs"); every value
# visited is counted against this budget so a hostile answers file fails fast instead.
MAX_NODES = 200_000


def _convert(node: yaml.Node, path: Path_, lines: dict[Path_, int], budget: list[int]) -> object:
    # Walking the composed node tree ourselves, rather than yaml.load, is what gives us line
    # numbers and lets us refuse duplicate keys, which PyYAML would silently overwrite.
    budget[0] -= 1
    if budget[0] < 0:
        raise YamlError(f"the document holds more than {MAX_NODES:,} values")
    if len(path) > 64:
        raise YamlError("the document is nested more than 64 levels deep", node.start_mark.line + 1)
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        result: dict[object, object] = {}
        for key_node, value_node in _merged_pairs(node):
            key = _constructor.construct_object(key_node, deep=True)
            if isinstance(key, (list, dict)):
                raise YamlError("a mapping key must be a plain value", key_node.start_mark.line + 1)
            # YAML reads `0:` as the integer 0; keys are names here, so keep their spelling.
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) and key is not None else key
            if key in result:
                raise YamlError(f"duplicate key '{key}' (YAML would silently keep only the last)",
                                key_node.start_mark.line + 1)
            # A key's own line is where an editor should jump for anything about its value.
            lines[(*path, key)] = key_node.start_mark.line + 1
            result[key] = _convert(value_node, (*path, key), lines, budget)
        return result
    if isinstance(node, yaml.SequenceNode):
        return [_convert(item, (*path, index), lines, budget) for index, item in enumerate(node.value)]
    return _constructor.construct_object(node, deep=True)


def _merged_pairs(node: yaml.MappingNode) -> Iterator[tuple[yaml.Node, yaml.Node]]:
    for key_node, value_node in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            raise YamlError("merge keys (<<) are not supported", key_node.start_mark.line + 1)
        yield key_node, value_node
