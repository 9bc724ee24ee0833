"""Benchmarks for `cvgrade submit` (issue: answer checking). Run by hand; prints medians and a ratio.

    python bench/bench_submit.py [--runs N]

1. `cvgrade submit` on the full Assignment 1 key, as a new process each time (wall clock, median).
2. Checking answers: cvgrader's read + compare + diagnose, against a baseline that calls SymPy's
   parse_expr and simplify per answer entry, on the same answers, side by side in this run.
   (The baseline runs parse_expr on our own trusted fixture text here, never on student input.)
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sympy
import yaml
from sympy.parsing.sympy_parser import (implicit_multiplication_application, parse_expr,
                                        standard_transformations)

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from cvgrader.api import load_assignment  # noqa: E402
from cvgrader.engine.solve import solve  # noqa: E402
from cvgrader.answers.tolerance import numeric  # noqa: E402
from cvgrader.grading.submission import grade_exercise  # noqa: E402

KEY = ROOT / "solutions" / "assignment-1.yaml"
WRONG = ROOT / "tests" / "fixtures" / "wrong-answers.yaml"
NUMERIC = {"number", "vector", "matrix", "homogeneous", "direction", "expression"}


def median_time(function, runs: int, setup=lambda: None) -> float:
    times = []
    for _ in range(runs):
        setup()
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def bench_process(runs: int, variants: bool = False) -> float:
    with tempfile.TemporaryDirectory() as folder:
        answers = KEY
        if variants:  # a course with variants on: the key graded as one student's (mostly wrong) answers
            Path(folder, "cvgrade.toml").write_text('[variants]\nenabled = true\nsecret = "bench-secret-0123456789"\n')
            answers = Path(folder, "answers.yaml")
            answers.write_text(KEY.read_text(encoding="utf-8").replace("student: answer-key", "student: alice"))
        command = [sys.executable, "-m", "cvgrader", "submit", str(answers), "--report", f"{folder}/report.html"]
        env = {"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", folder)}
        run = lambda: subprocess.run(command, check=True, capture_output=True, env=env, cwd=folder)  # noqa: E731
        run()  # warm the file-system cache and .pyc files, as a second run by a student would be
        return median_time(run, runs)


def numeric_answers():
    """(exercise, part, raw answer) for every numeric answer of the key and of the wrong file."""
    bank = {exercise.id: exercise for exercise in load_assignment()}
    rows = []
    for path in (KEY, WRONG):
        for exercise_id, raw in yaml.safe_load(path.read_text(encoding="utf-8"))["answers"].items():
            exercise = bank[exercise_id]
            for name, spec in exercise.answer_settings().items():
                if spec.type in NUMERIC:
                    part_raw = raw if name is None else raw.get(name)
                    if part_raw is not None:
                        rows.append((exercise, name, raw, part_raw))
    return rows


def flatten(raw):
    if isinstance(raw, list):
        return [entry for item in raw for entry in flatten(item)]
    if isinstance(raw, str) and raw.strip().startswith(("(", "[")):
        return [piece.strip() for piece in raw.strip("()[] ").split(",")]
    return [raw]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args()

    process = bench_process(args.runs)
    print(f"cvgrade submit, full assignment, new process: median {process * 1000:.0f} ms over {args.runs} runs")
    with_variants = bench_process(args.runs, variants=True)
    print(f"the same with variants on (one student's own numbers): median {with_variants * 1000:.0f} ms")

    rows = numeric_answers()
    solutions = {exercise.id: solve(exercise) for exercise, *_ in rows}
    transformations = standard_transformations + (implicit_multiplication_application,)
    local = {"ku": sympy.Symbol("k_u"), "kv": sympy.Symbol("k_v"), "alpha": sympy.Symbol("alpha")}
    pairs = []
    for exercise, name, _, part_raw in rows:
        expected = solutions[exercise.id].part(name)
        expected_entries = list(expected) if isinstance(expected, (tuple, sympy.MatrixBase)) else [expected]
        for entry, target in zip(flatten(part_raw), expected_entries):
            pairs.append((str(entry).replace("^", "**").replace("√", "sqrt"), target))

    def ours():
        for exercise, name, raw, _ in rows:
            grade_exercise(exercise, raw, solutions[exercise.id])

    def baseline():
        for text, target in pairs:
            sympy.simplify(parse_expr(text, local_dict=local, transformations=transformations) - target) == 0

    ours(), baseline()  # import and initialise everything both sides use
    # Each submission is graded in a new process, so each timed run starts with SymPy's cache, and
    # cvgrader's own memo of numeric values, empty.
    def cold():
        sympy.core.cache.clear_cache()
        numeric.cache_clear()
    # Interleaved, so a noisy neighbour slows both sides alike; the ratio is the median of pairs.
    ours_times, base_times = [], []
    for _ in range(args.runs):
        ours_times.append(median_time(ours, 1, setup=cold))
        base_times.append(median_time(baseline, 1, setup=cold))
    ratios = [b / o for o, b in zip(ours_times, base_times)]
    print(f"checking {len(rows)} answers ({len(pairs)} entries): cvgrader median "
          f"{statistics.median(ours_times) * 1000:.1f} ms, parse_expr+simplify baseline median "
          f"{statistics.median(base_times) * 1000:.1f} ms; ratio median {statistics.median(ratios):.1f}x "
          f"(range {min(ratios):.1f}x to {max(ratios):.1f}x over {args.runs} interleaved pairs)")


if __name__ == "__main__":
    main()
