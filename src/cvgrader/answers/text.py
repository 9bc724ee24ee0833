"""Free text: recorded, shown beside the model answer, and left for a person to grade."""

from __future__ import annotations

from collections.abc import Collection
from typing import Any

from cvgrader.parsing import FormatFailure, describe_raw
from cvgrader.core.results import Shown, Status, Verdict
from cvgrader.core.model import AnswerSettings
from cvgrader.answers.base import AnswerType, Context, Match, ShapeError, answer_type

MAX_TEXT = 5000


@answer_type
class TextAnswer(AnswerType):
    name = "text"
    example = "Write your explanation as text."
    hint = "your explanation"
    keyed_in_spec = True
    graded_by_person = True
    display = "text"
    settings_schema = {"model": {"type": "string", "description": "the model answer of a free-text question"}}

    def check_settings(self, settings: AnswerSettings, *, computed: bool, parts: Collection[str] = ()):
        if not settings.model:
            yield ("model",), "missing; a free-text answer needs a model answer to show beside it"

    def spec_key(self, settings: AnswerSettings) -> Any:
        return settings.model

    def conform(self, value: Any, context: Context) -> Any:
        if not isinstance(value, str):
            raise ShapeError(f"expected text, got {type(value).__name__}")
        return value

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        return {"type": ["string", "number"], "maxLength": MAX_TEXT}

    def read(self, raw: Any, context: Context) -> Any:
        if not isinstance(raw, (str, int, float)) or isinstance(raw, bool):
            return FormatFailure("Write your explanation as text.", describe_raw(raw), None, self.example)
        text = (raw if isinstance(raw, str) else describe_raw(raw)).strip()
        if len(text) > MAX_TEXT:
            return FormatFailure(f"Your explanation has {len(text):,} characters; at most {MAX_TEXT:,} are read.",
                                 text[:200], None)
        return text

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(False)

    def grade(self, answer: Any, context: Context, match: Match | None = None) -> Verdict:
        return Verdict(Status.MANUAL, 0.0, "Recorded for your teacher to grade; compare it with the model answer.")

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, lambda text: (text, ""))
