"""The JSON Schema of exercise spec files, built from the registries of kinds and answer types so they cannot drift."""

from __future__ import annotations

import json
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.answers.base import GENERIC
from cvgrader.answers.forms import FORMS
from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.formula import FORMULA
from cvgrader.core.model import Kind, Param, ParamType, Reveal, ToleranceMode
from cvgrader.parsing import AngleUnit
from cvgrader.core.registry import Registry

SCHEMA_ID = "https://cvgrader.invalid/schema/exercise.schema.json"

_SCALAR = {"type": ["number", "string"], "description": "a number, or an exact expression such as \"sqrt(2)\""}
_IDENTIFIER = {"type": "string", "pattern": r"^[A-Za-z_][A-Za-z0-9_]*$"}


def _param_schema(param: Param) -> dict[str, Any]:
    if param.type is ParamType.NUMBER:
        schema: dict[str, Any] = dict(_SCALAR)
    elif param.type is ParamType.VECTOR:
        schema = {"type": "array", "items": _SCALAR, "minItems": param.length or 1}
        if param.length:
            schema["maxItems"] = param.length
    elif param.type is ParamType.MATRIX:
        rows, cols = param.shape or (None, None)
        row: dict[str, Any] = {"type": "array", "items": _SCALAR, "minItems": cols or 1}
        schema = {"type": "array", "items": row, "minItems": rows or 1}
        if cols:
            row["maxItems"] = cols
        if rows:
            schema["maxItems"] = rows
    elif param.type is ParamType.WORD:
        schema = {"type": "string", "enum": list(param.choices)} if param.choices else {"type": "string"}
    elif param.type is ParamType.WORDS:
        item = {"type": "string", "enum": list(param.choices)} if param.choices else {"type": "string"}
        schema = {"type": "array", "items": item, "minItems": 1}
    else:  # a product of transforms, written as text
        schema = {"type": "string", "description": "a product of transforms such as \"R(45) T(1, 2)\""}
    schema["description"] = param.doc
    return schema


def _formula_rule() -> dict[str, Any]:
    # A formula spec declares its own parameters; the builder checks each against its declaration.
    value = {"type": ["number", "string", "array"], "description": "the printed value of a declared parameter"}
    params = {"type": "object", "additionalProperties": value, "propertyNames": _IDENTIFIER}
    return {
        "if": {"properties": {"kind": {"const": FORMULA}}, "required": ["kind"]},
        "then": {"properties": {"params": params}, "required": ["declare", "params"]},
    }


def _kind_rule(kind: Kind) -> dict[str, Any]:
    if kind.name == FORMULA:
        return _formula_rule()
    params = {
        "type": "object",
        "properties": {param.name: _param_schema(param) for param in kind.params},
        "additionalProperties": False,
        "required": [param.name for param in kind.params if param.required],
    }
    return {
        "if": {"properties": {"kind": {"const": kind.name}}, "required": ["kind"]},
        "then": {"properties": {"params": params}, **({"required": ["params"]} if params["required"] else {})},
    }


def _tolerance_schema() -> dict[str, Any]:
    modes = {mode.value: {"type": "number", "exclusiveMinimum": 0} for mode in ToleranceMode}
    modes["sigfigs"] = {"type": "integer", "minimum": 1, "maximum": 15}
    modes["decimals"] = {"type": "integer", "minimum": 0, "maximum": 15}
    return {
        "type": "object",
        "description": "one of relative, sigfigs or decimals, and optionally an absolute floor",
        "properties": modes,
        "additionalProperties": False,
        "minProperties": 1,
    }


def _distribution_schema() -> dict[str, Any]:
    entry = {"anyOf": [{"type": ["number", "string"]}, {"$ref": "#/$defs/distribution"}]}
    return {
        "type": "object",
        "description": "choices, a (stepped) range, the readable angle family, or a vector, matrix or "
                       "formatted text built from other distributions",
        "properties": {
            "choices": {"type": "array", "minItems": 1},
            "family": {"enum": ["readable_angles"]},
            "range": {"type": "array", "items": {"type": ["number", "string"]}, "minItems": 2, "maxItems": 2},
            "step": {"type": ["number", "string"]},
            "exclude": {"type": "array"},
            "entries": {"type": "array", "items": entry, "minItems": 1},
            "each": entry,
            "length": {"type": "integer", "minimum": 1, "maximum": 64},
            "rows": {"type": "array", "minItems": 1,
                     "items": {"anyOf": [{"type": "array", "items": entry, "minItems": 1}, entry]}},
            "format": {"type": "string"},
            "with": {"type": "object", "additionalProperties": entry},
        },
        "additionalProperties": False,
        "minProperties": 1,
    }


def _answer_schema(answer_types: Registry[AnswerType], with_parts: bool) -> dict[str, Any]:
    """An answer (or part): the common keys, and each registered answer type's own settings."""
    properties: dict[str, Any] = {
        "type": {"enum": list(answer_types), "description": "the answer type: how answers are read and compared"},
        "label": {"type": "string", "description": "what this part asks for, shown beside it"},
        "tolerance": {"$ref": "#/$defs/tolerance"},
        "formula": {"type": ["string", "number", "array"],
                    "description": "kind formula: what computes this answer, over the declared parameters and steps"},
        "form": {"type": "array", "items": {"enum": list(FORMS)}, "uniqueItems": True,
                 "description": "forms a right answer must be written in, checked on what the student wrote"},
        "uses": {"type": "array", "items": {"type": "string"}, "uniqueItems": True,
                 "description": "the earlier parts this part is computed from, for follow-through credit"},
        "form_credit": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.5,
                        "description": "what a right value in another form than `form` asks earns (a fraction of "
                                       "the part's points)"},
    }
    for _, answer_type in answer_types.items():
        for key, fragment in answer_type.settings_schema.items():
            properties.setdefault(key, fragment)
    schema: dict[str, Any] = {"type": "object", "properties": properties, "additionalProperties": False}
    if with_parts:
        properties["parts"] = {
            "type": "object",
            "additionalProperties": {"$ref": "#/$defs/part"},
            "minProperties": 1,
            "propertyNames": {"pattern": r"^[A-Za-z0-9_]+$"},
        }
    else:
        schema["required"] = ["type"]
    return schema


def exercise_schema(kinds: Registry[Kind] = KINDS, answer_types: Registry[AnswerType] = ANSWER_TYPES, *,
                    only_kind: str | None = None) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) that every file in exercises/ must satisfy.

    With `only_kind`, the per-kind parameter rules are cut to that kind's: the same verdicts for a
    file of that kind, at a fraction of the cost of trying every kind's rule.
    """
    rules = [_kind_rule(kind) for name, kind in kinds.items() if only_kind is None or name == only_kind]
    mistake = {
        "type": "object",
        "properties": {
            "name": _IDENTIFIER,
            "feedback": {"type": "string", "minLength": 1},
            "credit": {"type": "number", "minimum": 0, "maximum": 1},
            "part": {"type": "string"},
            "params": {"type": "object", "minProperties": 1},
            "formula": {"description": "an answer-shaped value of expressions over the kind's parameters"},
            "answer": {"description": "a literal wrong answer, written as a student would"},
            "printed_only": {"type": "boolean",
                             "description": "a literal answer meant for the printed numbers only (variants differ)"},
            "reveals_key": {"type": "boolean",
                            "description": "the feedback spells out the answer: hidden while the course hides the key"},
        },
        "required": ["name", "feedback"],
        "additionalProperties": False,
        "oneOf": [{"required": [key]} for key in ("params", "formula", "answer")],
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "cvgrader exercise",
        "type": "object",
        "properties": {
            "id": {"type": "string", "pattern": r"^[0-9]+[a-z]+$|^[A-Za-z0-9_-]+$"},
            "title": {"type": "string", "minLength": 1},
            "prompt": {"type": "string", "minLength": 1, "description": "Markdown with $LaTeX$"},
            "topic": {"type": "string", "minLength": 1},
            "points": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000},
            "kind": {"enum": list(kinds), "description": "which solver computes the answer"},
            "params": {"type": "object"},
            "declare": {
                "type": "object",
                "description": "kind formula: each parameter's type: number, angle (degrees), vector N or matrix MxN, "
                               "or {type: ..., doc: ...}",
                "additionalProperties": {"type": ["string", "object"]},
                "propertyNames": _IDENTIFIER,
                "minProperties": 1,
            },
            "where": {
                "type": "object",
                "description": "kind formula: named intermediate results, each a formula over the parameters and "
                               "the steps before it",
                "additionalProperties": {"type": "string", "minLength": 1},
                "propertyNames": _IDENTIFIER,
            },
            "symbols": {
                "description": "free symbols, each with the other spellings a student may use",
                "type": "object",
                "additionalProperties": {"type": "array", "items": {"type": "string"}},
                "propertyNames": {"pattern": r"^[A-Za-z][A-Za-z0-9_]*$"},
            },
            "answer": {"$ref": "#/$defs/answer"},
            "tolerance": {"$ref": "#/$defs/tolerance"},
            "reveal": {"enum": [reveal.value for reveal in Reveal]},
            "follow_through": {"type": "number", "minimum": 0, "maximum": 1,
                               "description": "what a part earns that is wrong but right for the student's own "
                                              "values of the earlier parts it uses (default 0.75)"},
            "angles": {"enum": [unit.value for unit in AngleUnit],
                       "description": "the unit of a bare number under sin, cos and tan in this exercise's answers "
                                      "(default: degrees where its kind's angles are in degrees, else radians)"},
            "mistakes": {"type": "array", "items": mistake},
            "detectors": {
                "type": "object",
                "description": "this exercise's own feedback and partial credit for generic mistake detectors, or off",
                "propertyNames": {"enum": list(GENERIC)},
                "additionalProperties": {"anyOf": [
                    {
                        "type": "object",
                        "properties": {"credit": {"type": "number", "minimum": 0, "maximum": 1},
                                       "feedback": {"type": "string", "minLength": 1},
                                       "reveals_key": {"type": "boolean",
                                                       "description": "the feedback spells out the answer: hidden "
                                                                      "while the course hides the key"}},
                        "additionalProperties": False,
                        "minProperties": 1,
                    },
                    # `off` unquoted is YAML's false: both switch the detector off for this exercise.
                    {"enum": ["off", False], "description": "never apply this detector here"},
                ]},
            },
            "variants": {
                "type": "object",
                "description": "how a student's own numbers are drawn when the course turns variants on",
                "properties": {
                    "fixed": {"type": "boolean", "description": "the printed numbers are the question's point"},
                    "draw": {"type": "object", "additionalProperties": {"$ref": "#/$defs/distribution"},
                             "minProperties": 1},
                    "constraints": {"type": "array", "items": {"$ref": "#/$defs/constraint"}},
                },
                "additionalProperties": False,
            },
        },
        "required": ["id", "title", "prompt", "topic", "points", "kind", "answer"],
        "additionalProperties": False,
        "allOf": rules,
        "$defs": {
            "answer": _answer_schema(answer_types, with_parts=True),
            "part": _answer_schema(answer_types, with_parts=False),
            "tolerance": _tolerance_schema(),
            "distribution": _distribution_schema(),
            "constraint": {
                "type": "object",
                "description": "one condition a drawn set of parameters must meet",
                "properties": {
                    "nonzero": {"type": ["string", "number"]},
                    "positive": {"type": ["string", "number"]},
                    "distinct": {"type": "array", "items": {"type": ["string", "number"]}, "minItems": 2},
                    "not_collinear": {"type": "array", "items": {"type": "string"}, "minItems": 3, "maxItems": 3},
                },
                "additionalProperties": False,
                "minProperties": 1,
                "maxProperties": 1,
            },
        },
    }


def schema_json(kinds: Registry[Kind] = KINDS, answer_types: Registry[AnswerType] = ANSWER_TYPES) -> str:
    """The spec schema as the JSON text published in schema/exercise.schema.json."""
    return json.dumps(exercise_schema(kinds, answer_types), indent=2, ensure_ascii=False, allow_nan=False) + "\n"
