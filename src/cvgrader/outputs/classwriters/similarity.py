"""How alike two students' answers are: over all their answers, each answer written alike weighed by how rare it is in the class."""

from __future__ import annotations

import heapq
import math
from collections import defaultdict
from collections.abc import Hashable, Mapping, Sequence
from dataclasses import dataclass

# Pair updates at most: an answer a whole class shares makes a pair of every two students. Groups are
# weighed from the rarest up; the commonest, which weigh least, are left out past this many.
MAX_PAIR_UPDATES = 2_000_000
MIN_ANSWERED = 3  # a part fewer students answered says nothing of rarity


@dataclass(frozen=True, slots=True)
class Similarity:
    """Two students' answers compared."""

    students: tuple[str, str]
    similarity: float  # 0..1: the rarity-weighted share of their answers written alike
    shared: int  # answers written alike
    answered: int  # answers the one who answered more gave (on parts enough of the class answered)
    rarest: tuple[Hashable, ...]  # the parts of their shared answers, rarest first


@dataclass(frozen=True, slots=True)
class ClassSimilarity:
    pairs: tuple[Similarity, ...]  # the most similar pairs (at most `shown`), most similar first
    pair_count: int  # pairs in the class, those sharing nothing too
    typical: float  # the median similarity over every pair of the class
    left_out: int  # groups of a common answer not weighed (over MAX_PAIR_UPDATES); they would weigh least
    alike: int = 0  # pairs with any answer written alike


def weight(given_by: int, answered: int) -> float:
    """What one answer written alike by two students weighs, when `given_by` of the `answered` students wrote it:
    how surprising it is that a classmate wrote it too, log((answered − 1) / (given_by − 1)), over the most it
    can be (only these two wrote it): 1 for an answer nobody else gave, 0 for one everybody gave."""
    if answered < MIN_ANSWERED or given_by < 2:
        return 0.0
    return math.log((answered - 1) / (given_by - 1)) / math.log(answered - 1)


def similarities(answers: Mapping[str, Mapping[Hashable, str]], *, shown: int = 20,
                 max_updates: int = MAX_PAIR_UPDATES) -> ClassSimilarity:
    """The class's most similar pairs (`shown` of them) and its typical pair, from each student's answers (part ->
    the answer as written; an unanswered part left out). A pair's similarity is the sum of the weights of the
    answers they wrote alike over the number of parts the one who answered more answered: a whole-file copy
    of unusual answers is near 1, and two students who share common answers, or a slip several students
    made, stay near 0."""
    students = sorted(answers)
    index = {student: number for number, student in enumerate(students)}
    size = len(students)
    answered: dict[Hashable, int] = defaultdict(int)
    groups: dict[tuple[Hashable, str], list[int]] = defaultdict(list)
    for student in students:
        for part, text in answers[student].items():
            answered[part] += 1
            groups[(part, text)].append(index[student])
    counts = [sum(answered[part] >= MIN_ANSWERED for part in answers[student]) for student in students]
    # Pairs keyed by one number (first * size + second, first < second): a class makes many of them.
    score: dict[int, float] = defaultdict(float)
    updates, left_out = 0, 0
    for (part, _), members in sorted(groups.items(), key=lambda entry: len(entry[1])):
        many = len(members)
        if many < 2 or answered[part] < MIN_ANSWERED:
            continue
        if updates + many * (many - 1) // 2 > max_updates:
            left_out += 1
            continue
        updates += many * (many - 1) // 2
        weighed = weight(many, answered[part])
        if not weighed:
            continue
        for position, first in enumerate(members):  # members are in index order: first < second
            row = first * size
            for second in members[position + 1:]:
                score[row + second] += weighed
    ranked = [(total / max(counts[key // size], counts[key % size], 1), key) for key, total in score.items()]
    top = heapq.nlargest(shown, ranked, key=lambda entry: (entry[0], -entry[1]))
    pairs = tuple(_described(students[key // size], students[key % size], similarity, answers, answered,
                             max(counts[key // size], counts[key % size]))
                  for similarity, key in top)
    pair_count = size * (size - 1) // 2
    return ClassSimilarity(pairs, pair_count, _median_with_zeros([value for value, _ in ranked], pair_count),
                           left_out, len(ranked))


def _described(first: str, second: str, similarity: float, answers: Mapping[str, Mapping[Hashable, str]],
               answered: Mapping[Hashable, int], most: int) -> Similarity:
    """One of the most similar pairs, with the parts where they wrote alike, rarest first."""
    mine, theirs = answers[first], answers[second]
    alike = [part for part, text in mine.items() if theirs.get(part) == text and answered[part] >= MIN_ANSWERED]
    given_by = {part: sum(1 for other in answers.values() if other.get(part) == mine[part]) for part in alike}
    alike.sort(key=lambda part: (-weight(given_by[part], answered[part]), str(part)))
    return Similarity((first, second), similarity, len(alike), most, tuple(alike))


def _median_with_zeros(values: Sequence[float], count: int) -> float:
    """The median of `values` padded with zeros to `count` (the pairs that share nothing), without making them."""
    if count == 0:
        return 0.0
    ordered = sorted(values)
    zeros = count - len(ordered)

    def at(index: int) -> float:
        return 0.0 if index < zeros else ordered[index - zeros]

    middle = count // 2
    return at(middle) if count % 2 else (at(middle - 1) + at(middle)) / 2
