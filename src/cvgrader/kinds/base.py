"""What an exercise kind is: its parameters, the shape of its answer and its exact solver."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

import sympy

from ..registry import Registry


class ParamType(Enum):
    """How a parameter is written in a spec and what exact value it becomes."""

    NUMBER = "number"  # 10, 0.5, "sqrt(2)", "k_u" -> sympy.Expr
    VECTOR = "vector"  # [3, 2, 1] -> tuple of sympy.Expr
    MATRIX = "matrix"  # [[1, 0], [0, 1]] -> sympy.ImmutableMatrix
    WORD = "word"  # one of `choices` -> str
    WORDS = "words"  # a list of words, e.g. the order transforms are applied in
    PRODUCT = "product"  # "R(45) T(1, 2)" -> values.Product


REQUIRED: Any = object()


@dataclass(frozen=True, slots=True)
class Param:
    """One parameter a kind reads from a spec's `params:`."""

    name: str
    type: ParamType
    doc: str
    default: Any = REQUIRED
    length: int | None = None  # vectors: exact length, when the kind needs one
    shape: tuple[int, int] | None = None  # matrices: exact shape, when the kind needs one
    choices: tuple[str, ...] = ()  # words: the allowed words
    unit: str | None = None  # "degrees" marks an angle, for the degrees-read-as-radians detector

    @property
    def required(self) -> bool:
        return self.default is REQUIRED


Params = Mapping[str, Any]


@dataclass(frozen=True, slots=True)
class Kind:
    """An exercise kind: a small pure solver from exact parameters to the exact answer.

    `answer` is the answer type of a single answer, or a mapping part name -> answer type for a
    kind whose answer has named parts. `check` returns problems with a set of parameters that the
    types alone cannot express (a depth of zero, a point that is not at infinity), each as
    (parameter name, message).
    """

    name: str
    summary: str
    params: tuple[Param, ...]
    answer: str | Mapping[str, str]
    solve: Callable[[Params], Any]
    check: Callable[[Params], list[tuple[str, str]]] = lambda params: []
    # Names a spec's mistake formulas may use, as exact values; the default offers every
    # scalar parameter, each vector entry as name1, name2, ... (P1, P2, P3) and each matrix entry
    # as name<row><col> (M11, M12, ...), counting from 1.
    namespace: Callable[[Params], dict[str, sympy.Expr]] | None = None
    choice_ids: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # part -> ids it can return
    # Whether the solver gives the right answer for symbolic parameters, so a spec can be solved
    # once for all variants; False where it branches on values (identify_transform reads zeros).
    symbolic: bool = True

    def __hash__(self) -> int:
        return hash(self.name)  # registered names are unique; the fields hold unhashable mappings

    def __reduce__(self) -> tuple[Any, tuple[str]]:
        # Solvers and checks are code: a pickled exercise refers to its kind by registered name.
        return (_registered_kind, (self.name,))

    def param(self, name: str) -> Param | None:
        return next((param for param in self.params if param.name == name), None)

    def formula_names(self, params: Params) -> dict[str, sympy.Expr]:
        if self.namespace is not None:
            return self.namespace(params)
        names: dict[str, sympy.Expr] = {}
        for param in self.params:
            value = params.get(param.name)
            if param.type is ParamType.NUMBER:
                names[param.name] = value
            elif param.type is ParamType.VECTOR:
                for index, entry in enumerate(value, start=1):
                    names[f"{param.name}{index}"] = entry
            elif param.type is ParamType.MATRIX:
                for row in range(value.rows):
                    for col in range(value.cols):
                        names[f"{param.name}{row + 1}{col + 1}"] = value[row, col]
        return names


KINDS: Registry[Kind] = Registry("exercise kind")


def _registered_kind(name: str) -> Kind:
    return KINDS[name]


def kind(registry: Registry[Kind] = KINDS, **fields: Any) -> Callable[[Callable[[Params], Any]], Kind]:
    """Register the decorated solver as a kind; the kind's name is the solver's name."""

    def wrap(solve: Callable[[Params], Any]) -> Kind:
        summary = (solve.__doc__ or "").strip().splitlines()[0] if solve.__doc__ else solve.__name__
        return registry.add(solve.__name__, Kind(name=solve.__name__, summary=summary, solve=solve, **fields))

    return wrap


def degrees(angle: sympy.Expr) -> sympy.Expr:
    """An angle in degrees as an exact angle in radians (45 -> pi/4)."""
    return angle * sympy.pi / 180


def column(values: tuple[sympy.Expr, ...]) -> sympy.ImmutableMatrix:
    return sympy.ImmutableMatrix(len(values), 1, list(values))


def as_tuple(matrix: sympy.MatrixBase) -> tuple[sympy.Expr, ...]:
    # radsimp puts 1/sqrt(2) as sqrt(2)/2, the form a key shows; exact arithmetic does the rest.
    return tuple(sympy.radsimp(sympy.expand(entry)) for entry in matrix)


def homogeneous(point: tuple[sympy.Expr, ...]) -> sympy.ImmutableMatrix:
    return column((*point, sympy.Integer(1)))


def dehomogenise(point: sympy.MatrixBase | tuple[sympy.Expr, ...]) -> tuple[sympy.Expr, ...]:
    """Divide by the last coordinate; a zero there is a point at infinity, which has no cartesian form."""
    entries = list(point)
    w = entries[-1]
    if w == 0:
        raise ValueError("the point is at infinity (its last coordinate is 0)")
    return tuple(sympy.radsimp(sympy.cancel(entry / w)) for entry in entries[:-1])
