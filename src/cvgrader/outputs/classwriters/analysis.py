"""What the class report says about a class: each exercise's statistics and common wrong answers, the test's
reliability, what waits for a person, and signs of copying."""

from __future__ import annotations

import json
import math
from collections import Counter, defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord
from cvgrader.grading.copies import explained
from cvgrader.core.model import Exercise
from cvgrader.core.registry import Registry
from cvgrader.core.results import ItemResult, PartResult, Status
from cvgrader.outputs.classwriters import statistics
from cvgrader.outputs.classwriters.similarity import similarities
from cvgrader.outputs.classwriters.statistics import Bin

MAX_WRONG_ANSWERS = 5  # per exercise, the most common first
MAX_SHOWN = 120  # characters of an answer shown
RARE_SHARE = 0.1  # a wrong answer is rare when at most this share of the class gives it (and at least 2 do)
MIN_SHARED_LENGTH = 3  # characters: "0" shared by two students says nothing
MAX_PAIRS = 20
MAX_PLACES = 6  # shared answers named per pair, the rarest
# Answer types, besides choices and free text, whose answers coincide by design: a shape such as 3x4.
FEW_ANSWERS = frozenset({"dimensions"})


@dataclass(frozen=True, slots=True)
class WrongAnswer:
    """One wrong answer to an exercise (or part) and how many students gave it."""

    part: str | None
    answer: str  # as read, so 0.5 and 1/2 count as one; the text written where it could not be read
    written: str  # how one of the students wrote it
    diagnosis: str | None  # the mistake recognised, if any
    status: Status
    count: int


@dataclass(frozen=True, slots=True)
class Pending:
    """An item whose points wait for a person: free text, an answer the checker could not decide, a fault."""

    student: str
    exercise: str
    status: Status
    detail: str | None  # the fault's cause, for the instructor (status error)


@dataclass(frozen=True, slots=True)
class ItemStats:
    exercise: Exercise
    max_score: float
    scored: int  # students whose score on it is final (not waiting for a person)
    mean: float | None
    facility: float | None  # mean ÷ max
    fully_right: float | None  # share of `scored` with every point
    discrimination: float | None  # item–rest correlation over the students in the test statistics
    efficiency: float | None  # Moodle's discriminative efficiency, likewise
    in_test_statistics: bool
    wrong_answers: tuple[WrongAnswer, ...]
    pending: tuple[Pending, ...]

    @property
    def dubious(self) -> bool:
        """Moodle's flag: a discriminative efficiency under 15 %."""
        return self.efficiency is not None and self.efficiency < statistics.DUBIOUS_BELOW


@dataclass(frozen=True, slots=True)
class TestStats:
    graded: int  # graded submissions; every statistic below is over them, before late penalties
    max_score: float
    mean: float | None
    median: float | None
    sd: float | None
    lowest: float | None
    highest: float | None
    alpha: float | None  # Cronbach's α
    sem: float | None  # its standard error of measurement, in points
    alpha_students: int  # students with every counted item scored
    alpha_items: int  # exercises counted: those scored (not waiting for a person) for most of the class
    histogram: tuple[Bin, ...]
    mean_after_penalties: float | None = None  # the mean of what the LMS exports hold: after late penalties


@dataclass(frozen=True, slots=True)
class SharedAnswer:
    """The same unusual wrong answer, written alike by a few students."""

    exercise: str
    part: str | None
    written: str
    students: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class SharedPair:
    """Two students whose answers are alike: their similarity over all answers (similarity.similarities)."""

    students: tuple[str, str]
    exercises: tuple[str, ...]  # where they wrote alike, rarest answer first ("1b difference" for a part)
    similarity: float = 0.0  # 0..1, each answer written alike weighed by how rare it is in the class
    shared: int = 0  # answers written alike
    answered: int = 0  # of this many (the answers of the one who gave more)


@dataclass(frozen=True, slots=True)
class VariantMatch:
    """A wrong answer that is right for other students' numbers."""

    student: str
    exercise: str
    others: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class ClassAnalysis:
    test: TestStats
    items: tuple[ItemStats, ...]
    ungraded: tuple[SubmissionRecord, ...]
    id_warnings: tuple[SubmissionRecord, ...]
    shared_answers: tuple[SharedAnswer, ...]
    shared_pairs: tuple[SharedPair, ...]
    variant_matches: tuple[VariantMatch, ...]
    rare_limit: int  # at most this many students share an answer counted as rare
    typical_similarity: float = 0.0  # the median similarity of the class's pairs
    pair_count: int = 0  # pairs in the class
    off_roster: tuple[SubmissionRecord, ...] = ()  # submissions of ids the roster does not list: in no LMS export
    absent: tuple[str, ...] = ()  # roster students with no submission


def analyse(results: ClassResults, answer_types: Registry[AnswerType] = ANSWER_TYPES) -> ClassAnalysis:
    """The class report's content, computed from the class's results."""
    graded = [record for record in results.records if record.status is GradingStatus.GRADED and record.graded]
    items_of = [{item.exercise.id: item for item in record.graded.items} for record in graded]  # type: ignore[union-attr]
    exercises = list(results.exercises)
    # One column of item results per exercise (None where a submission lacks it), and whether each is
    # final: a class has thousands of them, so each is looked at once.
    columns = {exercise.id: [table.get(exercise.id) for table in items_of] for exercise in exercises}
    finals = {exercise_id: [item is not None and not pending(item.status) for item in column]
              for exercise_id, column in columns.items()}

    # The test statistics need every counted item scored: an exercise waiting for a person for most of
    # the class (free text, say) is left out, then the students still waiting on a counted one.
    counted = [exercise for exercise in exercises if 2 * sum(finals[exercise.id]) > len(items_of)]
    complete = [n for n in range(len(items_of)) if all(finals[exercise.id][n] for exercise in counted)]
    matrix = [[columns[exercise.id][n].score for exercise in counted] for n in complete]  # type: ignore[union-attr]
    totals = [sum(row) for row in matrix]
    alpha = statistics.cronbach_alpha(matrix)
    raw_totals = [record.graded.score for record in graded]  # type: ignore[union-attr]
    test = TestStats(
        graded=len(graded), max_score=results.max_score, mean=statistics.mean(raw_totals),
        median=statistics.median(raw_totals), sd=statistics.standard_deviation(raw_totals),
        lowest=min(raw_totals, default=None), highest=max(raw_totals, default=None), alpha=alpha,
        sem=statistics.standard_error_of_measurement(totals, alpha), alpha_students=len(complete),
        alpha_items=len(counted), histogram=tuple(statistics.histogram(raw_totals, results.max_score)),
        mean_after_penalties=statistics.mean([record.score for record in graded]))

    items = []
    for exercise in exercises:
        column = counted.index(exercise) if exercise in counted else None
        scored = [item for item, done in zip(columns[exercise.id], finals[exercise.id]) if done]
        item_scores = [row[column] for row in matrix] if column is not None else []
        average = statistics.mean([item.score for item in scored])  # type: ignore[union-attr]
        items.append(ItemStats(
            exercise=exercise, max_score=exercise.points, scored=len(scored), mean=average,
            facility=average / exercise.points if average is not None and exercise.points else None,
            fully_right=(sum(item.status is Status.CORRECT for item in scored) / len(scored)  # type: ignore[union-attr]
                         if scored else None),
            discrimination=statistics.discrimination_index(item_scores, totals) if column is not None else None,
            efficiency=statistics.discriminative_efficiency(item_scores, totals) if column is not None else None,
            in_test_statistics=column is not None,
            wrong_answers=_wrong_answers(columns[exercise.id]),
            pending=tuple(Pending(record.student, exercise.id, item.status, item.error)
                          for record, item in zip(graded, columns[exercise.id])
                          if item is not None and pending(item.status))))

    rare_limit = max(2, math.floor(RARE_SHARE * len(graded)))
    handed_in = {record.student for record in results.records}
    shared = _shared_answers(exercises, graded, items_of, rare_limit, answer_types)
    alike = _similar_pairs(graded)
    return ClassAnalysis(
        test=test, items=tuple(items),
        ungraded=tuple(record for record in results.records if record.status is not GradingStatus.GRADED),
        id_warnings=tuple(record for record in results.records if record.id_warning),
        shared_answers=shared, shared_pairs=alike.pairs, rare_limit=rare_limit,
        typical_similarity=alike.typical, pair_count=alike.pair_count,
        variant_matches=tuple(VariantMatch(record.student, item.exercise.id, item.matches_variant_of)
                              for record in graded for item in record.graded.items  # type: ignore[union-attr]
                              if item.matches_variant_of and not explained(item)),
        off_roster=tuple(record for record in results.records
                         if results.roster is not None and results.roster.get(record.student) is None),
        absent=tuple(entry.student for entry in results.roster or () if entry.student not in handed_in))


def written(raw: Any) -> str:
    """An answer as the answers file held it, on one line: text with its spaces collapsed, lists as [a, b]."""
    if isinstance(raw, str):
        return " ".join(raw.split())
    return json.dumps(raw, ensure_ascii=False, sort_keys=True, default=str)


def shorten(text: str, limit: int = MAX_SHOWN) -> str:
    """`text` cut to `limit` characters, an ellipsis marking the cut."""
    return text if len(text) <= limit else text[: limit - 1] + "…"


def pending(status: Status) -> bool:
    """Whether an item's points wait for a person (compared by identity: hashing an Enum is slow)."""
    return status is Status.MANUAL or status is Status.UNDECIDED or status is Status.ERROR


def _wrong(status: Status) -> bool:
    return status is Status.INCORRECT or status is Status.PARTIAL or status is Status.INVALID


def _wrong_parts(item: ItemResult | None) -> Iterable[PartResult]:
    if item is None or pending(item.status):
        return ()
    return (part for part in item.parts if _wrong(part.verdict.status))


def _wrong_answers(column: list[ItemResult | None]) -> tuple[WrongAnswer, ...]:
    # Grouped by what was written first, so an answer is printed (SymPy, slow) once per distinct
    # spelling rather than once per student; then spellings of one value are merged.
    written_alike: dict[tuple[str | None, str], list[PartResult]] = defaultdict(list)
    for item in column:
        for part in _wrong_parts(item):
            written_alike[(part.name, written(part.raw))].append(part)
    groups: dict[tuple[str | None, str], list[PartResult]] = defaultdict(list)
    for (name, text), parts in written_alike.items():
        first = parts[0]
        read = first.answer.text if first.answer is not None and first.verdict.status is not Status.INVALID else text
        groups[(name, read)].extend(parts)
    ranked = sorted(groups.items(), key=lambda entry: (-len(entry[1]), entry[0][0] or "", entry[0][1]))
    found = []
    for (name, read), parts in ranked[:MAX_WRONG_ANSWERS]:
        diagnosis = Counter(part.verdict.diagnosis for part in parts).most_common(1)[0][0]
        status = Counter(part.verdict.status for part in parts).most_common(1)[0][0]
        found.append(WrongAnswer(name, shorten(read), shorten(written(parts[0].raw)), diagnosis, status, len(parts)))
    return tuple(found)


def _shared_answers(exercises: list[Exercise], graded: list[SubmissionRecord], items_of: list[dict[str, ItemResult]],
                    rare_limit: int, answer_types: Registry[AnswerType]) -> tuple[SharedAnswer, ...]:
    """Identical wrong answers that no known mistake explains, given by at least two students and at most
    `rare_limit`: answers that coincide by chance are common or are a known mistake."""
    groups: dict[tuple[str, str | None, str], list[str]] = defaultdict(list)
    diagnosed: set[tuple[str, str | None, str]] = set()
    for record, table in zip(graded, items_of):
        for item in table.values():
            for part in _wrong_parts(item):
                answer_type = answer_types.get(part.settings.type)
                if answer_type is None or answer_type.graded_by_person or answer_type.display in ("choices", "text") \
                        or answer_type.name in FEW_ANSWERS or part.raw is None:
                    continue
                text = written(part.raw)
                if len(text.replace(" ", "")) < MIN_SHARED_LENGTH:
                    continue
                key = (item.exercise.id, part.name, text)
                groups[key].append(record.student)
                if part.verdict.diagnosis is not None:
                    diagnosed.add(key)
    order = {exercise.id: index for index, exercise in enumerate(exercises)}
    keys = sorted(groups, key=lambda key: (order.get(key[0], len(order)), key[1] or "", key[2]))
    return tuple(SharedAnswer(key[0], key[1], shorten(key[2]), tuple(sorted(set(groups[key])))) for key in keys
                 if key not in diagnosed and 2 <= len(set(groups[key])) <= rare_limit)


@dataclass(frozen=True, slots=True)
class _Alike:
    pairs: tuple[SharedPair, ...]
    typical: float
    pair_count: int


def _similar_pairs(graded: list[SubmissionRecord]) -> _Alike:
    """The most similar pairs of the class, over every answer each wrote (as written: the same value in another
    notation is not the same answer), each weighed by its rarity."""
    answers: dict[str, dict[tuple[str, str | None], str]] = {}
    for record in graded:
        assert record.graded is not None
        answers[record.student] = {(item.exercise.id, part.name): written(part.raw) for item in record.graded.items
                                   for part in item.parts if part.raw is not None}
    found = similarities(answers, shown=MAX_PAIRS)
    pairs = tuple(SharedPair(pair.students, tuple(dict.fromkeys(
        f"{exercise} {part}" if part else exercise for exercise, part in pair.rarest[:MAX_PLACES])),
        pair.similarity, pair.shared, pair.answered) for pair in found.pairs[:MAX_PAIRS])
    return _Alike(pairs, found.typical, found.pair_count)
