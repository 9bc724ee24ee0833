"""The reference engine: an exercise's exact expected answer and the exact value of each of its mistakes."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import sympy

from cvgrader.core.memo import BoundedMemo
from cvgrader.engine import exact
from cvgrader.core.model import Exercise, LiteralAnswer, Mistake, ParamType
from cvgrader.engine.parameters import convert_param


@dataclass(frozen=True, slots=True)
class Solution:
    """The exact answer (a value, or part name -> value) and each mistake's value, by mistake name."""

    expected: Any
    mistakes: Mapping[str, Any] = field(default_factory=dict)

    def part(self, name: str | None) -> Any:
        return self.expected if name is None else self.expected[name]


def solve(exercise: Exercise) -> Solution:
    """Solve an exercise exactly. Raises exact.ValueProblem for a spec whose mistakes cannot be computed.

    Pure: the bank that loaded the exercise keeps its solution (spec.bank.Bank.solution); a variant
    carries its own.
    """
    computed = exercise.kind.solve(exercise.params)
    expected = _shape(exercise, computed)
    mistakes = {mistake.name: _mistake_value(exercise, mistake) for mistake in exercise.mistakes}
    return Solution(expected, mistakes)


def _shape(exercise: Exercise, computed: Any) -> Any:
    """The expected answer: what the kind computed, and the spec's own key where it computes none."""
    if not exercise.has_parts:
        assert exercise.answer is not None
        return exercise.answer.key if exercise.answer.key is not None else computed
    return {name: computed[name] if isinstance(computed, Mapping) and name in computed else settings.key
            for name, settings in exercise.parts.items()}


def _mistake_value(exercise: Exercise, mistake: Mistake) -> Any:
    if mistake.params is not None:
        try:
            params = {**exercise.params, **{name: _override(exercise, name, raw) for name, raw in mistake.params.items()}}
        except exact.ValueProblem as problem:
            raise exact.ValueProblem(f"mistake {mistake.name}: params.{problem}") from None
        return part_of(exercise.kind.solve(params), mistake.part)
    if mistake.formula is not None:
        return _formula(exercise, mistake)
    return LiteralAnswer(mistake.answer)


def part_of(computed: Any, part: str | None) -> Any:
    """One part of what a kind's solver returned (the whole of a single answer)."""
    return computed[part] if part is not None and isinstance(computed, Mapping) else computed


def _override(exercise: Exercise, name: str, raw: Any) -> Any:
    """A mistake's replacement for one parameter. Numbers, vectors and matrices are formulas over the
    kind's names (`angle: "-angle"` rotates the other way, whatever angle a student drew); words and
    products are read as written."""
    param = exercise.kind.param(name)
    assert param is not None  # the loader refuses overrides of parameters the kind lacks
    try:
        if param.type in (ParamType.NUMBER, ParamType.VECTOR, ParamType.MATRIX):
            value = evaluate_formula(exercise, raw)
            return sympy.ImmutableMatrix(value) if param.type is ParamType.MATRIX else value
        return convert_param(param, raw, exercise.symbols)
    except exact.ValueProblem as problem:
        raise exact.ValueProblem(f"{name}: {problem}") from None


def _formula(exercise: Exercise, mistake: Mistake) -> Any:
    try:
        return evaluate_formula(exercise, mistake.formula)
    except exact.ValueProblem as problem:
        raise exact.ValueProblem(f"mistake {mistake.name}: formula: {problem}") from None


def evaluate_formula(exercise: Exercise, formula: Any) -> Any:
    """Evaluate an answer-shaped formula over the kind's names, e.g. [-f*X/Z, -f*Y/Z] for 1a.

    Used by mistakes and by variant constraints; raises exact.ValueProblem naming the usable names.
    A kind with a formula language of its own (the formula kind) evaluates its formulas itself.
    """
    if exercise.kind.evaluate is not None:
        return exercise.kind.evaluate(exercise.params, formula)
    names = exercise.kind.formula_names(exercise.params)
    template, placeholders = _compiled_formula(exercise, formula, names)
    # Only the names the formula uses: a kind may compute some names only when asked (camera_chain's ch).
    used = set().union(*(entry.free_symbols for entry in template)) if isinstance(template, tuple) \
        else template.free_symbols
    substitution = {placeholders[name]: names[name] for name in names if placeholders[name] in used}
    # Exact values, compared by value, never shown: no simplification is owed them.
    if isinstance(template, tuple):
        return tuple(entry.xreplace(substitution) for entry in template)
    return template.xreplace(substitution)


# A formula is read once per kind, spelling and set of names, then evaluated by substitution:
# variant constraints are checked for every draw of every student. The memo is keyed by content
# (what is read decides what it means), so it is a pure function's cache, and it is bounded.
_COMPILED: BoundedMemo[tuple, tuple[Any, dict[str, sympy.Symbol]]] = BoundedMemo(2048)


def _compiled_formula(exercise: Exercise, formula: Any, names: Mapping[str, Any]) -> tuple[Any, dict[str, sympy.Symbol]]:
    key = (exercise.kind.name, repr(formula), tuple(names), tuple(sorted(exercise.symbols.items())))
    return _COMPILED.get_or_make(key, lambda: _compile_formula(exercise, formula, names))


def _compile_formula(exercise: Exercise, formula: Any, names: Mapping[str, Any]) -> tuple[Any, dict[str, sympy.Symbol]]:
    placeholders = {name: sympy.Symbol(f"_formula_{name}") for name in names}
    symbols = {**exercise.symbols, **placeholders}
    try:
        if isinstance(formula, list) and formula and all(isinstance(row, list) for row in formula):
            template: Any = exact.matrix(formula, symbols)
        elif isinstance(formula, list):
            template = exact.vector(formula, symbols)
        else:
            template = exact.scalar(formula, symbols)
    except exact.ValueProblem as problem:
        known = ", ".join(sorted(names)) or "none"
        raise exact.ValueProblem(f"{problem} (names you can use: {known})") from None
    return template, placeholders
