"""The order a student sees a choice question's options in: drawn per student, so no position gives the answer away.

Answers are graded by option id, so the order changes nothing but what "the first option" is.
The order is a pure function of (course secret, student, exercise, part): reproducible, and
without a secret still different for every student and away from the order the spec lists.
"""

from __future__ import annotations

import dataclasses

from cvgrader.core.model import AnswerSettings, Exercise
from cvgrader.engine.variants.stream import Stream

PUBLIC_ORDER_KEY = "cvgrader option order"  # without a course secret: the order is not secret, only unbiased


def shuffle_options(exercise: Exercise, student: str | None, secret: str | None) -> Exercise:
    """The exercise with each choice part's options in the order `student` sees them (no student: the
    printed sheet's order, which is drawn too, never the spec's own)."""
    settings = exercise.answer_settings()
    if not any(len(part.options) > 1 for part in settings.values()):
        return exercise
    key = secret or PUBLIC_ORDER_KEY
    who = student or ""

    def shuffled(name: str | None, part: AnswerSettings) -> AnswerSettings:
        if len(part.options) < 2:
            return part
        stream = Stream(key, who, f"{exercise.id}/{name or ''}/options")
        options = list(part.options)
        for i in range(len(options) - 1, 0, -1):  # Fisher-Yates on the unbiased stream
            j = stream.below(i + 1)
            options[i], options[j] = options[j], options[i]
        return dataclasses.replace(part, options=tuple(options))

    if not exercise.has_parts:
        assert exercise.answer is not None
        return dataclasses.replace(exercise, answer=shuffled(None, exercise.answer))
    return dataclasses.replace(exercise, parts={name: shuffled(name, part) for name, part in exercise.parts.items()})
