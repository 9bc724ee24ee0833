"""Bounded memos that a loaded bank or a run owns and passes down, never module globals.

A class's batch asks the same questions many times (the same exercise re-solved with the same
replaced parameters, the same graded part rendered for every student who wrote that answer). The
answers are remembered by the object that asks, for as long as it lives, and never beyond a bound:
a long-lived worker that grades course after course must not grow without limit.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any, Generic, TypeVar

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")
T = TypeVar("T")


class BoundedMemo(Generic[K, V]):
    """Least recently used values by key, at most `size` of them."""

    def __init__(self, size: int) -> None:
        if size < 1:
            raise ValueError("a memo holds at least one entry")
        self.size = size
        self._entries: OrderedDict[K, V] = OrderedDict()

    def get_or_make(self, key: K, make: Callable[[], V]) -> V:
        try:
            value = self._entries[key]
        except KeyError:
            value = make()
            self._entries[key] = value
            if len(self._entries) > self.size:
                self._entries.popitem(last=False)
            return value
        self._entries.move_to_end(key)
        return value

    def __len__(self) -> int:
        return len(self._entries)

    def clear(self) -> None:
        self._entries.clear()


class IdentityMemo(Generic[T, V]):
    """Values remembered per argument object (frozen records shared across a class's reports).

    An entry holds its argument, so the argument's id cannot be reused by another object while the
    entry lives; the memo itself belongs to whoever made it, and dies with it.
    """

    def __init__(self, size: int) -> None:
        self._memo: BoundedMemo[int, tuple[Any, Any]] = BoundedMemo(size)

    def get_or_make(self, argument: T, make: Callable[[T], V], *extra: Hashable) -> V:
        key = (id(argument), *extra) if extra else id(argument)
        held, value = self._memo.get_or_make(key, lambda: (argument, make(argument)))  # type: ignore[arg-type]
        if held is not argument:  # pragma: no cover - impossible while the entry holds its argument
            raise AssertionError("an identity memo served another object's entry")
        return value

    def __len__(self) -> int:
        return len(self._memo)

    def clear(self) -> None:
        self._memo.clear()
