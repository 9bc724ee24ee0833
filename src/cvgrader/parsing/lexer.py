"""Turn student text into tokens with character offsets, refusing anything unexpected."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import sympy

from cvgrader.core.failure import FormatFailure, Refused
from cvgrader.parsing.limits import Limits


class TokenType(Enum):
    NUMBER = "number"
    NAME = "name"
    OP = "operator"  # text is normalised to one of + - * / ^ ( ) [ ] , ;
    SQRT = "√"
    DEGREE = "°"
    SUPERSCRIPT = "superscript"  # value is the integer exponent, e.g. ² -> 2, ⁻¹ -> -1
    TRANSPOSE = "ᵀ"
    END = "end"


@dataclass(frozen=True, slots=True)
class Token:
    type: TokenType
    text: str  # normalised spelling (operators) or the source text (numbers, names)
    start: int
    end: int
    value: sympy.Rational | int | None = None


# Typographic variants students paste from slides or phones, mapped to one spelling.
_OPERATORS = {
    "+": "+", "-": "-", "−": "-", "–": "-",
    "*": "*", "·": "*", "×": "*", "⋅": "*", "∙": "*", "@": "*",
    "/": "/", "÷": "/", "^": "^",
    "(": "(", ")": ")", "[": "[", "]": "]", ",": ",", ";": ";",
}
_DEGREE_SIGNS = "°º˚"
_TRANSPOSE_SIGNS = "ᵀ⊤"
# MATLAB's transpose R', and the apostrophes a phone or word processor puts in its place.
_PRIMES = "'’′"
_SUPERSCRIPT_DIGITS = {ch: str(i) for i, ch in enumerate("⁰¹²³⁴⁵⁶⁷⁸⁹")}
_SUPERSCRIPT_SIGNS = {"⁻": "-", "⁺": "+"}

# Hints for characters students commonly try; keyed by the character.
_CHARACTER_HINTS = {
    "|": "Write absolute values as abs(x).",
    "=": "Write only the value, e.g. 3/4 rather than x = 3/4.",
    "%": "Write a percentage as a fraction or decimal, e.g. 0.05 for 5%.",
    "{": "Use ( ) or [ ] for grouping.",
    "}": "Use ( ) or [ ] for grouping.",
    "'": "Write a transpose as M^T.",
}


def is_name_start(ch: str) -> bool:
    return ch.isascii() and (ch.isalpha() or ch == "_") or _is_greek(ch)


def _is_name_part(ch: str) -> bool:
    return ch.isascii() and (ch.isalnum() or ch == "_") or _is_greek(ch)


def _is_greek(ch: str) -> bool:
    return "\u0370" <= ch <= "\u03ff" and ch.isalpha()


def tokenize(text: str, limits: Limits, *, primes: bool = False) -> list[Token]:
    """Split text into tokens ending with an END token; raise Refused on unreadable input.

    With `primes`, an apostrophe is a transpose (MATLAB's R'), as in students' answers.
    """
    tokens: list[Token] = []
    pos = 0
    while pos < len(text):
        ch = text[pos]
        if ch.isspace() or ch == "\u200b":
            pos += 1
            continue
        if len(tokens) >= limits.max_nodes:
            raise Refused(FormatFailure(
                f"Your answer has too many parts; the limit is {limits.max_nodes} numbers, names and operators.",
                text, pos))
        if _is_digit(ch) or ch == "." and _is_digit(text[pos + 1 : pos + 2]):
            token = _number(text, pos, limits)
        elif is_name_start(ch):
            end = pos + 1
            while end < len(text) and _is_name_part(text[end]):
                end += 1
            token = Token(TokenType.NAME, text[pos:end], pos, end)
        elif text.startswith("**", pos):
            token = Token(TokenType.OP, "^", pos, pos + 2)
        elif ch in _OPERATORS:
            token = Token(TokenType.OP, _OPERATORS[ch], pos, pos + 1)
        elif ch == "√":
            token = Token(TokenType.SQRT, ch, pos, pos + 1)
        elif ch in _DEGREE_SIGNS:
            token = Token(TokenType.DEGREE, ch, pos, pos + 1)
        elif ch in _TRANSPOSE_SIGNS or primes and ch in _PRIMES:
            token = Token(TokenType.TRANSPOSE, ch, pos, pos + 1)
        elif ch in _SUPERSCRIPT_DIGITS or ch in _SUPERSCRIPT_SIGNS:
            token = _superscript(text, pos, limits)
        else:
            shown = ch if ch.isprintable() else f"U+{ord(ch):04X}"
            raise Refused(FormatFailure(
                f"You wrote the character '{shown}', which cannot be used in an answer.",
                text, pos, _CHARACTER_HINTS.get(ch)))
        tokens.append(token)
        pos = token.end
    tokens.append(Token(TokenType.END, "", len(text), len(text)))
    return tokens


def _is_digit(ch: str) -> bool:
    # str.isdigit() also accepts '²' and other scripts' digits, which are not number literals here.
    return len(ch) == 1 and "0" <= ch <= "9"


def _digits_end(text: str, pos: int) -> int:
    while pos < len(text) and _is_digit(text[pos]):
        pos += 1
    return pos


def _number(text: str, start: int, limits: Limits) -> Token:
    """Read 12, 1.17, .5, 2.5E4 or 1e-3 as an exact Rational (never a float)."""
    int_end = _digits_end(text, start)
    whole, fraction, end = text[start:int_end], "", int_end
    if end < len(text) and text[end] == ".":
        frac_end = _digits_end(text, end + 1)
        fraction, end = text[end + 1 : frac_end], frac_end
    digit_count = len(whole) + len(fraction)
    if digit_count > limits.max_digits:
        raise Refused(FormatFailure(
            f"You wrote a number with {digit_count} digits; the limit is {limits.max_digits}.",
            text, start, "Write large or small numbers in scientific notation, e.g. 1.5e12."))
    if end < len(text) and text[end] == "." and _is_digit(text[end + 1 : end + 2]):
        raise Refused(FormatFailure(
            "You wrote a number with two decimal points.", text, end, "Write decimals like 1.17."))
    exponent = 0
    # An 'e' only starts an exponent when digits follow, so 2exp(1) stays 2*exp(1).
    if end < len(text) and text[end] in "eE":
        sign_end = end + 1 + (text[end + 1 : end + 2] in ("+", "-", "−"))
        exp_end = _digits_end(text, sign_end)
        if exp_end > sign_end:
            exp_digits = text[sign_end:exp_end]
            too_big = len(exp_digits) > len(str(limits.max_exponent)) or int(exp_digits) > limits.max_exponent
            if too_big:
                raise Refused(FormatFailure(
                    f"You wrote a power of ten ({text[start:exp_end]}) that is too large; "
                    f"the exponent can be at most {limits.max_exponent}.", text, end))
            exponent = -int(exp_digits) if text[end + 1] in "-−" else int(exp_digits)
            end = exp_end
    numerator = int(whole + fraction) if digit_count else 0
    denominator = 10 ** len(fraction)
    if exponent >= 0:
        numerator *= 10**exponent
    else:
        denominator *= 10**-exponent
    return Token(TokenType.NUMBER, text[start:end], start, end, sympy.Rational(numerator, denominator))


def _superscript(text: str, start: int, limits: Limits) -> Token:
    """Read ², ³, ⁻¹ and similar runs as an integer exponent."""
    end, sign = start, ""
    if text[end] in _SUPERSCRIPT_SIGNS:
        sign, end = _SUPERSCRIPT_SIGNS[text[end]], end + 1
    digits = ""
    while end < len(text) and text[end] in _SUPERSCRIPT_DIGITS and len(digits) <= limits.max_digits:
        digits += _SUPERSCRIPT_DIGITS[text[end]]
        end += 1
    if not digits:
        raise Refused(FormatFailure(
            "You wrote a superscript sign without a number after it.", text, start, "Write x⁻¹ or x^-1."))
    return Token(TokenType.SUPERSCRIPT, text[start:end], start, end, int(sign + digits))
