"""Instructors' formulas over a spec's declared parameters: vectors, matrices and the course's functions, exactly."""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import sympy

from cvgrader.core.transforms import rotation, scaling, translation
from cvgrader.parsing.evaluate import MAX_TRIG_ARGUMENT
from cvgrader.parsing.expression import CONSTANTS, FUNCTIONS, NO_SYMBOLS, check_defined
from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.limits import Limits
from cvgrader.parsing.parser import NameRole, Operand, parse
from cvgrader.parsing.held import Held
from cvgrader.parsing.products import MatrixAlgebra, degrees_argument

# A spec's formula is longer than a student's answer (a DLT system is an 8×9 matrix written out),
# but still bounded: its author is trusted with the numbers, not with unbounded work.
FORMULA_LIMITS = Limits(max_length=4000, max_depth=32, max_nodes=2000, max_elements=64)
MAX_ENTRIES = 256  # entries of any matrix a formula builds (hcat and vcat can outgrow a literal)
MAX_SOLVE_SIZE = 12  # rows or columns of a matrix inverted, solved or reduced exactly
MAX_SYMBOLIC_SIZE = 3  # larger exact inverses and solves are worth doing only for concrete numbers
MAX_MATRIX_POWER = 16

FormulaValue = sympy.Expr | sympy.ImmutableMatrix


def _degrees_to_radians(angle: sympy.Expr) -> sympy.Expr:
    return degrees_argument(angle) * sympy.pi / 180


def _rotation4(axis: str) -> Callable[[sympy.Expr], sympy.ImmutableMatrix]:
    def build(angle: sympy.Expr) -> sympy.ImmutableMatrix:
        radians = _degrees_to_radians(angle)
        c, s = sympy.cos(radians), sympy.sin(radians)
        linear = {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
                  "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
        return sympy.ImmutableMatrix([[*row, 0] for row in linear] + [[0, 0, 0, 1]])
    return build


def _t3(tx: sympy.Expr, ty: sympy.Expr, tz: sympy.Expr) -> sympy.ImmutableMatrix:
    return sympy.ImmutableMatrix([[1, 0, 0, tx], [0, 1, 0, ty], [0, 0, 1, tz], [0, 0, 0, 1]])


def _s3(sx: sympy.Expr, sy: sympy.Expr, sz: sympy.Expr) -> sympy.ImmutableMatrix:
    return sympy.ImmutableMatrix(sympy.diag(sx, sy, sz, 1))


def _r2(angle: sympy.Expr) -> sympy.ImmutableMatrix:
    return rotation(degrees_argument(angle))


def _t2(tx: sympy.Expr, ty: sympy.Expr) -> sympy.ImmutableMatrix:
    return translation(tx, ty)


def _s2(sx: sympy.Expr, sy: sympy.Expr) -> sympy.ImmutableMatrix:
    return scaling(sx, sy)


# The course's transforms, as homogeneous matrices: 3×3 in 2D, 4×4 in 3D; angles in degrees.
CONSTRUCTORS: Mapping[str, Callable[..., sympy.ImmutableMatrix]] = MappingProxyType({
    "R": _r2, "T": _t2, "S": _s2, "Rx": _rotation4("x"), "Ry": _rotation4("y"), "Rz": _rotation4("z"),
    "T3": _t3, "S3": _s3,
})

# What each function of the formula language does, as (how it is called, what it gives): for
# messages, the docs (docs/formula.md) and the authoring tools.
FUNCTION_DOCS: tuple[tuple[str, str], ...] = (
    ("R θ", "2D rotation by θ degrees, 3×3 homogeneous"), ("T tx, ty", "2D translation, 3×3"),
    ("S sx, sy", "2D scaling, 3×3"), ("Rx θ; Ry θ; Rz θ", "3D rotation about an axis, 4×4"),
    ("T3 tx, ty, tz", "3D translation, 4×4"), ("S3 sx, sy, sz", "3D scaling, 4×4"),
    ("inv M", "inverse (also M^-1)"), ("transpose M", "transpose (also M^T)"), ("det M", "determinant"),
    ("dot u, v", "dot product"), ("cross u, v", "cross product of 3-vectors"), ("norm v", "length (Frobenius norm)"),
    ("hom v", "v with a 1 appended"), ("dehom v", "v divided by its last entry, which is dropped"),
    ("entry v, i; entry M, i, j", "one entry, counting from 1"), ("row M, i; col M, j", "a row (as a column), a column"),
    ("hcat A, B, …; vcat A, B, …", "blocks side by side; one above the other (v^T is a row)"),
    ("linear M", "the top-left block of a homogeneous transform: its linear part"),
    ("reshape v, m, n", "a vector's entries as an m×n matrix, row by row"),
    ("solve A, b", "the x with A x = b (A square and invertible)"),
    ("null A", "the direction spanning A's null space, scaled so its last nonzero entry is 1"),
    ("sqrt x; abs x; exp x; log x", "as usual"), ("sin θ; cos θ; tan θ", "of an angle in degrees"),
    ("asin x; acos x; atan x; atan2 y, x", "an angle in degrees"),
)


def signature(call: str) -> str:
    """A FUNCTION_DOCS call as written in a formula: "dot u, v" -> "dot(u, v)"."""
    return "; ".join(f"{name}({args})" for name, _, args in (piece.strip().partition(" ")
                                                           for piece in call.split(";")))

_TRIG = {"sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan}
_INVERSE_TRIG = {"asin": sympy.asin, "acos": sympy.acos, "atan": sympy.atan, "arcsin": sympy.asin,
                 "arccos": sympy.acos, "arctan": sympy.atan}
# name -> (fewest, most) arguments
_ARITY: Mapping[str, tuple[int, int]] = MappingProxyType({
    "det": (1, 1), "dot": (2, 2), "cross": (2, 2), "norm": (1, 1), "hom": (1, 1), "dehom": (1, 1),
    "entry": (2, 3), "row": (2, 2), "col": (2, 2), "hcat": (1, 16), "vcat": (1, 16), "linear": (1, 1),
    "reshape": (3, 3), "solve": (2, 2), "null": (1, 1), "atan2": (2, 2),
})
FUNCTION_NAMES = frozenset({*CONSTRUCTORS, *_ARITY, *FUNCTIONS, "inv", "transpose"})
RESERVED_NAMES = frozenset({*FUNCTION_NAMES, *CONSTANTS, "e", "E", "deg", "degree", "degrees"})


@dataclass(frozen=True, slots=True)
class Evaluated:
    """A formula's exact value and what it took to compute it."""

    value: FormulaValue  # a scalar, or a matrix (a vector is one column)
    names: frozenset[str]  # the parameters and steps it read
    heavy: bool  # it used solve or null, or inverted a matrix larger than 3×3: for numbers only, never symbols


def is_matrix(value: object) -> bool:
    """Whether a formula's value is a matrix (a vector is a one-column matrix) rather than a number."""
    return isinstance(value, sympy.MatrixBase)


def _exact(node: Held) -> sympy.ImmutableMatrix:
    """A held matrix expression multiplied out exactly. The student parser holds products it
    cannot multiply out cheaply; a spec's formula is the instructor's, its matrices are small
    (MAX_ENTRIES), and its key must be exact, so here the product is carried out."""
    args = [_exact(arg) if isinstance(arg, Held) else arg for arg in node.args]
    explicit = [sympy.ImmutableMatrix(arg.as_explicit()) if getattr(arg, "is_Matrix", False)
                and not isinstance(arg, sympy.ImmutableMatrix) else arg for arg in args]
    if node.op == "mul":
        return sympy.ImmutableMatrix(explicit[0] * explicit[1])
    if node.op == "add":
        return sympy.ImmutableMatrix(explicit[0] + explicit[1])
    if node.op == "pow":
        return sympy.ImmutableMatrix(explicit[0] ** int(explicit[1]))
    if node.op == "inverse":
        return sympy.ImmutableMatrix(explicit[0].inv())
    if node.op == "transpose":
        return sympy.ImmutableMatrix(explicit[0].T)
    if node.op == "scale":
        return sympy.ImmutableMatrix(explicit[0] * explicit[1])
    raise ValueError(f"unknown held operation {node.op!r}")


class FormulaAlgebra(MatrixAlgebra):
    """MatrixAlgebra over concrete values: a spec's parameters and steps, and the functions above."""

    def __init__(self, text: str, values: Mapping[str, Any], symbols: Mapping[str, sympy.Symbol],
                 limits: Limits) -> None:
        matrices = {name: value for name, value in values.items() if is_matrix(value)}
        scalars = {name: value for name, value in values.items() if not is_matrix(value)}
        super().__init__(text, matrices, CONSTRUCTORS, {**symbols, **scalars}, limits)
        self.declared = sorted(values)
        self.used: set[str] = set()
        self.heavy = False

    # -- names ---------------------------------------------------------------------------
    def role(self, name: str) -> NameRole | None:
        if name in self.matrices or name in self.symbols or name in CONSTANTS:
            return NameRole.VALUE
        if name in self.functions or name in _ARITY or name in _INVERSE_TRIG or name in FUNCTION_NAMES:
            return NameRole.FUNCTION
        return None

    def name(self, name: str) -> object:
        self.used.add(name)
        return super().name(name)

    def unknown_name(self, name: str, start: int) -> FormatFailure:
        if name in ("e", "E"):
            return super().unknown_name(name, start)
        # Case is ignored in the comparison (a for A), and kept in the suggestion.
        spelled = {known.lower(): known for known in sorted([*FUNCTION_NAMES, *self.declared], reverse=True)}
        near = difflib.get_close_matches(name.lower(), list(spelled), n=1, cutoff=0.6)
        hint = f" Did you mean '{spelled[near[0]]}'?" if near else ""
        known = ", ".join(self.declared) or "none"
        return FormatFailure(f"You wrote '{name}', which is no parameter, step or function here.{hint} "
                             f"Parameters and steps: {known}.", self.text, start)

    # -- values --------------------------------------------------------------------------
    def settle(self, value: object, where: int | None) -> object:
        """A 1×1 result is a number; a matrix may not outgrow MAX_ENTRIES."""
        if isinstance(value, Held):
            value = _exact(value)
        if is_matrix(value):
            if value.shape == (1, 1):
                return value[0, 0]
            if value.rows * value.cols > MAX_ENTRIES:
                raise self.fail(f"This builds a {value.rows}×{value.cols} matrix; at most {MAX_ENTRIES} entries "
                                "are allowed.", where)
            if not isinstance(value, sympy.ImmutableMatrix):
                value = sympy.ImmutableMatrix(value.as_explicit())
        return value

    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object:
        return self.settle(super().binary(op, left, right, op_offset), op_offset)

    def negate(self, operand: Operand) -> object:
        return self.settle(super().negate(operand), operand.start)

    def transpose(self, operand: Operand) -> object:
        return self.settle(super().transpose(operand), operand.start)

    def power(self, base: Operand, exponent: Operand) -> object:
        if is_matrix(base.value) and not is_matrix(exponent.value) and exponent.value.is_Integer:
            power = int(exponent.value)
            if abs(power) > MAX_MATRIX_POWER:
                raise self.fail(f"A matrix power can be at most {MAX_MATRIX_POWER} here.", exponent.start)
            rows, cols = base.value.shape
            if rows != cols:
                raise self.fail(f"Only square matrices have powers, but {self.describe(base)} is not square.",
                                base.start)
            value = self.inverse(base) if power < 0 else base.value
            return self.settle(sympy.ImmutableMatrix(value ** abs(power)), base.start)
        return self.settle(super().power(base, exponent), base.start)

    def inverse(self, operand: Operand) -> sympy.ImmutableMatrix:
        matrix = self.square(operand, "inv")
        if matrix.det().is_zero:
            raise self.fail(f"The matrix {self.quote(operand)} has no inverse (its determinant is 0).", operand.start)
        return sympy.ImmutableMatrix(matrix.inv())

    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object:
        values = [item.value for item in items]
        if bracket == "(" and len(items) == 1:
            return values[0]
        if values and all(is_matrix(value) and value.cols == 1 for value in values):
            if len({value.rows for value in values}) != 1:
                raise self.fail("The rows of this matrix have different lengths.", start, "[[1, 0], [0, 1]]")
            return self.settle(sympy.ImmutableMatrix([list(value) for value in values]), start)
        return self.settle(super().group(items, bracket, start, end), start)

    # -- functions -----------------------------------------------------------------------
    def call(self, name: str, spelling: str, args: list[Operand], start: int, end: int) -> object:
        if name in _ARITY:
            fewest, most = _ARITY[name]
            if not fewest <= len(args) <= most:
                wanted = str(fewest) if fewest == most else f"{fewest} to {most}"
                raise self.fail(f"'{spelling}' takes {wanted} arguments, but you gave {len(args)}.", start)
            return self.settle(getattr(self, f"_{name}")(args, start), start)
        if name in _TRIG:
            argument = self.scalar(self.one(args, spelling, start), f"take {spelling} of")
            if argument.is_number and abs(self.settled(argument, args[0])) > MAX_TRIG_ARGUMENT:
                # Trigonometry of larger arguments needs working precision that grows with them.
                raise self.fail(f"The angle {self.quote(args[0])} is too large: keep it between "
                                f"-{MAX_TRIG_ARGUMENT:,} and {MAX_TRIG_ARGUMENT:,} degrees.", args[0].start)
            return self.checked(_TRIG[name](_degrees_to_radians(argument)), start, end)
        if name in _INVERSE_TRIG:
            argument = self.scalar(self.one(args, spelling, start), f"take {spelling} of")
            return _INVERSE_TRIG[name](argument) * 180 / sympy.pi
        if name == "inv":
            return self.settle(self.inverse(self.one(args, spelling, start)), start)
        return self.settle(super().call(name, spelling, args, start, end), start)

    def one(self, args: list[Operand], spelling: str, start: int) -> Operand:
        if len(args) != 1:
            raise self.fail(f"'{spelling}' takes one argument, but you gave {len(args)}.", start)
        return args[0]

    def matrix(self, operand: Operand, function: str) -> sympy.ImmutableMatrix:
        if not is_matrix(operand.value):
            raise self.fail(f"{function}() needs a vector or matrix, but {self.quote(operand)} is a number.",
                            operand.start)
        return operand.value

    def vector(self, operand: Operand, function: str, length: int | None = None) -> sympy.ImmutableMatrix:
        value = self.matrix(operand, function)
        if value.cols != 1:
            raise self.fail(f"{function}() needs a vector, but {self.describe(operand)} is a matrix.", operand.start)
        if length is not None and value.rows != length:
            raise self.fail(f"{function}() needs a {length}-vector, but {self.quote(operand)} has {value.rows} "
                            "entries.", operand.start)
        return value

    def square(self, operand: Operand, function: str, *, solving: bool = True) -> sympy.ImmutableMatrix:
        value = self.matrix(operand, function)
        if value.rows != value.cols:
            raise self.fail(f"{function}() needs a square matrix, but {self.describe(operand)} is not square.",
                            operand.start)
        if solving:
            self.sized(value, operand, function)
        return value

    def sized(self, value: sympy.ImmutableMatrix, operand: Operand, function: str, *, by_rank: bool = False) -> None:
        """Refuse work that grows out of bounds before doing it: an exact inverse is cheap for numbers and
        for small matrices of symbols, and explodes for large matrices of symbols. A solve or null space
        (`by_rank`) is for numbers only: with symbols, elimination takes every pivot to be nonzero, so
        the answer it gives would be wrong for the numbers that make one zero."""
        if max(value.shape) > MAX_SOLVE_SIZE:
            raise self.fail(f"{function}() works on matrices of at most {MAX_SOLVE_SIZE} rows and columns.",
                            operand.start)
        if by_rank and value.free_symbols:
            raise self.fail(f"{function}() needs numbers, not symbols.", operand.start)
        heavy = by_rank or max(value.shape) > MAX_SYMBOLIC_SIZE
        if heavy and value.free_symbols:
            raise self.fail(f"{function}() of a matrix of symbols larger than {MAX_SYMBOLIC_SIZE}×{MAX_SYMBOLIC_SIZE} "
                            "would grow without bound; it needs numbers.", operand.start)
        self.heavy = self.heavy or heavy

    def index(self, operand: Operand, bound: int, what: str) -> int:
        value = operand.value
        if is_matrix(value) or not value.is_Integer or not 1 <= int(value) <= bound:
            raise self.fail(f"The {what} {self.quote(operand)} must be a whole number from 1 to {bound}.",
                            operand.start)
        return int(value) - 1

    def _det(self, args: list[Operand], start: int) -> object:
        return self.square(args[0], "det").det()

    def _dot(self, args: list[Operand], start: int) -> object:
        u, v = self.vector(args[0], "dot"), self.vector(args[1], "dot")
        if u.rows != v.rows:
            raise self.fail(f"dot() needs vectors of one length, not {u.rows} and {v.rows}.", start)
        return u.dot(v)

    def _cross(self, args: list[Operand], start: int) -> object:
        return self.vector(args[0], "cross", 3).cross(self.vector(args[1], "cross", 3))

    def _norm(self, args: list[Operand], start: int) -> object:
        value = self.matrix(args[0], "norm")
        return sympy.sqrt(sum(entry**2 for entry in value))

    def _hom(self, args: list[Operand], start: int) -> object:
        value = self.vector(args[0], "hom")
        return sympy.ImmutableMatrix([*value, 1])

    def _dehom(self, args: list[Operand], start: int) -> object:
        value = self.vector(args[0], "dehom")
        if value.rows < 2:
            raise self.fail("dehom() needs at least two entries.", args[0].start)
        w = value[-1]
        if w.is_zero:
            raise self.fail(f"dehom({self.quote(args[0])}) divides by its last entry, which is 0: the point is "
                            "at infinity.", args[0].start)
        return sympy.ImmutableMatrix([entry / w for entry in value[:-1]])

    def _entry(self, args: list[Operand], start: int) -> object:
        value = self.matrix(args[0], "entry")
        if len(args) == 2:
            if value.cols != 1:
                raise self.fail("entry(M, i, j) takes a row and a column for a matrix.", start)
            return value[self.index(args[1], value.rows, "index"), 0]
        return value[self.index(args[1], value.rows, "row"), self.index(args[2], value.cols, "column")]

    def _row(self, args: list[Operand], start: int) -> object:
        value = self.matrix(args[0], "row")
        return value.row(self.index(args[1], value.rows, "row")).T

    def _col(self, args: list[Operand], start: int) -> object:
        value = self.matrix(args[0], "col")
        return value.col(self.index(args[1], value.cols, "column"))

    def _blocks(self, args: list[Operand]) -> list[sympy.ImmutableMatrix]:
        return [arg.value if is_matrix(arg.value) else sympy.ImmutableMatrix([[arg.value]]) for arg in args]

    def _hcat(self, args: list[Operand], start: int) -> object:
        blocks = self._blocks(args)
        if len({block.rows for block in blocks}) != 1:
            raise self.fail("hcat() needs blocks with as many rows each: "
                            + ", ".join(f"{b.rows}×{b.cols}" for b in blocks) + ".", start)
        return sympy.ImmutableMatrix(sympy.Matrix.hstack(*blocks))

    def _vcat(self, args: list[Operand], start: int) -> object:
        blocks = self._blocks(args)
        if len({block.cols for block in blocks}) != 1:
            raise self.fail("vcat() needs blocks with as many columns each: "
                            + ", ".join(f"{b.rows}×{b.cols}" for b in blocks) + "; a vector's transpose v^T is a row.",
                            start)
        return sympy.ImmutableMatrix(sympy.Matrix.vstack(*blocks))

    def _linear(self, args: list[Operand], start: int) -> object:
        value = self.square(args[0], "linear", solving=False)
        if value.rows < 2:
            raise self.fail("linear() needs a homogeneous transform, at least 2×2.", args[0].start)
        return value[: value.rows - 1, : value.cols - 1]

    def _reshape(self, args: list[Operand], start: int) -> object:
        value = self.matrix(args[0], "reshape")
        rows, cols = (self.index(arg, MAX_ENTRIES, "size") + 1 for arg in args[1:])
        if rows * cols != len(value):
            raise self.fail(f"reshape() cannot make {len(value)} entries into a {rows}×{cols} matrix.", start)
        return sympy.ImmutableMatrix(rows, cols, list(value))

    def _solve(self, args: list[Operand], start: int) -> object:
        a = self.square(args[0], "solve", solving=False)  # sized below, with b
        b = self.matrix(args[1], "solve")
        self.sized(a.row_join(b) if b.rows == a.rows else a, args[0], "solve", by_rank=True)
        if b.rows != a.rows:
            raise self.fail(f"solve(A, b) needs b with as many rows as A: {a.rows}, not {b.rows}.", args[1].start)
        if a.det().is_zero:
            raise self.fail(f"solve(A, b) needs an invertible A, but {self.quote(args[0])} is singular: the "
                            "system has no unique solution.", args[0].start)
        return sympy.ImmutableMatrix(a.LUsolve(b).applyfunc(sympy.cancel))

    def _null(self, args: list[Operand], start: int) -> object:
        a = self.matrix(args[0], "null")
        self.sized(a, args[0], "null", by_rank=True)
        basis = a.nullspace()
        if len(basis) != 1:
            raise self.fail(f"null() needs a null space of one direction, but that of {self.quote(args[0])} has "
                            f"{len(basis)}.", args[0].start)
        direction = basis[0]
        last = next(entry for entry in reversed(list(direction)) if not entry.is_zero)
        return sympy.ImmutableMatrix([sympy.cancel(entry / last) for entry in direction])

    def _atan2(self, args: list[Operand], start: int) -> object:
        y, x = (self.scalar(arg, "use in atan2") for arg in args)
        return sympy.atan2(y, x) * 180 / sympy.pi


def evaluate(text: str, values: Mapping[str, Any], *, symbols: Mapping[str, sympy.Symbol] = NO_SYMBOLS,
             limits: Limits = FORMULA_LIMITS) -> Evaluated | FormatFailure:
    """Evaluate one formula exactly over `values` (name -> scalar Expr or ImmutableMatrix; a vector is a
    column) and the free `symbols` a spec declares.

    Returns the value with the names it read, or a FormatFailure (never raises) pointing at the fault.
    """
    algebra = FormulaAlgebra(text, values, symbols, limits)
    try:
        value = parse(text, algebra, limits).value
        value = algebra.settle(value, None)
        check_defined(algebra, tuple(value) if is_matrix(value) else value)
    except Refused as refused:
        return refused.failure
    return Evaluated(value, frozenset(algebra.used), algebra.heavy)
