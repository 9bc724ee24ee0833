"""Benchmark for per-student variants (issue: variants). Run by hand; prints medians and a ratio.

    python bench/bench_variants.py [--students N] [--runs R]

Prepares the keys (every exercise's exact expected answer) of N students for the whole of
Assignment 1, in one process, the way batch grading or `cvgrade key --student` does: draw the
student's parameters, check the constraints, substitute into the exercise's template. Beside it,
the same keys solved from scratch per student (no templates), measured in the same run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from cvgrader.api import load_assignment  # noqa: E402
from cvgrader.engine.variants import for_student, variant  # noqa: E402

SECRET = "benchmark-secret-0123456789"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=1000)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    bank = load_assignment()
    students = [f"student-{i:05d}" for i in range(args.students)]
    for exercise in bank:  # templates are made once per loaded bank, before any student
        for_student(exercise, "warm-up", SECRET)

    def templated():
        for student in students:
            for exercise in bank:
                for_student(exercise, student, SECRET).solution.expected

    def from_scratch(count: int):
        for student in students[:count]:
            for exercise in bank:
                variant(exercise, student=student, secret=SECRET).solution.expected

    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        templated()
        times.append(time.perf_counter() - start)
    median = statistics.median(times)
    sample = max(1, args.students // 10)
    scratch = []
    for _ in range(args.runs):
        start = time.perf_counter()
        from_scratch(sample)
        scratch.append((time.perf_counter() - start) * args.students / sample)
    varying = sum(1 for e in bank if e.variants is not None and e.variants.varies)
    print(f"keys of {args.students} students x {len(bank)} exercises ({varying} varying): "
          f"median {median:.2f} s over {args.runs} runs")
    print(f"solving every variant from scratch instead: median {statistics.median(scratch):.2f} s "
          f"(extrapolated from {sample} students), {statistics.median(scratch) / median:.1f}x slower")


if __name__ == "__main__":
    main()
