"""A course's own exercise kinds and answer types: modules named in its config, and installed plug-ins.

A course names modules in its config (`extensions = ["course_kinds"]`), imported from the course
folder; an installed package declares modules in the entry-point group `cvgrader.kinds`. Importing
such a module registers its kinds (`cvgrader.engine.kinds.base.kind`) and answer types
(`cvgrader.answers.base.answer_type`) in the global registries, as the built-in ones are.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from cvgrader.core.errors import CvgraderError
from cvgrader.io.course import Course

ENTRY_POINT_GROUP = "cvgrader.kinds"


class ExtensionError(CvgraderError):
    """A course extension that cannot be imported; str() names the module and the cause."""


def load_extensions(course: Course) -> list[Path]:
    """Import every installed `cvgrader.kinds` entry point and the course's extension modules.

    Returns the source files of all of them (their code decides what a spec means, so the bank's
    fingerprint covers them). Raises ExtensionError, naming the extension, for one that is missing
    or fails to import: on every call, since a failed import leaves nothing behind to skip it by.
    """
    sources = _load_entry_points()
    for name in course.extensions:
        module = sys.modules.get(name) or _import_from(course.folder or Path.cwd(), name)
        sources += _module_sources(module)
    return sources


def _module_sources(module: ModuleType) -> list[Path]:
    """The files of a module's code: the module, or every Python file of a package's folder."""
    location = getattr(module, "__file__", None)
    if not location:
        return []
    path = Path(location)
    if path.name == "__init__.py":
        return sorted(path.parent.rglob("*.py"))
    return [path]


def _import_from(folder: Path, name: str) -> ModuleType:
    relative = Path(*name.split("."))
    candidates = [folder / relative.with_suffix(".py"), folder / relative / "__init__.py"]
    location = next((candidate for candidate in candidates if candidate.is_file()), None)
    if location is None:
        raise ExtensionError(f"extension {name!r}: no {candidates[0].name} or {name}/__init__.py in {folder}")
    module_spec = importlib.util.spec_from_file_location(name, location)  # importlib calls it a spec
    assert module_spec is not None and module_spec.loader is not None
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[name] = module
    try:
        module_spec.loader.exec_module(module)
    except Exception as error:
        del sys.modules[name]
        raise ExtensionError(f"extension {name!r} ({location}) failed to import: {type(error).__name__}: {error}") from error
    return module


def _load_entry_points() -> list[Path]:
    # Loaded on every call: an entry point already imported comes from sys.modules at no cost, and
    # one that failed fails again, so it is reported every time rather than skipped after once.
    sources: list[Path] = []
    for entry_point in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        try:
            entry_point.load()
        except Exception as error:
            raise ExtensionError(f"the installed extension {entry_point.name!r} ({entry_point.value}) failed to import: "
                                 f"{type(error).__name__}: {error}") from error
        module = sys.modules.get(entry_point.module)
        if module is not None:
            sources += _module_sources(module)
    return sources
