"""A per-user cache of validated, solved exercise folders, so grading skips re-validating an unchanged bank."""

# Validating specs (JSON Schema) and solving them exactly costs more than grading one submission;
# both depend only on the spec files and on cvgrader itself, so their result is kept, keyed by a
# fingerprint of both. The cache is an optimisation only: any failure to read or write it is a miss.
#
# A cache file is read only from a folder the current user alone can write, and only when signed
# with the user's cache key (see cachedir: an unsigned file is never unpickled, since a deep enough
# pickle crashes CPython whatever it builds); it is then unpickled by an unpickler that builds
# nothing but cvgrader's own classes, registered kinds (by name) and SymPy values rebuilt from
# checked parts, so even a signed file cannot call `os.system`.

from __future__ import annotations

import io
import pickle
import sys

from typing import Any

import sympy
from sympy.core.symbol import Str

from cvgrader.io.cachedir import cache_dir, read, write
from cvgrader.engine.solve import Solution
from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.formula import kind_from_recipe, recipe
from cvgrader.core.model import Exercise, Kind
from cvgrader.engine.variants import Template

__all__ = ["Entry", "cache_dir", "load", "store"]

# The only classes outside cvgrader that a bank pickles by reference (found by listing the globals
# of the bundled banks' pickles); SymPy values go through _sympy_from instead.
_FOREIGN_CLASSES = {
    ("pathlib", "PosixPath"), ("pathlib", "WindowsPath"), ("pathlib", "PurePosixPath"), ("pathlib", "PureWindowsPath"),
    # Python 3.13 moved the classes into pathlib._local.
    ("pathlib._local", "PosixPath"), ("pathlib._local", "WindowsPath"),
    ("pathlib._local", "PurePosixPath"), ("pathlib._local", "PureWindowsPath"),
}


Entry = tuple[Exercise, Solution, "Template | None"]


def load(key: str) -> list[Entry] | None:
    """The cached (exercise, solution, template) entries stored under `key`, or None on a miss.

    Raises nothing: a missing, untrusted, damaged or foreign cache file is a miss.
    """
    directory = cache_dir()
    if directory is None:
        return None
    try:
        data = read(directory / f"{key}.pickle")
        if data is None:
            return None
        return _entries(_Unpickler(io.BytesIO(data)).load())
    # Whatever a damaged file makes pickle raise (OverflowError, MemoryError, RecursionError, ...)
    # is a miss: the bank is loaded from its specs and the entry rewritten.
    except Exception:
        return None


def store(key: str, entries: list[Entry]) -> None:
    """Write a bank's solved entries under `key`, replacing any entry atomically. Raises nothing."""
    directory = cache_dir()
    if directory is None:
        return
    try:
        buffer = io.BytesIO()
        _Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL).dump(entries)
        # SymPy values are rebuilt from their parts: a bank that does not read back equal is not cached.
        if _Unpickler(io.BytesIO(buffer.getvalue())).load() != entries:
            return
        write(directory / f"{key}.pickle", buffer.getvalue())
    except (OSError, pickle.PickleError, TypeError, AttributeError, ValueError, RecursionError):
        pass


def _entries(loaded: Any) -> list[Entry] | None:
    """The loaded object when it has the shape store writes, else None."""
    if not isinstance(loaded, list) or not loaded:
        return None
    for entry in loaded:
        if not (isinstance(entry, tuple) and len(entry) == 3 and isinstance(entry[0], Exercise)
                and isinstance(entry[0].kind, Kind) and isinstance(entry[1], Solution)
                and (entry[2] is None or isinstance(entry[2], Template))):
            return None
    return loaded


class _Pickler(pickle.Pickler):
    """Writes kinds by registered name and SymPy values as checked parts (see _sympy_from)."""

    def persistent_id(self, obj: Any) -> tuple[str, Any] | None:
        # A kind's solver and checks are code: a cached exercise refers to its kind by name, and a
        # formula spec's own kind by its recipe, plain data from which it is made again.
        if isinstance(obj, Kind):
            made = recipe(obj)
            if made is not None:
                return ("formula", made)
            if KINDS.get(obj.name) is not obj:
                raise pickle.PicklingError(f"kind '{obj.name}' is not the registered one")
            return ("kind", obj.name)
        return None

    def reducer_override(self, obj: Any) -> Any:
        if isinstance(obj, sympy.Basic):
            return _sympy_from, _sympy_parts(obj)
        if type(obj).__module__.startswith(("sympy", "mpmath")) or (
                isinstance(obj, type) and obj.__module__.startswith(("sympy", "mpmath"))):
            # It would be refused when read back; better not to cache this bank at all.
            raise pickle.PicklingError(f"cannot cache {type(obj).__qualname__}")
        return NotImplemented


class _Unpickler(pickle.Unpickler):
    """Builds only cvgrader's own classes, a few path classes, registered kinds and checked SymPy values."""

    def find_class(self, module: str, name: str) -> Any:
        if (module, name) == (__name__, "_sympy_from"):
            return _sympy_from
        if (module, name) in _FOREIGN_CLASSES:
            return super().find_class(module, name)
        found = _class_in(module, name, ("cvgrader",))
        # Kinds hold code and arrive by registered name only.
        if found is None or issubclass(found, Kind):
            raise pickle.UnpicklingError(f"the bank cache may not hold {module}.{name}")
        return found

    def persistent_load(self, pid: Any) -> Any:
        if isinstance(pid, tuple) and len(pid) == 2 and pid[0] == "kind" and isinstance(pid[1], str):
            found = KINDS.get(pid[1])
            if found is not None:
                return found
        if isinstance(pid, tuple) and len(pid) == 2 and pid[0] == "formula":
            try:
                return kind_from_recipe(pid[1])
            except ValueError:
                pass
        raise pickle.UnpicklingError("unknown persistent id")


def _class_in(module: str, name: str, packages: tuple[str, ...]) -> type | None:
    """The class `name` defined in the already imported `module` of one of `packages`, or None."""
    if not (module in packages or module.startswith(tuple(f"{package}." for package in packages))):
        return None
    if not name.isidentifier() or module not in sys.modules:  # no dotted names, nothing new imported
        return None
    found = getattr(sys.modules[module], name, None)
    # Defined there, not imported there: `from subprocess import Popen` in a module gives nothing.
    if isinstance(found, type) and found.__module__ == module and found.__qualname__ == name:
        return found
    return None


def _sympy_parts(value: sympy.Basic) -> tuple[Any, ...]:
    """The parts _sympy_from rebuilds `value` from; raises PicklingError for a value it cannot rebuild."""
    if isinstance(value, sympy.Rational):
        return ("rational", int(value.p), int(value.q))
    if isinstance(value, sympy.Float):
        sign, mantissa, exponent, bits = value._mpf_
        return ("float", (int(sign), int(mantissa), int(exponent), int(bits)), int(value._prec))
    if type(value) is sympy.Symbol:
        _, assumptions = value.__getnewargs_ex__()  # as given, as SymPy's own pickle keeps them
        return ("symbol", value.name, dict(assumptions))
    if type(value) is Str:
        return ("str", value.name)
    if value.is_Atom and not value.args:
        if getattr(sympy.S, type(value).__name__, None) is value:
            return ("singleton", type(value).__name__)
        raise pickle.PicklingError(f"cannot cache the SymPy atom {type(value).__qualname__}")
    func = value.func
    if isinstance(func, type) and _class_in(func.__module__, func.__qualname__, ("sympy",)) is func:
        return ("call", func.__module__, func.__qualname__, tuple(value.args))
    raise pickle.PicklingError(f"cannot cache the SymPy value {type(value).__qualname__}")


def _sympy_from(tag: str, *parts: Any) -> sympy.Basic:
    """A SymPy value rebuilt from _sympy_parts; raises UnpicklingError for parts it did not write.

    SymPy's own pickles call a class with whatever arguments the file holds, and many SymPy
    classes pass a string argument to `sympify`, which runs it as Python: so a string reaches only
    a Symbol's or Str's name here, and every other argument must already be a SymPy value.
    """
    if tag == "rational" and len(parts) == 2 and all(type(part) is int for part in parts):
        return sympy.Rational(*parts)
    if tag == "float" and len(parts) == 2 and _ints(parts[0], 4) and type(parts[1]) is int:
        return sympy.Float(parts[0], precision=parts[1])
    if (tag == "symbol" and len(parts) == 2 and type(parts[0]) is str and type(parts[1]) is dict
            and all(type(key) is str and type(flag) is bool for key, flag in parts[1].items())):
        return sympy.Symbol(parts[0], **parts[1])
    if tag == "str" and len(parts) == 1 and type(parts[0]) is str:
        return Str(parts[0])
    if tag == "singleton" and len(parts) == 1 and type(parts[0]) is str and parts[0].isidentifier() \
            and not parts[0].startswith("_"):
        found = getattr(sympy.S, parts[0], None)
        if isinstance(found, sympy.Basic):
            return found
    if tag == "call" and len(parts) == 3 and type(parts[0]) is str and type(parts[1]) is str \
            and type(parts[2]) is tuple and all(isinstance(arg, sympy.Basic) for arg in parts[2]):
        cls = _class_in(parts[0], parts[1], ("sympy",))
        if cls is not None and issubclass(cls, sympy.Basic) and not cls.is_Atom:
            return cls(*parts[2])
    raise pickle.UnpicklingError(f"the bank cache may not hold the SymPy value {tag}")


def _ints(parts: Any, count: int) -> bool:
    return type(parts) is tuple and len(parts) == count and all(type(part) is int for part in parts)
