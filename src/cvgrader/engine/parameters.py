"""A kind's parameters as exact values: what a spec (or a student's drawn variant) writes, converted and checked."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import sympy

from cvgrader.engine import exact
from cvgrader.core.model import Kind, Param, ParamType
from cvgrader.core.transforms import ELEMENTARY_ARITY


def convert_param(param: Param, raw: object, symbols: Mapping[str, sympy.Symbol]) -> Any:
    """The exact value of one parameter. Raises exact.ValueProblem saying what was expected."""
    if param.type is ParamType.NUMBER:
        return exact.scalar(raw, symbols)
    if param.type is ParamType.VECTOR:
        return exact.vector(raw, symbols)
    if param.type is ParamType.MATRIX:
        return exact.matrix(raw, symbols)
    if param.type is ParamType.PRODUCT:
        return exact.product(raw, ELEMENTARY_ARITY, symbols)
    if param.type is ParamType.WORDS:
        return tuple(raw)  # type: ignore[arg-type]
    return raw


def convert_params(kind: Kind, raw: Mapping[str, Any], symbols: Mapping[str, sympy.Symbol],
                   report: Callable[[str, str], None] | None = None) -> dict[str, Any] | None:
    """Exact parameters with defaults filled in, checked by the kind.

    Each problem goes to `report(name, message)` and the result is None; without `report`, the
    first problem raises exact.ValueProblem.
    """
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
