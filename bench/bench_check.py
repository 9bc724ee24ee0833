"""Benchmark: `cvgrade check` on the bundled bank as a new process, the command an exercise repository's CI runs.

    python bench/bench_check.py [--runs N] [--samples N]

Prints the median wall time of the whole command, with the bank cache warm (specs are always
loaded afresh: the check validates them).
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

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--samples", type=int, default=20)
    args = parser.parse_args()
    environment = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "CVGRADER_CACHE_DIR": tempfile.mkdtemp()}
    command = [sys.executable, "-m", "cvgrader", "check", str(ROOT / "exercises"), "--samples", str(args.samples)]
    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        subprocess.run(command, env=environment, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    print(f"cvgrade check (bundled bank, {args.samples} samples a spec): median {statistics.median(times):.2f} s "
          f"over {args.runs} runs (min {min(times):.2f}, max {max(times):.2f})")


if __name__ == "__main__":
    main()
