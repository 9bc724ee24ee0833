"""Benchmark of the course server (`cvgrade serve`). Run by hand; prints throughput, latency, errors, memory.

    python bench/bench_serve.py [--students 300] [--duration 300] [--workers 2] [--keep DIR]
    python bench/bench_serve.py --in-process [--students 3]

A course with variants on (a roster of --students ids) is served by `cvgrade serve --workers N` as
a new process on a free port, with a SQLite database in a scratch folder. Each simulated student
(an httpx.AsyncClient of its own, so its own cookie) signs in by its link, then checks every one
of Assignment 1's 37 items once, each at a random moment within --duration seconds, as a browser
without JavaScript does: the form's POST, then the page it is sent back to (which grades the
answers again to show their feedback). The answers are the printed numbers' keys, so most are
wrong for a student's own numbers: the slow path, through the mistake detectors.

With --in-process, no server: the grading work alone of a check and of the page after it, per
item, for --students new students (each first check also draws the student's numbers), in this
process.

Reported: checks per second over the run; the latency of a whole check (POST and the page after
it) at p50/p95/p99, and of the POST alone; errors (any status other than the expected ones, and
transport failures); the resident memory of every server and grading process at the end. The
load average is printed too: other work on a shared machine inflates every figure.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import re
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import psutil

from cvgrader import api
from cvgrader.core import formatting
from cvgrader.server.store import Store

SECRET = "bench-serve-secret-0123456789"


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q / 100 * (len(ordered) - 1))))]


def printed_answers() -> list[tuple[str, dict[str, str]]]:
    """Each item's form fields, filled with the key of the printed numbers."""
    filled = []
    for entry in api.key():
        forms = formatting.describe_solution(entry.exercise, entry.expected)
        fields = {f"answer:{'' if name is None else name}": value["text"] for name, value in forms.items()}
        filled.append((entry.exercise.id, fields))
    return filled


async def student(client: httpx.AsyncClient, link: str, items: list[tuple[str, dict[str, str]]], duration: float,
                  start: float, rng: random.Random, whole: list[float], posts: list[float], errors: list[str]) -> None:
    try:
        signed = await client.get(link, follow_redirects=True)
        token = re.search(r'name="csrf-token" content="([^"]+)"', signed.text)
        if signed.status_code != 200 or token is None:
            errors.append(f"sign-in {signed.status_code}")
            return
    except httpx.HTTPError as error:
        errors.append(f"sign-in {type(error).__name__}")
        return
    moments = sorted(rng.uniform(0, duration) for _ in items)
    order = items[:]
    rng.shuffle(order)
    for moment, (exercise, fields) in zip(moments, order):
        await asyncio.sleep(max(0.0, start + moment - time.perf_counter()))
        began = time.perf_counter()
        try:
            posted = await client.post(f"/a/assignment-1/{exercise}", data={"csrf": token.group(1), **fields,
                                                                             "action": "check"})
            posts.append(time.perf_counter() - began)
            if posted.status_code != 303:
                errors.append(f"check {posted.status_code}")
                continue
            page = await client.get(posted.headers["location"])
            if page.status_code != 200 or 'id="feedback"' not in page.text:
                errors.append(f"page {page.status_code}")
                continue
            whole.append(time.perf_counter() - began)
        except httpx.HTTPError as error:
            errors.append(f"check {type(error).__name__}")


def memory(root: int) -> list[tuple[str, float]]:
    """(process, resident MB) of the server and every process under it."""
    parent = psutil.Process(root)
    found = [(f"uvicorn supervisor pid {parent.pid}", parent.memory_info().rss / 2**20)]
    for worker in parent.children():
        try:
            command = " ".join(worker.cmdline())
            if "resource_tracker" in command:
                continue  # multiprocessing's bookkeeping, a few MB
            found.append((f"server worker pid {worker.pid}", worker.memory_info().rss / 2**20))
            found += [(f"  its grader pid {grader.pid}", grader.memory_info().rss / 2**20)
                      for grader in worker.children() if "resource_tracker" not in " ".join(grader.cmdline())]
        except psutil.NoSuchProcess:
            continue
    return found


async def load(address: str, links: list[str], items, duration: float, seed: int):
    whole: list[float] = []
    posts: list[float] = []
    errors: list[str] = []
    limits = httpx.Limits(max_connections=2, max_keepalive_connections=1)
    clients = [httpx.AsyncClient(base_url=address, timeout=120, limits=limits) for _ in links]
    start = time.perf_counter() + 5.0  # every student signed in before the first check
    try:
        await asyncio.gather(*(student(client, link, items, duration, start, random.Random(seed + number), whole,
                                       posts, errors) for number, (client, link) in enumerate(zip(clients, links))))
    finally:
        await asyncio.gather(*(client.aclose() for client in clients))
    return whole, posts, errors, time.perf_counter() - start


def in_process(students: int, config: Path) -> None:
    """The grader's own work per item: a check (grading and its feedback), then the page after it."""
    from datetime import datetime, timezone

    from cvgrader.server import ServerSettings, grader
    from cvgrader.server.visibility import Attempts

    bank = grader.load_bank(ServerSettings(config=config))
    items = [(exercise, {name.removeprefix("answer:"): text for name, text in fields.items()})
             for exercise, fields in printed_answers()]
    now = datetime.now(timezone.utc)
    for number in range(students + 1):  # the first student warms the caches and is not reported
        checks, pages = [], []
        for exercise, texts in items:
            began = time.perf_counter()
            out = grader.check_item(bank, assignment="assignment-1", exercise=exercise, student=f"p{number}",
                                    texts=texts, attempts=Attempts(1, None), now=now)
            checked = time.perf_counter()
            previews = {"" if part["name"] is None else part["name"]: part["preview"] for part in out.parts
                        if part.get("preview")}
            grader.view_exercise(bank, assignment="assignment-1", exercise=exercise, student=f"p{number}",
                                 texts=texts, checked=grader.LastCheck(texts, out.feedback, out.revealed, previews),
                                 attempts=Attempts(1, None), now=now)
            checks.append(checked - began)
            pages.append(time.perf_counter() - checked)
        if number:
            print(f"student {number}: check {1000 * statistics.mean(checks):.1f} ms per item, the page after it "
                  f"{1000 * statistics.mean(pages):.1f} ms per item")
    print(f"load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} CPUs")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--duration", type=float, default=300.0, help="seconds over which the checks are spread")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--keep", type=Path, help="a folder for the database and course, kept afterwards")
    parser.add_argument("--in-process", action="store_true", help="time the grading work alone, with no server")
    args = parser.parse_args()
    folder = args.keep or Path(tempfile.mkdtemp(prefix="bench-serve-"))
    folder.mkdir(parents=True, exist_ok=True)
    ids = [f"b{number:04d}" for number in range(args.students)]
    (folder / "roster.txt").write_text("\n".join(ids) + "\n")
    config = folder / "cvgrade.toml"
    config.write_text(f'[variants]\nenabled = true\nsecret = "{SECRET}"\n[class]\nroster_file = "roster.txt"\n')
    if args.in_process:
        in_process(args.students, config)
        return
    db = folder / "server.sqlite"
    if db.exists():
        db.unlink()
    store = Store.open(str(db))
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    address = f"http://127.0.0.1:{port}"
    links = []
    for student_id in ids:
        token = f"bench-{student_id}-{SECRET}"
        store.add_token(token, student=student_id, role="student")
        links.append(f"/signin?token={token}")
    store.close()
    items = printed_answers()
    server = subprocess.Popen([sys.executable, "-m", "cvgrader", "serve", "--config", str(config), "--db", str(db),
                               "--port", str(port), "--workers", str(args.workers)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(1200):
            try:
                if httpx.get(f"{address}/healthz", timeout=2).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            time.sleep(0.1)
        time.sleep(2)  # every worker process of uvicorn has started its graders
        whole, posts, errors, took = asyncio.run(load(address, links, items, args.duration, args.seed))
        used = memory(server.pid)
    finally:
        server.terminate()
        server.wait(30)
    checks = len(items) * len(ids)
    print(f"cvgrade serve --workers {args.workers}: {len(ids)} students x {len(items)} items = {checks} checks "
          f"spread over {args.duration:g} s (load average {os.getloadavg()[0]:.2f} at the end, {os.cpu_count()} CPUs)")
    print(f"throughput: {len(whole) / took:.1f} checks/s completed ({len(whole)} in {took:.1f} s)")
    if whole:
        print(f"check + feedback page: p50 {1000 * statistics.median(whole):.0f} ms, p95 "
              f"{1000 * percentile(whole, 95):.0f} ms, p99 {1000 * percentile(whole, 99):.0f} ms, "
              f"max {1000 * max(whole):.0f} ms")
    if posts:
        print(f"the check's POST alone: p50 {1000 * statistics.median(posts):.0f} ms, p95 "
              f"{1000 * percentile(posts, 95):.0f} ms, p99 {1000 * percentile(posts, 99):.0f} ms")
    counted: dict[str, int] = {}
    for error in errors:
        counted[error] = counted.get(error, 0) + 1
    print(f"errors: {len(errors)}" + (f" ({', '.join(f'{name}: {n}' for name, n in sorted(counted.items()))})"
                                      if errors else ""))
    for name, megabytes in used:
        print(f"memory: {name}: {megabytes:.0f} MB")
    if args.keep is None:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
