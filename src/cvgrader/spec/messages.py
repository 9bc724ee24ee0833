"""JSON Schema errors as sentences an instructor can act on: what was expected, what was found."""

from __future__ import annotations

import difflib
from collections.abc import Collection, Iterable
from typing import Any

from cvgrader.engine import exact
from cvgrader.core.model import Kind
from cvgrader.core.registry import Registry


_TYPE_NAMES = {"number": "a number", "string": "text", "array": "a list", "object": "a mapping",
               "integer": "a whole number", "boolean": "true or false", "null": "nothing"}


def did_you_mean(word: str, candidates: Collection[str]) -> str:
    """The suggestion " (did you mean 'x'?)" of the candidate nearest `word`, or "" when none is near."""
    # Case is ignored in the comparison (a for A), and kept in the suggestion.
    spelled = {str(candidate).lower(): str(candidate) for candidate in sorted(map(str, candidates), reverse=True)}
    near = difflib.get_close_matches(str(word).lower(), list(spelled), n=1, cutoff=0.6)
    return f" (did you mean {spelled[near[0]]!r}?)" if near and spelled[near[0]] != word else ""


def schema_messages(error: Any, kinds: Registry[Kind], data: dict[str, Any]) -> Iterable[tuple[tuple[str | int, ...], str]]:
    """A JSON Schema error as (path, sentence) pairs an instructor can act on."""
    path = tuple(error.absolute_path)
    check, expected, instance = error.validator, error.validator_value, error.instance
    if check == "type":
        names = [expected] if isinstance(expected, str) else list(expected)
        if names == ["number", "string"]:
            wanted = "a number"
        else:
            wanted = " or ".join(_TYPE_NAMES.get(name, name) for name in names)
        yield path, f"expected {wanted}, got {exact.describe(instance)}"
    elif check == "required":
        present = set(instance) if isinstance(instance, dict) else set()
        for name in expected:
            if name not in present:
                yield (*path, name), f"missing; {_required_hint(path, name, kinds.get(str(data.get('kind'))))}"
    elif check == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        for name in instance:
            if name not in error.schema.get("properties", {}):
                hint = f"expected one of: {', '.join(allowed)}" if allowed else "this kind takes no parameters"
                yield (*path, name), f"unknown key{did_you_mean(name, allowed)}; {hint}"
    elif check == "enum":
        if path == ("kind",):
            yield path, (f"unknown exercise kind {instance!r}; known kinds: {', '.join(kinds)}"
                         f"{did_you_mean(instance, list(kinds))}")
        else:
            yield path, (f"expected one of: {', '.join(map(str, expected))}; got {instance!r}"
                         f"{did_you_mean(instance, [str(value) for value in expected])}")
    elif check in ("minItems", "maxItems"):
        yield path, f"expected {'at least' if check == 'minItems' else 'at most'} {expected} entries, got {len(instance)}"
    elif check in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        relation = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}[check]
        yield path, f"expected a number {relation} {expected}, got {instance}"
    elif check == "anyOf" and path and path[0] == "variants":
        yield path, "expected a literal value, a list of entries, or a distribution such as {range: [1, 5]}"
    elif check == "oneOf" and path and path[0] == "mistakes":
        yield path, "give exactly one of params, formula or answer"
    elif check == "enum" and len(path) == 2 and path[0] == "detectors":
        yield path, f"unknown detector; expected one of: {', '.join(expected)}"
    elif check == "pattern":
        yield path, f"{instance!r} is not a valid name (letters, digits and _ only)"
    elif check == "minProperties":
        yield path, "must not be empty"
    elif check == "minLength":
        yield path, "must not be empty"
    else:
        yield path, error.message


def _required_hint(path: tuple, name: str, kind: Kind | None) -> str:
    if path == () and name == "declare":
        return "a formula exercise declares each parameter with its type, e.g. declare: {d: vector 3, K: matrix 3x3}"
    if kind is not None and path == ("params",) and (param := kind.param(name)) is not None:
        return f"the {kind.name} kind needs it: {param.doc}"
    if kind is not None and path == () and name == "params":
        needed = ", ".join(param.name for param in kind.params if param.required)
        return f"the {kind.name} kind needs the parameters {needed}"
    return "this key is required"
