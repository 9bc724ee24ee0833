"""Hostile inputs of issue 19 (hardening, round 3), class by class: how many were tried, crashes, hangs and the slowest. Run by hand.

    python bench/bench_hostile_round3.py [--timeout SECONDS] [--only N]

Each input runs in a forked process of its own, in a fresh temporary folder, with a hard time limit
(default 60 s): past it, the input is a hang and the process is killed. An input is a crash when it
raises anything but the clear error its class expects, or when what it produced is wrong (a FIFO
read, a forged workflow command printed, a formula left in a cell, a tampered shard merged...).
Times are wall-clock seconds of the whole input (setting it up included), on this machine.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import re
import shutil
import socket
import sqlite3
import stat
import sys
import tempfile
import threading
import time
import traceback
import unicodedata
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from cvgrader import api
from cvgrader.io import paths  # noqa: E402
from cvgrader.core.safetext import starts_like_a_formula, terminal_text, text_cell  # noqa: E402

KEY = paths.bundled("solutions") / "assignment-1.yaml"
PE04 = paths.bundled("exercises") / "projective-extras" / "pe-04.yaml"
A1 = paths.bundled("exercises") / "assignment-1"
Case = tuple[str, Callable[[Path], None]]


class Wrong(AssertionError):
    """The input was handled without a crash, but what came out is wrong."""


def expect(condition: bool, what: str) -> None:
    if not condition:
        raise Wrong(what)


def answers(student: str) -> str:
    return KEY.read_text().replace("student: answer-key", f"student: {student}")


# --- 1. discovery --------------------------------------------------------------------------------

def _special(kind: str) -> Callable[[Path], None]:
    def make(path: Path) -> None:
        if kind == "fifo":
            os.mkfifo(path)
        elif kind == "loop":
            os.symlink(path.name, path)
        elif kind == "pair":
            os.symlink(path.name + ".b", path)
            os.symlink(path.name, path.with_name(path.name + ".b"))
        elif kind == "dangling":
            os.symlink("nowhere", path)
        elif kind == "socket":
            server = socket.socket(socket.AF_UNIX)
            server.bind(str(path))
            server.close()
        elif kind == "device":
            os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(1, 3))
    return make


def discovery_cases() -> list[Case]:
    cases: list[Case] = []
    kinds = ["fifo", "loop", "pair", "dangling", "socket"] + (["device"] if os.geteuid() == 0 else [])
    for kind in kinds:
        for layout in ("repos", "flat"):
            def run(tmp: Path, kind: str = kind, layout: str = layout) -> None:
                folder = tmp / "in"
                folder.mkdir()
                if layout == "repos":
                    (folder / "kim").mkdir()
                    (folder / "kim" / "answers.yaml").write_text(answers("kim"))
                    (folder / "lee").mkdir()
                    _special(kind)(folder / "lee" / "answers.yaml")
                else:
                    (folder / "kim.yaml").write_text(answers("kim"))
                    _special(kind)(folder / "lee.yaml")
                summary = api.grade(submissions=[folder], out=tmp / "out")
                expect(summary.graded == 1 and "lee" in {s for s, _, _ in summary.failed}, "lee not listed")
            cases.append((f"{kind} in {layout}", run))
    for where in ("out", "db", "old-out"):
        def run(tmp: Path, where: str = where) -> None:
            folder = tmp / "in"
            (folder / "kim").mkdir(parents=True)
            (folder / "kim" / "answers.yaml").write_text(answers("kim"))
            out = folder / "graded" if where == "out" else tmp / "out"
            db = folder / "book" / "gradebook.sqlite" if where == "db" else None
            if db is not None:
                db.parent.mkdir()
            if where == "old-out":
                api.grade(submissions=[folder], out=folder / "previous")
            for _ in range(2):
                summary = api.grade(submissions=[folder], out=out, db=db)
                expect(summary.graded == 1 and not summary.failed, f"{where} graded as a student")
        cases.append((f"{where} inside SUBMISSIONS", run))
    return cases


# --- 2. one id per person ------------------------------------------------------------------------

def identity_cases() -> list[Case]:
    cases: list[Case] = []
    nfc, nfd = unicodedata.normalize("NFC", "zoë"), unicodedata.normalize("NFD", "zoë")
    for file_form, roster_form in ((nfd, nfc), (nfc, nfd), ("\u212b" + "x", "\u00c5x"), (" zoë ", "zoë")):
        for layout in ("repos", "flat"):
            def run(tmp: Path, file_form: str = file_form, roster_form: str = roster_form, layout: str = layout) -> None:
                folder = tmp / "in"
                folder.mkdir()
                name = file_form.strip()
                if layout == "repos":
                    (folder / name).mkdir()
                    (folder / name / "answers.yaml").write_text(answers(roster_form))
                else:
                    (folder / f"{name}.yaml").write_text(answers(roster_form))
                roster = tmp / "roster.csv"
                roster.write_text(f"student\n{roster_form}\n")
                summary = api.grade(submissions=[folder], out=tmp / "out", roster=roster)
                expect(summary.graded == 1 and not summary.absent and not summary.off_roster, "two ids")
            cases.append((f"{file_form!a} vs roster {roster_form!a} ({layout})", run))
    for names, roster in ((["Bob", "bob"], []), (["Bob"], ["bob"]), (["BOB", "kim"], ["Bob", "bob"])):
        def run(tmp: Path, names: list[str] = names, roster: list[str] = roster) -> None:
            folder = tmp / "in"
            folder.mkdir()
            for name in names:
                (folder / f"{name}.yaml").write_text(answers(name))
            roster_file = tmp / "roster.csv"
            roster_file.write_text("student\n" + "".join(f"{r}\n" for r in roster) if roster else "student\nzz\n")
            api.grade(submissions=[folder], out=tmp / "out", roster=roster_file)
            folders = [p.name.casefold() for p in (tmp / "out").iterdir() if p.is_dir()]
            expect(len(folders) == len(set(folders)), "two folders differ only in case")
        cases.append((f"case {names} roster {roster}", run))
    return cases


# --- 3. no forged workflow command -----------------------------------------------------------------

HOSTILE = ["x\n::stop-commands::tok", "x\r::add-mask::s", "  ::set-output name=r::f", "a\u2028::group::x",
           "##[set-env name=A;]b", "e\x1b]0;t\x07\x1b[2J", "r\u202el", ":::", "a: :b", "\x85::error::z"]
_BREAKS = re.compile("\r\n|[\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029]")
_OURS = re.compile(r"::(?:error|warning|notice)(?: [^:\n]*)?::")


def _no_command(text: str) -> None:
    bad = [line for line in _BREAKS.split(text) if (line.lstrip().startswith("::") or "##[" in line)
           and not _OURS.match(line)]
    expect(not bad and "\x1b" not in text, f"forged command line {bad[:1]!r}")


def terminal_cases() -> list[Case]:
    from click.testing import CliRunner

    from cvgrader.cli import main

    cases: list[Case] = []
    for text in HOSTILE:
        def unit(tmp: Path, text: str = text) -> None:
            safe = terminal_text(text)
            expect("::" not in safe and "##[" not in safe and not any(
                unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp") for c in safe), "unsafe")
        cases.append((f"terminal_text {text!a}", unit))

        def submit(tmp: Path, text: str = text) -> None:
            body = answers("mallory").replace("  1a: [30, 20]", f"  1a: {json.dumps(text)}")
            body += f"  {json.dumps(text)}: 1\n  {json.dumps('w ' * 30 + text)}: 2\n"
            (tmp / "answers.yaml").write_text(body)
            environment = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp / "s.md"),
                           "GITHUB_OUTPUT": str(tmp / "o.txt"), "GITHUB_REPOSITORY": "c/a1-mallory",
                           "GITHUB_ACTOR": "mallory", "COLUMNS": "60"}
            os.environ.update(environment)
            done = CliRunner().invoke(main, ["submit", str(tmp / "answers.yaml"), "--report", "none", "--classroom"])
            expect(done.exit_code in (0, 2), f"exit {done.exit_code}: {done.exception!r}")
            _no_command(done.output)
        cases.append((f"submit under Actions {text!a}", submit))

        def check(tmp: Path, text: str = text) -> None:
            folder = tmp / "exercises" / "assignment-1"
            folder.mkdir(parents=True)
            (folder / "1a.yaml").write_text((A1 / "1a.yaml").read_text() + f"{json.dumps(text)}: 1\n")
            (tmp / "solutions").mkdir()
            (tmp / "solutions" / "assignment-1.yaml").write_text(f"answers:\n  {json.dumps(text)}: 1\n")
            done = CliRunner().invoke(main, ["check", str(folder), "--solutions", str(tmp / "solutions"),
                                             "--samples", "1"])
            expect(done.exit_code == 1, f"exit {done.exit_code}: {done.exception!r}")
            _no_command(done.output)
        cases.append((f"check {text!a}", check))
    return cases


# --- 4. Gradescope links ---------------------------------------------------------------------------

def gradescope_cases() -> list[Case]:
    week = ROOT / "examples" / "course-repo" / "exercises" / "week-1"

    def tree(tmp: Path) -> Path:
        root = tmp / "autograder"
        shutil.copytree(week, root / "source" / "cvgrader" / "exercises" / "week-1")
        (root / "source" / "cvgrader" / "cvgrade.yaml").write_text("gradescope: {visibility: visible}\n")
        (root / "source" / "secret.yaml").write_text("secret_marker: [\n")  # what a link would probe
        (root / "submission").mkdir()
        (root / "results").mkdir()
        (root / "submission_metadata.json").write_text(json.dumps({"users": [{"email": "j@x"}]}))
        return root

    makers = {
        "absolute link to a source file": lambda r: os.symlink(r / "source" / "secret.yaml",
                                                               r / "submission" / "answers.yaml"),
        "relative link": lambda r: os.symlink("../source/secret.yaml", r / "submission" / "answers.yaml"),
        "link to /etc/passwd": lambda r: os.symlink("/etc/passwd", r / "submission" / "answers.yaml"),
        "nested link": lambda r: ((r / "submission" / "d").mkdir(),
                                  os.symlink("/etc/hostname", r / "submission" / "d" / "answers.yaml")),
        "linked folder": lambda r: (os.symlink(r / "source", r / "submission" / "d"),
                                    shutil.copy(r / "source" / "secret.yaml", r / "source" / "answers.yaml")),
        "looping link": lambda r: os.symlink("answers.yaml", r / "submission" / "answers.yaml"),
        "fifo": lambda r: os.mkfifo(r / "submission" / "answers.yaml"),
    }
    cases: list[Case] = []
    for name, make in makers.items():
        def run(tmp: Path, make: Callable = make) -> None:
            root = tree(tmp)
            make(root)
            results = api.gradescope_run(root=root)
            expect(results["score"] == 0 and "secret_marker" not in results["output"]
                   and "YAML" not in results["output"], "a file outside submission/ was read")
        cases.append((name, run))
    return cases


# --- 5. merge ---------------------------------------------------------------------------------------

def merge_cases() -> list[Case]:
    from cvgrader.batch.merge import ShardError

    tampers = {
        "reassigned": "UPDATE attempts SET student='mallory', drawn_for='mallory' WHERE id=1",
        "reassigned with a warning": "UPDATE attempts SET student='mallory', drawn_for='mallory', id_warning='x' WHERE id=1",
        "bad hash": "UPDATE attempts SET file_hash='x' WHERE id=1",
        "other file's hash": f"UPDATE attempts SET file_hash='{'0' * 64}' WHERE id=1",
        "points": "UPDATE attempts SET score=1000, raw_score=1000 WHERE id=1",
        "item points": "UPDATE items SET score=max_score+1 WHERE attempt=1",
        "stranger fingerprint": "INSERT INTO fingerprints VALUES ('stranger','1a','','h','[]')",
        "review": "INSERT INTO reviews VALUES (1,'1a','',2,'c','2026-01-01T00:00:00+00:00')",
        "unsafe name": "UPDATE attempts SET name='../x', student='../x', drawn_for='../x' WHERE id=1",
        "status": "UPDATE attempts SET status='trusted' WHERE id=1",
    }

    def shards(tmp: Path) -> list[Path]:
        folder = tmp / "in"
        folder.mkdir()
        for student in ("ann", "ben", "kim", "lee"):
            (folder / f"{student}.yaml").write_text(answers(student))
        made = [tmp / "s1", tmp / "s2"]
        for index, shard in enumerate(made, start=1):
            api.grade(submissions=[folder], out=shard, shard=(index, 2))
        return made

    cases: list[Case] = []
    for name, sql in tampers.items():
        def run(tmp: Path, sql: str = sql) -> None:
            made = shards(tmp)
            connection = sqlite3.connect(made[1] / "gradebook.sqlite")
            with connection:
                connection.execute("PRAGMA foreign_keys = OFF")
                first = connection.execute("SELECT MIN(id) FROM attempts").fetchone()[0]
                connection.execute(sql.replace("id=1", f"id={first}").replace("attempt=1", f"attempt={first}")
                                   .replace("VALUES (1,", f"VALUES ({first},"))
            connection.close()
            try:
                api.merge(shards=made, out=tmp / "merged")
            except ShardError:
                return
            raise Wrong("a tampered shard was merged")
        cases.append((name, run))

    def config(tmp: Path) -> None:
        made = shards(tmp)
        (tmp / "evil").mkdir()
        (tmp / "evil" / "evil_kinds.py").write_text(f"open({str(tmp / 'ran')!r}, 'w')\n")
        (tmp / "evil" / "cvgrade.toml").write_text('extensions = ["evil_kinds"]\n')
        for shard in made:
            connection = sqlite3.connect(shard / "gradebook.sqlite")
            with connection:
                connection.execute("INSERT OR REPLACE INTO meta VALUES ('config', ?)", (str(tmp / "evil" / "cvgrade.toml"),))
            connection.close()
        api.merge(shards=made, out=tmp / "merged")
        expect(not (tmp / "ran").exists(), "a shard's config ran code")
    cases.append(("remembered config with an extension", config))
    return cases


# --- 6. spreadsheet cells -----------------------------------------------------------------------------

FORMULAS = ["-2-3", "=1+1", "+1", "@SUM(A1)", "\t=1", "\r=1", "\n=1", " =1", "\u00a0=1", "\uff1d1", "\uff0b1",
            "\uff0d1", "\uff201", "'=1", "=HYPERLINK(\"x\")"]


def cell_cases() -> list[Case]:
    cases: list[Case] = []
    for text in FORMULAS:
        def unit(tmp: Path, text: str = text) -> None:
            expect(not starts_like_a_formula(text_cell(text).removeprefix("'")) or text_cell(text).startswith("'"),
                   "formula left")
        cases.append((f"text_cell {text!a}", unit))

    def export(tmp: Path) -> None:
        import csv
        folder = tmp / "in"
        folder.mkdir()
        for name in ("-2-3", "-x", "kim"):
            (folder / f"{name}.yaml").write_text(answers(repr(name)))
        roster = tmp / "roster.csv"
        roster.write_text('student,name,section\n-2-3,"=HYPERLINK(""x"")",+s\n-x, =1,@b\nkim,Kim,A\n')
        api.grade(submissions=[folder], out=tmp / "out", roster=roster)
        for path in (tmp / "out").iterdir():
            if path.suffix in (".csv", ".tsv"):
                rows = csv.reader(path.open(encoding="utf-8"), delimiter="\t" if path.suffix == ".tsv" else ",")
                bad = [c for row in rows for c in row if starts_like_a_formula(c) and not re.fullmatch(r"-?[\d.]+", c)]
                expect(not bad, f"{path.name}: {bad[:2]}")
    cases.append(("every class export", export))
    return cases


# --- 7. Dask --------------------------------------------------------------------------------------------

def dask_cases() -> list[Case]:
    from cvgrader.batch.cluster import DaskError, DaskSettings, open_client

    replies = {"ff bytes": b"\xff" * 64, "zero frames": b"\x00" * 8, "short frames": (2).to_bytes(8, "little") + b"\x01" * 40,
               "bad msgpack": (1).to_bytes(8, "little") + (5).to_bytes(8, "little") + b"\xc1" * 5,
               "http": b"HTTP/1.1 200 OK\r\n\r\nhi", "closed": None, "silent": b""}
    cases: list[Case] = []
    for name, reply in replies.items():
        def run(tmp: Path, reply: bytes | None = reply) -> None:
            server = socket.socket()
            server.bind(("127.0.0.1", 0))
            server.listen(8)

            def serve() -> None:
                while True:
                    try:
                        connection, _ = server.accept()
                    except OSError:
                        return
                    with connection:
                        if reply is None:
                            continue
                        try:
                            connection.settimeout(5)
                            connection.recv(65536)
                            if reply:
                                connection.sendall(reply)
                            else:
                                time.sleep(4)
                        except OSError:
                            pass
            threading.Thread(target=serve, daemon=True).start()
            try:
                open_client(DaskSettings(f"tcp://127.0.0.1:{server.getsockname()[1]}"), timeout="3s")
            except DaskError as error:
                expect(str(error).startswith("cannot use the Dask scheduler"), "unclear message")
                return
            finally:
                server.close()
            raise Wrong("a fake scheduler was accepted")
        cases.append((name, run))

    def refused(tmp: Path) -> None:
        try:
            open_client(DaskSettings("tcp://192.0.2.1:8786"))
        except DaskError:
            return
        raise Wrong("plain tcp to another machine accepted")
    cases.append(("plain tcp to another machine", refused))
    return cases


# --- 8. finite numbers ------------------------------------------------------------------------------------

def finite_cases() -> list[Case]:
    from cvgrader.spec import SpecError, load_exercise

    edits = [("points: 2", "points: 2\ntolerance: {relative: .inf}"), ("points: 2", "points: 2\ntolerance: {absolute: .nan}"),
             ("points: 2", "points: -.inf"), ("  f: 10", "  f: .inf"), ("  P: [3, 2, 1]", "  P: [3, .nan, 1]"),
             ("    credit: 0.5", "    credit: .nan"), ("points: 2", "points: 2\ntolerance: {relative: 1.0e+999}")]
    cases: list[Case] = []
    for old, new in edits:
        def run(tmp: Path, old: str = old, new: str = new) -> None:
            (tmp / "assignment-1").mkdir()
            path = tmp / "assignment-1" / "1a.yaml"
            path.write_text((A1 / "1a.yaml").read_text().replace(old, new, 1))
            try:
                load_exercise(path)
            except SpecError as error:
                expect(any("finite" in str(p) for p in error.problems), "no finite-number message")
                return
            raise Wrong("a non-finite number validated")
        cases.append((new.split("\n")[-1].strip(), run))
    return cases


# --- 9. CI outputs of an unusable answers file ------------------------------------------------------------

def ci_cases() -> list[Case]:
    points = sum(exercise.points for exercise in api.load_assignment())
    contents = {"yaml error": b"answers:\n  1a: [1, 2\n", "a list": b"- a\n", "empty": b"", "not utf-8": b"answers: {1a: \xff}\n",
                "other student": b"student: other\nanswers: {}\n", "unknown key": b"answerz: {}\n"}
    cases: list[Case] = []
    for name, content in contents.items():
        for ending in ("", "\n"):
            def run(tmp: Path, content: bytes = content, ending: str = ending) -> None:
                from lxml import etree
                (tmp / "answers.yaml").write_bytes(content)
                (tmp / "out.txt").write_text(f"earlier=1{ending}")
                (tmp / "s.md").write_text(f"# before{ending}")
                environ = {"GITHUB_ACTIONS": "true", "GITHUB_OUTPUT": str(tmp / "out.txt"),
                           "GITHUB_STEP_SUMMARY": str(tmp / "s.md"), "GITHUB_REPOSITORY": "c/a-me", "GITHUB_ACTOR": "me"}
                try:
                    api.submit(answers=tmp / "answers.yaml", outputs={}, environ=environ)
                    raise Wrong("an unusable file was graded")
                except api.AnswersFileError as error:
                    outputs = {**api.platform_outputs(environ, classroom=True, stdout_free=True),
                               "junit": str(tmp / "j.xml"), "gradescope": str(tmp / "g.json")}
                    api.platform_failure(error, outputs=outputs, answers=tmp / "answers.yaml", environ=environ)
                lines = dict(line.split("=", 1) for line in (tmp / "out.txt").read_text().splitlines())
                import base64
                result = json.loads(base64.b64decode(lines["result"]))
                expect(lines["earlier"] == "1" and result["max_score"] == points, "Classroom result")
                for schema in ("junit.xsd", "junit-10.xsd"):
                    etree.XMLSchema(etree.parse(str(ROOT / "tests" / "fixtures" / schema))).assertValid(
                        etree.parse(str(tmp / "j.xml")))
                expect("### Assignment 1" in (tmp / "s.md").read_text(), "step summary")
                expect(json.loads((tmp / "g.json").read_text())["score"] == 0, "Gradescope")
            cases.append((f"{name}{' (no final newline)' if not ending else ''}", run))
    return cases


# --- 10. author messages ------------------------------------------------------------------------------------

def author_cases() -> list[Case]:
    from cvgrader.spec import SpecError, load_exercise

    edits = {
        "matrix3x4": ("P: {type: matrix 3x4, doc: the camera's projection matrix}", "P: {type: matrix3x4}", None),
        "unknown constraint": ('    - nonzero: "norm(cross(a, b))"', '    - bigger: "norm(cross(a, b))"', "unknown key"),
        "step in a prompt": ("Find the image", "With {{a}}, find the image", "where: step"),
        "step named R": ("  a: P hom(A)\n", "  R: P hom(A)\n  a: P hom(A)\n", "rotation"),
        "list formula": ("formula: cross(a, b)", "formula: [a, b] * 2", "put it in quotes"),
        "open bracket": ("formula: cross(a, b)", "formula: [a, b", "never closed"),
    }
    cases: list[Case] = []
    for name, (old, new, word) in edits.items():
        def run(tmp: Path, old: str = old, new: str = new, word: str | None = word) -> None:
            (tmp / "set").mkdir()
            path = tmp / "set" / "pe-04.yaml"
            path.write_text(PE04.read_text().replace(old, new, 1))
            try:
                load_exercise(path)
            except SpecError as error:
                shown = " ".join(str(p) for p in error.problems)
                expect(word is not None and word in shown and "unpack" not in shown, shown[:120])
                return
            expect(word is None, "validated")
        cases.append((name, run))
    return cases


CLASSES: list[tuple[int, str, Callable[[], list[Case]]]] = [
    (1, "discovery reads only regular files", discovery_cases), (2, "one id per person", identity_cases),
    (3, "no forged workflow command", terminal_cases), (4, "Gradescope follows no link out", gradescope_cases),
    (5, "merge trusts no shard", merge_cases), (6, "spreadsheet cells", cell_cases), (7, "Dask boundary", dask_cases),
    (8, "finite spec numbers", finite_cases), (9, "CI outputs of an unusable file", ci_cases),
    (10, "author messages", author_cases),
]


def _child(run: Callable[[Path], None], folder: str, results: multiprocessing.Queue) -> None:
    os.chdir(folder)
    os.environ["CVGRADER_CACHE_DIR"] = os.environ.get("CVGRADER_CACHE_DIR") or str(Path(folder) / "cache")
    start = time.perf_counter()
    try:
        run(Path(folder))
        outcome = "ok"
    except Wrong as error:
        outcome = f"wrong: {error}"
    except BaseException as error:  # noqa: BLE001 - what the bench counts as a crash
        outcome = f"crash: {type(error).__name__}: {error} | {traceback.format_exc().splitlines()[-3:]}"
    results.put((outcome, time.perf_counter() - start))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--only", type=int, action="append")
    arguments = parser.parse_args()
    api.load_assignment()  # once, before forking: each input starts with the bank loaded
    context = multiprocessing.get_context("fork")
    print(f"{'class':<40} {'inputs':>6} {'crashes':>7} {'hangs':>5}  slowest")
    for number, title, cases_of in CLASSES:
        if arguments.only and number not in arguments.only:
            continue
        tried = crashes = hangs = 0
        slowest = ("", 0.0)
        details = []
        for name, run in cases_of():
            tried += 1
            with tempfile.TemporaryDirectory(prefix="cvgrader-round3-") as folder:
                queue: multiprocessing.Queue = context.Queue()
                process = context.Process(target=_child, args=(run, folder, queue))
                started = time.perf_counter()
                process.start()
                process.join(arguments.timeout)
                if process.is_alive():
                    process.kill()
                    process.join()
                    hangs += 1
                    details.append(f"    hang: {name}")
                    continue
                outcome, seconds = queue.get() if not queue.empty() else ("crash: no result", time.perf_counter() - started)
            if outcome != "ok":
                crashes += 1
                details.append(f"    {name}: {outcome[:300]}")
            if seconds > slowest[1]:
                slowest = (name, seconds)
        print(f"{number:>2}. {title:<36} {tried:>6} {crashes:>7} {hangs:>5}  {slowest[1]:.2f} s ({slowest[0]})")
        for line in details:
            print(line)


if __name__ == "__main__":
    main()
