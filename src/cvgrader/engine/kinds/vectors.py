"""Vector geometry used by the transformations: perpendicular vectors and vector projection."""

from __future__ import annotations

import sympy

from cvgrader.engine.kinds.base import Param, Params, ParamType, kind


def _nonzero(name: str):
    return lambda params: [] if any(entry != 0 for entry in params[name]) else [(name, "expected a nonzero vector")]


@kind(params=(Param("v", ParamType.VECTOR, "the 2D vector", length=2),), answer="direction", check=_nonzero("v"))
def perpendicular_vector(params: Params) -> tuple[sympy.Expr, ...]:
    """(a, b) is perpendicular to (-b, a): their dot product is -ab + ba = 0; so is every multiple."""
    a, b = params["v"]
    return (-b, a)


@kind(
    params=(
        Param("u", ParamType.VECTOR, "the vector to project"),
        Param("v", ParamType.VECTOR, "the direction to project onto"),
    ),
    answer="vector",
    check=lambda params: (_nonzero("v")(params)
                          or ([] if len(params["u"]) == len(params["v"]) else [("v", "expected as many entries as u")])),
)
def vector_projection(params: Params) -> tuple[sympy.Expr, ...]:
    """proj_v u = (u·v / v·v) v."""
    u, v = params["u"], params["v"]
    factor = sum((a * b for a, b in zip(u, v)), sympy.Integer(0)) / sum((b * b for b in v), sympy.Integer(0))
    return tuple(factor * entry for entry in v)
