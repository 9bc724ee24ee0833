"""A precedence-climbing parser that hands each construct to an algebra, which builds the value."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Literal, Protocol

import sympy

from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.lexer import TokenType, Token, tokenize
from cvgrader.parsing.limits import Limits

# Binding powers: higher binds tighter. Unary minus sits below power so that -2^2 == -4.
_ADD, _MUL, _UNARY, _POW, _TIGHT, _POSTFIX = 10, 20, 30, 40, 45, 50
DEGREE_WORDS = frozenset({"deg", "degree", "degrees"})
RADIAN_WORDS = frozenset({"rad", "rads", "radian", "radians"})
_UNIT_WORDS = DEGREE_WORDS | RADIAN_WORDS
_MAX_SPLIT_LENGTH = 64  # longer unknown names are not worth trying to split into known ones


@dataclass(frozen=True, slots=True)
class Expecting:
    """What a question asks for, so that a student's answer is read in the notations that fit it.

    Given for students' answers (never for spec formulas): an apostrophe is a transpose (R'); for
    a vector or matrix, square brackets may be written as in MATLAB ([1 0; 0 1]); and where an
    answer cannot be read, the fix suggested is the one that gives this shape (a comma or an
    operator between two numbers side by side).
    """

    shape: Literal["scalar", "vector", "matrix", "product"] = "scalar"
    length: int | None = None  # a vector's entries, where known

    @property
    def arrays(self) -> bool:
        """Whether [ ] may hold entries apart by spaces and rows apart by ';', as in MATLAB."""
        return self.shape in ("vector", "matrix")

    def entry(self) -> Expecting:
        """What one item of a YAML list of this shape is: a matrix's row, a vector's entry."""
        return Expecting("vector") if self.shape == "matrix" else Expecting("scalar")


@dataclass(slots=True)
class _Frame:
    """One level of brackets being read: the top level, ( ), [ ] or a call's ( )."""

    opener: int | None  # index of the opening token; None at the top level
    kind: Literal["top", "(", "[", "call"]
    spaced: bool = False  # entries apart by spaces, as in MATLAB's [1 2 3]
    function: str | None = None  # the name called, for a call
    counts: dict[str, int] | None = field(default=None)  # top-level ',' and ';', counted once when needed
    semicolon: int | None = None  # the index of its first top-level ';'; set with counts


_EXCERPT = 70  # longest example built from a student's own text; longer ones are shown around the fix


def excerpt(text: str, at: int) -> str:
    """`text` as an example to show, or a window of it around offset `at` when it is long."""
    shown = "".join(ch if ch.isprintable() else " " for ch in text).strip()
    if len(shown) <= _EXCERPT:
        return shown
    start = max(0, min(at - _EXCERPT // 2, len(shown) - _EXCERPT))
    window = shown[start : start + _EXCERPT]
    return ("…" if start else "") + window + ("…" if start + _EXCERPT < len(shown) else "")


def _quoted(text: str) -> str:
    """A piece of a student's answer as a message quotes it: at most 40 characters."""
    text = text.strip()
    return text if len(text) <= 40 else text[:39] + "…"


def _digits(text: str) -> bool:
    return bool(text) and all("0" <= ch <= "9" for ch in text)


def decimal_comma(text: str) -> bool:
    """Whether text is two runs of digits around one comma, as a decimal comma writes 2,93."""
    whole, comma, fraction = text.strip().lstrip("+-−–").partition(",")
    return bool(comma) and _digits(whole) and _digits(fraction)


def _x_for_times(name: str) -> bool:
    """Whether a name is an x that may stand for multiplication: x, X, or x4 as in 3x4."""
    return name[:1] in ("x", "X") and (len(name) == 1 or _digits(name[1:]))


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
    # Square brackets written as in MATLAB (only read where Expecting.arrays): rows of entries.
    def rows(self, rows: list[list[Operand]], start: int, end: int) -> object: ...
    def arguments(self, name: str) -> int | None: ...  # how many values a function takes, if known


def parse(text: str, algebra: Algebra, limits: Limits, expecting: Expecting | None = None) -> Operand:
    """Parse a whole answer; a bare top-level comma list becomes a group with bracket ''.

    `expecting` is given for a student's answer (see Expecting). Raises Refused when the text
    cannot be read.
    """
    if len(text) > limits.max_length:
        raise Refused(FormatFailure(
            f"Your answer is {len(text)} characters long; the limit is {limits.max_length}.",
            text, limits.max_length))
    return _Parser(text, algebra, limits, expecting).parse_answer()


class _Parser:
    def __init__(self, text: str, algebra: Algebra, limits: Limits, expecting: Expecting | None) -> None:
        self.text = text
        self.algebra = algebra
        self.limits = limits
        self.expecting = expecting
        self.tokens = tokenize(text, limits, primes=expecting is not None)
        self.pos = 0
        self.depth = 0
        self.frames = [_Frame(None, "top")]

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

    # -- where the parser is ---------------------------------------------------------------
    @property
    def frame(self) -> _Frame:
        return self.frames[-1]

    def counts(self, frame: _Frame) -> dict[str, int]:
        """The ',' and ';' directly inside a frame (not inside brackets within it), counted once."""
        if frame.counts is None:
            counts = {",": 0, ";": 0}
            depth = 0
            start = 0 if frame.opener is None else frame.opener + 1
            for index in range(start, len(self.tokens)):
                token = self.tokens[index]
                if token.type is not TokenType.OP:
                    continue
                if token.text in "([":
                    depth += 1
                elif token.text in ")]":
                    if depth == 0:
                        break
                    depth -= 1
                elif depth == 0 and token.text in counts:
                    counts[token.text] += 1
                    if token.text == ";" and frame.semicolon is None:
                        frame.semicolon = index
            frame.counts = counts
        return frame.counts

    def gap_before(self, index: int) -> bool:
        """Whether space separates token `index` from the one before it."""
        return index > 0 and self.tokens[index].start > self.tokens[index - 1].end

    def separates(self, token: Token) -> bool:
        """Whether token starts the next entry of a MATLAB-style row: [1 2], [1 -2] (but [1 - 2] is one)."""
        if not self.frame.spaced or not self.gap_before(self.pos):
            return False
        if self.starts_operand(token):
            return True
        after = self.tokens[self.pos + 1] if self.is_op(token, "+", "-") else None
        return after is not None and not self.gap_before(self.pos + 1) and self.starts_operand(after)

    def lists_expected(self) -> bool:
        """Whether the values here are entries of a list: a vector's or matrix's, or a call's several values."""
        if self.expecting is None:
            return False
        if self.frame.kind == "call":
            return (self.algebra.arguments(self.frame.function or "") or 1) > 1
        return self.expecting.shape in ("vector", "matrix")

    def comma_meant(self) -> bool:
        """Whether a comma (rather than an operator) most likely belongs between two terms side by side.

        Where a list is expected, a comma, unless this list already has as many entries as the
        answer (or the function called) takes.
        """
        if not self.lists_expected():
            return False
        entries = self.counts(self.frame)[","] + 1
        if self.frame.kind == "call":
            return entries < (self.algebra.arguments(self.frame.function or "") or 1)
        length = self.expecting.length if self.expecting is not None else None
        return length is None or entries < length

    # -- grammar -------------------------------------------------------------------------
    def parse_answer(self) -> Operand:
        if self.peek.type is TokenType.END:
            raise self.fail("You left this answer empty.", 0)
        if self.expecting is not None and self.expecting.arrays and self.counts(self.frame)[";"]:
            # 1 0; 0 1: rows meant, without their brackets; said before any entry is read.
            raise self.semicolon(self.tokens[self.frame.semicolon])
        items = [self.expression(0)]
        while self.is_op(self.peek, ","):
            self.advance()
            self.check_room(items)
            items.append(self.expression(0))
        if self.peek.type is not TokenType.END:
            token = self.peek
            if token.text == ";":
                raise self.semicolon(token)
            opener = "(" if token.text == ")" else "["
            repaired = excerpt(opener + self.text, token.start + 1)
            raise self.fail(f"You wrote '{token.text}' without a matching '{opener}'.", token.start,
                            f"Write {repaired}, or remove the '{token.text}'.")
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
            if self.separates(token):
                return left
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
            if token.text in "+-":
                self.check_sign(left, token)
            self.advance()
            right = self.expression(bp)
            return Operand(algebra.binary(token.text, left, right, token.start), left.start, right.end)
        previous = self.tokens[self.pos - 1]
        if token.type is TokenType.NUMBER and (previous.type is TokenType.NUMBER or self.gap_before(self.pos)
                                               and self.lists_expected() and self.ends_term(previous)):
            raise self.side_by_side(left, token)
        if previous.type is TokenType.NUMBER and not self.gap_before(self.pos) and self.pos >= 2 \
                and self.is_op(self.tokens[self.pos - 2], "/"):
            raise self.unclear_division(left, token)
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
            rows, close, matlab = self.bracketed(token)
            if matlab:
                value = self.algebra.rows(rows, token.start, close.end)
            else:
                value = self.algebra.group(rows[0], token.text, token.start, close.end)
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
                times = self.times_by_x(token)
                if times is not None:
                    raise times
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
            rows, close, _ = self.bracketed(self.advance(), function=name)
            items, end = rows[0], close.end
        elif self.starts_operand(self.peek):
            argument = self.expression(_TIGHT)
            if self.starts_operand(self.peek) and not self.separates(self.peek):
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

    def bracketed(self, opener: Token, function: str | None = None) -> tuple[list[list[Operand]], Token, bool]:
        """Read the entries up to the bracket that closes opener, as rows.

        Returns the rows (one, but for a MATLAB-style [1 2; 3 4]), the closing token, and whether
        the brackets were written MATLAB-style (entries apart by spaces, or rows by ';'): only
        square brackets, where Expecting.arrays, and a call's parentheses never.
        """
        self.enter(opener)
        closer = ")" if opener.text == "(" else "]"
        if self.is_op(self.peek, closer):
            raise self.fail(f"You wrote empty brackets '{opener.text}{closer}'.", opener.start,
                            f"Put a value inside, e.g. {opener.text}1 + 2{closer}.")
        frame = _Frame(self.pos - 1, "call" if function is not None else opener.text, function=function)
        arrays = function is None and opener.text == "[" and self.expecting is not None and self.expecting.arrays
        if arrays:
            counts = self.counts(frame)
            frame.spaced = counts[","] == 0
            arrays = frame.spaced or counts[";"] > 0
        self.frames.append(frame)
        if opener.text == "(" and self.expecting is not None and self.expecting.arrays and self.counts(frame)[";"]:
            # (1 0; 0 1): rows meant, in the wrong brackets; said before any entry is read.
            raise self.semicolon(self.tokens[frame.semicolon])
        rows = [[self.expression(0)]]
        entries = 1
        while True:
            token = self.peek
            if self.is_op(token, ","):
                self.advance()
                if self.is_op(self.peek, ")", "]", ";") or self.peek.type is TokenType.END:
                    raise self.fail("You wrote a comma with no entry after it.", self.peek.start, "[1, 2, 3]")
            elif arrays and self.is_op(token, ";"):
                self.advance()
                if self.is_op(self.peek, ")", "]", ";") or self.peek.type is TokenType.END:
                    repaired = excerpt(self.text[: token.start] + self.text[token.end :], token.start)
                    raise self.fail("You wrote ';' with no row after it.", token.start, f"Write {repaired}.")
                rows.append([])
            elif not (frame.spaced and self.separates(token)):
                break
            if entries >= self.limits.max_elements:
                raise self.fail(f"Your list has more than {self.limits.max_elements} entries.", self.peek.start)
            rows[-1].append(self.expression(0))
            entries += 1
        close = self.peek
        if not self.is_op(close, closer):
            if close.type is TokenType.END:
                closers = "".join("]" if open_frame.kind == "[" else ")" for open_frame in reversed(self.frames[1:]))
                repaired = excerpt(self.text.rstrip() + closers, len(self.text))
                raise self.fail(f"You opened '{opener.text}' but never closed it.", opener.start,
                                f"Close every bracket you open: {repaired}.")
            if close.text == ";":
                raise self.semicolon(close)
            repaired = excerpt(self.text[: close.start] + closer + self.text[close.end :], close.start)
            raise self.fail(f"You opened '{opener.text}' but closed it with '{close.text}'.", close.start,
                            f"Close '{opener.text}' with '{closer}': {repaired}.")
        self.advance()
        self.frames.pop()
        self.leave()
        # A lone entry, [[1, 2]], is a list as ever; MATLAB's reading is for [1 2] and [1; 2].
        return rows, close, arrays and (len(rows) > 1 or len(rows[0]) > 1)

    # -- what the student most likely meant --------------------------------------------------
    def ends_term(self, token: Token) -> bool:
        """Whether token can end a number-like term: 9/5, √2, cos(45°), pi, x²."""
        if token.type in (TokenType.NUMBER, TokenType.DEGREE, TokenType.SUPERSCRIPT, TokenType.TRANSPOSE):
            return True
        if token.type is TokenType.NAME:
            return self.algebra.role(token.text) is NameRole.VALUE
        return self.is_op(token, ")", "]")

    def term_text(self, index: int) -> str:
        """The term that starts at token `index`, as written: up to a space, comma, sign or bracket outside it."""
        end, depth = index, 1 if self.is_op(self.tokens[index], "(", "[") else 0
        while self.tokens[end + 1].type is not TokenType.END:
            following = self.tokens[end + 1]
            if depth == 0 and (self.gap_before(end + 1) or self.is_op(following, ",", ";", ")", "]", "+", "-")):
                break
            depth += self.is_op(following, "(", "[") - self.is_op(following, ")", "]")
            end += 1
        return self.text[self.tokens[index].start : self.tokens[end].end]

    def side_by_side(self, left: Operand, token: Token) -> Refused:
        """Two terms side by side with nothing between them: a comma meant, or an operator."""
        first, second = _quoted(self.text[left.start : left.end]), _quoted(self.term_text(self.pos))
        if self.comma_meant():
            repaired = excerpt(self.text[: left.end] + "," + self.text[left.end :], left.end)
            return self.fail(f"You wrote {first} and {second} side by side. Did you mean a comma between "
                             f"{first} and {second}?", token.start, f"Write {repaired}.")
        previous = self.tokens[self.pos - 1]
        if previous.type is TokenType.NUMBER:
            return self.fail(f"You wrote two numbers side by side ({self.source(previous)} {self.source(token)}).",
                             token.start,
                             f"Put an operator between them, e.g. {self.source(previous)}*{self.source(token)}.")
        return self.fail(f"You wrote {first} and {second} side by side.", token.start,
                         f"Put an operator between them, e.g. {first}*{second}.")

    def check_sign(self, left: Operand, token: Token) -> None:
        """Refuse `(1 -2)` where a vector is expected: one entry (1 - 2) or two (1, -2) is unclear.

        Only in a list without commas (a parenthesised tuple, or the whole answer) where the
        answer has several entries, and in a call short of values, T(-1 -2); MATLAB-style [1 -2]
        is read as two entries.
        """
        expecting, frame = self.expecting, self.frame
        if expecting is None:
            return
        if frame.kind == "call":
            if self.counts(frame)[","] + 1 >= (self.algebra.arguments(frame.function or "") or 1):
                return
            one_noun, two_noun = "value", "values"
        else:
            if expecting.shape != "vector" or expecting.length == 1 or frame.kind not in ("top", "(") \
                    or len(self.frames) > 2 or self.counts(frame)[","]:
                return
            one_noun, two_noun = "entry", "entries"
        after = self.tokens[self.pos + 1]
        if not self.gap_before(self.pos) or self.gap_before(self.pos + 1) or not self.starts_operand(after):
            return
        two = excerpt(self.text[: left.end] + "," + self.text[left.end :], left.end)
        one = excerpt(self.text[: token.end] + " " + self.text[token.end :], token.end)
        first, second = _quoted(self.text[left.start : left.end]), _quoted(self.term_text(self.pos + 1))
        raise self.fail(f"It is unclear whether you mean one {one_noun}, {first} {token.text} {second}, or two "
                        f"{two_noun}, {first} and {token.text}{second}.", token.start,
                        f"Write {two} for two {two_noun}, or {one} for one.")

    def unclear_division(self, left: Operand, token: Token) -> Refused:
        """`1/2pi`: (1/2)·π or 1/(2π) is unclear, so neither is guessed."""
        number = self.tokens[self.pos - 1]
        numerator = _quoted(self.text[left.start : self.tokens[self.pos - 2].start])
        factor = _quoted(self.term_text(self.pos))
        return self.fail(f"It is unclear whether {numerator}/{self.source(number)}{factor} divides by "
                         f"{self.source(number)} alone or by {self.source(number)}{factor}.", token.start,
                         f"Write ({numerator}/{self.source(number)}) {factor} or "
                         f"{numerator}/({self.source(number)} {factor}).")

    def times_by_x(self, token: Token) -> Refused | None:
        """An unknown x between two numbers (30 x 20, 3x4): multiplication meant, or None."""
        if not _x_for_times(token.text) or self.pos < 2:
            return None
        before = self.tokens[self.pos - 2]
        if not (before.type is TokenType.NUMBER or self.is_op(before, ")", "]")):
            return None
        if len(token.text) == 1 and not self.starts_operand(self.peek):
            return None
        repaired = excerpt(self.text[: token.start] + "*" + self.text[token.start + 1 :], token.start)
        return self.fail(f"You wrote '{token.text[0]}' after {self.source(before)}. Did you mean to multiply?",
                         token.start, f"Multiply with * (or ×): {repaired}.")

    def semicolon(self, token: Token) -> Refused:
        """A ';' where it separates nothing: only MATLAB-style square brackets take it, between rows."""
        shape = self.expecting.shape if self.expecting is not None else None
        frame = self.frame
        comma = excerpt(self.text[: token.start] + "," + self.text[token.end :], token.start)
        if frame.kind == "call":
            return self.fail("You wrote ';' between the values of a function.", token.start,
                             f"Separate them with commas: {comma}.")
        message = "You wrote ';', which separates the rows of a matrix, and only inside square brackets."
        if shape == "vector":
            return self.fail(message, token.start, f"Separate entries with commas: {comma}.")
        if shape == "matrix":
            # The rows' own brackets in place of the parentheses (or of none) around them.
            if frame.opener is None:
                repaired = "[" + self.text.strip() + "]"
            else:
                opener, close = self.tokens[frame.opener], self.matching(frame.opener)
                inside_end = self.tokens[close].start if close is not None else len(self.text)
                after = self.text[self.tokens[close].end :] if close is not None else ""
                repaired = self.text[: opener.start] + "[" + self.text[opener.end : inside_end] + "]" + after
            return self.fail(message, token.start, f"Write {excerpt(repaired, token.start)}.")
        if shape == "product":
            return self.fail("You wrote ';', which has no place in a product of transforms.", token.start)
        if shape == "scalar":
            return self.fail("You wrote ';', but a single value is expected here.", token.start)
        return self.fail("You wrote the character ';', which cannot be used here.", token.start)

    def matching(self, opener: int | None) -> int | None:
        """The index of the token that closes the bracket at `opener`, or None if none does."""
        if opener is None:
            return None
        depth = 0
        for index in range(opener, len(self.tokens)):
            token = self.tokens[index]
            if self.is_op(token, "(", "["):
                depth += 1
            elif self.is_op(token, ")", "]"):
                depth -= 1
                if depth == 0:
                    return index
        return None
