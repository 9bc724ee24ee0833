"""Loading spec files: YAML, the JSON Schema, building, solving and checking every value an answer is compared with."""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Any

from .. import exact
from ..answers import ANSWER_TYPES, AnswerType, Context
from ..answers.base import ShapeError
from ..engine import Solution, solve
from ..kinds import KINDS
from ..model import Exercise, Kind, LiteralAnswer, VariantRules
from ..parsing import FormatFailure
from ..paths import display_path
from ..registry import Registry
from ..variants import MIN_ACCEPTANCE, VariantError, acceptance, satisfies, variant
from ..yamlio import YamlError, load_file
from .build import build_exercise
from .messages import schema_messages
from .problems import Collector, Problem, SpecError
from .schema import exercise_schema


def load_exercise(path: Path, kinds: Registry[Kind] = KINDS,
                  answer_types: Registry[AnswerType] = ANSWER_TYPES) -> Exercise:
    """Load and validate one spec file.

    Returns the exercise, solved once (the engine remembers its solution). Raises SpecError
    listing every problem of the file: YAML, schema, building, solving, a key or mistake of the
    wrong shape for its answer type, constraints the printed numbers break, a variant that
    cannot be drawn.
    """
    file = display_path(path)
    try:
        located = load_file(path)
    except YamlError as error:
        raise SpecError([Problem(file, error.line, "", error.message)]) from None
    problems = Collector(file, located)
    data = located.data
    if not isinstance(data, dict):
        problems.add((), "an exercise file must be a mapping of keys such as id, title, kind")
        raise SpecError(problems.problems)
    kind_name = data.get("kind") if isinstance(data.get("kind"), str) and data.get("kind") in kinds else None
    validator = _validator(kinds, answer_types, kind_name)
    for error in sorted(validator.iter_errors(data), key=lambda error: list(map(str, error.absolute_path))):
        for where, message in schema_messages(error, kinds, data):
            problems.add(where, message)
    if problems.problems:
        raise SpecError(_by_line(problems.problems))
    exercise = build_exercise(data, path, kinds[data["kind"]], problems, answer_types)
    if problems.problems or exercise is None:
        raise SpecError(_by_line(problems.problems))
    # A spec that cannot be solved, or whose values cannot be compared, is invalid: better here
    # than in front of a class.
    try:
        solution = solve(exercise)
    except exact.ValueProblem as problem:
        problems.add(("mistakes",), str(problem))
    except (ValueError, ArithmeticError, TypeError) as error:
        problems.add(("params",), f"the {exercise.kind.name} solver cannot solve these parameters: {error}")
    else:
        check_values(exercise, solution, problems, answer_types)
    if not problems.problems and exercise.variants is not None:
        _check_printed_numbers(exercise, exercise.variants, problems)
    if not problems.problems and exercise.variants is not None and exercise.variants.varies:
        _sample_variant(exercise, problems)
    if problems.problems:
        raise SpecError(_by_line(problems.problems))
    return exercise


def check_values(exercise: Exercise, solution: Solution, problems: Collector,
                 answer_types: Registry[AnswerType] = ANSWER_TYPES) -> None:
    """Every key and mistake value in its answer type's shape, so grading never meets one it cannot compare."""
    settings_by_part = exercise.answer_settings()
    for part, settings in settings_by_part.items():
        where = ("answer",) if part is None else ("answer", "parts", part)
        context = Context.for_part(exercise, part, solution.part(part))
        try:
            answer_types[settings.type].conform(solution.part(part), context)
        except ShapeError as error:
            problems.add(where, f"the {exercise.kind.name} kind's answer does not fit a {settings.type} answer: {error}")
    for index, mistake in enumerate(exercise.mistakes):
        settings = settings_by_part.get(mistake.part)
        if settings is None:
            continue  # the builder reported the unknown part
        answer_type = answer_types[settings.type]
        context = Context.for_part(exercise, mistake.part, solution.part(mistake.part))
        value = solution.mistakes[mistake.name]
        if isinstance(value, LiteralAnswer):
            read = answer_type.read(value.raw, context)
            if isinstance(read, FormatFailure):
                problems.add(("mistakes", index, "answer"), f"cannot be read as a {settings.type} answer: {read.message}")
            continue
        try:
            answer_type.conform(value, context)
        except ShapeError as error:
            source = "formula" if mistake.formula is not None else "params"
            problems.add(("mistakes", index, source), f"gives a value a {settings.type} answer cannot be "
                         f"compared with: {error}")


def _check_printed_numbers(exercise: Exercise, rules: VariantRules, problems: Collector) -> None:
    try:
        ok = satisfies(exercise, rules)
    except (exact.ValueProblem, VariantError, KeyError, TypeError, ValueError) as error:
        problems.add(("variants", "constraints"), f"cannot be evaluated: {error}")
        return
    if not ok:
        problems.add(("variants", "constraints"), "the printed parameters do not meet these constraints")


def _sample_variant(exercise: Exercise, problems: Collector) -> None:
    """Draw one variant with a throwaway secret, so a broken distribution fails at load, not in class."""
    try:
        variant(exercise, student="spec-check", secret="spec-check")
        share = acceptance(exercise)
    except (VariantError, exact.ValueProblem, ValueError, TypeError, KeyError, ArithmeticError) as error:
        problems.add(("variants",), f"cannot draw a variant: {error}")
        return
    if share < MIN_ACCEPTANCE:
        problems.add(("variants", "constraints"), f"only {share:.0%} of draws meet the constraints and the kind's "
                     f"checks, so some students would get no variant at all: loosen the constraints or narrow "
                     f"the distributions (at least {MIN_ACCEPTANCE:.0%} must pass)")


def load_exercises(directory: Path, kinds: Registry[Kind] = KINDS,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES) -> tuple[list[Exercise], list[Problem]]:
    """Every spec in a folder, in the order students see them (1a, 1b, …, 1j, 2a), and every problem
    found in any of them; a folder without specs is itself a problem. Never raises SpecError."""
    exercises: list[Exercise] = []
    problems: list[Problem] = []
    files = sorted(directory.glob("*.yaml"), key=lambda file: _natural(file.stem))
    if not files:
        problems.append(Problem(display_path(directory), None, "", "no exercise files (*.yaml) here"))
    for file in files:
        try:
            exercises.append(load_exercise(file, kinds, answer_types))
        except SpecError as error:
            problems.extend(error.problems)
    return exercises, problems


def _natural(text: str) -> list[object]:
    return [int(piece) if piece.isdigit() else piece for piece in re.split(r"(\d+)", text)]


def _by_line(problems: list[Problem]) -> list[Problem]:
    return sorted(problems, key=lambda problem: problem.line or 0)


def _validator(kinds: Registry[Kind], answer_types: Registry[AnswerType], kind_name: str | None) -> Any:
    # Keyed by the registries' sizes too: a course's extension may register more after a first load.
    return _validator_for(kinds, len(kinds), answer_types, len(answer_types), kind_name)


@lru_cache(maxsize=256)
def _validator_for(kinds: Registry[Kind], _kind_count: int, answer_types: Registry[AnswerType], _type_count: int,
                   kind_name: str | None) -> Any:
    # Lazy for start-up time: jsonschema costs ~0.1 s to import, and a bank-cache hit never needs it.
    import jsonschema

    return jsonschema.Draft202012Validator(exercise_schema(kinds, answer_types, only_kind=kind_name))
