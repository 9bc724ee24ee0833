"""Formula specs: the Kind a spec declares (declare:, where:, each answer's formula:), checked at load.

A built-in kind fixes its parameters in Python; a formula spec declares its own, so its Kind is
made here, per spec, in two steps: `provisional_kind` from the declarations alone (enough to read
the parameters and the answer settings), then `finished_kind`, once the printed parameters are
known, from what the formulas actually yield for them: the answer's shape, and whether the spec can
be solved once with symbols for all variants.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from dataclasses import replace
from typing import Any

import sympy

from cvgrader.answers import AnswerType
from cvgrader.engine.kinds.formula import (FormulaProblem, Program, declared_param, describe_shape, program_kind, reserved, shape_of,
                             shape_problem, solver_of)
from cvgrader.core.model import Kind, Param
from cvgrader.parsing.formulas import FUNCTION_NAMES
from cvgrader.core.registry import Registry
from cvgrader.spec.messages import did_you_mean
from cvgrader.spec.problems import Collector

# A single number is graded as a number, or as an expression where the spec's type says so.
_SCALAR_SHAPES = ("number", "expression")


def declared_params(data: Mapping[str, Any], problems: Collector, skip: Collection[tuple]) -> tuple[Param, ...]:
    """The parameters under declare:, each checked: a type the language knows, a name it does not reserve."""
    raw = data.get("declare")
    if ("declare",) in skip or not isinstance(raw, Mapping):
        return ()  # the schema said what is wrong with it
    params = []
    for name, declaration in raw.items():
        found = declared_param(str(name), declaration)
        if isinstance(found, str):
            problems.add(("declare", name), found)
        elif reserved(str(name)):
            problems.add(("declare", name), f"{name!r} is a function or constant of the formula language; give the "
                         "parameter another name")
        else:
            params.append(found)
    return tuple(params)


def _steps(data: Mapping[str, Any], params: tuple[Param, ...], problems: Collector) -> tuple[tuple[str, str], ...]:
    raw = data.get("where") or {}
    declared = {param.name for param in params}
    steps = []
    for name, text in raw.items() if isinstance(raw, Mapping) else ():
        if reserved(str(name)):
            problems.add(("where", name), f"{name!r} is a function or constant of the formula language ({_meaning(name)}), "
                         f"so a step cannot take its name, and the formulas that use {name} read the language's own: "
                         f"name the step otherwise, e.g. {name}_{1}")
        elif name in declared:
            problems.add(("where", name), f"{name!r} is a declared parameter; name the step otherwise")
        else:
            steps.append((str(name), text))
    return tuple(steps)


def _meaning(name: str) -> str:
    """What a reserved name is in the formula language, said in a few words."""
    known = {"R": "the 2D rotation R(θ)", "T": "the 2D translation T(tx, ty)", "S": "the scaling S(sx, sy)",
             "pi": "the constant π", "e": "the constant e", "E": "the constant e"}
    return known.get(name, "a function" if name in FUNCTION_NAMES else "a constant")


def _formulas(data: Mapping[str, Any], answer_types: Registry[AnswerType],
              problems: Collector) -> tuple[tuple[tuple[str | None, Any], ...], dict[str | None, str]]:
    """Each computed answer's formula, and the answer type each says it is graded as."""
    answer = data.get("answer") if isinstance(data.get("answer"), Mapping) else {}
    parts = answer.get("parts") if isinstance(answer.get("parts"), Mapping) else None
    entries = [(None, answer)] if parts is None else [(str(name), part) for name, part in parts.items()
                                                       if isinstance(part, Mapping)]
    formulas, types = [], {}
    for part, settings in entries:
        where = ("answer",) if part is None else ("answer", "parts", part)
        answer_type = answer_types.get(str(settings.get("type")))
        if answer_type is None:
            continue  # the schema (or the answer's own check) says what is wrong with its type
        if answer_type.keyed_in_spec:
            if "formula" in settings:
                problems.add((*where, "formula"), f"a {answer_type.name} answer is keyed in the spec; remove formula")
            continue
        types[part] = answer_type.name
        if "formula" not in settings:
            problems.add((*where, "formula"), "missing; a formula exercise computes each answer from a formula over "
                         "its parameters, e.g. formula: dehom(K d)")
            continue
        formulas.append((part, settings["formula"]))
    return tuple(formulas), types


def provisional_kind(data: Mapping[str, Any], symbols: Mapping[str, sympy.Symbol], problems: Collector,
                     answer_types: Registry[AnswerType], skip: Collection[tuple]) -> Kind:
    """The spec's Kind from its declarations: its parameters, and answers of the shapes its types name.

    Its check does nothing: what the formulas make of the printed numbers is reported, at the
    formula that fails, by finished_kind.
    """
    params = declared_params(data, problems, skip)
    steps = _steps(data, params, problems)
    formulas, types = _formulas(data, answer_types, problems)
    program = Program(params, steps, formulas, tuple(sorted(symbols.items())))
    # A single answer keyed in the spec (a choice) leaves nothing to compute, as for the conceptual kind.
    answer: str | dict[str, str] = types[None] if None in types else dict(types)
    return replace(program_kind(program, answer), check=_no_check)


def _no_check(params: Mapping[str, Any]) -> list[tuple[str, str]]:
    return []


def check_printed(kind: Kind, raw_params: Mapping[str, Any], problems: Collector) -> bool:
    """Every declared parameter printed, and nothing undeclared; True when so (shapes are checked once read)."""
    ok = True
    declared = {param.name: param for param in kind.params}
    for name in raw_params:
        if name not in declared:
            problems.add(("params", name), f"not declared; add it under declare: with its type"
                         f"{did_you_mean(name, declared)}")
            ok = False
    for param in kind.params:
        if param.name not in raw_params:
            problems.add(("params",), f"missing {param.name}; give the printed value of every declared parameter")
            ok = False
    return ok


def finished_kind(provisional: Kind, params: Mapping[str, Any], problems: Collector,
                  answer_types: Registry[AnswerType], mistakes: tuple[Any, ...] = ()) -> Kind | None:
    """The spec's Kind with the answer shapes its formulas yield for the printed `params`; None (with
    each problem reported where it lies) when a formula cannot be evaluated or its shape cannot be graded.

    `mistakes` are the mistakes' formulas: a spec is solved once with symbols for all variants only
    when neither they nor the answers need a large exact solve."""
    solver = solver_of(provisional)
    assert solver is not None
    failed = False
    for param in provisional.params:
        problem = shape_problem(param, params[param.name])
        if problem is not None:
            problems.add(("params", param.name), problem)
            failed = True
    if failed:
        return None
    try:
        answers, heavy = solver.probe(params, mistakes)
    except FormulaProblem as problem:
        problems.add(problem.where, str(problem))
        return None
    shapes: dict[str | None, str] = {}
    declared_answer = provisional.answer
    for part, value in answers.items():
        declared_type = declared_answer if part is None else declared_answer[part]  # type: ignore[index]
        shape = shape_of(value)
        if shape == "number" and declared_type in _SCALAR_SHAPES:
            shape = declared_type
        answer_type = answer_types[declared_type]
        if not answer_type.can_grade(shape):
            allowed = ", ".join(name for name, other in answer_types.items() if other.can_grade(shape))
            where = ("answer", "formula") if part is None else ("answer", "parts", part, "formula")
            problems.add(where, f"gives {describe_shape(value)}, which a {declared_type} answer cannot grade; grade it "
                         f"as {allowed}, or change the formula")
            failed = True
        shapes[part] = shape
    if failed:
        return None
    answer: str | dict[str, str] = shapes[None] if None in shapes else {str(k): v for k, v in shapes.items()}
    return program_kind(solver.program, answer, symbolic=not heavy)


def refuse_formula_keys(data: Mapping[str, Any], kind: Kind, problems: Collector) -> None:
    """declare:, where: and formula: belong to formula exercises; another kind computes its answer itself."""
    for key in ("declare", "where"):
        if key in data:
            problems.add((key,), f"only a formula exercise has {key}:; the {kind.name} kind's parameters are its own "
                         "(use kind: formula to write the answer as formulas)")
    answer = data.get("answer") if isinstance(data.get("answer"), Mapping) else {}
    parts = answer.get("parts") if isinstance(answer.get("parts"), Mapping) else {}
    for where, settings in [(("answer",), answer), *((("answer", "parts", name), part) for name, part in parts.items())]:
        if isinstance(settings, Mapping) and "formula" in settings:
            problems.add((*where, "formula"), f"the {kind.name} kind computes this answer itself; only a formula "
                         "exercise has formula: here (mistakes may still have one)")
