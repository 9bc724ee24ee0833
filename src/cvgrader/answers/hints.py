"""How a wrong answer differs from the right one, said without giving the right one away.

"Check entry 2" tells a student nothing; "entry 2 has the wrong sign" or "entry 2 is twice what
it should be" says what to look at. Only relations are named (a sign, a factor, an exchange, a
power of a symbol), never the expected value: the spec's `reveal` setting decides that.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence

import sympy

from cvgrader.core.model import Tolerance
from cvgrader.core.results import EntryVerdict
from cvgrader.answers import tolerance as tol

_FACTORS = {2: "twice", 3: "three times", 4: "four times", 10: "ten times", 100: "a hundred times",
            1000: "a thousand times"}
_POINTS = 3  # points an expression relation is checked at; agreement at all of them names it
_MAX_POWER = 4


def entry_relation(answer: sympy.Expr, expected: sympy.Expr, tolerance: Tolerance) -> str | None:
    """How one entry relates to the expected one: "has the wrong sign", "is twice …", or None."""
    a, e = tol.numeric(answer), tol.numeric(expected)
    if a is None or e is None or abs(e) == 0 or abs(a) == 0:
        return None
    if tol.within(a, -e, tolerance):
        return "has the wrong sign"
    ratio = (a / e).real
    for factor, words in _FACTORS.items():
        if math.isclose(abs(ratio), factor, rel_tol=1e-9):
            return f"is {words} what it should be" + (", with the wrong sign" if ratio < 0 else "")
        if math.isclose(abs(ratio), 1 / factor, rel_tol=1e-9):
            return f"is 1/{factor} of what it should be" + (", with the wrong sign" if ratio < 0 else "")
    if math.isclose(abs(ratio), math.pi, rel_tol=1e-9) or math.isclose(abs(ratio), 1 / math.pi, rel_tol=1e-9):
        return "is off by a factor of π"
    return None


def entries_feedback(entries: tuple[EntryVerdict, ...], answer: Sequence[sympy.Expr] = (),
                     expected: Sequence[sympy.Expr] = (), tolerance: Tolerance | None = None) -> str:
    """Which entries are wrong and, where it can be told, how; `answer` and `expected` are flat, in
    the entries' order."""
    wrong = [position for position, entry in enumerate(entries) if not entry.correct]
    if not wrong:
        return "Your answer does not match the expected one."
    names = {position: _name(entries[position].index) for position in wrong}
    told: list[str] = []
    plain: list[str] = []
    for position in wrong:
        relation = None
        if tolerance is not None and position < len(answer) and position < len(expected):
            relation = entry_relation(answer[position], expected[position], tolerance)
            if relation is None:
                relation = _exchanged(position, answer, expected, tolerance, names, entries)
        (told.append(f"entry {names[position]} {relation}") if relation else plain.append(names[position]))
    sentences = []
    if told:
        sentences.append(_capital("; ".join(told)) + ".")
    if plain:
        noun = "entry" if len(plain) == 1 else "entries"
        verb = "is" if len(plain) == 1 else "are"
        sentences.append(f"{'Check' if not told else 'Also check'} {noun} {', '.join(plain)}: {'it' if len(plain) == 1 else 'they'} "
                         f"{verb} not right.")
    return " ".join(sentences)


def _exchanged(position: int, answer: Sequence[sympy.Expr], expected: Sequence[sympy.Expr], tolerance: Tolerance,
               names: dict[int, str], entries: tuple[EntryVerdict, ...]) -> str | None:
    for other, value in enumerate(expected):
        if other != position and other in names and other < len(answer) \
                and tol.close(answer[position], value, tolerance) and tol.close(answer[other], expected[position], tolerance):
            return f"is the value that belongs in entry {_name(entries[other].index)}"
    return None


def _name(index: tuple[int, ...]) -> str:
    return f"({', '.join(str(i + 1) for i in index)})" if len(index) > 1 else str(index[0] + 1)


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def expression_relation(answer: sympy.Expr, expected: sympy.Expr) -> str | None:
    """How an expression differs from the expected one, checked at a few seeded points: by a sign,
    a constant factor, or a power of one of its symbols (or of the cosine or sine of one); else None."""
    symbols = sorted(answer.free_symbols | expected.free_symbols, key=str)
    if not symbols:
        return None
    generator = random.Random(20261215)
    points = [{symbol: sympy.Rational(generator.randint(55, 145), 100) for symbol in symbols} for _ in range(_POINTS)]
    ratios = []
    for point in points:
        a, e = tol.numeric(answer.xreplace(point)), tol.numeric(expected.xreplace(point))
        if a is None or e is None or abs(e) < 1e-12 or abs(a) < 1e-12:
            return None
        ratios.append(a / e)
    if all(abs(r - ratios[0]) <= 1e-9 * abs(ratios[0]) for r in ratios):
        k = ratios[0].real
        if math.isclose(k, -1, rel_tol=1e-9):
            return "It differs from the right one by its sign: check where a minus sign enters."
        words = next((w for f, w in _FACTORS.items() if math.isclose(abs(k), f, rel_tol=1e-9)), None)
        if words:
            return f"It is {words} the right one{' and of the opposite sign' if k < 0 else ''}: check a constant factor."
        return "It differs from the right one by a constant factor: check the constants (π, 2, 4, …)."
    for first, second in ((s, t) for i, s in enumerate(symbols) for t in symbols[i + 1:]):
        for p in (-2, -1, 1, 2):
            for q in (-2, -1, 1, 2):
                if all(_agrees_product(ratio, point, first, p, second, q) for ratio, point in zip(ratios, points)):
                    return f"It is off by a factor of {sympy.sstr(first**p * second**q)}: check that ratio in your formula."
    for symbol in symbols:
        for wrap, shown in ((lambda s: s, str(symbol)), (sympy.cos, f"cos({symbol})"), (sympy.sin, f"sin({symbol})")):
            for power in [p for p in range(-_MAX_POWER, _MAX_POWER + 1) if p]:
                if all(_agrees(ratio, wrap(point[symbol]), power) for ratio, point in zip(ratios, points)):
                    which = "too many" if power > 0 else "too few"
                    count = abs(power)
                    return (f"It has {count} factor{'s' if count > 1 else ''} of {shown} {which} (or a power of "
                            f"{shown} that is off by {count}).")
    return None


def _agrees_product(ratio: complex, point: dict, first: sympy.Symbol, p: int, second: sympy.Symbol, q: int) -> bool:
    value = tol.numeric(point[first] ** p * point[second] ** q)
    return value is not None and abs(ratio - value) <= 1e-9 * abs(ratio)


def _agrees(ratio: complex, base: sympy.Expr, power: int) -> bool:
    value = tol.numeric(base)
    return value is not None and abs(value) > 1e-12 and abs(ratio - value**power) <= 1e-9 * abs(ratio)
