"""What is wrong with a spec file: each problem located as `file:line: path: message`."""

from __future__ import annotations

from dataclasses import dataclass

from cvgrader.core.errors import CvgraderError
from cvgrader.io.yamlio import Located


@dataclass(frozen=True, slots=True)
class Problem:
    """One thing wrong with a spec file, located so an editor can jump to it."""

    file: str
    line: int | None
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        return f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"


class SpecError(CvgraderError):
    """The instructor's mistakes in one or more exercise files, all of them; located at the first."""

    def __init__(self, problems: list[Problem]):
        first = problems[0] if problems else None
        super().__init__("\n".join(str(problem) for problem in problems),
                         path=first.file if first else None, line=first.line if first else None)
        self.problems = problems

    def lines(self) -> list[str]:
        return [str(problem) for problem in self.problems]


class Collector:
    """Gathers the problems of one file, each located by the line of its path in the YAML."""

    def __init__(self, file: str, located: Located):
        self.file, self.located, self.problems = file, located, []
        self.paths: list[tuple[str | int, ...]] = []
        # Faults that leave their section usable (an unknown key, dropped once reported).
        self.harmless: set[tuple[str | int, ...]] = set()

    def add(self, path: tuple[str | int, ...], message: str) -> None:
        dotted = ".".join(str(step) for step in path)
        problem = Problem(self.file, self.located.line_of(path), dotted, message)
        if problem not in self.problems:  # two checks may meet the same fault; say it once
            self.problems.append(problem)
            self.paths.append(tuple(path))

    def under(self, prefix: tuple[str | int, ...]) -> bool:
        """Whether any problem that matters lies at `prefix` or inside it."""
        return any(path[: len(prefix)] == prefix for path in self.paths if path not in self.harmless)
