"""Copy checks a TA can use (issue 18, item 16): a similarity per pair over all answers, each shared answer weighed by
how rare it is, so that a whole-file copy stands out and common answers or a slip several students made do not."""

from __future__ import annotations

import math
import random

import pytest

from cvgrader.outputs.classwriters.similarity import Similarity, similarities, weight

PARTS = 30


def _class(size: int, seed: int = 1) -> dict[str, dict[int, str]]:
    """A class as make_class makes one, per part: most right in one of three notations, some a common mistake,
    a few a wrong number of their own, a few nothing."""
    chance = random.Random(seed)
    students = {}
    for number in range(size):
        answers = {}
        for part in range(PARTS):
            roll = chance.random()
            if roll < 0.62:
                answers[part] = chance.choice(["right", "right-decimal", "right-tuple"])
            elif roll < 0.82:
                answers[part] = chance.choice(["mistake-a", "mistake-b"])
            elif roll < 0.94:
                answers[part] = f"own-{number}-{part}"
        students[f"s{number:02d}"] = answers
    return students


def _pair(found, first: str, second: str):
    """The pair's Similarity, or one of 0 where they share nothing that weighs."""
    wanted = tuple(sorted((first, second)))
    return next((pair for pair in found.pairs if pair.students == wanted), Similarity(wanted, 0.0, 0, 0, ()))


def every(students, **options):
    return similarities(students, shown=10 ** 6, **options)


def test_a_whole_file_copy_stands_out_from_two_students_who_share_two_answers():
    # The case: before, both showed as "2 shared" (the copy's unusual wrong answers were two).
    students = _class(40)
    students["copycat"] = dict(students["s00"])
    found = every(students)
    copy = _pair(found, "s00", "copycat")
    assert found.pairs[0] == copy and copy.similarity > 0.5 and copy.shared == len(students["s00"])
    others = [pair.similarity for pair in found.pairs[1:]]
    assert max(others) < copy.similarity / 2 and found.typical < 0.2
    # Two students who share exactly two answers, both common: near 0.
    two = {"a": {0: "right", 1: "right", 2: "own-a"}, "b": {0: "right", 1: "right", 2: "own-b"}}
    crowd = {f"c{n}": {0: "right", 1: "right", 2: f"own-{n}"} for n in range(20)}
    assert _pair(every({**two, **crowd}), "a", "b").similarity < 0.05


def test_a_slip_three_students_made_does_not_look_like_collusion():
    students = _class(40, seed=2)
    for student in ("s01", "s02", "s03"):
        students[student][7] = "slip-in-7"  # the same slip, once each
    found = every(students)
    slip = [_pair(found, a, b) for a, b in (("s01", "s02"), ("s01", "s03"), ("s02", "s03"))]
    assert all(pair.similarity < 0.25 for pair in slip)
    assert all(pair.similarity < found.pairs[0].similarity for pair in slip) or found.pairs[0] in slip
    # Against a copy of a file in the same class, the slip is small.
    students["copy"] = dict(students["s05"])
    again = every(students)
    assert again.pairs[0].students == ("copy", "s05")
    assert all(_pair(again, a, b).similarity < again.pairs[0].similarity / 2
               for a, b in (("s01", "s02"), ("s01", "s03"), ("s02", "s03")))


def test_a_copy_of_a_few_unusual_answers_outweighs_many_common_ones():
    # Two students share three answers nobody else gave; two others share ten that half the class gave.
    crowd = {f"c{n}": {part: ("common" if n % 2 else f"x{n}-{part}") for part in range(12)} for n in range(30)}
    crowd["p"] = {**{part: f"p-{part}" for part in range(12)}, **{0: "rare0", 1: "rare1", 2: "rare2"}}
    crowd["q"] = {**{part: f"q-{part}" for part in range(12)}, **{0: "rare0", 1: "rare1", 2: "rare2"}}
    found = every(crowd)
    rare, common = _pair(found, "p", "q"), _pair(found, "c1", "c3")
    assert (rare.shared, common.shared) == (3, 12)
    assert rare.similarity > common.similarity
    assert rare.similarity == pytest.approx(3 / 12)


@pytest.mark.parametrize("given_by, answered, expected", [
    (2, 40, 1.0),                                    # only these two
    (40, 40, 0.0),                                   # everybody
    (3, 40, math.log(39 / 2) / math.log(39)),
    (2, 2, 0.0),                                     # too few answered to tell
])
def test_the_weight_of_an_answer_written_alike(given_by, answered, expected):
    assert weight(given_by, answered) == pytest.approx(expected)


def test_weights_fall_as_more_students_give_the_answer():
    weights = [weight(n, 100) for n in range(2, 101)]
    assert weights == sorted(weights, reverse=True) and weights[0] == 1 and weights[-1] == 0


def test_work_is_bounded_by_counts_leaving_out_the_commonest_answers():
    students = {f"s{n}": {0: "everyone", 1: f"own-{n // 2}"} for n in range(100)}
    found = similarities(students, max_updates=100, shown=3)
    assert found.left_out == 1  # "everyone" would make 4,950 pairs: left out, and it weighs 0 anyway
    top = found.pairs[0]  # both parts written alike; only the rare one weighs
    assert top.similarity == pytest.approx(0.5) and top.shared == 2 and top.rarest == (1, 0)
    assert found.pair_count == 4950 and found.typical == 0.0 and found.alike == 50 and len(found.pairs) == 3
