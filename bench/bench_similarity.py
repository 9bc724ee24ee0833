"""Time the class report's pair similarity (classwriters.similarity) on made-up classes (run by hand).

Per part, as bench/make_class.py answers: most right in one of three notations, some one of two common
mistakes, a few a wrong number of their own, a few nothing; one student copies another's whole file.

    PYTHONPATH=src python bench/bench_similarity.py --students 1000 --parts 53
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from cvgrader.outputs.classwriters.similarity import similarities  # noqa: E402


def made_up(students: int, parts: int, seed: int) -> dict[str, dict[int, str]]:
    chance = random.Random(seed)
    found = {}
    for number in range(students):
        answers = {}
        for part in range(parts):
            roll = chance.random()
            if roll < 0.62:
                answers[part] = chance.choice(["right", "right-decimal", "right-tuple"])
            elif roll < 0.82:
                answers[part] = chance.choice(["mistake-a", "mistake-b"])
            elif roll < 0.94:
                answers[part] = f"own-{number}-{part}"
        found[f"s{number:05d}"] = answers
    found["copycat"] = dict(found["s00000"])
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, nargs="+", default=[40, 300, 1000])
    parser.add_argument("--parts", type=int, default=53)
    parser.add_argument("--seed", type=int, default=1)
    options = parser.parse_args()
    for students in options.students:
        answers = made_up(students, options.parts, options.seed)
        start = time.perf_counter()
        found = similarities(answers)
        took = time.perf_counter() - start
        top = found.pairs[0]
        print(f"{students + 1} students, {options.parts} parts: {took:.2f} s; top pair {top.students} "
              f"{top.similarity:.2f}, next {found.pairs[1].similarity:.2f}, typical {found.typical:.2f}; "
              f"{found.alike:,} of {found.pair_count:,} pairs alike, {found.left_out} common answers not weighed")


if __name__ == "__main__":
    main()
