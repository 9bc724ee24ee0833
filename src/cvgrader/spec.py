"""Loading exercise spec files: every problem of a file reported as `file:line: path: message`."""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import sympy

from . import exact
from .kinds import KINDS
from .kinds.base import Kind, Param, ParamType
from .kinds.transform2d import ELEMENTARY_ARITY
from .model import (AnswerSpec, ChoiceOption, Exercise, Mistake, Reveal, Tolerance,
                    ToleranceMode)
from .prompts import placeholders
from .registry import Registry
from .yamlio import Located, YamlError, load_file

# A kind's own answer type, and the types a spec may grade it as instead.
_COMPATIBLE = {"vector": {"vector", "homogeneous", "direction"}, "matrix": {"matrix"}}
_SPEC_KEYED = {"choice", "text"}  # parts whose key is in the spec itself, not computed by the kind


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


class SpecError(Exception):
    """The instructor's mistakes in one or more exercise files, all of them."""

    def __init__(self, problems: list[Problem]):
        super().__init__("\n".join(str(problem) for problem in problems))
        self.problems = problems


def display_path(path: Path) -> str:
    """A path as the user typed it: relative to the working directory where that is shorter."""
    try:
        relative = os.path.relpath(path)
    except ValueError:  # another drive on Windows
        return str(path)
    return relative if not relative.startswith("..") else str(path)


class _Collector:
    def __init__(self, file: str, located: Located):
        self.file, self.located, self.problems = file, located, []

    def add(self, path: tuple[str | int, ...], message: str) -> None:
        dotted = ".".join(str(step) for step in path)
        self.problems.append(Problem(self.file, self.located.line_of(path), dotted, message))


def load_exercise(path: Path, kinds: Registry[Kind] = KINDS) -> Exercise:
    """Load and validate one spec file; raises SpecError listing every problem in it."""
    file = display_path(path)
    try:
        located = load_file(path)
    except YamlError as error:
        raise SpecError([Problem(file, error.line, "", error.message)]) from None
    problems = _Collector(file, located)
    data = located.data
    if not isinstance(data, dict):
        problems.add((), "an exercise file must be a mapping of keys such as id, title, kind")
        raise SpecError(problems.problems)
    kind_name = data.get("kind") if isinstance(data.get("kind"), str) and data.get("kind") in kinds else None
    validator = _validator(kinds, kind_name)
    for error in sorted(validator.iter_errors(data), key=lambda error: list(map(str, error.absolute_path))):
        for where, message in _schema_messages(error, kinds, data):
            problems.add(where, message)
    if problems.problems:
        raise SpecError(_by_line(problems.problems))
    exercise = _build(data, path, kinds[data["kind"]], problems)
    if problems.problems or exercise is None:
        raise SpecError(_by_line(problems.problems))
    from .engine import solve  # the engine needs a built exercise; a spec that cannot be solved is invalid

    try:
        solve(exercise)
    except exact.ValueProblem as problem:
        problems.add(("mistakes",), str(problem))
    except (ValueError, ArithmeticError, TypeError) as error:
        problems.add(("params",), f"the {exercise.kind.name} solver cannot solve these parameters: {error}")
    if not problems.problems and exercise.variants is not None and exercise.variants.varies:
        _sample_variant(exercise, problems)
    if problems.problems:
        raise SpecError(problems.problems)
    return exercise


def _sample_variant(exercise: Exercise, problems: _Collector) -> None:
    """Draw one variant with a throwaway secret, so a broken distribution fails at load, not in class."""
    from .variants import VariantError, variant

    try:
        variant(exercise, student="spec-check", secret="spec-check")
    except (VariantError, exact.ValueProblem, ValueError, TypeError, KeyError) as error:
        problems.add(("variants",), f"cannot draw a variant: {error}")


def load_exercises(directory: Path, kinds: Registry[Kind] = KINDS) -> tuple[list[Exercise], list[Problem]]:
    """Every spec in a folder, in the order students see them, and every problem found in any of them."""
    exercises: list[Exercise] = []
    problems: list[Problem] = []
    files = sorted(directory.glob("*.yaml"), key=lambda file: _natural(file.stem))
    if not files:
        problems.append(Problem(display_path(directory), None, "", "no exercise files (*.yaml) here"))
    for file in files:
        try:
            exercises.append(load_exercise(file, kinds))
        except SpecError as error:
            problems.extend(error.problems)
    return exercises, problems


def _natural(text: str) -> list[object]:
    return [int(piece) if piece.isdigit() else piece for piece in re.split(r"(\d+)", text)]


def _by_line(problems: list[Problem]) -> list[Problem]:
    return sorted(problems, key=lambda problem: problem.line or 0)


@lru_cache(maxsize=256)
def _validator(kinds: Registry[Kind], kind_name: str | None) -> Any:
    # jsonschema costs ~0.1 s to import; only loading specs needs it.
    import jsonschema

    from .schema import exercise_schema

    return jsonschema.Draft202012Validator(exercise_schema(kinds, only_kind=kind_name))


_TYPE_NAMES = {"number": "a number", "string": "text", "array": "a list", "object": "a mapping",
               "integer": "a whole number", "boolean": "true or false", "null": "nothing"}


def _schema_messages(error: Any, kinds: Registry[Kind], data: dict[str, Any]) -> Iterable[tuple[tuple[str | int, ...], str]]:
    path = tuple(error.absolute_path)
    check, expected, instance = error.validator, error.validator_value, error.instance
    if check == "type":
        names = [expected] if isinstance(expected, str) else list(expected)
        if names == ["number", "string"]:
            wanted = "a number"
        else:
            wanted = " or ".join(_TYPE_NAMES.get(name, name) for name in names)
        yield path, f"expected {wanted}, got {exact.describe(instance)}"
    elif check == "required":
        present = set(instance) if isinstance(instance, dict) else set()
        for name in expected:
            if name not in present:
                yield (*path, name), f"missing; {_required_hint(path, name, kinds.get(str(data.get('kind'))))}"
    elif check == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        for name in instance:
            if name not in error.schema.get("properties", {}):
                hint = f"expected one of: {', '.join(allowed)}" if allowed else "this kind takes no parameters"
                yield (*path, name), f"unknown key; {hint}"
    elif check == "enum":
        if path == ("kind",):
            yield path, f"unknown exercise kind {instance!r}; known kinds: {', '.join(kinds)}"
        else:
            yield path, f"expected one of: {', '.join(map(str, expected))}; got {instance!r}"
    elif check in ("minItems", "maxItems"):
        yield path, f"expected {'at least' if check == 'minItems' else 'at most'} {expected} entries, got {len(instance)}"
    elif check in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        relation = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}[check]
        yield path, f"expected a number {relation} {expected}, got {instance}"
    elif check == "anyOf" and path and path[0] == "variants":
        yield path, "expected a literal value, a list of entries, or a distribution such as {range: [1, 5]}"
    elif check == "oneOf" and path and path[0] == "mistakes":
        yield path, "give exactly one of params, formula or answer"
    elif check == "enum" and len(path) == 2 and path[0] == "detectors":
        yield path, f"unknown detector; expected one of: {', '.join(expected)}"
    elif check == "pattern":
        yield path, f"{instance!r} is not a valid name (letters, digits and _ only)"
    elif check == "minProperties":
        yield path, "must not be empty"
    elif check == "minLength":
        yield path, "must not be empty"
    else:
        yield path, error.message


def _required_hint(path: tuple, name: str, kind: Kind | None) -> str:
    if kind is not None and path == ("params",) and (param := kind.param(name)) is not None:
        return f"the {kind.name} kind needs it: {param.doc}"
    if kind is not None and path == () and name == "params":
        needed = ", ".join(param.name for param in kind.params if param.required)
        return f"the {kind.name} kind needs the parameters {needed}"
    return "this key is required"


# --- building the exercise from schema-valid data ---------------------------------------------

_GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "theta": "θ", "phi": "φ", "lambda": "λ", "sigma": "σ",
          "omega": "ω", "delta": "δ", "mu": "μ"}


def _symbols(raw: Mapping[str, list[str]]) -> dict[str, sympy.Symbol]:
    """Every spelling a student may use for each declared symbol: k_u also as ku, alpha also as α."""
    spellings: dict[str, sympy.Symbol] = {}
    for name, aliases in raw.items():
        symbol = sympy.Symbol(name)
        for spelling in (name, name.replace("_", ""), _GREEK.get(name), *aliases):
            if spelling:
                spellings.setdefault(spelling, symbol)
    return spellings


def convert_param(param: Param, raw: object, symbols: Mapping[str, sympy.Symbol]) -> Any:
    """The exact value of one parameter; raises exact.ValueProblem."""
    if param.type is ParamType.NUMBER:
        return exact.scalar(raw, symbols)
    if param.type is ParamType.VECTOR:
        return exact.vector(raw, symbols)
    if param.type is ParamType.MATRIX:
        return exact.matrix(raw, symbols)
    if param.type is ParamType.PRODUCT:
        return exact.product(str(raw), ELEMENTARY_ARITY, symbols)
    if param.type is ParamType.WORDS:
        return tuple(raw)  # type: ignore[arg-type]
    return raw


def convert_params(kind: Kind, raw: Mapping[str, Any], symbols: Mapping[str, sympy.Symbol],
                   report: Any = None) -> dict[str, Any] | None:
    """Exact parameters with defaults filled in; problems go to `report(name, message)` or raise."""
    params: dict[str, Any] = {}
    failed = False
    for param in kind.params:
        value = raw.get(param.name, param.default)
        try:
            params[param.name] = convert_param(param, value, symbols)
        except exact.ValueProblem as problem:
            if report is None:
                raise
            report(param.name, str(problem))
            failed = True
    if failed:
        return None
    for name, message in kind.check(params):
        if report is None:
            raise exact.ValueProblem(f"params.{name}: {message}")
        report(name, message)
        failed = True
    return None if failed else params


def _build(data: dict[str, Any], path: Path, kind: Kind, problems: _Collector) -> Exercise | None:
    if str(data["id"]) != path.stem:
        problems.add(("id",), f"{data['id']!r} does not match the file name {path.name!r}; name the file {data['id']}.yaml")
    symbols = _symbols(data.get("symbols", {}))
    raw_params = data.get("params", {})
    params = convert_params(kind, raw_params, symbols, lambda name, message: problems.add(("params", name), message))
    tolerance = _tolerance(data.get("tolerance")) if "tolerance" in data else Tolerance()
    single, parts = _answers(data["answer"], kind, problems)
    mistakes = tuple(_mistake(raw, index, kind, parts, problems) for index, raw in enumerate(data.get("mistakes", [])))
    seen_names: set[str] = set()
    for index, mistake in enumerate(mistakes):
        if mistake.name in seen_names:
            problems.add(("mistakes", index, "name"), f"mistake name {mistake.name!r} is used twice; names must be unique")
        seen_names.add(mistake.name)
    texts = [(("prompt",), data["prompt"])] + [(("answer", "parts", part, "label"), spec.label)
                                               for part, spec in parts.items() if spec.label]
    for where, text in texts:
        for name in placeholders(text):
            if kind.param(name) is None:
                problems.add(where, f"{{{{{name}}}}} names no parameter of the {kind.name} kind")
    rules = _variant_rules(data.get("variants"), kind, problems)
    if params is None or problems.problems:
        return None
    exercise = Exercise(
        id=str(data["id"]), title=data["title"], prompt=data["prompt"], topic=data["topic"],
        points=float(data["points"]), kind=kind, params=params, raw_params=raw_params, symbols=symbols,
        answer=single, parts=parts, tolerance=tolerance, reveal=Reveal(data.get("reveal", "answer")),
        mistakes=mistakes, source=path, variants=rules,
        detectors={name: (setting.get("credit"), setting.get("feedback"))
                   for name, setting in data.get("detectors", {}).items()},
    )
    if rules is not None and not _printed_numbers_meet_constraints(exercise, rules, problems):
        return None
    return exercise


def _variant_rules(raw: Mapping[str, Any] | None, kind: Kind, problems: _Collector) -> Any:
    if raw is None:
        return None
    draw = raw.get("draw", {})
    for name, distribution in draw.items():
        param = kind.param(name)
        if param is None:
            problems.add(("variants", "draw", name), f"the {kind.name} kind has no parameter {name!r}")
            continue
        primary = [key for key in _PRIMARY_DRAW_KEYS if key in distribution]
        if len(primary) != 1:
            problems.add(("variants", "draw", name), "give exactly one of " + ", ".join(_PRIMARY_DRAW_KEYS))
    if raw.get("fixed") and draw:
        problems.add(("variants", "draw"), "a fixed exercise draws nothing; remove draw or fixed")
    from .variants import VariantRules

    return VariantRules(fixed=bool(raw.get("fixed", False)), draw=draw, constraints=tuple(raw.get("constraints", [])))


_PRIMARY_DRAW_KEYS = ("choices", "family", "range", "entries", "each", "rows", "format")


def _printed_numbers_meet_constraints(exercise: Exercise, rules: Any, problems: _Collector) -> bool:
    from .variants import VariantError, satisfies

    try:
        ok = satisfies(exercise, rules)
    except (exact.ValueProblem, VariantError, KeyError, TypeError, ValueError) as error:
        problems.add(("variants", "constraints"), f"cannot be evaluated: {error}")
        return False
    if not ok:
        problems.add(("variants", "constraints"), "the printed parameters do not meet these constraints")
    return ok


def _tolerance(raw: Mapping[str, Any] | None) -> Tolerance | None:
    if raw is None:
        return None
    absolute = float(raw.get("absolute", Tolerance().absolute))
    for mode in (ToleranceMode.RELATIVE, ToleranceMode.SIGFIGS, ToleranceMode.DECIMALS):
        if mode.value in raw:
            return Tolerance(mode, float(raw[mode.value]), absolute)
    return Tolerance(ToleranceMode.ABSOLUTE, absolute, absolute)


def _answers(raw: dict[str, Any], kind: Kind, problems: _Collector) -> tuple[AnswerSpec | None, dict[str, AnswerSpec]]:
    kind_parts = kind.answer if isinstance(kind.answer, Mapping) else None
    if "parts" in raw:
        extra = sorted(set(raw) - {"parts"})
        if extra:
            problems.add(("answer", extra[0]), "an answer with parts takes its settings inside each part")
        if kind_parts is None:
            problems.add(("answer", "parts"), f"the {kind.name} kind gives a single {kind.answer} answer, not parts")
            return None, {}
        parts = {}
        for name, part in raw["parts"].items():
            parts[str(name)] = _answer_spec(part, ("answer", "parts", name), kind, kind_parts.get(str(name)), problems)
            if str(name) not in kind_parts and part.get("type") not in _SPEC_KEYED:
                known = ", ".join(kind_parts) or "none"
                problems.add(("answer", "parts", name), f"the {kind.name} kind computes no part {name!r} "
                             f"(its parts: {known}); only choice and text parts can be keyed in the spec")
        for name, part in parts.items():
            if part.distinct_from is not None and part.distinct_from not in parts:
                problems.add(("answer", "parts", name, "distinct_from"), f"no part named {part.distinct_from!r}")
        return None, parts
    if "type" not in raw:
        problems.add(("answer", "type"), "missing; give the answer's type, or its parts")
        return None, {}
    if kind_parts:
        problems.add(("answer",), f"the {kind.name} kind gives the parts {', '.join(kind_parts)}; list them under parts")
        return None, {}
    computed = kind.answer if isinstance(kind.answer, str) else None
    return _answer_spec(raw, ("answer",), kind, computed, problems), {}


def _answer_spec(raw: dict[str, Any], where: tuple, kind: Kind, computed: str | None,
                 problems: _Collector) -> AnswerSpec:
    answer_type = raw["type"]
    if computed is not None and answer_type not in _COMPATIBLE.get(computed, {computed}):
        allowed = ", ".join(sorted(_COMPATIBLE.get(computed, {computed})))
        problems.add((*where, "type"), f"the {kind.name} kind computes a {computed}; grade it as: {allowed}")
    if computed is None and answer_type not in _SPEC_KEYED:
        problems.add((*where, "type"), f"the {kind.name} kind computes nothing here, so the answer must be "
                     "a choice or text keyed in the spec")
    options = tuple(ChoiceOption(o["id"], o["text"], o.get("correct"), o.get("feedback")) for o in raw.get("options", []))
    if answer_type == "choice":
        _check_options(options, raw, where, computed is not None, problems)
    elif "options" in raw or "select" in raw:
        problems.add((*where, "options" if "options" in raw else "select"), f"only a choice answer has options, not a {answer_type}")
    if answer_type == "text" and not raw.get("model"):
        problems.add((*where, "model"), "missing; a free-text answer needs a model answer to show beside it")
    tolerance = _tolerance(raw.get("tolerance"))
    return AnswerSpec(type=answer_type, label=raw.get("label"), options=options, select=raw.get("select", "one"),
                      model=raw.get("model"), up_to_scale=bool(raw.get("up_to_scale", False)),
                      distinct_from=raw.get("distinct_from"), tolerance=tolerance)


def _check_options(options: tuple[ChoiceOption, ...], raw: dict[str, Any], where: tuple, computed: bool,
                   problems: _Collector) -> None:
    if not options:
        problems.add((*where, "options"), "missing; a choice answer needs at least two options")
        return
    seen: set[str] = set()
    for index, option in enumerate(options):
        if option.id in seen:
            problems.add((*where, "options", index, "id"), f"option id {option.id!r} is used twice")
        seen.add(option.id)
        if computed and option.correct is not None:
            problems.add((*where, "options", index, "correct"), "the kind computes the right option here; remove 'correct'")
    if not computed:
        right = [option for option in options if option.correct]
        if not right:
            problems.add((*where, "options"), "no option is marked correct: true")
        elif raw.get("select", "one") == "one" and len(right) > 1:
            problems.add((*where, "options"), f"{len(right)} options are correct but select is 'one'; use select: all")


def _mistake(raw: dict[str, Any], index: int, kind: Kind, parts: Mapping[str, AnswerSpec],
             problems: _Collector) -> Mistake:
    where = ("mistakes", index)
    part = raw.get("part")
    if parts and part is None:
        problems.add((*where, "part"), f"missing; this exercise has parts ({', '.join(parts)}): say which one this mistake is about")
    elif part is not None and part not in parts:
        problems.add((*where, "part"), f"no part named {part!r}" + (f"; parts: {', '.join(parts)}" if parts else ""))
    if "params" in raw:
        for name in raw["params"]:
            if kind.param(name) is None:
                problems.add((*where, "params", name), f"the {kind.name} kind has no parameter {name!r}")
    return Mistake(name=raw["name"], feedback=raw["feedback"], credit=float(raw.get("credit", 0)), part=part,
                   params=raw.get("params"), formula=raw.get("formula"), answer=raw.get("answer"))
