"""Time the class-level writers on a generated class of graded Assignment 1 submissions (run by hand).

Each student's answers are the key with a random handful of the typical mistakes of
tests/fixtures/wrong-answers.yaml and a few unique wrong numbers. Grading is not timed; each writer
is timed once cold (the first call prints every answer shown, which later calls reuse) and then as
the median of --repeat warm calls.

    PYTHONPATH=src python bench/bench_class_outputs.py --students 300
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cvgrader.api import load_assignment  # noqa: E402
from cvgrader.grading.class_results import ClassResults, GradingStatus, SubmissionRecord  # noqa: E402
from cvgrader.outputs.classwriters import CLASS_WRITERS  # noqa: E402
from cvgrader.grading.submission import grade_submission  # noqa: E402


def generated_class(students: int, seed: int = 1) -> ClassResults:
    bank = load_assignment()
    key = yaml.safe_load((REPO / "solutions" / "assignment-1.yaml").read_text(encoding="utf-8"))["answers"]
    wrong = yaml.safe_load((REPO / "tests" / "fixtures" / "wrong-answers.yaml").read_text(encoding="utf-8"))["answers"]
    rng = random.Random(seed)
    records = []
    for n in range(students):
        answers = dict(key)
        for exercise in rng.sample(sorted(wrong), rng.randint(0, 8)):
            answers[exercise] = wrong[exercise]
        if rng.random() < 0.3:
            answers["1i"] = [rng.randint(0, 30), rng.randint(0, 30)]  # a unique wrong number, mostly
        student = f"s{n:05d}"
        graded = grade_submission(bank, answers, student=student, assignment="assignment-1")
        records.append(SubmissionRecord(student, GradingStatus.GRADED, graded, f"{student}.yaml"))
    return ClassResults("assignment-1", "Assignment 1", tuple(bank), tuple(records),
                        settings={"canvas_assignment_id": "1", "blackboard_column_id": "1"})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    start = time.perf_counter()
    results = generated_class(args.students)
    print(f"graded {args.students} submissions in {time.perf_counter() - start:.1f} s (not part of the timings)")
    with tempfile.TemporaryDirectory() as folder:
        for name, writer in CLASS_WRITERS.items():
            times = []
            for _ in range(1 + args.repeat):
                start = time.perf_counter()
                writer.write_to(results, Path(folder))
                times.append(time.perf_counter() - start)
            print(f"{name:13} cold {times[0] * 1000:8.1f} ms   warm median {statistics.median(times[1:]) * 1000:8.1f} ms")


if __name__ == "__main__":
    main()
