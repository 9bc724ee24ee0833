"""Matrix expressions held unevaluated, outside SymPy, so that nothing multiplies them out exactly."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import sympy

# SymPy's matrix-expression nodes (MatMul, MatPow, Inverse) are not enough: its printer, its
# negation and most of its methods call doit(), which multiplies concrete matrices out, and
# R(1)^64 eight times over has entries of millions of terms. A Held node is only ever evaluated
# numerically (parsing.evaluate) or printed by its own methods.

OPERATIONS = ("mul", "add", "pow", "inverse", "transpose", "scale")


@dataclass(frozen=True, slots=True)
class Held:
    """op applied to args: mul and add of matrices, pow (matrix, n), inverse and transpose (matrix,),
    scale (scalar, matrix). Matrices are SymPy matrices or matrix expressions, or Held nodes."""

    op: str
    args: tuple
    shape: tuple[int, int]

    is_Matrix = True  # read by the parser's algebra like SymPy's own flag

    @property
    def rows(self) -> int:
        return self.shape[0]

    @property
    def cols(self) -> int:
        return self.shape[1]

    def leaves(self) -> Iterator[sympy.Basic]:
        """Every SymPy object inside, scalars and matrices, depth first."""
        for arg in self.args:
            if isinstance(arg, Held):
                yield from arg.leaves()
            elif isinstance(arg, sympy.Basic):
                yield arg

    def text(self) -> str:
        """The expression as plain text, e.g. [[1, 0, 2], [0, 1, 3], [0, 0, 1]] (R)^64."""
        return self._form(_plain, " ", "^")

    def latex(self) -> str:
        return self._form(sympy.latex, r"\,", "^")

    def _form(self, leaf, times: str, caret: str) -> str:
        def part(arg: object) -> str:
            if isinstance(arg, Held):
                inner = arg._form(leaf, times, caret)
                return inner if arg.op in ("inverse", "transpose", "pow") else f"({inner})"
            shown = leaf(arg)
            return shown if isinstance(arg, (sympy.MatrixSymbol, sympy.MatrixBase)) or arg.is_Atom else f"({shown})"

        if self.op == "mul":
            return times.join(part(arg) for arg in self.args)
        if self.op == "add":
            return " + ".join(part(arg) for arg in self.args)
        if self.op == "scale":
            return f"{part(self.args[0])}{times}{part(self.args[1])}"
        if self.op == "pow":
            return f"{part(self.args[0])}{caret}{{{self.args[1]}}}" if leaf is sympy.latex else \
                f"{part(self.args[0])}^{self.args[1]}"
        suffix = "-1" if self.op == "inverse" else "T"
        return f"{part(self.args[0])}{caret}{{{suffix}}}" if leaf is sympy.latex else f"{part(self.args[0])}^{suffix}"


def _plain(value: sympy.Basic) -> str:
    if isinstance(value, sympy.MatrixBase):
        return "[" + ", ".join("[" + ", ".join(sympy.sstr(x) for x in value.row(i)) + "]"
                               for i in range(value.rows)) + "]"
    return sympy.sstr(value)


def held(op: str, *args: object) -> Held:
    """A Held node with its shape worked out; products are flattened so T R S is one node."""
    if op == "mul":
        flat: list = []
        for arg in args:
            flat.extend(arg.args if isinstance(arg, Held) and arg.op == "mul" else (arg,))
        return Held("mul", tuple(flat), (int(flat[0].shape[0]), int(flat[-1].shape[1])))
    if op == "scale":
        return Held("scale", args, tuple(int(n) for n in args[1].shape))
    rows, cols = (int(n) for n in args[0].shape)
    return Held(op, args, (cols, rows) if op == "transpose" else (rows, cols))
