"""Where the bundled exercise bank, templates and keys are: inside the wheel, or at the checkout's top."""

from __future__ import annotations

import os
from pathlib import Path

from cvgrader.core.safetext import terminal_text

_PACKAGE = Path(__file__).resolve().parents[1]
_CHECKOUT = _PACKAGE.parent.parent  # src/cvgrader -> the repository


def bundled(name: str) -> Path:
    """The folder `name` (exercises, templates, solutions) that ships with cvgrader."""
    installed = _PACKAGE / "data" / name
    if installed.is_dir():
        return installed
    return _CHECKOUT / name


DEFAULT_ASSIGNMENT = "assignment-1"


def assignment_dir(assignment: str = DEFAULT_ASSIGNMENT) -> Path:
    """The folder of one bundled assignment's specs (default: Assignment 1)."""
    return bundled("exercises") / assignment


def display_path(path: Path) -> str:
    """A path as the user typed it, for a message: relative to the working directory where that is
    shorter, and safe to print (a file name may hold a newline, an escape sequence or a `::`)."""
    try:
        relative = os.path.relpath(path)
    except ValueError:  # another drive on Windows
        return terminal_text(path)
    return terminal_text(relative if not relative.startswith("..") else str(path))


def assignment_title(name: str) -> str:
    """An assignment as people name it: assignment-1 -> Assignment 1, lecture-12 -> Lecture 12."""
    words = name.replace("_", " ").replace("-", " ").split()
    return " ".join(word[:1].upper() + word[1:] for word in words) or name
