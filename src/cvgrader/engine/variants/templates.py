"""Variant templates: an exercise solved once with its drawn parameters as symbols, then substituted.

Solving exactly is what costs; a class's worth of keys is one symbolic solution per exercise and
a substitution per student. Kinds that branch on values (identify_transform) are solved per student.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

import sympy

from cvgrader.engine import exact
from cvgrader.engine.solve import Solution, solve
from cvgrader.core.model import Exercise, ParamType
from cvgrader.core.values import Dimensions, Factor, Product


@dataclass(slots=True)
class Template:
    """An exercise solved once with its drawn parameters as symbols, ready for substitution."""

    exercise: Exercise
    symbols: dict[str, Any]  # parameter -> its symbolic stand-in (a Symbol, tuple or matrix of them)
    solution: Solution | None  # None where the kind branches on values: then each variant is solved


def template_for(exercise: Exercise) -> Template:
    """The exercise solved once with symbols for its drawn parameters (no solution where the kind branches on values)."""
    rules = exercise.variants
    assert rules is not None
    stand_ins: dict[str, Any] = {}
    for name, distribution in rules.draw.items():
        param = exercise.kind.param(name)
        assert param is not None
        stand_ins[name] = _stand_in(name, param.type, distribution)
    if not exercise.kind.symbolic or any(value is None for value in stand_ins.values()):
        return Template(exercise, stand_ins, None)
    symbolic = dataclasses.replace(exercise, params={**exercise.params, **stand_ins})
    return Template(exercise, stand_ins, solve(symbolic))


def _stand_in(name: str, param_type: ParamType, distribution: Any) -> Any:
    """Symbols in the shape of a parameter, where its distribution draws (literal entries stay)."""
    if param_type is ParamType.NUMBER:
        return sympy.Symbol(f"variant_{name}")
    if param_type is ParamType.VECTOR:
        entries = _entries(distribution)
        if entries is None:
            return None
        return tuple(sympy.Symbol(f"variant_{name}_{i}") if isinstance(entry, Mapping) else exact.scalar(entry, {})
                     for i, entry in enumerate(entries))
    if param_type is ParamType.MATRIX and isinstance(distribution, Mapping) and "rows" in distribution:
        rows = []
        for i, row in enumerate(distribution["rows"]):
            entries = _entries(row)
            if entries is None:
                return None
            rows.append([sympy.Symbol(f"variant_{name}_{i}_{j}") if isinstance(entry, Mapping) else exact.scalar(entry, {})
                         for j, entry in enumerate(entries)])
        return sympy.ImmutableMatrix(rows)
    return None  # words, products, whole-vector choices: solved per variant


def _entries(distribution: Any) -> list[Any] | None:
    """The per-entry distributions of a drawn vector, or None when it is drawn whole (choices)."""
    if isinstance(distribution, list):
        return distribution
    if isinstance(distribution, Mapping) and "entries" in distribution:
        return list(distribution["entries"])
    if isinstance(distribution, Mapping) and "each" in distribution:
        return [distribution["each"]] * int(distribution["length"])
    return None


def solution_for(mine: Exercise, params: Mapping[str, Any], template: Template | None) -> Solution:
    """The exact answers of an exercise with drawn `params`: the template substituted, or solved afresh."""
    if template is None or template.solution is None:
        return solve(mine)
    substitution: dict[sympy.Symbol, Any] = {}
    for name, stand_in in template.symbols.items():
        value = params[name]
        if isinstance(stand_in, sympy.Symbol):
            substitution[stand_in] = value
        else:
            for symbol, entry in zip(list(stand_in), list(value)):
                if isinstance(symbol, sympy.Symbol):
                    substitution[symbol] = entry
    return Solution(substitute(template.solution.expected, substitution),
                    _LazyMistakes(template.solution.mistakes, substitution))


class _LazyMistakes(Mapping):
    """A variant's mistake values, substituted only when a wrong answer is checked against them."""

    def __init__(self, templates: Mapping[str, Any], substitution: dict[sympy.Symbol, Any]):
        self._templates, self._substitution, self._done = templates, substitution, {}

    def __getitem__(self, name: str) -> Any:
        if name not in self._done:
            self._done[name] = substitute(self._templates[name], self._substitution)
        return self._done[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._templates)

    def __len__(self) -> int:
        return len(self._templates)


def substitute(value: Any, substitution: Mapping[sympy.Symbol, Any]) -> Any:
    """Put concrete values for symbols into any expected-answer value."""
    if not substitution:
        return value
    if isinstance(value, Mapping):
        return {name: substitute(part, substitution) for name, part in value.items()}
    if isinstance(value, tuple):
        return tuple(substitute(entry, substitution) for entry in value)
    if isinstance(value, Product):
        return Product(tuple(Factor(f.name, substitute(f.args, substitution), f.inverse, f.transpose)
                             for f in value.factors))
    if isinstance(value, (str, frozenset, Dimensions)) or value is None:
        return value
    if isinstance(value, sympy.Basic):
        return value.xreplace(substitution)
    return value
