"""Multiple choice and select-all: option ids, with the feedback of each option chosen."""

from __future__ import annotations

import re
from collections.abc import Collection
from typing import Any

from cvgrader.parsing import FormatFailure, describe_raw
from cvgrader.core.results import Shown, Status, Verdict
from cvgrader.core.formatting import latex
from cvgrader.core.model import AnswerSettings
from cvgrader.answers.base import RIGHT, AnswerType, Context, Match, ShapeError, answer_type

MAX_CHOICES = 32
LEFT_OUT_ONE = "You left out an option that applies: read each one again."
LEFT_OUT_SOME = "You left out some options that apply: read each one again."


@answer_type
class ChoiceAnswer(AnswerType):
    name = "choice"
    memoisable = True
    example = "Write the id of an option, e.g. bigger; for select-all, a list such as [a, b]."
    hint = "an option id"
    keyed_in_spec = True
    display = "choices"
    settings_schema = {
        "options": {"type": "array", "minItems": 2, "items": {
            "type": "object",
            "properties": {"id": {"type": "string", "pattern": r"^[A-Za-z_][A-Za-z0-9_]*$"}, "text": {"type": "string"},
                           "correct": {"type": "boolean"}, "feedback": {"type": "string"}},
            "required": ["id", "text"],
            "additionalProperties": False,
        }},
        "select": {"enum": ["one", "all"]},
    }

    def check_settings(self, settings: AnswerSettings, *, computed: bool, parts: Collection[str] = ()):
        options = settings.options
        if not options:
            yield ("options",), "missing; a choice answer needs at least two options"
            return
        seen: set[str] = set()
        for index, option in enumerate(options):
            if option.id in seen:
                yield ("options", index, "id"), f"option id {option.id!r} is used twice"
            seen.add(option.id)
            if computed and option.correct is not None:
                yield ("options", index, "correct"), "the kind computes the right option here; remove 'correct'"
        if not computed:
            right = [option for option in options if option.correct]
            if not right:
                yield ("options",), "no option is marked correct: true"
            elif settings.select == "one" and len(right) > 1:
                yield ("options",), f"{len(right)} options are correct but select is 'one'; use select: all"

    def spec_key(self, settings: AnswerSettings) -> Any:
        return frozenset(option.id for option in settings.options if option.correct)

    def template_hint(self, settings: AnswerSettings) -> str:
        ids = ", ".join(option.id for option in settings.options)
        return ("a list of the option ids that apply: " if settings.select == "all" else "one of: ") + ids

    def conform(self, value: Any, context: Context) -> Any:
        if isinstance(value, str):
            value = frozenset({value})
        if not isinstance(value, (frozenset, set, tuple, list)) or not all(isinstance(v, str) for v in value):
            raise ShapeError(f"expected option ids, got {type(value).__name__}")
        unknown = sorted(set(value) - {option.id for option in context.settings.options})
        if unknown:
            raise ShapeError(f"{', '.join(unknown)} is not among the options")
        return frozenset(value)

    def answer_schema(self, settings: AnswerSettings) -> dict[str, Any]:
        ids = [option.id for option in settings.options]
        if settings.select == "all":
            return {"anyOf": [{"type": "array", "items": {"enum": ids}, "minItems": 1, "uniqueItems": True},
                              {"type": "string", "maxLength": 1000}]}
        return {"enum": ids}

    def read(self, raw: Any, context: Context) -> Any:
        settings = context.settings
        ids = {option.id.lower(): option.id for option in settings.options}
        raw = _as_written(raw, ids)
        if isinstance(raw, str):
            picked = [piece for piece in re.split(r"[\s,;]+", raw.strip()) if piece]
        elif isinstance(raw, list) and all(isinstance(item, (str, int)) and not isinstance(item, bool) for item in raw):
            picked = [item if isinstance(item, str) else describe_raw(item) for item in raw]
        else:
            return FormatFailure("Write the id of an option as text.", describe_raw(raw), None, self._example(context))
        if not picked:
            return FormatFailure("You chose no option.", describe_raw(raw), None, self._example(context))
        if len(picked) > MAX_CHOICES:
            return FormatFailure(f"You listed {len(picked)} options; there are only {len(settings.options)}.",
                                 describe_raw(raw), None)
        chosen = set()
        text = raw if isinstance(raw, str) else ", ".join(picked)
        for piece in picked:
            option_id = ids.get(piece.lower().strip("[]()'\""))
            if option_id is None:
                offset = text.find(piece) if isinstance(raw, str) else None
                return FormatFailure(f"You wrote '{piece[:40]}', which is not one of the options: "
                                     f"{', '.join(sorted(option.id for option in settings.options))}.", text, offset,
                                     self._example(context))
            chosen.add(option_id)
        if settings.select == "one" and len(chosen) > 1:
            return FormatFailure("You chose several options; this question has one answer.", text, None,
                                 self._example(context))
        return frozenset(chosen)

    def _example(self, context: Context) -> str:
        # In id order, not the order shown: a student's order is drawn for them, the feedback is the same for all.
        first, second = sorted(option.id for option in context.settings.options)[:2]
        return f"Write one option id, e.g. {first}." if context.settings.select == "one" else \
            f"Write a list of option ids, e.g. [{first}, {second}]."

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(answer == target)

    def grade(self, answer: Any, context: Context, match: Match | None = None) -> Verdict:
        settings, expected = context.settings, context.expected
        chosen_feedback = [settings.option(option_id).feedback for option_id in sorted(answer)
                           if settings.option(option_id) and settings.option(option_id).feedback]
        if answer == expected:
            return Verdict(Status.CORRECT, 1.0, " ".join(chosen_feedback) or RIGHT)
        wrong = sorted(answer - expected)
        missed = sorted(expected - answer)
        feedback = [settings.option(option_id).feedback or f"'{option_id}' is not right." for option_id in wrong]
        if settings.select == "all":
            credit = max(0.0, (len(answer & expected) - len(wrong)) / len(expected))
            concealed = None
            if missed:
                # Naming the options left out names the key: while it is hidden, only that some are.
                concealed = " ".join([*feedback, LEFT_OUT_SOME if len(missed) > 1 else LEFT_OUT_ONE])
                feedback.append("You left out: " + "; ".join(settings.option(option_id).text for option_id in missed))
            status = Status.PARTIAL if credit > 0 else Status.INCORRECT
            return Verdict(status, credit, " ".join(feedback), f"chose_{'_'.join(wrong)}" if wrong else "incomplete",
                           concealed=concealed)
        return Verdict(Status.INCORRECT, 0.0, " ".join(feedback), f"chose_{wrong[0]}" if wrong else None)

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, _choice_forms, choices=tuple(sorted(value)))


# YAML reads unquoted yes/no/on/off/true/false as booleans; as a choice, they are the words written.
_BOOLEAN_WORDS = {True: ("yes", "on", "true"), False: ("no", "off", "false")}


def _as_written(raw: Any, ids: dict[str, str]) -> Any:
    """A YAML boolean back as the option id the student typed, where the options have such an id."""
    if isinstance(raw, bool):
        return next((ids[word] for word in _BOOLEAN_WORDS[raw] if word in ids), raw)
    if isinstance(raw, list):
        return [_as_written(item, ids) if isinstance(item, bool) else item for item in raw]
    return raw


def _choice_forms(value: frozenset[str]) -> tuple[str, str]:
    return ", ".join(sorted(value)), latex(value)
