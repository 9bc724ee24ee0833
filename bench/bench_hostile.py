"""Benchmark for refusing hostile answers (issue 8: tests that stay honest). Run by hand; prints medians.

    python bench/bench_hostile.py [--runs N]

The tests bound the work of each refusal in function calls; this measures the time the same
refusals take: every hostile text, YAML value and matrix text of tests/parsing/test_parsing_safety.py,
and the hostile answers graded whole in tests/answers/test_answer_tables.py.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
for folder in (ROOT / "src", ROOT / "tests", ROOT / "tests" / "parsing", ROOT / "tests" / "answers"):
    sys.path.insert(0, str(folder))

import sympy  # noqa: E402

from cvgrader.parsing import parse_expression, parse_matrix_expression, parse_value  # noqa: E402
from test_answer_tables import HOSTILE_ANSWERS, grade  # noqa: E402
from test_parsing_safety import HOSTILE_MATRIX_TEXT, HOSTILE_TEXT, HOSTILE_VALUES, short_id  # noqa: E402


def median_ms(function, runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--show", type=int, default=10, help="how many of the slowest inputs to list")
    args = parser.parse_args()
    x, R = sympy.Symbol("x"), sympy.MatrixSymbol("R", 3, 3)
    cases = [(f"text {short_id(text)}", lambda text=text: parse_expression(text, symbols={"x": x}))
             for text, _ in HOSTILE_TEXT]
    cases += [(f"value {short_id(raw)}", lambda raw=raw: parse_value(raw)) for raw, _ in HOSTILE_VALUES]
    cases += [(f"matrix {short_id(text)}", lambda text=text: parse_matrix_expression(text, matrices={"R": R}))
              for text in HOSTILE_MATRIX_TEXT]
    cases += [(f"graded {short_id(raw)}", lambda raw=raw: grade("1a", raw)) for raw, _ in HOSTILE_ANSWERS]
    for _, refuse in cases:  # SymPy's caches warm up on the first call, as in a grading process
        refuse()
    timed = sorted(((median_ms(refuse, args.runs), name) for name, refuse in cases), reverse=True)
    print(f"{len(cases)} hostile inputs refused, median of {args.runs} runs each:")
    for ms, name in timed[:args.show]:
        print(f"  {ms:8.2f} ms  {name}")
    every = [ms for ms, _ in timed]
    print(f"all together: {sum(every):.1f} ms; median input {statistics.median(every):.2f} ms")


if __name__ == "__main__":
    main()
