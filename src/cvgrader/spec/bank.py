"""The exercise bank: one assignment's exercises loaded once, with their exact solutions, variant
templates and memos, and one fingerprint over everything that decides a key."""

# Grading needs, for every exercise, the exact answer (and for a varying spec the template that is
# solved once with symbols and substituted per student). These are made when the bank is loaded,
# kept by the Bank, and passed down to whoever grades, renders or checks: no module remembers them
# on the side, so two banks in one process (a server's courses, a test's fixtures) never mix.

from __future__ import annotations

import hashlib
from collections.abc import Hashable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, overload

from cvgrader import __version__
from cvgrader.core.memo import IdentityMemo
from cvgrader.core.model import Exercise
from cvgrader.engine.solve import Solution, part_of, solve
from cvgrader.engine.variants import Template, Variant, for_student, template_for
from cvgrader.io import paths
from cvgrader.io.course import Course
from cvgrader.spec import cache
from cvgrader.spec.extensions import load_extensions
from cvgrader.spec.load import load_exercises
from cvgrader.spec.problems import SpecError

_PACKAGE = Path(__file__).resolve().parents[1]
# Re-solves of an exercise with other parameters (a detector's "what if the angle were read in
# radians"), for every wrong answer of a class: bounded, since the wrong answers are not.
RESOLVED_AT_MOST = 1024


def varies(exercise: Exercise) -> bool:
    return exercise.variants is not None and exercise.variants.varies


@dataclass(eq=False)
class Bank(Sequence[Exercise]):
    """An assignment's exercises as loaded, in order, with what grading needs of each.

    A Bank is a sequence of its exercises, so code that only reads the exercises takes one as it
    would a list. `fingerprint` changes whenever anything that could change a key or a verdict
    changes: a spec, a report template, the answer key file, cvgrader's code or an extension's.
    """

    folder: Path
    exercises: tuple[Exercise, ...]
    solutions: Mapping[str, Solution]  # by exercise id: the printed exercise's exact answers
    templates: Mapping[str, Template]  # by exercise id, for each spec whose numbers vary
    fingerprint: str
    extension_sources: tuple[Path, ...] = ()  # the code of the course's and the installed extensions
    key_file: Path | None = None  # solutions/<set>.yaml, where the bank has one
    resolved: IdentityMemo[Exercise, Any] = field(default_factory=lambda: IdentityMemo(RESOLVED_AT_MOST))

    @overload
    def __getitem__(self, index: int) -> Exercise: ...
    @overload
    def __getitem__(self, index: slice) -> Sequence[Exercise]: ...
    def __getitem__(self, index: int | slice) -> Exercise | Sequence[Exercise]:
        return self.exercises[index]

    def __len__(self) -> int:
        return len(self.exercises)

    def __iter__(self) -> Iterator[Exercise]:
        return iter(self.exercises)

    def by_id(self, exercise_id: str) -> Exercise | None:
        return next((exercise for exercise in self.exercises if exercise.id == exercise_id), None)

    def solution(self, exercise: Exercise) -> Solution:
        """The exact answers of one of the bank's exercises (an exercise from elsewhere is solved here)."""
        mine = self.solutions.get(exercise.id)
        if mine is not None and self.by_id(exercise.id) is exercise:
            return mine
        return solve(exercise)

    def template(self, exercise: Exercise) -> Template | None:
        """The variant template of one of the bank's varying exercises (None where nothing varies)."""
        if not varies(exercise):
            return None
        mine = self.templates.get(exercise.id)
        if mine is not None and mine.exercise is exercise:
            return mine
        return template_for(exercise)

    def variant(self, exercise: Exercise, student: str | None, secret: str | None) -> Variant:
        """The exercise as `student` gets it: their numbers when a secret is given and the spec varies."""
        if student is None or secret is None or not varies(exercise):
            return Variant(exercise, self.solution(exercise), {})
        return for_student(exercise, student, secret, solution=self.solution(exercise), template=self.template(exercise))

    def variants(self, student: str | None, secret: str | None) -> list[Variant]:
        return [self.variant(exercise, student, secret) for exercise in self.exercises]

    def resolve(self, exercise: Exercise, part: str | None, replaced: Mapping[str, Any]) -> Any:
        """One part of `exercise` solved with some parameters replaced, made once per question asked."""
        def solved(_: Exercise) -> Any:
            return part_of(exercise.kind.solve({**exercise.params, **replaced}), part)
        try:
            key: Hashable = (part, tuple(sorted(replaced.items())))
            hash(key)
        except TypeError:  # an unhashable parameter (a mutable matrix): solved afresh
            return solved(exercise)
        return self.resolved.get_or_make(exercise, solved, key)


def load_bank(folder: Path | None = None, course: Course | None = None, *,
              templates: Path | None = None) -> Bank:
    """Load one assignment folder (default: the bundled Assignment 1) as a Bank.

    The course's extensions (and the installed ones) are imported first, and their code is part
    of the fingerprint, so a fixed extension is never served an old key from the cache. Raises
    SpecError for a broken bank and ExtensionError, naming the extension, for one that fails to
    import (every time it is loaded, not only the first).
    """
    course = course if course is not None else Course()
    folder = folder if folder is not None else paths.assignment_dir()
    sources = tuple(load_extensions(course))
    key_file = _key_file(folder)
    digest = fingerprint(folder, sources, templates=templates)
    entries = cache.load(digest)
    if entries is None:
        found, problems = load_exercises(folder)
        if problems:
            raise SpecError(problems)
        # Templates (each varying spec solved once with symbols) cost more than the rest together,
        # and every graded student of a course with variants needs all of them.
        entries = [(exercise, solve(exercise), template_for(exercise) if varies(exercise) else None)
                   for exercise in found]
        cache.store(digest, entries)
    for exercise, _, template in entries:
        if template is not None:
            template.exercise = exercise  # read back from the cache: the same object as the bank's
    return Bank(folder=folder, exercises=tuple(exercise for exercise, _, _ in entries),
                solutions={exercise.id: solution for exercise, solution, _ in entries},
                templates={exercise.id: template for exercise, _, template in entries if template is not None},
                fingerprint=digest, extension_sources=sources, key_file=key_file)


def _key_file(folder: Path) -> Path | None:
    """The bank's answer key, solutions/<set>.yaml beside exercises/<set>/, where there is one."""
    candidate = folder.parent.parent / "solutions" / f"{folder.name}.yaml"
    return candidate if candidate.is_file() else None


def fingerprint(folder: Path, sources: Iterable[Path] = (), *, templates: Path | None = None) -> str:
    """A digest of everything that decides what the bank's specs mean and how they are shown:
    cvgrader's version and code, the extensions' code, the specs, the report templates (bundled
    and the course's) and the answer key file."""
    digest = hashlib.sha256(f"cvgrader {__version__}\n".encode())
    # cvgrader's own code decides what a spec means: a changed solver must not serve an old key.
    for source in sorted(_PACKAGE.rglob("*.py")):
        stat = source.stat()
        digest.update(f"{source.relative_to(_PACKAGE)} {stat.st_size} {stat.st_mtime_ns}\n".encode())
    for source in sources:
        digest.update(str(source).encode() + b"\0" + source.read_bytes() + b"\0")
    for spec_file in sorted(folder.glob("*.yaml")):
        digest.update(spec_file.name.encode() + b"\0" + spec_file.read_bytes() + b"\0")
    for template_folder in (paths.bundled("templates"), templates):
        if template_folder is not None and template_folder.is_dir():
            for template in sorted(template_folder.rglob("*.j2")):
                digest.update(template.name.encode() + b"\0" + template.read_bytes() + b"\0")
    key_file = _key_file(folder)
    if key_file is not None:
        digest.update(b"key\0" + key_file.read_bytes())
    return digest.hexdigest()


__all__ = ["Bank", "fingerprint", "load_bank", "varies"]
