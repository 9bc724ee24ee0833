"""Benchmark for formula specs' variants (issue: exercise authoring). Run by hand; prints medians and a ratio.

    python bench/bench_formula_variants.py [--students N] [--runs R]

Prepares the keys of N students for the projective-extras set (nine formula specs, all varying),
in one process, as batch grading does: draw, check the formulas and constraints for the draw,
substitute into the template (or solve, for the DLT spec). Beside it, in the same run, the same
keys with every formula read afresh for each draw instead of read once and substituted into.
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
from cvgrader.engine.kinds.formula import FormulaSolver  # noqa: E402
from cvgrader.engine.variants import for_student  # noqa: E402

SECRET = "benchmark-secret-0123456789"


def keys(bank: list, students: list[str]) -> float:
    start = time.perf_counter()
    for student in students:
        for exercise in bank:
            for_student(exercise, student, SECRET).solution.expected
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=200)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    bank = load_assignment(exercises=ROOT / "exercises" / "projective-extras")
    for exercise in bank:  # templates are made once per loaded bank, before any student
        for_student(exercise, "warm-up", SECRET)
    # Each run draws other students, so no run is served by the solvers' memory of the last draws.
    substituted = [keys(bank, [f"s{run}-{i:05d}" for i in range(args.students)]) for run in range(args.runs)]
    read_once = FormulaSolver._substituted
    FormulaSolver._substituted = lambda self, text, visible: None  # type: ignore[method-assign]
    try:
        fresh = [keys(bank, [f"f{run}-{i:05d}" for i in range(args.students)]) for run in range(args.runs)]
    finally:
        FormulaSolver._substituted = read_once  # type: ignore[method-assign]
    median, baseline = statistics.median(substituted), statistics.median(fresh)
    print(f"keys of {args.students} students x {len(bank)} formula exercises: median {median:.2f} s "
          f"({1000 * median / (args.students * len(bank)):.1f} ms a key) over {args.runs} runs")
    print(f"reading every formula afresh for each draw instead: median {baseline:.2f} s, "
          f"{baseline / median:.1f}x slower")


if __name__ == "__main__":
    main()
