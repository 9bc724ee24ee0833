"""The registry of exercise kinds, the decorator that fills it, and small exact helpers the solvers share."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy

from cvgrader.core.model import REQUIRED, Kind, Param, Params, ParamType
from cvgrader.core.registry import Registry
from cvgrader.core.transforms import degrees

__all__ = ["KINDS", "REQUIRED", "Kind", "Param", "ParamType", "Params", "as_tuple", "column", "degrees",
           "dehomogenise", "homogeneous", "kind"]


KINDS: Registry[Kind] = Registry("exercise kind")


def kind(registry: Registry[Kind] = KINDS, **fields: Any) -> Callable[[Callable[[Params], Any]], Kind]:
    """Register the decorated solver as a kind; the kind's name is the solver's name."""

    def wrap(solve: Callable[[Params], Any]) -> Kind:
        summary = (solve.__doc__ or "").strip().splitlines()[0] if solve.__doc__ else solve.__name__
        return registry.add(solve.__name__, Kind(name=solve.__name__, summary=summary, solve=solve, **fields))

    return wrap


def column(values: tuple[sympy.Expr, ...]) -> sympy.ImmutableMatrix:
    """A column vector of exact values."""
    return sympy.ImmutableMatrix(len(values), 1, list(values))


def as_tuple(matrix: sympy.MatrixBase) -> tuple[sympy.Expr, ...]:
    """A matrix's entries as a tuple, each expanded and rationalised as a key shows it."""
    # radsimp puts 1/sqrt(2) as sqrt(2)/2, the form a key shows; exact arithmetic does the rest.
    return tuple(sympy.radsimp(sympy.expand(entry)) for entry in matrix)


def homogeneous(point: tuple[sympy.Expr, ...]) -> sympy.ImmutableMatrix:
    """A point with a 1 appended, as a column: its homogeneous coordinates."""
    return column((*point, sympy.Integer(1)))


def dehomogenise(point: sympy.MatrixBase | tuple[sympy.Expr, ...]) -> tuple[sympy.Expr, ...]:
    """Divide by the last coordinate; a zero there is a point at infinity, which has no cartesian form."""
    entries = list(point)
    w = entries[-1]
    if w == 0:
        raise ValueError("the point is at infinity (its last coordinate is 0)")
    return tuple(sympy.radsimp(sympy.cancel(entry / w)) for entry in entries[:-1])
