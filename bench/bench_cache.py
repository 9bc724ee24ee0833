"""Benchmarks for the bank cache (issue: caches that cannot be turned against their user). Run by hand.

    python bench/bench_cache.py [--runs N]

1. Reading each bundled exercise set back from a warm cache, in this process (spec.cache.load).
2. `cvgrade submit` on the Assignment 1 key as a new process with a warm cache, with variants off
   and on (wall clock, median), in a fresh cache folder of its own.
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
sys.path.insert(0, str(ROOT / "src"))

from cvgrader import api
from cvgrader.spec import cache as bankcache
from cvgrader.spec.bank import fingerprint
from cvgrader.io import paths  # noqa: E402

KEY = ROOT / "solutions" / "assignment-1.yaml"


def median_ms(function, runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


def bench_load(runs: int) -> None:
    for folder in api.exercise_sets(paths.bundled("exercises")):
        api.load_assignment(exercises=folder)  # fills the cache
        key = fingerprint(folder)
        if bankcache.load(key) is None:  # store leaves out a bank that does not read back equal
            print(f"bankcache.load({folder.name}): not cached, so not timed")
            continue
        print(f"bankcache.load({folder.name}), warm: median {median_ms(lambda: bankcache.load(key), runs):.1f} ms")


def bench_submit(runs: int, cache: str, variants: bool) -> float:
    with tempfile.TemporaryDirectory() as folder:
        answers = KEY
        if variants:
            Path(folder, "cvgrade.toml").write_text('[variants]\nenabled = true\nsecret = "bench-secret-0123456789"\n')
            answers = Path(folder, "answers.yaml")
            answers.write_text(KEY.read_text(encoding="utf-8").replace("student: answer-key", "student: alice"))
        command = [sys.executable, "-m", "cvgrader", "submit", str(answers), "--report", f"{folder}/report.html"]
        env = {"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin", "HOME": folder, "CVGRADER_CACHE_DIR": cache}
        run = lambda: subprocess.run(command, check=True, capture_output=True, env=env, cwd=folder)  # noqa: E731
        run()  # fills the cache and warms .pyc files
        return median_ms(run, runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        os.environ["CVGRADER_CACHE_DIR"] = cache
        bench_load(args.runs)
        for variants in (False, True):
            took = bench_submit(args.runs, cache, variants)
            print(f"cvgrade submit, warm cache, variants {'on' if variants else 'off'}: median {took:.0f} ms "
                  f"over {args.runs} runs")


if __name__ == "__main__":
    main()
