"""A student kit's key-less bank: what reading an answers file and checking its shapes needs (ids, titles, part
names, answer types and shapes, option ids), and no formula, mistake, solution, key value or secret."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sympy

from cvgrader.core.errors import CvgraderError
from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import Match
from cvgrader.io.answers_file import AnswersFile
from cvgrader.engine.solve import Solution
from cvgrader.grading.submission import unknown_answers, unknown_parts_sentence
from cvgrader.core.model import AnswerSettings, ChoiceOption, Exercise, Kind, LiteralAnswer
from cvgrader.parsing import AngleUnit, FormatFailure
from cvgrader.core.registry import Registry
from cvgrader.core.values import Factor, Product
from cvgrader.outputs.writers.base import atomic_text

KIT_FILE = "kit.json"  # in KIT/exercises/: its presence makes a folder a kit's bank
KIT_FORMAT = 1
MAX_KIT_BYTES = 4 * 1024 * 1024
# Answer types whose shape the kit records, so a wrong number of entries is told before hand-in.
SHAPED = frozenset({"vector", "matrix", "homogeneous", "direction"})


class KitError(CvgraderError, ValueError):
    """A kit's bank that cannot be used; str() names the file and what to do."""


def _unsolvable(params: Mapping[str, Any]) -> Any:
    raise KitError("a kit's bank holds no key: its answers are graded where the key is")


# The kit's exercises are of no kind a solver knows: nothing in the kit can compute a key.
KIT_KIND = Kind(name="kit", summary="an exercise of a student kit, without its key", params=(), answer="text",
                solve=_unsolvable)


# --- writing ------------------------------------------------------------------------------------

def kit_bank(variants: Sequence[tuple[Exercise, Solution]], *, assignment: str, title: str) -> dict[str, Any]:
    """The kit's bank as JSON data, from each exercise and its solution (one student's: shapes,
    part names and option ids are everyone's). Only the key's shape is kept, never a value."""
    return {"kit": KIT_FORMAT, "assignment": assignment, "title": title,
            "note": "A key-less bank: cvgrade submit --exercises checks that answers can be read; "
                    "they are graded where the key is.",
            "exercises": [_exercise_entry(exercise, solution) for exercise, solution in variants]}


def write_kit_bank(folder: Path, data: Mapping[str, Any]) -> Path:
    """Write the kit's bank into `folder` (made if needed); returns the file written."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / KIT_FILE
    with atomic_text(path) as stream:
        stream.write(json.dumps(data, indent=1, ensure_ascii=False, sort_keys=False) + "\n")
    return path


def _exercise_entry(exercise: Exercise, solution: Solution) -> dict[str, Any]:
    parts = {}
    for name, settings in exercise.answer_settings().items():
        context = Context.for_part(exercise, name, solution.part(name))
        parts["" if name is None else name] = _part_entry(settings, context, solution.part(name))
    return {"id": exercise.id, "title": exercise.title, "points": exercise.points,
            "symbols": {spelling: symbol.name for spelling, symbol in exercise.symbols.items()},
            **({"answer": parts[""]} if not exercise.has_parts else {"parts": parts})}


def _part_entry(settings: AnswerSettings, context: Context, expected: Any) -> dict[str, Any]:
    angles = context.angles  # resolved here, where the kind's parameters say which angles are degrees
    entry: dict[str, Any] = {"type": settings.type, "angles": angles.trig.value, "unit": angles.answer.value}
    if settings.label:
        entry["label"] = settings.label
    if settings.options:
        # Ids and texts, as on the sheet; never which are right, nor their feedback.
        # In id order: the order a student sees is drawn for them, and the kit is the same for all.
        entry["options"] = [{"id": option.id, "text": option.text}
                            for option in sorted(settings.options, key=lambda option: option.id)]
        entry["select"] = settings.select
    if settings.distinct_from:
        entry["distinct_from"] = settings.distinct_from
    shape = _shape(settings.type, expected)
    if shape is not None:
        entry["shape"] = shape
    if settings.type == "transform_product":
        entry["matrices"] = _matrices(expected)
    return entry


def _shape(answer_type: str, expected: Any) -> list[int] | None:
    if answer_type not in SHAPED:
        return None
    if isinstance(expected, sympy.MatrixBase):
        return [int(n) for n in expected.shape]
    if isinstance(expected, tuple):
        if expected and isinstance(expected[0], tuple):
            return [len(expected), len(expected[0])]
        return [len(expected)]
    return None


def _matrices(expected: Any) -> dict[str, Any]:
    """The matrix letters an answer may use (what the prompt names), without how the key combines them."""
    if isinstance(expected, Product):
        return {"planar": True, "names": sorted({factor.name for factor in expected.factors if not factor.args})}
    found = {symbol.name: [int(n) for n in symbol.shape] for symbol in getattr(expected, "free_symbols", ())
             if isinstance(symbol, sympy.MatrixSymbol)}
    return {"planar": False, "shapes": dict(sorted(found.items()))}


# --- reading ------------------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class KitPart:
    settings: AnswerSettings
    stand_in: Any  # a value of the key's shape with none of its values: what readers consult


@dataclass(frozen=True, slots=True)
class Kit:
    path: Path
    assignment: str
    title: str
    exercises: tuple[tuple[Exercise, dict[str | None, KitPart]], ...]


def is_kit(folder: Path | None) -> bool:
    """Whether `folder` is a kit's key-less bank (it holds kit.json)."""
    return folder is not None and (folder / KIT_FILE).is_file()


def load_kit(folder: Path) -> Kit:
    """The kit's bank in `folder`. Raises KitError for one that cannot be read."""
    path = folder / KIT_FILE
    try:
        if path.stat().st_size > MAX_KIT_BYTES:
            raise KitError(f"{path}: too large for a kit's bank")
        data = json.loads(path.read_text(encoding="utf-8"))
        if data.get("kit") != KIT_FORMAT:
            raise KitError(f"{path}: not a kit's bank of this cvgrader (format {data.get('kit')!r}); "
                           "ask your teacher for the current kit")
        exercises = tuple(_exercise(entry) for entry in data["exercises"])
        return Kit(path, str(data["assignment"]), str(data["title"]), exercises)
    except (OSError, UnicodeDecodeError, KeyError, TypeError, ValueError, AttributeError) as error:
        if isinstance(error, KitError):
            raise
        raise KitError(f"{path}: cannot be read as a kit's bank ({error}); ask your teacher for the kit again") from None


def _exercise(entry: Mapping[str, Any]) -> tuple[Exercise, dict[str | None, KitPart]]:
    raw_parts = {"": entry["answer"]} if "answer" in entry else entry["parts"]
    parts = {(None if name == "" else name): _part(part) for name, part in raw_parts.items()}
    symbols = {spelling: sympy.Symbol(name) for spelling, name in entry.get("symbols", {}).items()}
    settings = {name: part.settings for name, part in parts.items()}
    exercise = Exercise(id=str(entry["id"]), title=str(entry["title"]), prompt="", topic="",
                        points=float(entry["points"]), kind=KIT_KIND, params={}, raw_params={}, symbols=symbols,
                        answer=settings.get(None), parts={} if None in settings else settings)
    return exercise, parts


MAX_SIDE = 64  # entries of a vector, rows or columns of a matrix: what the answer parser reads at most


def _part(entry: Mapping[str, Any]) -> KitPart:
    if entry["type"] not in ANSWER_TYPES:
        raise ValueError(f"unknown answer type {entry['type']!r}")
    sides = [*entry.get("shape", ()), *(n for shape in entry.get("matrices", {}).get("shapes", {}).values()
                                        for n in shape)]
    if not all(isinstance(n, int) and not isinstance(n, bool) and 0 < n <= MAX_SIDE for n in sides):
        raise ValueError(f"a shape must be whole numbers from 1 to {MAX_SIDE}")
    options = tuple(ChoiceOption(str(option["id"]), str(option["text"])) for option in entry.get("options", ()))
    settings = AnswerSettings(type=str(entry["type"]), label=entry.get("label"), options=options,
                              select=str(entry.get("select", "one")), distinct_from=entry.get("distinct_from"),
                              angles=AngleUnit(entry["angles"]), unit=AngleUnit(entry["unit"]))
    return KitPart(settings, _stand_in(entry))


def _stand_in(entry: Mapping[str, Any]) -> Any:
    shape = entry.get("shape")
    if shape is not None:
        if len(shape) == 2 and entry["type"] == "matrix":
            return sympy.ImmutableMatrix.zeros(int(shape[0]), int(shape[1]))
        if len(shape) == 2:
            return tuple(tuple(sympy.Integer(0) for _ in range(int(shape[1]))) for _ in range(int(shape[0])))
        return tuple(sympy.Integer(0) for _ in range(int(shape[0])))
    matrices = entry.get("matrices")
    if matrices is not None:
        if matrices.get("planar"):
            return Product(tuple(Factor(str(name)) for name in matrices.get("names", ())))
        return sympy.Tuple(*(sympy.MatrixSymbol(name, int(rows), int(cols))
                             for name, (rows, cols) in matrices.get("shapes", {}).items()))
    return sympy.Integer(0)


# --- checking an answers file -----------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class KitProblem:
    """An answer that cannot be read (or is of the wrong shape), as today's grading words it."""

    exercise: str
    part: str | None
    message: str
    line: int | None


@dataclass(frozen=True, slots=True)
class KitCheck:
    """What a kit can say of an answers file: which answers cannot be read, and nothing of right or wrong."""

    problems: tuple[KitProblem, ...]
    warnings: tuple[str, ...]
    answered: int  # answers (and parts) that could be read
    missing: tuple[str, ...]  # exercise ids (id.part) with no answer yet

    @property
    def readable(self) -> bool:
        return not self.problems


def check_answers(kit: Kit, answers: AnswersFile, *,
                  answer_types: Registry[AnswerType] = ANSWER_TYPES) -> KitCheck:
    """Read every answer of `answers` as grading would and check its shape and part names; never
    compares with a key (the kit has none). Returns the problems, in the words grading uses."""
    exercises = [exercise for exercise, _ in kit.exercises]
    warnings = list(unknown_answers(exercises, answers.answers))
    problems: list[KitProblem] = []
    answered = 0
    missing: list[str] = []
    for exercise, parts in kit.exercises:
        raw = answers.answers.get(exercise.id)
        line = answers.lines.get(exercise.id)
        if raw is None:
            missing.append(exercise.id)
            continue
        if exercise.has_parts and not isinstance(raw, Mapping):
            problems.append(KitProblem(exercise.id, None, f"This question has parts ({', '.join(map(str, parts))}); "
                                       "answer each by name.", line))
            continue
        if exercise.has_parts:
            stray = sorted(str(key) for key in raw if str(key) not in exercise.parts)
            if stray:
                warnings.append(f"{exercise.id}: {unknown_parts_sentence(stray, list(exercise.parts))}")
        for name, part in parts.items():
            part_raw = raw if name is None else raw.get(name)
            if part_raw is None:
                missing.append(f"{exercise.id}.{name}")
                continue
            message = _problem(exercise, name, part, part_raw, answer_types)
            if message is None:
                answered += 1
            else:
                problems.append(KitProblem(exercise.id, name, message, line))
    return KitCheck(tuple(problems), tuple(warnings), answered, tuple(missing))


def _problem(exercise: Exercise, name: str | None, part: KitPart, raw: Any,
             answer_types: Registry[AnswerType]) -> str | None:
    answer_type = answer_types[part.settings.type]
    context = Context.for_part(exercise, name, part.stand_in)
    read = answer_type.read(LiteralAnswer(raw).raw, context)
    value = getattr(read, "value", read)  # a Noted reading carries its value
    if isinstance(value, FormatFailure):
        return _failure_text(value)
    if part.settings.type in SHAPED and _shape_of(value) != _shape_of(part.stand_in):
        return answer_type.mismatch_feedback(value, Match(False), context)
    return None


def _shape_of(value: Any) -> tuple[int, ...] | None:
    if isinstance(value, sympy.MatrixBase):
        return tuple(value.shape)
    if isinstance(value, tuple):
        return (len(value), len(value[0])) if value and isinstance(value[0], tuple) else (len(value),)
    return None


def _failure_text(failure: FormatFailure) -> str:
    text = failure.message
    if failure.example:
        text += f" {failure.example}"
    return text


__all__ = ["KIT_FILE", "Kit", "KitCheck", "KitError", "KitProblem", "check_answers", "is_kit", "kit_bank",
           "load_kit", "write_kit_bank"]
