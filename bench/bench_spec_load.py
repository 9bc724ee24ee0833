"""Benchmark: loading and validating each exercise spec (the cost of a cache miss). Run by hand.

    python bench/bench_spec_load.py [--runs N]

Prints, per exercise set, the median load time of its specs and the slowest spec's median.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from cvgrader.spec import load_exercise  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    for folder in sorted((ROOT / "exercises").iterdir()):
        specs = sorted(folder.glob("*.yaml"))
        medians = {}
        for path in specs:
            load_exercise(path)  # the kind's schema validator is built on first use
            times = []
            for _ in range(args.runs):
                start = time.perf_counter()
                load_exercise(path)
                times.append(time.perf_counter() - start)
            medians[path.stem] = statistics.median(times)
        slowest = max(medians, key=medians.get)
        print(f"{folder.name}: {len(specs)} specs, median load {statistics.median(medians.values()) * 1000:.1f} ms, "
              f"slowest {slowest} {medians[slowest] * 1000:.1f} ms")


if __name__ == "__main__":
    main()
