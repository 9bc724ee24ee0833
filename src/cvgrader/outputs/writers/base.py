"""What an output writer is, the registry of them, and where their output goes: a file, or standard output."""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO, TypeVar

from cvgrader.core.errors import CvgraderError
from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.core.registry import Registry
from cvgrader.core.results import GradedSubmission

T = TypeVar("T")

STDOUT = "-"  # the destination that means standard output, for the text formats
HEAD_BYTES = 65_536  # of an existing file: enough to tell whether a writer wrote it

Destination = Path | str


class OutputError(CvgraderError):
    """A destination a writer refuses (standard output for a binary format, a symlink, the input itself)."""


@dataclass(frozen=True, slots=True)
class OutputOptions:
    """What writers may need beyond the graded submission; each reads only its own."""

    templates: Path | None = None  # a course's template folder, overriding the bundled one (HTML)
    answer_types: Registry[AnswerType] = ANSWER_TYPES  # how each answer type is shown
    answers_path: Path | None = None  # the answers file graded, for writers that point at its lines
    lines: Mapping[str, int] = field(default_factory=dict)  # exercise id -> line of its answer in that file
    extra: Mapping[str, Any] = field(default_factory=dict)  # a course's own writers' settings
    # A run's report renderer (outputs.report.html.ReportRenderer), shared by all the reports it writes.
    renderer: Any = None


WriteFunction = Callable[[GradedSubmission, TextIO, OutputOptions], None]
Recogniser = Callable[[str], bool]  # the first HEAD_BYTES of a file, as text -> whether a writer wrote it


@dataclass(frozen=True, slots=True)
class Writer:
    """An output format: a name (`--report`, `json`, …), and a function writing a graded submission as text."""

    name: str
    write: WriteFunction
    description: str = ""
    to_stdout: bool = True  # whether "-" (standard output) is a sensible destination
    # Whether output is added to the end of the file, for files other steps share ($GITHUB_OUTPUT).
    append: bool = False
    # How the writer knows its own earlier output from the start of a file: a file it does not
    # recognise may be a person's work, and is not replaced (or added to) unless forced. None (a
    # course's own writer that declares no way): any file is written.
    recognises: Recogniser | None = None
    noun: str = ""  # what its output is called in a message: "report", "JUnit file"; default "<name> output"

    def may_overwrite(self, path: Path) -> bool:
        """Whether writing to `path` loses nothing a person wrote: it is missing or empty, is this
        writer's own earlier output, or this writer declares no way to tell. Raises nothing."""
        if self.recognises is None:
            return True
        try:
            with path.open("rb") as stream:
                head = stream.read(HEAD_BYTES)
        except FileNotFoundError:
            return True
        except OSError:
            return False
        if len(head) == HEAD_BYTES:  # a longer file: its last line is cut, and left out
            head = head[:head.rfind(b"\n") + 1] or head
        return not head or self.recognises(head.decode("utf-8", "replace"))

    def write_to(self, graded: GradedSubmission, destination: Destination,
                 options: OutputOptions | None = None) -> None:
        """Write `graded` to a file (atomically, never through a symlink) or, for "-", to standard output.

        Raises OutputError for a destination this writer refuses, OSError when the file cannot be written.
        """
        options = options or OutputOptions()
        if str(destination) == STDOUT and not self.to_stdout:
            raise OutputError(f"the {self.name} output cannot go to standard output; give a file name")
        if self.append and str(destination) != STDOUT:
            path = Path(destination)
            if path.is_symlink():
                raise OutputError(f"{path} is a symbolic link; cvgrader does not write through links")
            with path.open("a", encoding="utf-8", newline="") as stream:
                if not ends_a_line(path):
                    stream.write("\n")  # else the first line added glues onto the file's last: earlier=1result=…
                self.write(graded, stream, options)
            return
        write_text(destination, lambda stream: self.write(graded, stream, options))


def ends_a_line(path: Path) -> bool:
    """Whether what is added to the end of `path` starts a line of its own: the file is empty, missing,
    or ends with a line break. Raises nothing."""
    try:
        with path.open("rb") as stream:
            if stream.seek(0, os.SEEK_END) == 0:
                return True
            stream.seek(-1, os.SEEK_END)
            return stream.read(1) == b"\n"  # a lone CR is a line end to some readers only
    except OSError:
        return True


def write_text(destination: Destination, write: Callable[[TextIO], T]) -> T:
    """Run `write` on standard output for "-", else on a file that replaces `destination` only once
    complete (never through a symlink); returns what `write` returns. Shared by every kind of writer."""
    if str(destination) == STDOUT:
        result = write(sys.stdout)
        sys.stdout.flush()
        return result
    with atomic_text(Path(destination)) as stream:
        return write(stream)


@contextmanager
def atomic_text(path: Path) -> Iterator[TextIO]:
    """A text stream whose content replaces `path` only once complete; a symlink at `path` is refused."""
    if path.is_symlink():
        raise OutputError(f"{path} is a symbolic link; cvgrader does not write through links")
    folder = path.parent if str(path.parent) else Path(".")
    handle = tempfile.NamedTemporaryFile("w", encoding="utf-8", dir=folder, prefix=f".{path.name}.", suffix=".tmp",
                                         delete=False, newline="")
    try:
        with handle:
            yield handle
        os.replace(handle.name, path)
    except BaseException:
        os.unlink(handle.name)
        raise


WRITERS: Registry[Writer] = Registry("output format")


def writer(name: str, *, description: str = "", to_stdout: bool = True, append: bool = False,
           recognises: Recogniser | None = None, noun: str = "",
           registry: Registry[Writer] = WRITERS) -> Callable[[WriteFunction], WriteFunction]:
    """Register the decorated function as the writer of output format `name`; `recognises` tells
    its own earlier output from a file's start (see Writer). Returns the function unchanged."""

    def register(write: WriteFunction) -> WriteFunction:
        registry.add(name, Writer(name, write, description or (write.__doc__ or "").strip().splitlines()[0], to_stdout,
                                  append, recognises, noun or f"{name} output"))
        return write

    return register
