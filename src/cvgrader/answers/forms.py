"""Forms a question may require of a right answer: restating the question is not answering it.

A form is checked on what the student wrote, after the value is found right: `(R(45) T(1, 2))^-1`
is the inverse of R(45) T(1, 2), but not "the inverse as a product of elementary transforms".
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy

from cvgrader.core.formatting import plain
from cvgrader.parsing import DEFAULT_LIMITS, FormatFailure, parse_product
from cvgrader.core.failure import Refused
from cvgrader.parsing.lexer import TokenType
from cvgrader.parsing.lexer import tokenize
from cvgrader.core.registry import Registry
from cvgrader.core.transforms import ELEMENTARY_ARITY
from cvgrader.answers.base import Context


@dataclass(frozen=True, slots=True)
class Form:
    """A requirement on how a right answer is written, with the sentence that names it."""

    name: str
    asks_for: str  # completes "the question asks for …"
    types: frozenset[str]  # the answer types it applies to
    holds: Callable[[Any, Any, Context], bool]  # (raw answer, value read, context) -> whether it is in form

    def feedback(self, credit: float) -> str:
        """Why a right value earns `credit` only (the part's form_credit)."""
        earns = (f"it earns {_share(credit)} of the points" if credit > 0 else "it earns no points")
        return f"Your value is right, but the question asks for {self.asks_for}; in another form {earns}."


def _share(credit: float) -> str:
    return {0.5: "half", 0.25: "a quarter", 0.75: "three quarters"}.get(credit, f"{credit:.0%}")


FORMS: Registry[Form] = Registry("answer form")

_INVERSE_OF_GROUP = re.compile(r"\)\s*(?:\^\s*\(?\s*-\s*1\s*\)?|\*\*\s*\(?\s*-\s*1\s*\)?|⁻¹)|\binv\s*\(")


# inv(T(3, -5)) is one factor inverted, as T(3, -5)^-1 is: the form asks for the factors "each
# inverted if need be", so either spelling of it is in form.
_INVERTED_FACTOR = re.compile(r"\binv\s*\(\s*([A-Za-z]\w*\s*\([^()]*\))\s*\)")


def _elementary_factors(raw: Any, value: Any, context: Context) -> bool:
    text = _INVERTED_FACTOR.sub(lambda match: f"{match.group(1)}^-1", str(raw)[:DEFAULT_LIMITS.max_length])
    parsed = parse_product(text, arity=ELEMENTARY_ARITY, symbols=context.exercise.symbols)
    return not isinstance(parsed, FormatFailure)


def _no_inverse_of_product(raw: Any, value: Any, context: Context) -> bool:
    return _elementary_factors(raw, value, context) or not _INVERSE_OF_GROUP.search(str(raw))


def _dehomogenised(raw: Any, value: Any, context: Context) -> bool:
    return isinstance(value, tuple) and bool(value) and value[-1] == 1


_OPERATORS = frozenset("+-*/^")


def _operations(text: str) -> int | None:
    """Operators and function calls in `text`: how much arithmetic is left undone."""
    try:
        tokens = tokenize(text, DEFAULT_LIMITS, primes=True)
    except Refused:
        return None
    count = 0
    for index, token in enumerate(tokens):
        if token.type is TokenType.OP and token.text in _OPERATORS:
            # A leading minus, or one after an opening bracket or comma, is a sign, not an operation.
            before = tokens[index - 1] if index else None
            if token.text == "-" and (before is None or before.type is TokenType.OP and before.text in "(,[;"):
                continue
            count += 1
        elif token.type in (TokenType.SQRT, TokenType.SUPERSCRIPT):
            count += 1
        elif token.type is TokenType.NAME and index + 1 < len(tokens) and tokens[index + 1].text == "(":
            count += 1
    return count


def _entries_text(raw: Any) -> list[str]:
    if isinstance(raw, (list, tuple)):
        return [text for item in raw for text in _entries_text(item)]
    return [str(raw)]


def _simplified(raw: Any, value: Any, context: Context) -> bool:
    """No more arithmetic left in any entry than in the key's own plain form of that entry."""
    expected = context.expected
    keys = [expected] if not isinstance(expected, (tuple, sympy.MatrixBase)) else list(
        expected if isinstance(expected, tuple) and not (expected and isinstance(expected[0], tuple))
        else sympy.ImmutableMatrix(expected))
    written = _entries_text(raw)
    if isinstance(raw, str) and len(keys) > 1:
        written = [piece for piece in re.split(r",(?![^()]*\))", raw.strip().strip("[]()")) if piece.strip()]
    if len(written) != len(keys):
        return True  # laid out otherwise (a string of a whole matrix): leave it to the value
    for text, key in zip(written, keys):
        mine, theirs = _operations(text), _operations(plain(key))
        if mine is not None and theirs is not None and mine > theirs:
            return False
    return True


_DECIMAL = re.compile(r"\d\.\d|\d[eE][-+−]?\d|\.\d")


def _exact(raw: Any, value: Any, context: Context) -> bool:
    return not any(isinstance(item, float) for item in _flat(raw)) and not any(
        _DECIMAL.search(text) for text in _entries_text(raw))


def _flat(raw: Any) -> list[Any]:
    if isinstance(raw, (list, tuple)):
        return [entry for item in raw for entry in _flat(item)]
    return [raw]


_NUMERIC = frozenset({"number", "vector", "matrix", "expression", "homogeneous", "direction"})
for _form in (
    Form("elementary_factors", "the transform as a product of elementary transforms T(tx, ty), R(θ) and "
         "S(sx, sy), each inverted if need be: write the factors out, not an inverse of their product",
         frozenset({"transform_product"}), _elementary_factors),
    Form("no_inverse_of_product", "the inverse worked out, not written as the inverse of a product: "
         "(AB)⁻¹ = B⁻¹A⁻¹", frozenset({"transform_product"}), _no_inverse_of_product),
    Form("dehomogenised", "the representative with last coordinate 1: divide every entry by the last one",
         frozenset({"homogeneous", "vector"}), _dehomogenised),
    Form("simplified", "the value simplified: carry out the arithmetic left in your answer",
         _NUMERIC, _simplified),
    Form("exact", "the exact value (a fraction or a root), not a decimal", _NUMERIC, _exact),
):
    FORMS.add(_form.name, _form)
