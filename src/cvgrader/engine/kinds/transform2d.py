"""2D transformations as 3x3 homogeneous matrices: apply, compose, identify and invert them."""

from __future__ import annotations

import sympy

from cvgrader.core.transforms import ELEMENTARY, ELEMENTARY_ARITY, rotation, scaling, translation
from cvgrader.core.values import Factor, Product
from cvgrader.engine.kinds.base import Param, Params, ParamType, as_tuple, homogeneous, kind


def factor_matrix(factor: Factor) -> sympy.ImmutableMatrix:
    """The concrete matrix of an elementary factor such as T(1, 2) or R(45)^-1."""
    matrix = ELEMENTARY[factor.name](*factor.args)
    if factor.transpose:
        matrix = matrix.T
    if factor.inverse:
        matrix = matrix.inv()
    return sympy.ImmutableMatrix(sympy.simplify(matrix))


def product_matrix(product: Product) -> sympy.ImmutableMatrix:
    """The exact 3x3 matrix of a product of elementary transforms."""
    result = sympy.ImmutableMatrix(sympy.eye(3))
    for factor in product.factors:
        result = result * factor_matrix(factor)
    return sympy.ImmutableMatrix(sympy.simplify(result))


def _apply(matrix: sympy.MatrixBase, point: tuple[sympy.Expr, ...]) -> tuple[sympy.Expr, ...]:
    return as_tuple((matrix * homogeneous(point))[:2, 0])


_POINT = Param("point", ParamType.VECTOR, "the 2D point", length=2)


@kind(params=(_POINT, Param("t", ParamType.VECTOR, "the translation (tx, ty)", length=2)), answer="vector")
def translate_2d(params: Params) -> tuple[sympy.Expr, ...]:
    """Translate a point: T(tx, ty) (x, y, 1)."""
    return _apply(translation(*params["t"]), params["point"])


@kind(params=(_POINT, Param("s", ParamType.VECTOR, "the scale factors (sx, sy)", length=2)), answer="vector")
def scale_2d(params: Params) -> tuple[sympy.Expr, ...]:
    """Scale a point about the origin: S(sx, sy) (x, y, 1)."""
    return _apply(scaling(*params["s"]), params["point"])


_ANGLE = Param("angle", ParamType.NUMBER, "the rotation angle in degrees, counter-clockwise", unit="degrees")


@kind(params=(_POINT, _ANGLE), answer="vector")
def rotate_2d(params: Params) -> tuple[sympy.Expr, ...]:
    """Rotate a point about the origin: R(θ) (x, y, 1)."""
    return _apply(rotation(params["angle"]), params["point"])


@kind(params=(_POINT, _ANGLE, Param("centre", ParamType.VECTOR, "the fixed point of the rotation", length=2)),
      answer="vector")
def rotate_about_point(params: Params) -> tuple[sympy.Expr, ...]:
    """Rotate about a point c: T(c) R(θ) T(-c), i.e. move c to the origin, rotate, move back."""
    cx, cy = params["centre"]
    about = translation(cx, cy) * rotation(params["angle"]) * translation(-cx, -cy)
    return _apply(about, params["point"])


@kind(
    params=(Param("steps", ParamType.WORDS, "the transforms in the order they are applied, first first",
                  choices=tuple("ABCDEFGHKMNPQRSTUVW")),),
    answer="transform_product",
)
def composition_order(params: Params) -> Product:
    """Transforms act on a column vector from the right, so 'first R, then T' is the product T R."""
    return Product(tuple(Factor(name) for name in reversed(params["steps"])))


IDENTIFIED = ("identity", "translation", "scaling", "rotation", "rigid", "affine", "projective")


@kind(
    params=(Param("M", ParamType.MATRIX, "a 3x3 homogeneous 2D transform", shape=(3, 3)),),
    answer={"transform": "choice", "parameters": "vector"},
    choice_ids={"transform": IDENTIFIED},
    symbolic=False,
)
def identify_transform(params: Params) -> dict[str, object]:
    """Read the type of a transform and its parameters off its matrix [[A, t], [0, 1]]."""
    M = params["M"]
    # Plain lists of the exact entries: this runs for every student's draw, and SymPy's matrix
    # slicing costs more than the whole reading.
    (a, b, tx), (c, d, ty), last = M.tolist()
    if last != [0, 0, 1]:
        return {"transform": frozenset({"projective"}), "parameters": tuple(M)}
    still = tx == 0 and ty == 0
    if [a, b, c, d] == [1, 0, 0, 1]:
        found = ("identity", ()) if still else ("translation", (tx, ty))
    elif still and b == 0 and c == 0:
        found = ("scaling", (a, d))
    elif all(sympy.expand(value) == 0 for value in (a * a + c * c - 1, b * b + d * d - 1, a * b + c * d, a * d - b * c - 1)):
        angle = sympy.simplify(sympy.atan2(c, a) * 180 / sympy.pi)
        found = ("rotation", (angle,)) if still else ("rigid", (angle, tx, ty))
    else:
        found = ("affine", (a, b, tx, c, d, ty))
    return {"transform": frozenset({found[0]}), "parameters": found[1]}


@kind(
    params=(Param("M", ParamType.MATRIX, "an invertible 3x3 homogeneous 2D transform", shape=(3, 3)),),
    answer="matrix",
    check=lambda params: [] if params["M"].det() != 0 else [("M", "the matrix is singular and has no inverse")],
    homogeneous=frozenset({None}),
)
def inverse_matrix(params: Params) -> sympy.ImmutableMatrix:
    """The matrix that undoes M: M⁻¹, with M⁻¹ M = I."""
    return sympy.ImmutableMatrix(sympy.simplify(params["M"].inv()))


def _elementary_inverse(factor: Factor) -> Factor:
    if factor.name == "T":
        return Factor("T", tuple(-arg for arg in factor.args))
    if factor.name == "R":
        return Factor("R", (-factor.args[0],))
    return Factor("S", tuple(1 / arg for arg in factor.args))


def _invertible_product(params: Params) -> list[tuple[str, str]]:
    product: Product = params["product"]
    for factor in product.factors:
        if factor.name not in ELEMENTARY or len(factor.args) != ELEMENTARY_ARITY[factor.name]:
            return [("product", f"'{factor}' is not one of T(tx, ty), R(degrees), S(sx, sy)")]
        if factor.name == "S" and any(arg == 0 for arg in factor.args):
            return [("product", f"'{factor}' scales by zero and has no inverse")]
    return []


@kind(
    params=(Param("product", ParamType.PRODUCT, "the transform, as a product such as R(45) T(1, 2)"),),
    answer="transform_product",
    check=_invertible_product,
)
def inverse_product(params: Params) -> Product:
    """(AB)⁻¹ = B⁻¹A⁻¹, and each elementary inverse is elementary: T(t)⁻¹ = T(-t), R(θ)⁻¹ = R(-θ), S(s)⁻¹ = S(1/s)."""
    return Product(tuple(_elementary_inverse(factor) for factor in reversed(params["product"].factors)))
