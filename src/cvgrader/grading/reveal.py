"""The reveal policy applied: one pure step over graded results, taking out what of the key a student may not yet see."""

from __future__ import annotations

import dataclasses
from datetime import datetime

from cvgrader.io.course import RevealPolicy
from cvgrader.grading.submission import item_result
from cvgrader.core.results import GradedSubmission, ItemResult, PartResult


def apply_reveal(submission: GradedSubmission, policy: RevealPolicy, *, now: datetime,
                 attempts_used: int | None = None) -> GradedSubmission:
    """The submission as a student may see it at `now` under the course's `policy`.

    Every output a student reads (report, JSON, JUnit, Classroom, Gradescope, step summary,
    annotations, terminal table, the course server's pages) is made from what this returns. While
    the policy hides the key, each part's expected value is taken out and feedback that spells the
    answer out (Verdict.concealed) is replaced by its concealed form; a note says when the answers
    will be shown. Scores, statuses and diagnoses are never changed: the grade does not depend on
    `now`. `attempts_used` is how many attempts the student has used where someone counts them
    (None elsewhere); the policy's `after_attempts` needs it. A spec's own `reveal` has already
    hidden what it hides when grading: this step only ever hides more.

    `now` must carry its time zone (compare with the deadline's). Pure: nothing is read from a
    clock, a file or a global; `submission` is not changed.
    """
    if now.tzinfo is None:
        raise ValueError("apply_reveal: `now` needs a time zone, e.g. datetime.now(timezone.utc)")
    if policy.shows_key(now=now, attempts_used=attempts_used):
        return submission
    items = tuple(_concealed_item(item) for item in submission.items)
    return dataclasses.replace(submission, items=items, warnings=(*submission.warnings, hidden_note(policy)))


def hidden_note(policy: RevealPolicy) -> str:
    """What a student is told about the answers they are not shown, and when they will be."""
    if policy.expected == "never":
        return "Your course does not show the expected answers; ask your teacher about an answer you cannot find."
    when = []
    if policy.due is not None:
        when.append(f"after the deadline, {policy.due.isoformat(sep=' ', timespec='minutes')}")
    if policy.after_attempts is not None:
        when.append(f"once you have used {policy.after_attempts} attempt{'s' if policy.after_attempts != 1 else ''}")
    if not when:
        return ("The expected answers are hidden until your course sets a deadline; your feedback says what to "
                "look at again.")
    return f"The expected answers are not shown yet: you will see them {' or '.join(when)}."


def conceal_item(item: ItemResult) -> ItemResult:
    """One item with the key taken out, as apply_reveal takes it out of each item it hides."""
    return _concealed_item(item)


def _concealed_item(item: ItemResult) -> ItemResult:
    parts = tuple(_concealed_part(part) for part in item.parts)
    if all(new is old for new, old in zip(parts, item.parts)):
        return item
    # The item's one-line feedback comes from its parts' (grading.item_result): made again from the
    # concealed ones; its score, status and diagnosis stay as graded.
    return dataclasses.replace(item, parts=parts, feedback=item_result(item.exercise, parts).feedback)


def _concealed_part(part: PartResult) -> PartResult:
    verdict = part.verdict
    if part.expected is None and verdict.concealed is None:
        return part
    if verdict.concealed is not None:
        verdict = dataclasses.replace(verdict, feedback=verdict.concealed, concealed=None)
    return dataclasses.replace(part, expected=None, verdict=verdict)


__all__ = ["apply_reveal", "conceal_item", "hidden_note"]
