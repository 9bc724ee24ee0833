"""The JSON Schema of one assignment's answers file: its ids, part names and value shapes, for students' editors."""

from __future__ import annotations

import copy
from collections.abc import Sequence
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.core.registry import Registry

DRAFT = "https://json-schema.org/draft/2020-12/schema"


def answers_schema(exercises: Sequence[Exercise], *, assignment: str,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES) -> dict[str, Any]:
    """A JSON Schema (draft 2020-12) that an answers.yaml for these exercises meets; every answer may be
    left empty, and an id or part name the assignment lacks is refused (cvgrader would ignore it)."""
    answers = {exercise.id: _exercise_schema(exercise, answer_types) for exercise in exercises}
    return {
        "$schema": DRAFT,
        "title": f"Answers to {assignment}",
        "description": "The answers file cvgrade submit grades (write one with cvgrade sheet).",
        "type": "object",
        "properties": {
            "student": {"type": ["string", "integer"], "description": "your student id"},
            "assignment": {"type": "string"},
            "answers": {"type": "object", "properties": answers, "additionalProperties": False},
            "explanations": {"type": "object", "additionalProperties": {"type": "string"}},
        },
        "required": ["answers"],
        "additionalProperties": False,
    }


def _exercise_schema(exercise: Exercise, answer_types: Registry[AnswerType]) -> dict[str, Any]:
    settings = exercise.answer_settings()
    if None in settings:
        return {"description": f"{exercise.id}. {exercise.title}: {_hint(settings[None], answer_types)}",
                **_value(settings[None], answer_types)}
    parts = {name: {"description": f"{settings_of.label or name}: {_hint(settings_of, answer_types)}",
                    **_value(settings_of, answer_types)}
             for name, settings_of in settings.items() if name is not None}
    # Not anyOf: an editor then points at the part that is wrong, not at the whole answer.
    return {"description": f"{exercise.id}. {exercise.title}", "type": ["object", "null"], "properties": parts,
            "additionalProperties": False}


def _value(settings: AnswerSettings, answer_types: Registry[AnswerType]) -> dict[str, Any]:
    fragment = copy.deepcopy(answer_types[settings.type].answer_schema(settings))
    # An empty entry (`1a:` in the template) is an answer not yet given, not a wrong one.
    return {"anyOf": [fragment, {"type": "null"}]} if fragment else {}


def _hint(settings: AnswerSettings, answer_types: Registry[AnswerType]) -> str:
    return answer_types[settings.type].template_hint(settings)
