"""An MkDocs hook: the spec-fields page's tables, made at build time from schema/exercise.schema.json.

A page that holds the marker `<!-- schema-fields -->` gets, in its place, a table of a spec's
top-level fields, a table for each object a field holds (a mistake, an answer, a tolerance, ...),
and the parameters of every kind: so the reference cannot drift from the schema cvgrader
validates with.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

MARKER = "<!-- schema-fields -->"
SCHEMA = Path(__file__).resolve().parents[2] / "schema" / "exercise.schema.json"


def _code(value: Any) -> str:
    return "`" + (value if isinstance(value, str) else json.dumps(value)) + "`"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


class Tables:
    """The sections in the order they are first reached; each object schema becomes one section."""

    def __init__(self, schema: dict[str, Any]) -> None:
        self.schema = schema
        self.sections: list[tuple[str, str, dict[str, Any], str]] = []  # (title, anchor, schema, intro)
        self.anchors: dict[str, str] = {}  # by the object schema's JSON: the same object is one table

    def section(self, title: str, anchor: str, schema: dict[str, Any], intro: str = "") -> str:
        key = json.dumps(schema, sort_keys=True)
        if key not in self.anchors:
            self.anchors[key] = anchor
            self.sections.append((title, anchor, schema, intro))
        return self.anchors[key]

    def resolve(self, schema: dict[str, Any]) -> tuple[dict[str, Any], str | None]:
        reference = schema.get("$ref")
        if reference and reference.startswith("#/$defs/"):
            name = reference.removeprefix("#/$defs/")
            return self.schema["$defs"][name], name
        return schema, None

    def type_of(self, schema: dict[str, Any], name: str) -> str:
        """How a value is written, in a few words; an object with fields links to its own table."""
        target, defined = self.resolve(schema)
        if "properties" in target:
            title = defined or name
            anchor = self.section(f"`{title}`", "field-" + title.replace("_", "-").replace("[]", ""), target,
                                  target.get("description", ""))
            return f"[{'an entry' if name.endswith('[]') else 'an object'}](#{anchor})"
        if "enum" in target:
            return "one of " + ", ".join(_code(value) for value in target["enum"])
        if "const" in target:
            return _code(target["const"])
        if "anyOf" in target or "oneOf" in target:
            return " or ".join(self.type_of(choice, name) for choice in target.get("anyOf", target.get("oneOf")))
        kind = target.get("type")
        if kind == "array":
            items = target.get("items")
            if not isinstance(items, dict):
                return "a list"
            each = self.type_of(items, f"{name}[]")
            return f"a list, each {each}" if each.startswith("one of") else f"a list of {each}"
        if kind == "object" and isinstance(target.get("additionalProperties"), dict):
            return f"a mapping to {self.type_of(target['additionalProperties'], name)}"
        if isinstance(kind, list):
            return " or ".join(kind)
        return kind or "any value"

    @staticmethod
    def bounds(schema: dict[str, Any]) -> list[str]:
        said = []
        if schema.get("minItems") is not None and schema.get("minItems") == schema.get("maxItems"):
            count = schema["minItems"]
            said.append(f"{count} {'entry' if count == 1 else 'entries'}")
            schema = {key: value for key, value in schema.items() if key not in ("minItems", "maxItems")}
        for key, words in (("minimum", "at least"), ("exclusiveMinimum", "more than"), ("maximum", "at most"),
                           ("minItems", "at least {} entries"), ("maxItems", "at most {} entries"),
                           ("minLength", "not empty"), ("pattern", "matching")):
            if key in schema:
                value = schema[key]
                if "{}" in words:
                    said.append(words.format(value).replace("1 entries", "1 entry"))
                elif key == "minLength":
                    said.append(words)
                elif key == "pattern":
                    said.append(f"{words} {_code(value)}")
                else:
                    said.append(f"{words} {value}")
        return said

    def table(self, schema: dict[str, Any]) -> str:
        required = set(schema.get("required", ()))
        rows = ["| field | value | required | meaning |", "|---|---|---|---|"]
        for name, field in schema["properties"].items():
            target, _ = self.resolve(field)
            meaning = "; ".join(filter(None, [target.get("description", field.get("description", "")),
                                              *self.bounds(target)]))
            rows.append(f"| `{name}` | {_cell(self.type_of(field, name))} | {'yes' if name in required else ''} | "
                        f"{_cell(meaning)} |")
        one_of = schema.get("oneOf")
        if one_of and all(list(choice) == ["required"] for choice in one_of):
            names = ", ".join(f"`{choice['required'][0]}`" for choice in one_of)
            rows.append("")
            rows.append(f"Exactly one of {names}.")
        return "\n".join(rows)

    def kinds(self) -> str:
        """Each kind's parameters, from the schema's `if kind is ... then params ...` rules."""
        out = []
        for rule in self.schema.get("allOf", ()):
            kind = rule.get("if", {}).get("properties", {}).get("kind", {}).get("const")
            then = rule.get("then", {})
            params = then.get("properties", {}).get("params", {})
            if kind is None:
                continue
            out.append(f"### `{kind}` {{#kind-{kind.replace('_', '-')}}}\n")
            fields = params.get("properties")
            if fields:
                required = set(params.get("required", ()))
                rows = ["| parameter | value | required | meaning |", "|---|---|---|---|"]
                for name, field in fields.items():
                    meaning = "; ".join(filter(None, [field.get("description", ""), *self.bounds(field)]))
                    rows.append(f"| `{name}` | {_cell(self.type_of(field, name))} | "
                                f"{'yes' if name in required else ''} | {_cell(meaning)} |")
                out.append("\n".join(rows) + "\n")
            elif isinstance(params.get("additionalProperties"), dict):
                also = ", ".join(f"`{name}`" for name in then.get("required", ()))
                out.append(f"The parameters are the spec's own, as `declare:` types them "
                           f"({self.type_of(params['additionalProperties'], 'params')}); required here: {also}.\n")
            else:
                out.append("No parameters.\n")
        return "\n".join(out)

    def render(self) -> str:
        self.section("The exercise", "field-exercise", self.schema,
                     "The top level of a spec file: one exercise.")
        out = []
        done = 0
        while done < len(self.sections):  # tables reached from a table are added as they are met
            title, anchor, schema, intro = self.sections[done]
            body = self.table(schema)
            out.append(f"## {title} {{#{anchor}}}\n\n" + (f"{intro}\n\n" if intro else "") + body + "\n")
            done += 1
        out.append("## Each kind's parameters {#kind-parameters}\n\n"
                   "What `params:` holds, by `kind:`.\n\n" + self.kinds())
        return "\n".join(out)


def render(schema: dict[str, Any]) -> str:
    """The Markdown of every table of the schema."""
    return Tables(schema).render()


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    if MARKER not in markdown:
        return markdown
    return markdown.replace(MARKER, render(json.loads(SCHEMA.read_text(encoding="utf-8"))))
