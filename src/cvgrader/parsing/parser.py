"""A precedence-climbing parser that hands each construct to an algebra, which builds the value."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Protocol

import sympy

from .failure import FormatFailure, Refused
from .lexer import TokenType, Token, tokenize
from .limits import Limits

# Binding powers: higher binds tighter. Unary minus sits below power so that -2^2 == -4.
_ADD, _MUL, _UNARY, _POW, _TIGHT, _POSTFIX = 10, 20, 30, 40, 45, 50
DEGREE_WORDS = frozenset({"deg", "degree", "degrees"})
RADIAN_WORDS = frozenset({"rad", "rads", "radian", "radians"})
_UNIT_WORDS = DEGREE_WORDS | RADIAN_WORDS
_MAX_SPLIT_LENGTH = 64  # longer unknown names are not worth trying to split into known ones


class NameRole(Enum):
    VALUE = "value"  # a symbol, constant or matrix
    FUNCTION = "function"  # must be followed by an argument
    BOTH = "both"  # a function when '(' follows, otherwise a value (e.g. T and T(1, 2))


@dataclass(frozen=True, slots=True)
class Operand:
    """A built value with the span of text it came from, so messages can quote the student."""

    value: object
    start: int
    end: int


class Algebra(Protocol):
    """Builds values for the parser; raises Refused for values that make no sense."""

    transpose_by_caret: bool  # whether X^T means transpose rather than X to the power T

    def role(self, name: str) -> NameRole | None: ...
    def unknown_name(self, name: str, start: int) -> FormatFailure: ...
    def number(self, value: sympy.Rational) -> object: ...
    def name(self, name: str) -> object: ...
    def call(self, name: str, spelling: str, args: list[Operand], start: int, end: int) -> object: ...
    def negate(self, operand: Operand) -> object: ...
    def binary(self, op: str, left: Operand, right: Operand, op_offset: int) -> object: ...
    def power(self, base: Operand, exponent: Operand) -> object: ...
    def transpose(self, operand: Operand) -> object: ...
    def degrees(self, operand: Operand) -> object: ...
    def radians(self, operand: Operand) -> object: ...
    def group(self, items: list[Operand], bracket: str, start: int, end: int) -> object: ...


def parse(text: str, algebra: Algebra, limits: Limits) -> Operand:
    """Parse a whole answer; a bare top-level comma list becomes a group with bracket ''."""
    if len(text) > limits.max_length:
        raise Refused(FormatFailure(
            f"Your answer is {len(text)} characters long; the limit is {limits.max_length}.",
            text, limits.max_length))
    return _Parser(text, algebra, limits).parse_answer()


class _Parser:
    def __init__(self, text: str, algebra: Algebra, limits: Limits) -> None:
        self.text = text
        self.algebra = algebra
        self.limits = limits
        self.tokens = tokenize(text, limits)
        self.pos = 0
        self.depth = 0

    def fail(self, message: str, offset: int | None, example: str | None = None) -> Refused:
        return Refused(FormatFailure(message, self.text, offset, example))

    # -- token helpers -------------------------------------------------------------------
    @property
    def peek(self) -> Token:
        return self.tokens[self.pos]

    def advance(self) -> Token:
        token = self.tokens[self.pos]
        self.pos += 1
        return token

    def source(self, token: Token) -> str:
        return self.text[token.start : token.end]

    def is_op(self, token: Token, *ops: str) -> bool:
        return token.type is TokenType.OP and token.text in ops

    def is_unit_word(self, token: Token) -> bool:
        return token.type is TokenType.NAME and token.text in _UNIT_WORDS and self.algebra.role(token.text) is None

    def starts_operand(self, token: Token) -> bool:
        if token.type is TokenType.NAME:
            return not self.is_unit_word(token)
        return token.type in (TokenType.NUMBER, TokenType.SQRT) or self.is_op(token, "(", "[")

    def enter(self, token: Token) -> None:
        self.depth += 1
        if self.depth > self.limits.max_depth:
            raise self.fail(
                f"Your answer is nested too deeply: more than {self.limits.max_depth} levels of "
                "brackets, function calls, signs or powers.", token.start)

    def leave(self) -> None:
        self.depth -= 1

    # -- grammar -------------------------------------------------------------------------
    def parse_answer(self) -> Operand:
        if self.peek.type is TokenType.END:
            raise self.fail("You left this answer empty.", 0)
        items = [self.expression(0)]
        while self.is_op(self.peek, ","):
            self.advance()
            self.check_room(items)
            items.append(self.expression(0))
        if self.peek.type is not TokenType.END:
            token = self.peek
            opener = "(" if token.text == ")" else "["
            raise self.fail(f"You wrote '{token.text}' without a matching '{opener}'.", token.start)
        if len(items) == 1:
            return items[0]
        end = items[-1].end
        return Operand(self.algebra.group(items, "", 0, end), 0, end)

    def check_room(self, items: list[Operand]) -> None:
        if len(items) >= self.limits.max_elements:
            raise self.fail(f"Your list has more than {self.limits.max_elements} entries.", self.peek.start)

    def expression(self, min_bp: int) -> Operand:
        left = self.prefix()
        while True:
            token = self.peek
            if self.is_op(token, "+", "-"):
                bp = _ADD
            elif self.is_op(token, "*", "/"):
                bp = _MUL
            elif self.is_op(token, "^"):
                bp = _POW
            elif (token.type in (TokenType.DEGREE, TokenType.SUPERSCRIPT, TokenType.TRANSPOSE)
                  or self.is_unit_word(token)):
                bp = _POSTFIX
            elif self.starts_operand(token):
                bp = _MUL  # juxtaposition: 2pi, (1+2)(3+4), k_u k_v
            else:
                return left
            if bp <= min_bp:
                return left
            left = self.infix(left, token, bp)

    def infix(self, left: Operand, token: Token, bp: int) -> Operand:
        algebra = self.algebra
        if bp == _POSTFIX:
            self.advance()
            if token.type is TokenType.SUPERSCRIPT:
                exponent = Operand(algebra.number(sympy.Integer(token.value)), token.start, token.end)
                value = algebra.power(left, exponent)
            elif token.type is TokenType.TRANSPOSE:
                value = algebra.transpose(left)
            elif token.text in RADIAN_WORDS:
                value = algebra.radians(left)
            else:
                value = algebra.degrees(left)
            return Operand(value, left.start, token.end)
        if bp == _POW:
            self.advance()
            after = self.peek
            if algebra.transpose_by_caret and after.type is TokenType.NAME and after.text == "T":
                self.advance()
                return Operand(algebra.transpose(left), left.start, after.end)
            self.enter(token)
            exponent = self.expression(_POW - 1)  # one below its own power: right-associative
            self.leave()
            return Operand(algebra.power(left, exponent), left.start, exponent.end)
        if token.type is TokenType.OP and token.text in "+-*/":
            self.advance()
            right = self.expression(bp)
            return Operand(algebra.binary(token.text, left, right, token.start), left.start, right.end)
        previous = self.tokens[self.pos - 1]
        if token.type is TokenType.NUMBER and previous.type is TokenType.NUMBER:
            raise self.fail(
                f"You wrote two numbers side by side ({self.source(previous)} {self.source(token)}).",
                token.start,
                f"Put an operator between them, e.g. {self.source(previous)}*{self.source(token)}.")
        right = self.expression(_MUL)
        return Operand(algebra.binary("*", left, right, right.start), left.start, right.end)

    def prefix(self) -> Operand:
        token = self.advance()
        if token.type is TokenType.NUMBER:
            return Operand(self.algebra.number(token.value), token.start, token.end)
        if token.type is TokenType.NAME:
            return self.name(token)
        if token.type is TokenType.SQRT:
            return self.call("sqrt", token)
        if self.is_op(token, "(", "["):
            items, close = self.bracketed(token)
            value = self.algebra.group(items, token.text, token.start, close.end)
            return Operand(value, token.start, close.end)
        if self.is_op(token, "-", "+"):
            self.enter(token)
            operand = self.expression(_UNARY)
            self.leave()
            value = self.algebra.negate(operand) if token.text == "-" else operand.value
            return Operand(value, token.start, operand.end)
        if token.type is TokenType.END:
            before = self.source(self.tokens[self.pos - 2])
            raise self.fail(f"Your answer ends too early: something is missing after '{before}'.", token.start)
        raise self.fail(f"You wrote '{self.source(token)}' where a number or name was expected.", token.start)

    def name(self, token: Token) -> Operand:
        role = self.algebra.role(token.text)
        if role is None:
            if token.text in _UNIT_WORDS:
                raise self.fail(f"You wrote '{token.text}' without an angle before it.", token.start,
                                "45°" if token.text in DEGREE_WORDS else "0.785 rad")
            pieces = self.split(token)
            if pieces is None:
                raise Refused(self.algebra.unknown_name(token.text, token.start))
            # Re-read the name as the known names it is made of, e.g. kukv -> ku kv, TR -> T R.
            self.tokens[self.pos - 1 : self.pos] = pieces
            self.pos -= 1
            return self.prefix()
        if role is NameRole.FUNCTION or role is NameRole.BOTH and self.is_op(self.peek, "("):
            return self.call(token.text, token)
        return Operand(self.algebra.name(token.text), token.start, token.end)

    def split(self, token: Token) -> list[Token] | None:
        """Split an unknown name into known names (digits allowed only right after a function)."""
        word = token.text
        if len(word) > _MAX_SPLIT_LENGTH or len(word) < 2:
            return None
        memo: dict[tuple[int, bool], list[Token] | None] = {}

        def pieces_from(i: int, after_function: bool) -> list[Token] | None:
            if i == len(word):
                return []
            if (i, after_function) in memo:
                return memo[i, after_function]
            found = None
            if after_function and word[i].isdigit():
                j = i
                while j < len(word) and word[j].isdigit():
                    j += 1
                rest = pieces_from(j, False)
                if rest is not None and j - i <= self.limits.max_digits:
                    value = sympy.Integer(int(word[i:j]))
                    found = [Token(TokenType.NUMBER, word[i:j], token.start + i, token.start + j, value), *rest]
            for j in range(len(word), i, -1):  # longest known name first
                if found is not None:
                    break
                role = self.algebra.role(word[i:j])
                if role is not None:
                    rest = pieces_from(j, role is NameRole.FUNCTION)
                    if rest is not None:
                        found = [Token(TokenType.NAME, word[i:j], token.start + i, token.start + j), *rest]
            memo[i, after_function] = found
            return found

        pieces = pieces_from(0, False)
        if pieces is not None and len(self.tokens) + len(pieces) > self.limits.max_nodes + 1:
            raise self.fail(f"Your answer has too many parts; the limit is {self.limits.max_nodes}.", token.start)
        return pieces

    def call(self, name: str, token: Token) -> Operand:
        spelling = self.source(token)
        self.enter(token)
        power = None
        if self.algebra.role(name) is NameRole.FUNCTION and (
            self.is_op(self.peek, "^") or self.peek.type is TokenType.SUPERSCRIPT
        ):
            power = self.function_power(spelling)
        if self.is_op(self.peek, "("):
            items, close = self.bracketed(self.advance())
            end = close.end
        elif self.starts_operand(self.peek):
            argument = self.expression(_TIGHT)
            if self.starts_operand(self.peek):
                inside, after = self.text[argument.start : argument.end], self.source(self.peek)
                raise self.fail(
                    f"It is unclear how much of what follows '{spelling}' belongs to it.", self.peek.start,
                    f"Use parentheses: {spelling}({inside})*{after} or {spelling}({inside}*{after}).")
            items, end = [argument], argument.end
        else:
            raise self.fail(f"You wrote '{spelling}' without an argument.", token.start, f"{spelling}(x)")
        self.leave()
        result = Operand(self.algebra.call(name, spelling, items, token.start, end), token.start, end)
        if power is not None:
            result = Operand(self.algebra.power(result, power), token.start, end)
        return result

    def function_power(self, spelling: str) -> Operand:
        """Read the 2 of sin^2(x) or sin²(x), which means sin(x)^2."""
        token = self.advance()
        if token.type is TokenType.SUPERSCRIPT:
            exponent = Operand(self.algebra.number(sympy.Integer(token.value)), token.start, token.end)
            negative = token.value < 0
        else:
            negative = self.is_op(self.peek, "-")
            exponent = self.expression(_TIGHT)
        if negative:
            raise self.fail(
                f"You wrote a negative power right after '{spelling}', which is ambiguous.", token.start,
                f"For the inverse function write a{spelling}(x); for one over it write 1/{spelling}(x).")
        if not self.is_op(self.peek, "("):
            raise self.fail(
                f"After '{spelling}' and its power, write the argument in parentheses.", self.peek.start,
                f"{spelling}(x)^2 or {spelling}^2(x)")
        return exponent

    def bracketed(self, opener: Token) -> tuple[list[Operand], Token]:
        """Read comma-separated entries up to the bracket that closes opener."""
        self.enter(opener)
        closer = ")" if opener.text == "(" else "]"
        if self.is_op(self.peek, closer):
            raise self.fail(f"You wrote empty brackets '{opener.text}{closer}'.", opener.start,
                            f"Put a value inside, e.g. {opener.text}1 + 2{closer}.")
        items = [self.expression(0)]
        while self.is_op(self.peek, ","):
            self.advance()
            if self.is_op(self.peek, ")", "]") or self.peek.type is TokenType.END:
                raise self.fail("You wrote a comma with no entry after it.", self.peek.start, "[1, 2, 3]")
            self.check_room(items)
            items.append(self.expression(0))
        close = self.advance()
        if not self.is_op(close, closer):
            if close.type is TokenType.END:
                raise self.fail(f"You opened '{opener.text}' but never closed it.", opener.start,
                                f"Close every bracket, e.g. {opener.text}1 + 2{closer}*3.")
            raise self.fail(f"You opened '{opener.text}' but closed it with '{close.text}'.", close.start,
                            f"Close '{opener.text}' with '{closer}'.")
        self.leave()
        return items, close
