"""A set of homogeneous equations, one a row: right in any order, each row up to a nonzero factor."""

from __future__ import annotations

from typing import Any

import sympy

from cvgrader.core.results import EntryVerdict
from cvgrader.answers.base import GENERIC, Context, Match, answer_type
from cvgrader.answers.matrix import MatrixAnswer
from cvgrader.answers.numeric import same, scale_between


@answer_type
class EquationsAnswer(MatrixAnswer):
    """Rows of coefficients, each an equation `row · p = 0` (or `row · (q, -1) = 0` with a right side).

    An equation is unchanged by a nonzero factor, and a set of equations by its order, so a row is
    right when it is a nonzero multiple of a key row, and the answer is right when its rows match the
    key's one to one. A row of zeros says 0 = 0, which is no equation.
    """

    name = "equations"
    # Rows right up to a factor each and in any order: entry-by-entry fingerprints (copy checks) say nothing.
    numeric = False
    example = ("Write the equations as a list of rows of coefficients, one row per equation, "
               "e.g. [[1, 2, 0, -1], [0, 1, 3, 2]].")
    hint = "a list of rows, one equation each, e.g. [[1, 2, 0, -1], [0, 1, 3, 2]]"
    grades = frozenset({"matrix"})
    settings_schema = {}
    # A negated or rescaled row is right, so sign_flip, up_to_scale and rounding-by-entries say nothing true.
    generic = ("transposed",)

    def form_example(self, context: Context) -> str:
        return self.example

    def match(self, answer: Any, target: Any, context: Context) -> Match:
        target = sympy.ImmutableMatrix(target)
        if answer.shape != target.shape:
            return Match(False)
        pairing = _pairing(answer, target, context)
        entries = tuple(EntryVerdict((i, j), pairing[i] is not None)
                        for i in range(answer.rows) for j in range(answer.cols))
        return Match(all(found is not None for found in pairing), entries)

    def mismatch_feedback(self, answer: Any, match: Match, context: Context) -> str:
        expected = sympy.ImmutableMatrix(context.expected)
        if answer.shape != expected.shape:
            return (f"You gave {_rows(answer.rows)} of {answer.cols} coefficients; {_rows(expected.rows)} of "
                    f"{expected.cols} are expected, one equation each.")
        zero = [i for i in range(answer.rows) if _is_zero_row(answer, i, context)]
        pairing = _pairing(answer, expected, context)
        repeated = [i for i in range(answer.rows) if pairing[i] is None and i not in zero
                    and any(_proportional(answer, i, expected, j, context) for j in range(expected.rows))]
        wrong = [i for i in range(answer.rows) if pairing[i] is None and i not in zero and i not in repeated]
        sentences = []
        if wrong:
            what = "is not one of the equations" if len(wrong) == 1 else "are not equations"
            sentences.append(f"{_naming(wrong)} {what} asked for, nor a multiple of one: check the coefficients.")
        if zero:
            sentences.append(f"{_naming(zero)} {'is' if len(zero) == 1 else 'are'} all zeros, which says 0 = 0: "
                             "no equation.")
        if repeated:
            sentences.append(f"{_naming(repeated)} repeat{'s' if len(repeated) == 1 else ''} an equation you "
                             "already gave (a multiple of another row); give each equation once.")
        sentences.append("Rows may come in any order, and any nonzero multiple of a row is the same equation.")
        return " ".join(sentences)

    def detectors(self, answer: Any, context: Context):
        expected = sympy.ImmutableMatrix(context.expected)
        if answer.shape == expected.T.shape and answer.shape != expected.shape:
            if all(found is not None for found in _pairing(answer.T, expected, context)):
                yield GENERIC["transposed"].found()


def _rows(count: int) -> str:
    return f"{count} row" if count == 1 else f"{count} rows"


def _naming(rows: list[int]) -> str:
    numbers = [str(i + 1) for i in rows]
    if len(numbers) == 1:
        return f"Row {numbers[0]}"
    return f"Rows {', '.join(numbers[:-1])} and {numbers[-1]}"


def _is_zero_row(matrix: sympy.MatrixBase, i: int, context: Context) -> bool:
    return all(same(entry, sympy.Integer(0), context.tolerance) for entry in matrix.row(i))


def _proportional(answer: sympy.MatrixBase, i: int, target: sympy.MatrixBase, j: int, context: Context) -> bool:
    # scale_between refuses a vanishing factor, so a row of zeros is a multiple of nothing.
    return scale_between(tuple(answer.row(i)), tuple(target.row(j)), context.tolerance) is not None


def _pairing(answer: sympy.MatrixBase, target: sympy.MatrixBase, context: Context) -> list[int | None]:
    """For each answer row, the key row it is matched to, one to one and as many as can be; None where none is.

    A maximum bipartite matching (augmenting paths), so two answer rows never share one key row and a
    row that fits several key rows cannot block another that fits only one.
    """
    fits = [[j for j in range(target.rows) if _proportional(answer, i, target, j, context)]
            for i in range(answer.rows)]
    owner: dict[int, int] = {}  # key row -> answer row

    def augment(i: int, seen: set[int]) -> bool:
        for j in fits[i]:
            if j not in seen:
                seen.add(j)
                if j not in owner or augment(owner[j], seen):
                    owner[j] = i
                    return True
        return False

    for i in range(answer.rows):
        augment(i, set())
    pairing: list[int | None] = [None] * answer.rows
    for j, i in owner.items():
        pairing[i] = j
    return pairing
