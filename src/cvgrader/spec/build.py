"""Building an Exercise from a spec's schema-valid data: parameters, answers, mistakes and variant rules."""

from __future__ import annotations

import math
import re
from collections.abc import Collection, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import sympy

from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.answers.base import GENERIC
from cvgrader.answers.forms import FORMS
from cvgrader.engine.kinds.formula import FORMULA
from cvgrader.core.model import (FOLLOW_THROUGH, AnswerSettings, ChoiceOption, Exercise, Kind, Mistake, Param, ParamType, Reveal,
                     Tolerance, ToleranceMode, VariantRules)
from cvgrader.engine.parameters import convert_params
from cvgrader.parsing import AngleUnit
from cvgrader.engine.prompts import placeholders
from cvgrader.core.registry import Registry
from cvgrader.engine.variants.constraints import CONSTRAINTS
from cvgrader.engine.variants.distributions import check_distribution, drawn_shape
from cvgrader.spec.declared import check_printed, finished_kind, provisional_kind, refuse_formula_keys
from cvgrader.spec.messages import did_you_mean
from cvgrader.spec.problems import Collector

# Keys every answer (or part) may carry, whatever its type; the rest belong to the type.
COMMON_SETTINGS = ("type", "label", "tolerance", "form", "form_credit", "uses", "formula")

_GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "theta": "θ", "phi": "φ", "lambda": "λ", "sigma": "σ",
          "omega": "ω", "delta": "δ", "mu": "μ"}

PRIMARY_DRAW_KEYS = ("choices", "family", "range", "entries", "each", "rows", "format")


def symbol_spellings(raw: Mapping[str, list[str]]) -> dict[str, sympy.Symbol]:
    """Every spelling a student may use for each declared symbol: k_u also as ku, alpha also as α."""
    spellings: dict[str, sympy.Symbol] = {}
    for name, aliases in raw.items():
        symbol = sympy.Symbol(name)
        for spelling in (name, name.replace("_", ""), _GREEK.get(name), *aliases):
            if spelling:
                spellings.setdefault(spelling, symbol)
    return spellings


def kept_mistakes(data: Mapping[str, Any], skip: Collection[tuple] = (), problems: Collector | None = None) -> list[int]:
    """The indices of the spec's mistakes that are built: those the schema found no fault in, and (given
    the problems found so far) those without a problem of their own, which the exercise leaves out."""
    raw = data.get("mistakes")
    if not isinstance(raw, list) or ("mistakes",) in skip:
        return []
    return [index for index, mistake in enumerate(raw) if ("mistakes", index) not in skip and isinstance(mistake, dict)
            and (problems is None or not problems.under(("mistakes", index)))]


def build_exercise(data: dict[str, Any], path: Path, kind: Kind, problems: Collector,
                   answer_types: Registry[AnswerType] = ANSWER_TYPES, *, skip: Collection[tuple] = ()) -> Exercise | None:
    """The Exercise `data` describes, with every problem found added to `problems`; None when it cannot be made.

    `skip` names the sections the schema found wrong (("params",), ("mistakes", 2), ...): they are
    left out, not reported twice. An exercise is returned even when other sections have problems, so
    the loader can go on to solve and check the sound ones: one pass finds every problem of a file.
    """
    if ("id",) not in skip and str(data.get("id")) != path.stem:
        problems.add(("id",), f"{data['id']!r} does not match the file name {path.name!r}; name the file {data['id']}.yaml")
    if ("points",) not in skip and "points" in data and not math.isfinite(float(data["points"])):
        # NaN slips past the schema's bounds: every comparison is false
        problems.add(("points",), f"expected a finite number of points, got {data['points']}")
    symbols = symbol_spellings(data.get("symbols", {})) if ("symbols",) not in skip else {}
    formula = kind.name == FORMULA
    if formula:
        kind = provisional_kind(data, symbols, problems, answer_types, skip)
    else:
        refuse_formula_keys(data, kind, problems)
    raw_params = data.get("params", {})
    params = None
    if ("params",) not in skip and (not formula or check_printed(kind, raw_params, problems)):
        params = convert_params(kind, raw_params, symbols, lambda name, message: problems.add(("params", name), message))
    tolerance = _tolerance(data.get("tolerance")) if "tolerance" in data and ("tolerance",) not in skip else Tolerance()
    answer_ok = ("answer",) not in skip and isinstance(data.get("answer"), dict)
    single, parts = _answers(data["answer"], kind, problems, answer_types) if answer_ok else (None, {})
    rules = _variant_rules(data.get("variants"), kind, problems) if ("variants",) not in skip else None
    mistakes = tuple(_mistake(data["mistakes"][index], index, kind, parts if answer_ok else None, rules, problems)
                     for index in kept_mistakes(data, skip))
    seen_names: set[str] = set()
    for index, mistake in zip(kept_mistakes(data, skip), mistakes):
        if mistake.name in seen_names:
            problems.add(("mistakes", index, "name"), f"mistake name {mistake.name!r} is used twice; names must be unique")
        seen_names.add(mistake.name)
    texts = [(("prompt",), data.get("prompt") if ("prompt",) not in skip else None)]
    texts += [(("answer", "parts", part, "label"), settings.label) for part, settings in parts.items() if settings.label]
    texts += [(("mistakes", index, "feedback"), raw.get("feedback")) for index, raw in enumerate(data.get("mistakes") or [])
              if isinstance(raw, dict)]
    for where, text in texts:
        for name in placeholders(text) if isinstance(text, str) else ():
            if kind.param(name) is None and formula and isinstance(data.get("where"), Mapping) \
                    and name in data["where"]:
                problems.add(where, f"{{{{{name}}}}} is a where: step; a prompt shows parameters only, never a step "
                             "(steps are computed from the numbers a student must use): show the parameters it "
                             "is made of, or declare it as a parameter")
            elif kind.param(name) is None:
                known = [param.name for param in kind.params]
                problems.add(where, f"{{{{{name}}}}} names no parameter of the {kind.name} kind{did_you_mean(name, known)}")
    # Options and detectors' feedback are shown as text too, with no placeholders filled in.
    for where, text in texts + _option_and_detector_texts(data):
        for message in _markup_problems(text) if isinstance(text, str) else ():
            problems.add(where, message)
    detectors = data.get("detectors", {}) if ("detectors",) not in skip else {}
    if answer_ok:
        _check_detectors(detectors, single, parts, answer_types, problems)
    if formula and params is not None and answer_ok and not problems.under(("answer",)):
        finished = finished_kind(kind, params, problems, answer_types,
                                 tuple(mistake.formula for mistake in mistakes if mistake.formula is not None))
        if finished is None:
            params = None  # the formulas fail for the printed numbers: nothing to solve
        else:
            kind = finished
    if params is None or not answer_ok or (single is None and not parts):
        return None
    # A mistake with a fault of its own is left out, so the sound ones can still be solved and checked.
    mistakes = tuple(mistake for index, mistake in zip(kept_mistakes(data, skip), mistakes)
                     if index in kept_mistakes(data, skip, problems))
    return Exercise(
        id=str(data.get("id", path.stem)), title=str(data.get("title", "")), prompt=str(data.get("prompt", "")),
        topic=str(data.get("topic", "")), points=_points(data, skip), kind=kind, params=params,
        raw_params=raw_params, symbols=symbols, answer=single, parts=parts, tolerance=tolerance,
        reveal=Reveal(data.get("reveal", "answer")) if ("reveal",) not in skip else Reveal.ANSWER,
        mistakes=mistakes, source=path, variants=rules,
        detectors={name: (setting.get("credit"), setting.get("feedback")) for name, setting in detectors.items()
                   if isinstance(setting, Mapping)},
        detectors_off=frozenset(name for name, setting in detectors.items() if not isinstance(setting, Mapping)),
        detectors_revealing=frozenset(name for name, setting in detectors.items()
                                      if isinstance(setting, Mapping) and setting.get("reveals_key")),
        angles=_unit(data.get("angles")) if ("angles",) not in skip else None,
        follow_through=float(data.get("follow_through", FOLLOW_THROUGH)) if ("follow_through",) not in skip
        else FOLLOW_THROUGH,
    )


def _unit(raw: Any) -> AngleUnit | None:
    return AngleUnit(raw) if raw in {unit.value for unit in AngleUnit} else None


def _points(data: Mapping[str, Any], skip: Collection[tuple]) -> float:
    # A spec whose points the schema refused is still built, to find its other problems; it never loads.
    return float(data["points"]) if ("points",) not in skip and "points" in data else 1.0


# Prompts and feedback are Markdown with $…$ math, shown as text: markup in them would be escaped
# and shown to students as tags, so it is refused where an instructor can fix it.
_HTML_TAG = re.compile(r"<\s*/?\s*(script|style|iframe|img|a|div|span|p|br|svg|object|embed|link|meta|form|input|"
                       r"button|table|html|body|head|base|textarea|video|audio|source|details|template)\b", re.I)
_BRACES = re.compile(r"\{\{(.*?)\}\}|\{%.*?%\}", re.S)


def _option_and_detector_texts(data: Mapping[str, Any]) -> list[tuple[tuple[Any, ...], Any]]:
    """Each choice option's text and feedback and each detector's feedback, with its path in the spec."""
    answer = data.get("answer")
    answers = [(("answer",), answer)] if isinstance(answer, Mapping) else []
    parts = answer.get("parts") if isinstance(answer, Mapping) else None
    if isinstance(parts, Mapping):
        answers += [(("answer", "parts", name), part) for name, part in parts.items() if isinstance(part, Mapping)]
    found = []
    for where, settings in answers:
        options = settings.get("options")
        for index, option in enumerate(options if isinstance(options, list) else []):
            if isinstance(option, Mapping):
                found += [((*where, "options", index, key), option.get(key)) for key in ("text", "feedback")]
    detectors = data.get("detectors")
    if isinstance(detectors, Mapping):
        found += [(("detectors", name, "feedback"), setting.get("feedback")) for name, setting in detectors.items()
                  if isinstance(setting, Mapping)]
    return found


def _markup_problems(text: str) -> list[str]:
    found = []
    if (tag := _HTML_TAG.search(text)) is not None:
        found.append(f"raw HTML ({tag.group(0).strip()}…) is not allowed: prompts and feedback are Markdown with $…$ "
                     "math, shown as text")
    for match in _BRACES.finditer(text):
        inner = (match.group(1) or "").strip()
        if not inner.isidentifier():
            found.append(f"{match.group(0)[:40]!r} is not a placeholder: only {{{{name}}}} of a parameter is "
                         "filled in; write other braces inside $…$ math or escape them")
    return found


def _check_detectors(detectors: Mapping[str, Any], single: AnswerSettings | None, parts: Mapping[str, AnswerSettings],
                     answer_types: Registry[AnswerType], problems: Collector) -> None:
    """A spec may configure only a detector that one of its answers' types can fire."""
    types = [answer_types[settings.type] for settings in ([single] if single else list(parts.values()))
             if settings.type in answer_types]
    possible = {name for answer_type in types for name in answer_type.generic}
    for name in detectors:
        if name in GENERIC and name not in possible:
            kinds_of_answer = ", ".join(sorted({answer_type.name for answer_type in types})) or "no"
            problems.add(("detectors", name), f"the {name} detector never applies to a {kinds_of_answer} answer")


def _variant_rules(raw: Mapping[str, Any] | None, kind: Kind, problems: Collector) -> VariantRules | None:
    if raw is None:
        return None
    draw = raw.get("draw", {})
    for name, distribution in draw.items():
        param = kind.param(name)
        if param is None:
            known = [param.name for param in kind.params]
            problems.add(("variants", "draw", name), f"the {kind.name} kind has no parameter {name!r}"
                         f"{did_you_mean(name, known)}")
            continue
        primary = [key for key in PRIMARY_DRAW_KEYS if key in distribution]
        if len(primary) != 1:
            problems.add(("variants", "draw", name), "give exactly one of " + ", ".join(PRIMARY_DRAW_KEYS))
            continue
        for message in check_distribution(distribution):
            problems.add(("variants", "draw", name), message)
        shape, wanted = drawn_shape(distribution), _param_shape(param)
        if shape is not None and wanted is not None and shape != wanted:
            problems.add(("variants", "draw", name), f"draws {_shape_words(shape)}, but {name} is {_shape_words(wanted)}")
    if raw.get("fixed") and draw:
        problems.add(("variants", "draw"), "a fixed exercise draws nothing; remove draw or fixed")
    # A constraint naming no known test is the schema's to report ("unknown key"): it is not evaluated too.
    constraints = tuple(constraint for constraint in raw.get("constraints", []) if isinstance(constraint, Mapping)
                        and len(constraint) == 1 and next(iter(constraint)) in CONSTRAINTS)
    return VariantRules(fixed=bool(raw.get("fixed", False)), draw=draw, constraints=constraints)


def _param_shape(param: Param) -> tuple[int, ...] | None:
    if param.type is ParamType.VECTOR and param.length:
        return (param.length,)
    if param.type is ParamType.MATRIX and param.shape:
        return param.shape
    return None


def _shape_words(shape: tuple[int, ...]) -> str:
    if len(shape) == 1:
        return f"a vector of {shape[0]} entries"
    return "a matrix with rows of different lengths" if shape[1] < 0 else f"a {shape[0]}x{shape[1]} matrix"


def _tolerance(raw: Mapping[str, Any] | None) -> Tolerance | None:
    if raw is None:
        return None
    absolute = float(raw.get("absolute", Tolerance().absolute))
    for mode in (ToleranceMode.RELATIVE, ToleranceMode.SIGFIGS, ToleranceMode.DECIMALS):
        if mode.value in raw:
            return Tolerance(mode, float(raw[mode.value]), absolute)
    return Tolerance(ToleranceMode.ABSOLUTE, absolute, absolute)


def _answers(raw: dict[str, Any], kind: Kind, problems: Collector,
             answer_types: Registry[AnswerType]) -> tuple[AnswerSettings | None, dict[str, AnswerSettings]]:
    kind_parts = kind.answer if isinstance(kind.answer, Mapping) else None
    if "parts" in raw:
        extra = sorted(set(raw) - {"parts"})
        if extra:
            problems.add(("answer", extra[0]), "an answer with parts takes its settings inside each part")
        if kind_parts is None:
            problems.add(("answer", "parts"), f"the {kind.name} kind gives a single {kind.answer} answer, not parts")
            return None, {}
        names = [str(name) for name in raw["parts"]]
        parts = {}
        for name, part in raw["parts"].items():
            parts[str(name)] = _answer_settings(part, ("answer", "parts", name), kind, kind_parts.get(str(name)),
                                                names, problems, answer_types)
            answer_type = answer_types.get(part["type"])
            if str(name) not in kind_parts and answer_type is not None and not answer_type.keyed_in_spec:
                known = ", ".join(kind_parts) or "none"
                keyed = ", ".join(name for name, other in answer_types.items() if other.keyed_in_spec)
                problems.add(("answer", "parts", name), f"the {kind.name} kind computes no part {name!r} "
                             f"(its parts: {known}); only {keyed} parts can be keyed in the spec")
        return None, parts
    if "type" not in raw:
        problems.add(("answer", "type"), "missing; give the answer's type, or its parts")
        return None, {}
    if kind_parts:
        problems.add(("answer",), f"the {kind.name} kind gives the parts {', '.join(kind_parts)}; list them under parts")
        return None, {}
    computed = kind.answer if isinstance(kind.answer, str) else None
    return _answer_settings(raw, ("answer",), kind, computed, [], problems, answer_types), {}


def _answer_settings(raw: dict[str, Any], where: tuple, kind: Kind, computed: str | None, parts: list[str],
                     problems: Collector, answer_types: Registry[AnswerType]) -> AnswerSettings:
    """One answer's settings, checked against its type's own rules; the spec's key where it holds one."""
    type_name = raw["type"]
    answer_type = answer_types.get(type_name)
    if answer_type is None:  # the schema names the registered types; a fresh registry may lack one
        problems.add((*where, "type"), f"unknown answer type {type_name!r}; known: {', '.join(answer_types)}")
        return AnswerSettings(type=type_name)
    if computed is not None and not answer_type.can_grade(computed):
        allowed = ", ".join(name for name, other in answer_types.items() if other.can_grade(computed))
        problems.add((*where, "type"), f"the {kind.name} kind computes a {computed}; grade it as: {allowed}")
    if computed is None and not answer_type.keyed_in_spec:
        keyed = " or ".join(name for name, other in answer_types.items() if other.keyed_in_spec)
        problems.add((*where, "type"), f"the {kind.name} kind computes nothing here, so the answer must be "
                     f"{keyed} keyed in the spec")
    own = set(answer_type.settings_schema)
    for key in raw:
        if key not in COMMON_SETTINGS and key not in own:
            owners = [name for name, other in answer_types.items() if key in other.settings_schema]
            problems.add((*where, key), f"only a {' or '.join(owners) or 'different'} answer has {key}, not a {type_name}")
    options = tuple(ChoiceOption(o["id"], o["text"], o.get("correct"), o.get("feedback")) for o in raw.get("options", []))
    known = {"options", "select", "model", "up_to_scale", "distinct_from", "angles", "unit"}
    settings = AnswerSettings(
        type=type_name, label=raw.get("label"), options=options, select=raw.get("select", "one"),
        model=raw.get("model"), up_to_scale=bool(raw.get("up_to_scale", False)),
        distinct_from=raw.get("distinct_from"), tolerance=_tolerance(raw.get("tolerance")),
        form=tuple(raw.get("form", ())), form_credit=float(raw.get("form_credit", 0.5)),
        uses=tuple(str(name) for name in raw.get("uses", ())), angles=_unit(raw.get("angles")),
        unit=_unit(raw.get("unit")),
        extra={key: value for key, value in raw.items() if key in own and key not in known},
    )
    found = list(answer_type.check_settings(settings, computed=computed is not None, parts=parts))
    here = str(where[-1]) if len(where) == 3 else None
    for index, name in enumerate(settings.uses):
        if name not in parts or here is None or parts.index(name) >= parts.index(here):
            found.append((("uses", index), f"{name!r} is no earlier part of this answer; a part uses only the parts "
                                           f"above it ({', '.join(parts[:parts.index(here)]) if here in parts else 'none'})"))
        elif kind.follow is None:
            found.append((("uses", index), f"the {kind.name} kind cannot solve a part again from a student's own "
                                           "earlier values, so it has no follow-through credit"))
    for index, name in enumerate(settings.form):
        if type_name not in FORMS[name].types:
            found.append((("form", index), f"the {name} form does not apply to a {type_name} answer; it applies to "
                                           f"{', '.join(sorted(FORMS[name].types))}"))
    for path, message in found:
        problems.add((*where, *path), message)
    if computed is None and answer_type.keyed_in_spec and not found:
        settings = replace(settings, key=answer_type.spec_key(settings))
    return settings


def _mistake(raw: dict[str, Any], index: int, kind: Kind, parts: Mapping[str, AnswerSettings] | None,
             rules: VariantRules | None, problems: Collector) -> Mistake:
    """One mistake, checked against the kind and the answer's parts (None: the answer is broken, so its
    parts are unknown and not checked)."""
    where = ("mistakes", index)
    part = raw.get("part")
    if parts is None:
        pass
    elif parts and part is None:
        problems.add((*where, "part"), f"missing; this exercise has parts ({', '.join(parts)}): say which one this mistake is about")
    elif part is not None and part not in parts:
        problems.add((*where, "part"), f"no part named {part!r}" + (f"; parts: {', '.join(parts)}" if parts else "")
                     + did_you_mean(part, parts))
    if "params" in raw:
        known = [param.name for param in kind.params]
        for name in raw["params"]:
            if kind.param(name) is None:
                problems.add((*where, "params", name), f"the {kind.name} kind has no parameter {name!r}"
                             f"{did_you_mean(name, known)}")
    if "answer" in raw and rules is not None and rules.varies and not raw.get("printed_only"):
        problems.add((*where, "answer"), "a literal answer fits only the printed numbers, but this exercise draws "
                     "each student's own, so it would stop matching: write it as a formula (formula:) or as changed "
                     "parameters (params:) so it follows every student's numbers, or add printed_only: true if it "
                     "is meant for the printed numbers only")
    if raw.get("printed_only") and "answer" not in raw:
        problems.add((*where, "printed_only"), "only a literal answer (answer:) can be meant for the printed numbers "
                     "only; a formula or params mistake follows every student's numbers")
    return Mistake(name=raw["name"], feedback=raw["feedback"], credit=float(raw.get("credit", 0)), part=part,
                   params=raw.get("params"), formula=raw.get("formula"), answer=raw.get("answer"),
                   reveals_key=bool(raw.get("reveals_key", False)))
