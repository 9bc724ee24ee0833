"""Time and peak memory of cvgrader on the worst YAML files we can construct (issue 12). Run by hand.

    python bench/bench_hostile_files.py [--runs N] [--python-parser]

Each case is an answers file of at most 1 MB (the cap) written to a temporary folder. For each:
1. reading it (cvgrader.io.answers_file.read_answers) in a new process: the median time over N runs
   and the process's peak RSS; in one more run, the peak Python allocation of the read (tracemalloc);
2. `cvgrade submit` on it in a new process, once: exit code, wall time and peak RSS, beside the
   same for the bundled answer key (the normal case).
Two spec files (an alias bomb, aliases just under the 200,000-value budget) are run through
`cvgrade validate` the same way. --python-parser uses PyYAML's pure-Python parser instead of libyaml.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MB = 1_000_000 - 100  # just under the answers file cap

# Run in the child: read the file (timed, traced), or run a command of the CLI in-process.
CHILD = r"""
import json, resource, sys, time, tracemalloc
from pathlib import Path
import yaml
from cvgrader import yamlio
if sys.argv[1] == "python":
    yamlio._Loader = yaml.SafeLoader
mode, target = sys.argv[2], Path(sys.argv[3])
result = {}
if mode in ("read", "trace"):
    from cvgrader.io.answers_file import AnswersFileError, read_answers
    if mode == "trace":  # tracing slows every allocation: its run is not timed
        tracemalloc.start()
    start = time.perf_counter()
    try:
        read_answers(target)
        result["outcome"] = "read"
    except AnswersFileError as error:
        result["outcome"] = "refused: " + error.message.splitlines()[0][:70]
    result["seconds"] = time.perf_counter() - start
    if mode == "trace":
        result["traced_peak_mb"] = tracemalloc.get_traced_memory()[1] / 1e6
else:
    from cvgrader.cli import main
    start = time.perf_counter()
    try:
        main(sys.argv[4:], standalone_mode=False)
        result["exit"] = 0
    except SystemExit as exit:
        result["exit"] = exit.code
    result["seconds"] = time.perf_counter() - start
result["rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3
print("RESULT " + json.dumps(result))
"""


def answers(body: str) -> str:
    return "student: bench\nanswers:\n" + body


def laughs(levels: int, width: int, indent: str = "  ") -> str:
    lines = [f"{indent}x0: &l0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]"]
    for level in range(1, levels):
        lines.append(f"{indent}x{level}: &l{level} [" + ", ".join([f"*l{level - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def fill(prefix: str, unit: str, suffix: str = "\n") -> str:
    return prefix + unit * ((MB - len(prefix) - len(suffix)) // len(unit)) + suffix


def cases() -> dict[str, bytes]:
    digits_1000 = "9" * 1000
    under_budget = "  1a: &a [" + ", ".join(["1"] * 99) + "]\n  1b: [" + ", ".join(["*a"] * 490) + "]\n"
    rng = random.Random(12)
    files = {
        "alias bomb (10 levels x 10)": answers(laughs(10, 10)),
        "1 MB of aliases in one list": fill("student: bench\nanswers:\n  1a: &a [1]\n  1b: [", "*a, ", "*a]\n"),
        "aliases just under the budget": answers(under_budget),
        "1 MB of nested flow lists": answers("  1a: " + "[" * (MB // 2 - 40) + "]" * (MB // 2 - 40) + "\n"),
        "nested block lists": answers("  1a:\n" + "".join("  " * (depth + 2) + "-\n" for depth in range(990))),
        "1 MB of 60-deep lists": fill("student: bench\nanswers:\n  1a:\n", "  - " + "[" * 60 + "]" * 60 + "\n"),
        "one 1 MB quoted string": answers('  1a: "' + "x" * (MB - 40) + '"\n'),
        "one 1 MB plain string": answers("  1a: " + "x" * (MB - 40) + "\n"),
        "a 1 MB integer": answers("  1a: " + "9" * (MB - 40) + "\n"),
        "4000-digit integers": answers("".join(f"  x{i}: {'9' * 4000}\n" for i in range(240))),
        "1000-digit integers in a list": answers("  1a: [" + ", ".join([digits_1000] * 990) + "]\n"),
        "a 1 MB float": answers("  1a: 0." + "0" * (MB - 50) + "1\n"),
        "20,000 keys": answers("".join(f"  x{i:05d}: {i}\n" for i in range(20_000))),
        "1 MB of comments": fill("", "# a comment line\n", ""),
        "random bytes": rng.randbytes(MB).decode("latin-1"),
        "NUL bytes": "\x00" * MB,
        "UTF-16 with a BOM (the key)": None,  # filled in below
    }
    data = {name: (text.encode("latin-1" if name == "random bytes" else "utf-8") if text else b"")
            for name, text in files.items()}
    key = (ROOT / "solutions" / "assignment-1.yaml").read_text(encoding="utf-8")
    data["UTF-16 with a BOM (the key)"] = key.encode("utf-16")
    return data


def child(parser: str, mode: str, target: Path, *command: str) -> dict:
    env = {"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"),
           "CVGRADER_CACHE_DIR": os.environ["CVGRADER_CACHE_DIR"]}
    process = subprocess.run([sys.executable, "-c", CHILD, parser, mode, str(target), *command],
                             capture_output=True, text=True, env=env, cwd=target.parent)
    line = next((line for line in process.stdout.splitlines() if line.startswith("RESULT ")), None)
    if line is None or "Traceback" in process.stderr:
        raise SystemExit(f"{target.name}: the child failed:\n{process.stderr[-3000:]}")
    return json.loads(line.removeprefix("RESULT "))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--python-parser", action="store_true")
    args = parser.parse_args()
    which = "python" if args.python_parser else "c"
    with tempfile.TemporaryDirectory() as folder:
        os.environ.setdefault("CVGRADER_CACHE_DIR", str(Path(folder, "cache")))
        base = Path(folder)
        key = ROOT / "solutions" / "assignment-1.yaml"
        submit = lambda path: child(which, "cli", path, "submit", str(path), "--report",  # noqa: E731
                                    str(base / "report.html"))
        normal = submit(key)
        print(f"parser: {which}; normal answer key: submit {normal['seconds'] * 1000:.0f} ms, "
              f"peak RSS {normal['rss_mb']:.0f} MB")
        print(f"{'case':34} {'bytes':>9} {'read ms':>8} {'traced MB':>9} {'RSS MB':>7} "
              f"{'submit':>6} {'ms':>6} {'RSS MB':>7}  outcome")
        for name, content in cases().items():
            path = base / "answers.yaml"
            path.write_bytes(content)
            reads = [child(which, "read", path) for _ in range(args.runs)]
            traced = child(which, "trace", path)
            graded = submit(path)
            print(f"{name:34} {len(content):>9,} {statistics.median(r['seconds'] for r in reads) * 1000:>8.1f} "
                  f"{traced['traced_peak_mb']:>9.1f} {max(r['rss_mb'] for r in reads):>7.0f} "
                  f"{graded['exit']:>6} {graded['seconds'] * 1000:>6.0f} {graded['rss_mb']:>7.0f}  "
                  f"{reads[0]['outcome']}")
        specs = base / "specs"
        specs.mkdir()
        spec = (ROOT / "exercises" / "assignment-1" / "1a.yaml").read_text(encoding="utf-8")
        for name, extra in (("spec: alias bomb", laughs(12, 10, indent="")),
                            ("spec: 199,000 values by aliases",
                             "xa: &a [" + ", ".join(["1"] * 999) + "]\nxb: [" + ", ".join(["*a"] * 198) + "]\n")):
            (specs / "1a.yaml").write_text(spec + extra, encoding="utf-8")
            checked = child(which, "cli", specs / "1a.yaml", "validate", str(specs))
            print(f"{name:34} {(specs / '1a.yaml').stat().st_size:>9,} {'':>8} {'':>9} {'':>7} "
                  f"{checked['exit']:>6} {checked['seconds'] * 1000:>6.0f} {checked['rss_mb']:>7.0f}  validate")


if __name__ == "__main__":
    main()
