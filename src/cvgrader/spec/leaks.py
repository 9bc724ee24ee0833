"""Feedback that gives the key away: what `validate` flags where the key is hidden and the spec does not say so (reveals_key)."""

from __future__ import annotations

import re
import unicodedata
from typing import Any

from cvgrader.engine.solve import solve
from cvgrader.core.formatting import plain
from cvgrader.core.model import Exercise, Reveal
from cvgrader.io.paths import display_path
from cvgrader.spec.problems import Problem
from cvgrader.io.yamlio import load_file

MIN_KEY_CHARACTERS = 3  # a shorter key ("1", "0.5") turns up in any sentence and says nothing there
_DROPPED = re.compile(r"[\s*^\[\](){}]")  # spacing, brackets and operators people write either way


def normalised(text: str) -> str:
    """Text as compared: Unicode compatibility forms (Rᵀ is RT, ⁻¹ is -1), the minus sign as -,
    primes as ', and no spaces, brackets, `*` or `^`."""
    text = unicodedata.normalize("NFKC", text).replace("\u2212", "-").replace("\u2032", "'")
    return _DROPPED.sub("", text)


def contains_key(feedback: str, key: str) -> bool:
    """Whether `feedback` writes out `key` (compared normalised, as a whole: `30,20` is not in `130,205`)."""
    needle, haystack = normalised(key), normalised(feedback)
    if len(needle) < MIN_KEY_CHARACTERS:
        return False
    for found in re.finditer(re.escape(needle), haystack):
        before = haystack[found.start() - 1] if found.start() else ""
        after = haystack[found.end()] if found.end() < len(haystack) else ""
        if not (before.isalnum() or after.isalnum()):
            return True
    return False


def key_texts(exercise: Exercise, expected: Any) -> dict[str | None, str]:
    """Each part's key as plain text (choices left out: an option's id or text is what feedback names)."""
    found = {}
    for name, settings in exercise.answer_settings().items():
        value = expected if name is None else expected[name]
        if settings.options or isinstance(value, frozenset):
            continue
        found[name] = plain(value)
    return found


def key_leaks(exercise: Exercise, *, course_hides_key: bool) -> list[Problem]:
    """The feedback of `exercise`'s mistakes and detectors that writes out its key while the key is
    hidden (by the course's reveal policy, or by the spec's own `reveal: feedback`) and is not marked
    `reveals_key: true`. Each is a Problem at the feedback's line."""
    if exercise.reveal is Reveal.VERDICT or not (course_hides_key or exercise.reveal is Reveal.FEEDBACK):
        return []
    keys = key_texts(exercise, solve(exercise).expected)
    if not keys:
        return []
    suspects: list[tuple[tuple[str | int, ...], str, str | None]] = []
    for index, mistake in enumerate(exercise.mistakes):
        if not mistake.reveals_key:
            suspects.append((("mistakes", index, "feedback"), mistake.feedback, mistake.part))
    for name, (_, feedback) in exercise.detectors.items():
        if feedback and name not in exercise.detectors_revealing:
            suspects.append((("detectors", name, "feedback"), feedback, None))
    problems = []
    located = None
    for path, feedback, part in suspects:
        for key_part, key in keys.items():
            if part is not None and key_part != part:
                continue
            if contains_key(feedback, key):
                if located is None and exercise.source is not None:
                    located = load_file(exercise.source)
                line = located.line_of(path) if located is not None else None
                where = f" (part {key_part})" if key_part is not None else ""
                problems.append(Problem(display_path(exercise.source) if exercise.source else exercise.id, line, ".".join(map(str, path)),
                                        f"this feedback writes out the answer{where}, {key}, which this course "
                                        "hides until it shows the key; mark it reveals_key: true so students see "
                                        "it only then, or reword it"))
                break
    return problems


__all__ = ["contains_key", "key_leaks", "key_texts", "normalised"]
