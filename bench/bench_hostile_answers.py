"""Benchmark: how long each hostile answer of the test table takes to grade. Run by hand; prints medians.

    python bench/bench_hostile_answers.py [--runs N]

The answers are the rows of tests/parsing/test_hostile_answers.py (HOSTILE), graded with
grade_exercise on the bundled exercises, each run starting with SymPy's cache and cvgrader's
memo of numeric values empty, as in a new process. Prints each row's median, its status, and the
slowest row of each class of problem.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from pathlib import Path

import sympy

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from cvgrader.answers import tolerance  # noqa: E402
from cvgrader.grading.submission import grade_exercise  # noqa: E402


def load_table():
    spec = importlib.util.spec_from_file_location("hostile", ROOT / "tests" / "parsing" / "test_hostile_answers.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    table = load_table()
    slowest: dict[str, tuple[float, str]] = {}
    for problem, exercise_id, raw, _, _ in table.HOSTILE:
        exercise = table.EXERCISES[exercise_id]
        solution = table.solution(exercise)
        times, status = [], None
        for _ in range(args.runs):
            sympy.core.cache.clear_cache()
            tolerance.numeric.cache_clear()
            tolerance.answer_number.cache_clear()
            start = time.perf_counter()
            status = grade_exercise(exercise, raw, solution).status
            times.append(time.perf_counter() - start)
        median = statistics.median(times)
        shown = repr(raw) if len(repr(raw)) <= 60 else repr(raw)[:57] + "..."
        print(f"{median * 1000:8.1f} ms  {status.value:10}  {exercise_id:4}  {problem:28}  {shown}")
        if median > slowest.get(problem, (-1.0, ""))[0]:
            slowest[problem] = (median, f"{exercise_id} {shown}")
    print("\nslowest of each class (median over", args.runs, "runs):")
    for problem, (median, row) in slowest.items():
        print(f"{median * 1000:8.1f} ms  {problem:28}  {row}")


if __name__ == "__main__":
    main()
