"""Benchmark for grading a class (`cvgrade grade`). Run by hand; prints medians, CPU time and peak memory.

    python bench/bench_batch.py [--sizes 100 1000 10000] [--workers 2] [--runs 3] [--variants] [--keep DIR]

For each size, a class made by bench/make_class.py (made once, not timed; kept in --keep to reuse)
is graded by `cvgrade grade --quiet` as a new process into a fresh OUT: every report.html and
results.json, the gradebook and grades.csv. Wall time is the median of --runs; CPU time is the
user+system time of the process and its workers; memory is the peak of the sum of their resident
sets, sampled every 50 ms. The machine's load average is printed too: other work on the machine
inflates both times.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))

from make_class import make_class  # noqa: E402

SECRET = "bench-batch-secret-0123456789"
PARENT_PEAKS: list[float] = []  # the coordinating process's own peak, per run


def run_once(submissions: Path, out: Path, workers: int, config: Path | None) -> tuple[float, float, float]:
    """(wall seconds, CPU seconds, peak MB) of one `cvgrade grade` into a fresh `out`."""
    shutil.rmtree(out, ignore_errors=True)
    command = [sys.executable, "-m", "cvgrader", "grade", str(submissions), "--out", str(out), "--workers",
               str(workers), "--quiet", *(["--config", str(config)] if config else [])]
    environment = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    process = psutil.Popen(command, env=environment, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    peak = parent = 0.0
    while process.poll() is None:
        try:
            family = [process, *process.children(recursive=True)]
            peak = max(peak, sum(member.memory_info().rss for member in family) / 2**20)
            parent = max(parent, process.memory_info().rss / 2**20)
        except psutil.Error:
            pass
        time.sleep(0.05)
    PARENT_PEAKS.append(parent)
    wall = time.perf_counter() - start
    if process.returncode != 0:
        raise SystemExit(f"cvgrade grade failed: {process.stderr.read().decode()}")
    # The workers are waited for by cvgrade, and cvgrade by this process: their CPU time is all here.
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, peak


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--variants", action="store_true", help="a course with variants on, the class its roster")
    parser.add_argument("--keep", type=Path, help="a folder to keep the generated classes in, to reuse")
    parser.add_argument("--secret", default=SECRET, help="the variants' secret (of classes already made)")
    args = parser.parse_args()
    keep = args.keep or Path(tempfile.mkdtemp(prefix="bench-batch-"))
    print(f"{os.cpu_count()} cores; load average {os.getloadavg()[0]:.1f}; variants {'on' if args.variants else 'off'}; "
          f"--workers {args.workers}")
    per_submission = []
    for size in args.sizes:
        folder = keep / f"class-{size}{'-variants' if args.variants else ''}"
        config = None
        if args.variants:
            config = keep / f"cvgrade-{size}.toml"
            (keep / f"roster-{size}.txt").write_text("".join(f"s{n:05d}\n" for n in range(1, size + 1)))
            config.write_text(f'[variants]\nenabled = true\nsecret = "{args.secret}"\n'
                              f'[class]\nroster_file = "roster-{size}.txt"\n')
        if not folder.exists():
            started = time.perf_counter()
            make_class(folder, size, seed=size, secret=args.secret if args.variants else None)
            print(f"  made {size} answers files in {time.perf_counter() - started:.0f} s (not timed)")
        out = keep / f"out-{size}"
        results = [run_once(folder, out, args.workers, config) for _ in range(args.runs if size <= 1000 else 1)]
        wall = statistics.median(result[0] for result in results)
        cpu = statistics.median(result[1] for result in results)
        peak = max(result[2] for result in results)
        per_submission.append(wall / size)
        print(f"{size:>6} submissions: median {wall:6.1f} s wall over {len(results)} runs, {cpu:6.1f} s CPU, "
              f"peak {peak:5.0f} MB (the parent alone {max(PARENT_PEAKS[-len(results):]):4.0f}; a sum of resident sets, "
              f"which counts pages the forked workers share with it twice), {1000 * wall / size:5.1f} ms per submission "
              f"(load average now {os.getloadavg()[0]:.1f})")
    if len(per_submission) > 1:
        print("time per submission relative to the smallest class: "
              + ", ".join(f"{size}: {share / per_submission[0]:.2f}" for size, share in zip(args.sizes, per_submission)))


if __name__ == "__main__":
    main()
