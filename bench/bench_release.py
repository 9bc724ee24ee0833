"""Time `cvgrade release` for a class: every student's sheets, answers template and the key-less bank, in one run.

Usage: python bench/bench_release.py [--students 300] [--runs 3]. Each run is a new `cvgrade release`
process (start-up, loading the bank from a warm cache, each student's numbers, Markdown and HTML
sheets) with variants on, into a fresh folder; the median of the runs is printed, wall and CPU time,
and per student. Beside it, the old way: one `cvgrade sheet --student ID` process per student (its
Markdown sheet and template, then its HTML sheet), timed for a few students.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        root = Path(scratch)
        (root / "cvgrade.toml").write_text('[variants]\nenabled = true\nsecret = "bench-release-secret-0123"\n',
                                           encoding="utf-8")
        (root / "roster.txt").write_text("".join(f"student{n:04d}\n" for n in range(args.students)), encoding="utf-8")
        env = {**os.environ, "CVGRADER_CACHE_DIR": str(root / "cache")}
        command = [sys.executable, "-m", "cvgrader", "release", "--roster", "roster.txt", "--config", "cvgrade.toml"]
        subprocess.run([*command, "--out", "warm"], cwd=root, env=env, check=True, capture_output=True)  # the cache
        times, cpus = [], []
        for run in range(args.runs):
            start, cpu = time.perf_counter(), _children_cpu()
            subprocess.run([*command, "--out", f"kit-{run}"], cwd=root, env=env, check=True, capture_output=True)
            times.append(time.perf_counter() - start)
            cpus.append(_children_cpu() - cpu)
        files = sum(1 for path in (root / "kit-0").rglob("*") if path.is_file())
        one_by_one, one_cpu = [], []
        for n in range(3):  # the old way, per student: two processes (Markdown, then HTML)
            start, cpu = time.perf_counter(), _children_cpu()
            for fmt in ("md", "html"):
                subprocess.run([sys.executable, "-m", "cvgrader", "sheet", "--student", f"student{n:04d}", "--config",
                                "cvgrade.toml", "--format", fmt, "--output", f"old-{n}.{fmt}", "--answers",
                                f"old-{n}.yaml", "--force"], cwd=root, env=env, check=True, capture_output=True)
            one_by_one.append(time.perf_counter() - start)
            one_cpu.append(_children_cpu() - cpu)
    median, cpu = statistics.median(times), statistics.median(cpus)
    print(f"cvgrade release, {args.students} students ({files} files), median of {args.runs} runs: {median:.2f} s wall, "
          f"{cpu:.2f} s CPU ({1000 * median / args.students:.1f} ms wall, {1000 * cpu / args.students:.1f} ms CPU a "
          f"student); runs: {', '.join(f'{t:.2f}' for t in times)} s")
    print(f"cvgrade sheet --student, one student at a time (md and html), median of 3 students: "
          f"{statistics.median(one_by_one):.2f} s wall, {statistics.median(one_cpu):.2f} s CPU a student")
    print(f"load average at the end: {', '.join(f'{load:.1f}' for load in os.getloadavg())}")


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


if __name__ == "__main__":
    main()
