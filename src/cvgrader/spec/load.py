"""Loading spec files: YAML, the JSON Schema, building, solving and checking every value an answer is compared with."""

from __future__ import annotations

import copy
import dataclasses
import math
import re
from collections.abc import Iterator
from functools import lru_cache
from pathlib import Path
from typing import Any

import sympy

from cvgrader.engine import exact
from cvgrader.core import formatting
from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import ShapeError, read_and_match
from cvgrader.engine.solve import Solution, solve
from cvgrader.engine.kinds import KINDS
from cvgrader.core.model import Exercise, Kind, LiteralAnswer, Mistake, VariantRules
from cvgrader.parsing import FormatFailure
from cvgrader.io.paths import display_path
from cvgrader.engine.prompts import PLACEHOLDER
from cvgrader.core.registry import Registry
from cvgrader.engine.variants import MIN_ACCEPTANCE, VariantError, acceptance, satisfies, variant
from cvgrader.io.yamlio import YamlError, load_file
from cvgrader.spec.build import build_exercise, kept_mistakes
from cvgrader.spec.messages import schema_messages
from cvgrader.spec.problems import Collector, Problem, SpecError
from cvgrader.spec.schema import exercise_schema


# Problems in these sections leave nothing sound to solve; problems elsewhere (a mistake, the
# variants, a detector) do not stop the other checks.
_BLOCKING = (("kind",), ("params",), ("declare",), ("where",), ("answer",), ("symbols",))


def load_exercise(path: Path, kinds: Registry[Kind] = KINDS,
                  answer_types: Registry[AnswerType] = ANSWER_TYPES) -> Exercise:
    """Load and validate one spec file.

    Returns the exercise, solved once (the engine remembers its solution). Raises SpecError
    listing every problem of the file, found in one pass: YAML, schema, building, solving, a key
    or mistake of the wrong shape for its answer type, a mistake that gives the right answer,
    constraints the printed numbers break, a variant that cannot be drawn. Only a section whose
    problems leave nothing to check further (an unknown kind, parameters that cannot be read) keeps
    the checks that depend on it from running.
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
    data, skip = _schema_check(data, kinds, answer_types, kind_name, problems)
    if kind_name is None:
        raise SpecError(_by_line(problems.problems))
    exercise = build_exercise(data, path, kinds[kind_name], problems, answer_types, skip=skip)
    if exercise is not None and not any(problems.under(section) for section in _BLOCKING):
        _check_solved(exercise, kept_mistakes(data, skip, problems), problems, answer_types)
    if problems.problems or exercise is None:
        raise SpecError(_by_line(problems.problems))
    return exercise


def _schema_check(data: dict[str, Any], kinds: Registry[Kind], answer_types: Registry[AnswerType],
                  kind_name: str | None, problems: Collector) -> tuple[dict[str, Any], set[tuple]]:
    """Report every schema error; return the data without the unknown keys it names, and the sections
    whose values it refused (for the builder to leave out rather than report again)."""
    validator = _validator(kinds, answer_types, kind_name)
    skip: set[tuple] = set()
    unknown: list[tuple] = []
    for error in sorted(validator.iter_errors(data), key=lambda error: list(map(str, error.absolute_path))):
        for where, message in schema_messages(error, kinds, data):
            problems.add(where, message)
        path = tuple(error.absolute_path)
        if error.validator == "additionalProperties":
            unknown += [(*path, name) for name in error.instance if name not in error.schema.get("properties", {})]
        elif error.validator == "required":
            present = error.instance if isinstance(error.instance, dict) else {}
            skip |= {_section((*path, name)) for name in error.validator_value if name not in present}
        else:
            skip.add(_section(path))
    for path, value in non_finite(data):
        # YAML's .inf and .nan are floats that pass every schema bound (NaN compares false with all).
        problems.add(path, f"expected a finite number, got {value}: a spec's numbers (points, tolerances, "
                           "credits, parameters, ranges) must be finite")
        skip.add(_section(path))
    problems.harmless.update(unknown)
    if unknown:
        data = copy.deepcopy(data)
        for *parent, name in unknown:
            container = data
            for step in parent:
                container = container[step]
            container.pop(name, None)
    return data, skip


def non_finite(value: Any, path: tuple = ()) -> Iterator[tuple[tuple, float]]:
    """Every number in a spec's data that is infinite or NaN, with its path; nowhere is one meant."""
    if isinstance(value, float) and not math.isfinite(value):
        yield path, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from non_finite(item, (*path, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            yield from non_finite(item, (*path, index))


def _section(path: tuple) -> tuple:
    """The part of a spec a fault at `path` makes unusable: one mistake, or a whole top-level key."""
    if len(path) >= 2 and path[0] == "mistakes" and isinstance(path[1], int):
        return path[:2]
    return path[:1]


def _check_solved(exercise: Exercise, indices: list[int], problems: Collector,
                  answer_types: Registry[AnswerType]) -> None:
    """Solve the exercise, and check every value an answer is compared with, every mistake against the
    right answer, and the variants; each mistake that cannot be computed is reported and set aside."""
    try:
        solution = solve(exercise)
        sound = exercise
    except (exact.ValueProblem, ValueError, ArithmeticError, TypeError):
        sound, solution, indices = _sound_part(exercise, indices, problems)
        if solution is None:
            return
    check_values(sound, solution, problems, answer_types, indices=indices)
    _check_distinct(sound, solution, indices, problems, answer_types)
    rules = sound.variants
    if rules is not None and not problems.under(("variants",)):
        _check_printed_numbers(sound, rules, problems)
        if rules.varies:
            _check_own_numbers(sound, rules, problems)
        if rules.varies and not problems.under(("variants",)):
            _sample_variant(sound, problems)


def _sound_part(exercise: Exercise, indices: list[int],
                problems: Collector) -> tuple[Exercise, Solution | None, list[int]]:
    """The exercise without the mistakes that cannot be computed (each reported), its solution, and the
    spec indices of the mistakes it keeps; no solution when the answer itself cannot be computed."""
    try:
        solve(dataclasses.replace(exercise, mistakes=()))
    except exact.ValueProblem as problem:
        problems.add(getattr(problem, "where", None) or ("params",), str(problem))
        return exercise, None, []
    except (ValueError, ArithmeticError, TypeError) as error:
        problems.add(("params",), f"the {exercise.kind.name} solver cannot solve these parameters: {error}")
        return exercise, None, []
    kept: list[tuple[int, Mistake]] = []
    for index, mistake in zip(indices, exercise.mistakes):
        try:
            solve(dataclasses.replace(exercise, mistakes=(mistake,)))
        except (exact.ValueProblem, ValueError, ArithmeticError, TypeError) as error:
            source = "formula" if mistake.formula is not None else "params"
            problems.add(("mistakes", index, source), str(error))
        else:
            kept.append((index, mistake))
    sound = dataclasses.replace(exercise, mistakes=tuple(mistake for _, mistake in kept))
    return sound, solve(sound), [index for index, _ in kept]


def check_values(exercise: Exercise, solution: Solution, problems: Collector,
                 answer_types: Registry[AnswerType] = ANSWER_TYPES, *, indices: list[int] | None = None) -> None:
    """Every key and mistake value in its answer type's shape, so grading never meets one it cannot compare.

    `indices` gives each mistake's place in the spec file, where the builder left some out.
    """
    settings_by_part = exercise.answer_settings()
    for part, settings in settings_by_part.items():
        where = ("answer",) if part is None else ("answer", "parts", part)
        context = Context.for_part(exercise, part, solution.part(part))
        try:
            answer_types[settings.type].conform(solution.part(part), context)
        except ShapeError as error:
            problems.add(where, f"the {exercise.kind.name} kind's answer does not fit a {settings.type} answer: {error}")
    for index, mistake in zip(indices if indices is not None else range(len(exercise.mistakes)), exercise.mistakes):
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


def _check_distinct(exercise: Exercise, solution: Solution, indices: list[int], problems: Collector,
                    answer_types: Registry[AnswerType]) -> None:
    """A mistake whose value is the right answer for the printed numbers could never be told from it."""
    settings_by_part = exercise.answer_settings()
    for index, mistake in zip(indices, exercise.mistakes):
        settings = settings_by_part.get(mistake.part)
        if settings is None or problems.under(("mistakes", index)):
            continue
        expected = solution.part(mistake.part)
        context = Context.for_part(exercise, mistake.part, expected)
        try:
            reading = read_and_match(answer_types[settings.type], solution.mistakes[mistake.name], expected, context)
        except ShapeError:
            continue  # check_values reported it
        except Exception:  # noqa: BLE001 - a comparison that fails is grading's to report, item by item (error)
            continue
        if reading.equal:
            shown = formatting.plain(reading.value)
            problems.add(("mistakes", index), f"gives the right answer for the printed numbers ({shown}), so no "
                         "answer could ever be told to have made this mistake: change its formula or params so it "
                         "differs from the right answer, or remove it")


def _check_printed_numbers(exercise: Exercise, rules: VariantRules, problems: Collector) -> None:
    for index, constraint in enumerate(rules.constraints):
        where = ("variants", "constraints", index)
        try:
            ok = satisfies(exercise, VariantRules(constraints=(constraint,)))
        except (exact.ValueProblem, VariantError, KeyError, TypeError, ValueError) as error:
            problems.add(where, f"cannot be evaluated: {error}")
            continue
        if not ok:
            problems.add(where, "the printed parameters do not meet this constraint")


_PRINTED = re.compile(r"\bprinted\b", re.IGNORECASE)


def _student_texts(exercise: Exercise) -> list[tuple[tuple, str]]:
    """Every text a student is shown, with its place in the spec: prompt, labels, options, feedback."""
    texts: list[tuple[tuple, str]] = [(("prompt",), exercise.prompt)]
    for name, settings in exercise.answer_settings().items():
        where = ("answer",) if name is None else ("answer", "parts", name)
        if settings.label:
            texts.append(((*where, "label"), settings.label))
        for index, option in enumerate(settings.options):
            texts.append(((*where, "options", index, "text"), option.text))
            if option.feedback:
                texts.append(((*where, "options", index, "feedback"), option.feedback))
    texts += [(("mistakes", index, "feedback"), mistake.feedback) for index, mistake in enumerate(exercise.mistakes)]
    texts += [(("detectors", name, "feedback"), feedback) for name, (_, feedback) in exercise.detectors.items()
              if feedback]
    return texts


def _literal_texts(value: Any) -> list[str]:
    """How a printed value would be written in a text: 45, 0.5; (1, 3) and [1, 3] for a vector."""
    if isinstance(value, sympy.Expr) and value.is_number:
        # Small integers are in every sentence (3x4, step 2); a drawn 45 or 0.25 is a value.
        return [formatting.plain(value)] if not (value.is_Integer and abs(value) < 10) else []
    if isinstance(value, tuple) and value and all(isinstance(entry, sympy.Expr) for entry in value):
        entries = ", ".join(formatting.plain(entry) for entry in value)
        return [f"({entries})", f"[{entries}]"]
    return []


def _check_own_numbers(exercise: Exercise, rules: VariantRules, problems: Collector) -> None:
    """A varying spec speaks to each student of their own numbers: no text may state a drawn
    parameter's printed value or refer to the printed assignment (`{{name}}` shows theirs)."""
    for where, text in _student_texts(exercise):
        bare = PLACEHOLDER.sub("", text)
        if _PRINTED.search(bare):
            problems.add(where, "speaks of the printed assignment, but each student gets their own numbers: say it "
                                "of theirs with a {{name}} placeholder, or leave the printed ones out")
        for name in rules.draw:
            for literal in _literal_texts(exercise.params.get(name)):
                if re.search(rf"(?<![\w.]){re.escape(literal)}(?![\w.])", bare):
                    problems.add(where, f"states {literal}, the printed value of {name}, which each student draws "
                                        f"anew: write {{{{{name}}}}} to show theirs, or leave it out")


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
