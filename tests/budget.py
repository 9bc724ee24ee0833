"""A bound on the work a block may do, counted in function calls instead of measured on a clock."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from types import FrameType
from typing import Any


class OverBudget(BaseException):
    """Raised inside the block at the call that goes over budget; a BaseException, so that code
    under test which catches Exception cannot swallow it."""


@dataclass
class Calls:
    limit: int
    count: int = 0

    def __call__(self, frame: FrameType, event: str, arg: Any) -> None:
        if event in ("call", "c_call"):
            self.count += 1
            if self.count > self.limit:
                raise OverBudget(f"more than {self.limit:,} function calls")


@contextmanager
def call_budget(limit: int) -> Iterator[Calls]:
    """Count the Python and C function calls made in the block (yielded, with .count) and stop the
    block with OverBudget at the first call past `limit`. One C call (a huge integer power, say)
    still runs to its end: the parser's size checks are what keep such a call from being made."""
    calls = Calls(limit)
    previous = sys.getprofile()
    sys.setprofile(calls)
    try:
        yield calls
    finally:
        sys.setprofile(previous)


# Refusing a hostile answer may look at all of it, once: a fixed allowance, and a few dozen calls
# per character or list entry. Work that grows faster than the input (SymPy expanding a tower of
# powers, a recursion per nesting level of a huge input) goes over.
FIXED_CALLS = 50_000
CALLS_PER_UNIT = 20


def size_of(raw: object) -> int:
    """The characters of a string, or the lists, entries and characters of a YAML value, counted once each."""
    total, pending = 0, [raw]
    while pending:
        item = pending.pop()
        if isinstance(item, (list, tuple)):
            total += 1
            pending.extend(item)
        else:
            total += len(item) if isinstance(item, str) else 1
    return total


def linear_bound(raw: object) -> int:
    """The calls a parser may make to refuse `raw`: linear in its size."""
    return FIXED_CALLS + CALLS_PER_UNIT * size_of(raw)
