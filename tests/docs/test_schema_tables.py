"""The spec-fields page's hook renders every field of the JSON Schema, every object it holds and every kind."""

from __future__ import annotations

import importlib.util
import json
import sys

from docpages import ROOT

SCHEMA = json.loads((ROOT / "schema" / "exercise.schema.json").read_text(encoding="utf-8"))


def _hook():
    """The hook module, loaded as MkDocs loads it, without leaving its bytecode in docs/hooks/."""
    spec = importlib.util.spec_from_file_location("schema_tables", ROOT / "docs" / "hooks" / "schema_tables.py")
    module = importlib.util.module_from_spec(spec)
    writes, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    try:
        spec.loader.exec_module(module)
    finally:
        sys.dont_write_bytecode = writes
    return module


def test_every_field_and_object_has_a_row_or_a_table():
    text = _hook().render(SCHEMA)
    for name in SCHEMA["properties"]:
        assert f"| `{name}` |" in text, name
    for name, definition in SCHEMA["$defs"].items():
        assert f"{{#field-{name}}}" in text, name
        for field in definition.get("properties", ()):
            assert f"| `{field}` |" in text, (name, field)
    for field in SCHEMA["properties"]["mistakes"]["items"]["properties"]:
        assert f"| `{field}` |" in text, field
    required = [name for name in SCHEMA["required"]]
    for name in required:
        assert f"| `{name}` | " in text and text.split(f"| `{name}` | ", 1)[1].split("\n")[0].count("| yes |") == 1


def test_every_kind_has_its_parameters():
    text = _hook().render(SCHEMA)
    for kind in SCHEMA["properties"]["kind"]["enum"]:
        assert f"{{#kind-{kind.replace('_', '-')}}}" in text, kind
    # a kind's required parameter is marked: pinhole_projection needs f and P
    pinhole = text.split("{#kind-pinhole-projection}", 1)[1].split("### ", 1)[0]
    assert "| `f` |" in pinhole and "| yes |" in pinhole


def test_the_marker_is_replaced_on_its_page_only():
    hook = _hook()
    assert hook.on_page_markdown("# Other\n", None, None, None) == "# Other\n"
    page = hook.on_page_markdown("# Spec fields\n\n<!-- schema-fields -->\n", None, None, None)
    assert "<!-- schema-fields -->" not in page and "## The exercise" in page
