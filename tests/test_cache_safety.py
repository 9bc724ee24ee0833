"""A planted or damaged cache file runs no code and breaks no run: it is ignored, and a damaged one rewritten.

Entries are signed with a key kept outside the cache folder, so a file cvgrader did not write is a miss
before it is unpickled; the tests that plant a signed file show what the restricted unpickler alone does.
"""

from __future__ import annotations

import io
import json
import marshal
import os
import pickle
import random
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import sympy
import yaml
from jinja2 import FileSystemBytecodeCache
from jinja2.bccache import Bucket, bc_magic

from cvgrader import api
from cvgrader.spec import cache as bankcache
from cvgrader.spec.bank import fingerprint
from cvgrader.io import cachedir
from cvgrader.io import paths
from cvgrader.outputs.report import html
from cvgrader.core.results import Status

POSIX = pytest.mark.skipif(not hasattr(os, "getuid"), reason="POSIX owners and modes")
SPECS = ("1a", "2a", "2c", "3b")  # a small bank: numbers, a surd, a product of matrix symbols
SRC = Path(api.__file__).resolve().parents[2]


@pytest.fixture()
def bank(tmp_path: Path) -> Path:
    folder = tmp_path / "bank"
    folder.mkdir()
    for spec in SPECS:
        shutil.copy(paths.assignment_dir() / f"{spec}.yaml", folder)
    key = yaml.safe_load((paths.bundled("solutions") / "assignment-1.yaml").read_text(encoding="utf-8"))
    answers = {"student": "answer-key", "answers": {spec: key["answers"][spec] for spec in SPECS}}
    (tmp_path / "answers.yaml").write_text(yaml.safe_dump(answers), encoding="utf-8")
    return folder


@pytest.fixture()
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("CVGRADER_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("CVGRADER_NO_CACHE", raising=False)
    return tmp_path / "cache"


def graded_right(bank: Path) -> bool:
    """Whether the key's answers for the bank grade all correct, with the report written.

    Each call starts like a new process: the report's template environment, which a class's batch
    shares in memory, is built afresh, so its compiled code comes from the cache folder."""

    report = bank.parent / "report.html"
    graded = api.submit(answers=bank.parent / "answers.yaml", exercises=bank, outputs={"html": report})
    return report.stat().st_size > 1000 and [item.status for item in graded.items] == [Status.CORRECT] * len(SPECS)


def entry(bank: Path, cache: Path) -> Path:
    return cache / f"{fingerprint(bank)}.pickle"


def plant(path: Path, payload: bytes, *, signed: bool) -> None:
    """Put `payload` at `path` as an attacker without the key can (unsigned), or as one with it (signed)."""
    if signed:
        cachedir.write(path, payload)
    else:
        path.write_bytes(payload)
        path.chmod(0o600)


class _Call:
    """Pickles as a call of `function` with `args`: what an attacker's pickle does."""

    def __init__(self, function, *args):
        self.function, self.args = function, args

    def __reduce__(self):
        return self.function, self.args


def _string(text: str) -> bytes:
    data = text.encode()
    return b"\x8c" + bytes([len(data)]) + data  # SHORT_BINUNICODE


def dotted_global_call(module: str, name: str, argument: str) -> bytes:
    """A pickle calling module.name(argument), where name may hold dots, as protocol 4 allows."""
    return b"\x80\x04" + _string(module) + _string(name) + b"\x93" + _string(argument) + b"\x85R."


def planted(kind: str, marker: Path) -> bytes:
    """A pickle whose unpickling by pickle.loads creates `marker`."""
    if kind == "os.system":
        return pickle.dumps([_Call(os.system, f"touch '{marker}'")])
    if kind == "builtins.open":
        return pickle.dumps([_Call(open, str(marker), "w")])
    if kind == "sympify":  # a SymPy function class given a string runs it as Python
        return pickle.dumps([_Call(sympy.sin, f"__import__('pathlib').Path({str(marker)!r}).touch() or 0")])
    assert kind == "re-exported"  # os.system reached through a cvgrader module that imports os
    return dotted_global_call("cvgrader.io.cachedir", "os.system", f"touch '{marker}'")


def assert_would_run(payload: bytes, marker: Path) -> None:
    """The payload is a real attack: plain pickle runs it."""
    pickle.loads(payload)
    assert marker.exists()
    marker.unlink()


# A folder that is not the user's own -------------------------------------------------------------

@POSIX
@pytest.mark.parametrize("mode", [0o777, 0o770, 0o722], ids=oct)
def test_a_pickle_planted_in_a_folder_others_can_write_is_ignored(bank, cache, tmp_path, capsys, mode):
    marker = tmp_path / "marker"
    payload = planted("builtins.open", marker)
    assert_would_run(payload, marker)
    cache.mkdir()
    cache.chmod(mode)
    entry(bank, cache).write_bytes(payload)

    assert graded_right(bank)
    assert bankcache.load(fingerprint(bank)) is None
    assert not marker.exists()
    assert entry(bank, cache).read_bytes() == payload  # not read, and not written either
    assert list(cache.iterdir()) == [entry(bank, cache)]  # no templates/ folder made in it
    warning = capsys.readouterr().err.strip().splitlines()
    assert len(warning) == 1 and "written by other users" in warning[0] and "CVGRADER_CACHE_DIR" in warning[0]


@POSIX
def test_a_pickle_planted_in_a_folder_of_another_user_is_ignored(bank, cache, tmp_path, capsys, monkeypatch):
    marker = tmp_path / "marker"
    payload = planted("builtins.open", marker)
    assert_would_run(payload, marker)
    cache.mkdir(mode=0o700)
    entry(bank, cache).write_bytes(payload)
    me = os.getuid()
    monkeypatch.setattr(os, "getuid", lambda: me + 1)  # the folder is now someone else's

    assert graded_right(bank)
    assert not marker.exists()
    assert entry(bank, cache).read_bytes() == payload
    assert "belongs to another user" in capsys.readouterr().err


@POSIX
def test_a_file_others_can_write_in_a_safe_folder_is_not_read_and_is_replaced(bank, cache, tmp_path):
    marker = tmp_path / "marker"
    payload = planted("builtins.open", marker)
    cache.mkdir(mode=0o700)
    entry(bank, cache).write_bytes(payload)
    entry(bank, cache).chmod(0o666)

    assert bankcache.load(fingerprint(bank)) is None
    assert graded_right(bank)
    assert not marker.exists()
    assert entry(bank, cache).stat().st_mode & 0o077 == 0
    assert bankcache.load(fingerprint(bank)) is not None


def test_a_cache_path_that_is_a_file_turns_caching_off_with_one_warning(bank, cache, capsys):
    cache.write_text("not a folder", encoding="utf-8")
    assert graded_right(bank)
    assert cache.read_text(encoding="utf-8") == "not a folder"
    warning = capsys.readouterr().err.strip().splitlines()
    assert len(warning) == 1 and "is not a folder" in warning[0]


@POSIX
def test_a_symlink_is_judged_by_the_folder_it_points_to(cache, tmp_path):
    shared = tmp_path / "shared"
    shared.mkdir()
    shared.chmod(0o777)
    cache.symlink_to(shared)
    assert cachedir.cache_dir() is None
    shared.chmod(0o700)
    assert cachedir.cache_dir() == shared.resolve()


@POSIX
def test_the_default_folder_is_the_platform_cache_folder_made_private(tmp_path, monkeypatch):
    platformdirs = pytest.importorskip("platformdirs")
    monkeypatch.delenv("CVGRADER_CACHE_DIR", raising=False)
    monkeypatch.delenv("CVGRADER_NO_CACHE", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    found = cachedir.cache_dir()
    assert found == Path(platformdirs.user_cache_dir("cvgrader", appauthor=False)).resolve()
    assert found.is_relative_to(tmp_path.resolve())
    assert found.stat().st_mode & 0o777 == 0o700


def test_without_posix_owners_the_folder_is_used_and_the_unpickler_still_guards(bank, cache, tmp_path, monkeypatch):
    monkeypatch.delattr(os, "getuid", raising=False)  # as on Windows
    cache.mkdir()
    marker = tmp_path / "marker"
    plant(entry(bank, cache), planted("builtins.open", marker), signed=True)
    assert cachedir.cache_dir() == cache.resolve()
    assert graded_right(bank)
    assert not marker.exists()
    assert bankcache.load(fingerprint(bank)) is not None


# A folder that passes the checks: the restricted unpickler ---------------------------------------

@pytest.mark.parametrize("signed", [False, True], ids=["unsigned", "signed"])
@pytest.mark.parametrize("kind", [
    pytest.param("os.system", marks=POSIX), "builtins.open", "sympify", pytest.param("re-exported", marks=POSIX)])
def test_a_planted_pickle_in_a_safe_folder_is_refused_and_replaced(bank, cache, tmp_path, kind, signed):
    marker = tmp_path / "marker"
    payload = planted(kind, marker)
    assert_would_run(payload, marker)
    cache.mkdir(mode=0o700)
    plant(entry(bank, cache), payload, signed=signed)

    assert bankcache.load(fingerprint(bank)) is None
    assert graded_right(bank)
    assert not marker.exists()
    assert bankcache.load(fingerprint(bank)) is not None  # the next store rewrote the entry


# Damaged entries ----------------------------------------------------------------------------------

def _sympy_call(module: str, name: str) -> bytes:
    # memo 0 holds bankcache._sympy_from; memo 1 the value built last, which becomes the argument
    return b"h\x00(" + _string("call") + _string(module) + _string(name) + b"(h\x01ttR"


def _deep_tuple_then_set(depth: int) -> bytes:
    """A pickle in the cache's own SymPy records: a Tuple nested `depth` deep, then a set of it (hashing recurses)."""
    out = b"\x80\x04" + _string("cvgrader.spec.cache") + _string("_sympy_from") + b"\x93q\x000"
    out += b"h\x00(" + _string("symbol") + _string("x") + b"}tRq\x010"
    out += (_sympy_call("sympy.core.containers", "Tuple") + b"q\x010") * depth
    return out + _sympy_call("sympy.sets.sets", "FiniteSet") + b"."


class _WrongKindPickler(bankcache._Pickler):
    def persistent_id(self, obj):
        found = super().persistent_id(obj)
        return None if found is None else ("kind", "no_such_kind")


def damaged(kind: str, good: bytes) -> bytes:
    if kind == "truncated":
        return good[: len(good) // 2]
    if kind == "garbage":
        return random.Random(8).randbytes(4096)
    if kind == "OverflowError":  # a string of 2**63 bytes
        return b"\x80\x05\x8d" + (2**63).to_bytes(8, "little") + b"x."
    if kind == "RecursionError":
        return _deep_tuple_then_set(3 * sys.getrecursionlimit())
    if kind == "unknown kind":
        return _rewritten_with(_WrongKindPickler, good)
    shapes = {"a dict": {"a": 1}, "pairs": [(1, 2)], "wrong triples": [("2a", None, None)], "empty": []}
    return pickle.dumps(shapes[kind])


def _rewritten_with(pickler: type[pickle.Pickler], good: bytes) -> bytes:
    buffer = io.BytesIO()
    pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL).dump(bankcache._Unpickler(io.BytesIO(good)).load())
    return buffer.getvalue()


PREMISES = {"OverflowError": OverflowError, "RecursionError": RecursionError}


@pytest.mark.parametrize("kind", ["truncated", "garbage", "OverflowError", "RecursionError", "unknown kind",
                                  "a dict", "pairs", "wrong triples", "empty"])
def test_a_damaged_entry_is_a_miss_and_is_rewritten(bank, cache, kind):
    api.load_assignment(exercises=bank)
    good = cachedir.read(entry(bank, cache))
    assert good is not None
    bad = damaged(kind, good)
    if kind in PREMISES:
        with pytest.raises(PREMISES[kind]):
            pickle.loads(bad)
    plant(entry(bank, cache), bad, signed=True)  # signed, so that the unpickler meets it

    assert bankcache.load(fingerprint(bank)) is None
    assert graded_right(bank)
    assert cachedir.read(entry(bank, cache)) == good
    assert bankcache.load(fingerprint(bank)) is not None


@pytest.mark.parametrize("damage", ["cut short", "one bit flipped", "signature only", "empty", "another key"])
def test_an_entry_not_signed_with_the_users_key_is_never_unpickled(bank, cache, monkeypatch, tmp_path, damage):
    api.load_assignment(exercises=bank)
    signed = entry(bank, cache).read_bytes()
    if damage == "another key":  # e.g. a cache folder restored from another machine's or account's run
        with monkeypatch.context() as elsewhere:
            elsewhere.setenv("XDG_DATA_HOME", str(tmp_path / "elsewhere"))
            cachedir.write(entry(bank, cache), signed[32:])
        bad = entry(bank, cache).read_bytes()
        assert bad != signed and bad[32:] == signed[32:]  # the same bank, signed with the other key
    else:
        middle = len(signed) // 2
        flipped = signed[:middle] + bytes([signed[middle] ^ 1]) + signed[middle + 1:]
        bad = {"cut short": signed[:-1], "one bit flipped": flipped, "signature only": signed[:32], "empty": b""}[damage]
    plant(entry(bank, cache), bad, signed=False)
    unpickled = []
    with monkeypatch.context() as spy:
        spy.setattr(bankcache._Unpickler, "load", lambda self: unpickled.append(self) or [])
        assert bankcache.load(fingerprint(bank)) is None
    assert unpickled == []
    assert graded_right(bank)
    assert entry(bank, cache).read_bytes() == signed  # rewritten, signed again with the user's key


DEEP = 150_000


def deep_dict_key() -> bytes:
    """150 KB: an empty dict given a 150,000-deep nested tuple as a key; hashing it recurses in C."""
    return b"\x80\x04}" + b")" + b"\x85" * DEEP + b"Ns."


@pytest.mark.slow
def test_a_deep_pickle_planted_in_a_safe_folder_is_a_miss_not_a_crash(bank, cache, tmp_path):
    payload = deep_dict_key()
    assert len(payload) > DEEP
    # The premise, in a process of its own: plain pickle does not survive this file (CPython 3.11
    # segfaults; a version that bounds its C recursion raises instead).
    premise = subprocess.run([sys.executable, "-c", "import pickle, sys; pickle.loads(sys.stdin.buffer.read())"],
                             input=payload, capture_output=True, check=False)
    assert premise.returncode != 0
    api.load_assignment(exercises=bank)
    command = [sys.executable, "-m", "cvgrader", "submit", str(tmp_path / "answers.yaml"), "--exercises", str(bank),
               "--report", "none", "--json", "-"]
    env = {**os.environ, "PYTHONPATH": str(SRC)}
    alone = subprocess.run(command, env=env, cwd=tmp_path, capture_output=True, text=True, check=False)
    assert alone.returncode == 0, alone.stderr
    plant(entry(bank, cache), payload, signed=False)

    # In a process of its own, so that a crash fails this test instead of killing pytest.
    planted_run = subprocess.run(command, env=env, cwd=tmp_path, capture_output=True, text=True, check=False)
    assert planted_run.returncode == 0, (planted_run.returncode, planted_run.stderr)
    assert json.loads(planted_run.stdout) == json.loads(alone.stdout)
    assert {item["status"] for item in json.loads(planted_run.stdout)["items"]} == {"correct"}
    assert cachedir.read(entry(bank, cache)) is not None  # the miss was rewritten, and signed
    assert bankcache.load(fingerprint(bank)) is not None


# The key ----------------------------------------------------------------------------------------

def key_path() -> Path:
    return Path(os.environ["XDG_DATA_HOME"]) / "cvgrader" / cachedir.KEY_FILE


@POSIX
def test_the_key_is_made_private_outside_the_cache_folder(bank, cache):
    assert not key_path().exists()
    api.load_assignment(exercises=bank)
    key = key_path()
    assert key.stat().st_mode & 0o777 == 0o600 and key.parent.stat().st_mode & 0o777 == 0o700
    assert len(key.read_bytes()) == 32
    assert not key.is_relative_to(cache) and not list(cache.rglob(cachedir.KEY_FILE))
    assert cachedir.signing_key() == key.read_bytes()


@POSIX
@pytest.mark.parametrize("fault", ["readable by others", "writable by others", "too short", "a symlink"])
def test_a_key_others_could_know_or_a_damaged_one_is_replaced_and_old_entries_miss(bank, cache, tmp_path, fault):
    api.load_assignment(exercises=bank)
    key = key_path()
    old = key.read_bytes()
    if fault == "readable by others":
        key.chmod(0o644)
    elif fault == "writable by others":
        key.chmod(0o622)
    elif fault == "too short":
        key.write_bytes(old[:16])
    else:
        elsewhere = tmp_path / "known.key"
        elsewhere.write_bytes(old)
        elsewhere.chmod(0o600)
        key.unlink()
        key.symlink_to(elsewhere)

    assert bankcache.load(fingerprint(bank)) is None  # signed with a key that may be known: not trusted
    assert key.is_file() and not key.is_symlink() and key.stat().st_mode & 0o777 == 0o600
    assert key.read_bytes() != old and len(key.read_bytes()) == 32
    assert graded_right(bank)
    assert bankcache.load(fingerprint(bank)) is not None


@POSIX
def test_a_key_folder_others_can_write_turns_the_cache_off_with_one_warning(bank, cache, capsys):
    folder = key_path().parent
    folder.mkdir(parents=True, mode=0o700)
    folder.chmod(0o777)
    assert graded_right(bank)
    assert bankcache.load(fingerprint(bank)) is None
    assert not key_path().exists() and not list(cache.glob("*.pickle"))
    warning = capsys.readouterr().err.strip().splitlines()
    assert len(warning) == 1 and "cache key's folder" in warning[0] and "can be written by other users" in warning[0]


@pytest.mark.skipif(sys.platform != "linux", reason="address-space limit as Linux enforces it")
def test_an_entry_that_makes_pickle_run_out_of_memory_is_a_miss(bank, cache):
    resource = pytest.importorskip("resource")
    # Storing at memo index 2**32 - 1 makes the unpickler ask for a 64 GiB memo table; under an
    # address-space limit the allocation fails at once instead of touching memory.
    bad = b"\x80\x04N" + b"r" + (2**32 - 1).to_bytes(4, "little") + b"."
    api.load_assignment(exercises=bank)
    plant(entry(bank, cache), bad, signed=True)
    used = next(int(line.split()[1]) * 1024 for line in open("/proc/self/status") if line.startswith("VmSize"))
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = used + 4 * 2**30
    if hard != resource.RLIM_INFINITY and hard < limit:
        pytest.skip("the address-space limit is already lower than this test needs")
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    try:
        with pytest.raises(MemoryError):
            pickle.loads(bad)
        missed = bankcache.load(fingerprint(bank)) is None
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    assert missed
    assert graded_right(bank)
    assert bankcache.load(fingerprint(bank)) is not None


def test_a_folder_where_an_entry_belongs_is_a_miss_and_is_replaced(bank, cache):
    cache.mkdir(mode=0o700)
    entry(bank, cache).mkdir()
    assert bankcache.load(fingerprint(bank)) is None
    assert graded_right(bank)
    assert entry(bank, cache).is_file()
    assert bankcache.load(fingerprint(bank)) is not None


# The report's Jinja bytecode cache ----------------------------------------------------------------

def header_length(bytecode: bytes) -> int:
    """Where the code starts in a Jinja bytecode file: after the magic and the pickled source checksum."""
    checksum = pickle.loads(bytecode[len(bc_magic):])
    return len(bc_magic) + len(pickle.dumps(checksum, 2))


def template_bucket() -> tuple[html._CheckedBytecodeCache, Bucket]:
    env = html.environment(None)
    source, filename, _ = env.loader.get_source(env, html.TEMPLATE)
    return env.bytecode_cache, env.bytecode_cache.get_bucket(env, html.TEMPLATE, filename, source)


def test_the_report_template_is_served_from_the_bytecode_cache(bank, cache):
    assert graded_right(bank)
    _, bucket = template_bucket()
    assert bucket.code is not None


@pytest.mark.parametrize("damage", ["cut after the magic", "cut after the header", "cut in the code", "garbage"])
def test_damaged_template_bytecode_is_a_miss_and_is_rewritten(bank, cache, damage):
    assert graded_right(bank)
    first = (bank.parent / "report.html").read_text(encoding="utf-8")
    [compiled] = list((cache / "templates").iterdir())
    signed = compiled.read_bytes()
    good = cachedir.read(compiled)
    header = header_length(good)
    bad = {"cut after the magic": good[:len(bc_magic)], "cut after the header": good[:header],
           "cut in the code": good[:header + 40], "garbage": random.Random(12).randbytes(2048)}[damage]
    if damage == "cut after the magic":  # stock Jinja fails on this file in every later run
        with pytest.raises(EOFError):
            template_bucket()[1].bytecode_from_string(bad)
    plant(compiled, bad, signed=True)  # signed, so that the checks after the signature meet it

    assert graded_right(bank)
    assert (bank.parent / "report.html").read_text(encoding="utf-8") == first
    assert compiled.read_bytes() == signed
    assert marshal.loads(good[header:]) is not None


def test_template_bytecode_planted_unsigned_in_a_safe_folder_is_not_run(bank, cache, tmp_path):
    assert graded_right(bank)
    [compiled] = list((cache / "templates").iterdir())
    signed = compiled.read_bytes()
    good = cachedir.read(compiled)
    marker = tmp_path / "marker"
    code = compile(f"open({str(marker)!r}, 'w').close()", "planted", "exec")
    payload = good[:header_length(good)] + marshal.dumps(code)
    # The premise: stock Jinja, given this file, runs it as the template's code.
    env = html.environment(None)
    source, filename, _ = env.loader.get_source(env, html.TEMPLATE)
    stock = FileSystemBytecodeCache(str(tmp_path / "stock"))
    (tmp_path / "stock").mkdir()
    bucket = stock.get_bucket(env, html.TEMPLATE, filename, source)
    Path(stock._get_cache_filename(bucket)).write_bytes(payload)
    stock.load_bytecode(bucket)
    exec(bucket.code, {})
    assert marker.exists()
    marker.unlink()
    plant(compiled, payload, signed=False)

    assert graded_right(bank)
    assert not marker.exists()
    assert compiled.read_bytes() == signed


@POSIX
def test_template_bytecode_planted_in_a_folder_others_can_write_is_not_run(bank, cache, tmp_path):
    assert graded_right(bank)
    [compiled] = list((cache / "templates").iterdir())
    marker = tmp_path / "marker"
    good = cachedir.read(compiled)
    plant(compiled, good[:header_length(good)] + marshal.dumps(compile(f"open({str(marker)!r}, 'w')", "planted", "exec")),
          signed=True)
    (cache / "templates").chmod(0o777)

    assert graded_right(bank)
    assert not marker.exists()


# Many graders at once ------------------------------------------------------------------------------

@pytest.mark.slow
def test_concurrent_submits_on_a_cold_cache_agree_and_leave_it_readable(bank, cache, tmp_path):
    home = tmp_path / "home"
    home.mkdir()
    env = {**os.environ, "PYTHONPATH": str(SRC), "CVGRADER_CACHE_DIR": str(cache), "HOME": str(home)}
    env.pop("CVGRADER_NO_CACHE", None)
    runs = 8
    processes = [subprocess.Popen([sys.executable, "-m", "cvgrader", "submit", str(tmp_path / "answers.yaml"),
                                   "--exercises", str(bank), "--report", str(tmp_path / f"report-{n}.html"),
                                   "--json", str(tmp_path / f"result-{n}.json")],
                                  env=env, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                 for n in range(runs)]
    # Only a guard against a hung suite, far above any run's time; no speed is asserted.
    outcomes = [(process.wait(timeout=900), process.stderr.read()) for process in processes]
    for process in processes:
        process.stdout.close()
        process.stderr.close()
    assert outcomes == [(0, "")] * runs
    results = [json.loads((tmp_path / f"result-{n}.json").read_text(encoding="utf-8")) for n in range(runs)]
    assert all(result == results[0] for result in results)
    assert {item["status"] for item in results[0]["items"]} == {"correct"}

    assert sorted(path.name for path in cache.iterdir()) == sorted([entry(bank, cache).name, "templates"])
    assert not list((cache / "templates").glob("*.tmp"))
    fresh = subprocess.run([sys.executable, "-c", "import sys; from pathlib import Path; from cvgrader.spec import cache; "
                            "from cvgrader.spec.bank import fingerprint; "
                            "print(cache.load(fingerprint(Path(sys.argv[1]))) is not None)", str(bank)],
                           env=env, capture_output=True, text=True, check=True)
    assert fresh.stdout.strip() == "True"
