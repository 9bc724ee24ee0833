"""Multiple choice and select-all: option ids, with the feedback of each option chosen."""

from __future__ import annotations

import re
from typing import Any

from ..parsing import FormatFailure, describe_raw
from ..results import Shown, Status, Verdict
from .base import RIGHT, AnswerType, Context, Match, answer_type

MAX_CHOICES = 32


@answer_type
class ChoiceAnswer(AnswerType):
    name = "choice"
    example = "Write the id of an option, e.g. bigger; for select-all, a list such as [a, b]."

    def read(self, raw: Any, context: Context) -> Any:
        spec = context.spec
        ids = {option.id.lower(): option.id for option in spec.options}
        if isinstance(raw, str):
            picked = [piece for piece in re.split(r"[\s,;]+", raw.strip()) if piece]
        elif isinstance(raw, list) and all(isinstance(item, (str, int)) and not isinstance(item, bool) for item in raw):
            picked = [item if isinstance(item, str) else describe_raw(item) for item in raw]
        else:
            return FormatFailure("Write the id of an option as text.", describe_raw(raw), None, self._example(context))
        if not picked:
            return FormatFailure("You chose no option.", describe_raw(raw), None, self._example(context))
        if len(picked) > MAX_CHOICES:
            return FormatFailure(f"You listed {len(picked)} options; there are only {len(spec.options)}.", describe_raw(raw), None)
        chosen = set()
        text = raw if isinstance(raw, str) else ", ".join(picked)
        for piece in picked:
            option_id = ids.get(piece.lower().strip("[]()'\""))
            if option_id is None:
                offset = text.find(piece) if isinstance(raw, str) else None
                return FormatFailure(f"You wrote '{piece[:40]}', which is not one of the options: "
                                     f"{', '.join(option.id for option in spec.options)}.", text, offset,
                                     self._example(context))
            chosen.add(option_id)
        if spec.select == "one" and len(chosen) > 1:
            return FormatFailure("You chose several options; this question has one answer.", text, None,
                                 self._example(context))
        return frozenset(chosen)

    def _example(self, context: Context) -> str:
        first = context.spec.options[0].id
        return f"Write one option id, e.g. {first}." if context.spec.select == "one" else \
            f"Write a list of option ids, e.g. [{first}, {context.spec.options[1].id}]."

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        return Match(answer == target)

    def grade(self, answer: Any, context: Context) -> Verdict:
        spec, expected = context.spec, context.expected
        chosen_feedback = [spec.option(option_id).feedback for option_id in sorted(answer)
                           if spec.option(option_id) and spec.option(option_id).feedback]
        if answer == expected:
            return Verdict(Status.CORRECT, 1.0, " ".join(chosen_feedback) or RIGHT)
        wrong = sorted(answer - expected)
        missed = sorted(expected - answer)
        feedback = [spec.option(option_id).feedback or f"'{option_id}' is not right." for option_id in wrong]
        if spec.select == "all":
            credit = max(0.0, (len(answer & expected) - len(wrong)) / len(expected))
            if missed:
                feedback.append("You left out: " + "; ".join(spec.option(option_id).text for option_id in missed))
            status = Status.PARTIAL if credit > 0 else Status.INCORRECT
            return Verdict(status, credit, " ".join(feedback), f"chose_{'_'.join(wrong)}" if wrong else "incomplete")
        return Verdict(Status.INCORRECT, 0.0, " ".join(feedback), f"chose_{wrong[0]}" if wrong else None)

    def show(self, value: Any, context: Context) -> Shown:
        return Shown(value, _choice_forms, choices=tuple(sorted(value)))


def _choice_forms(value: frozenset[str]) -> tuple[str, str]:
    from ..formatting import latex

    return ", ".join(sorted(value)), latex(value)
