"""Grading in worker processes, bounded by counts: a slow answer holds one process, never the server.

Each grading process loads the bank once (its initializer) and keeps it: that ServedCourse is the only
state of a grading process. At most `graders * pending_per_grader` jobs wait at once; past that a
student is told the server is busy and to try again, instead of a queue growing without end.
"""

from __future__ import annotations

import asyncio
import multiprocessing
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from cvgrader.server import grader
from cvgrader.server.settings import ServerSettings

_BANK: grader.ServedCourse | None = None  # this grading process's bank, made by _start (a process's own, never shared)


class Busy(Exception):
    """Too many checks are waiting; the student should try again in a moment."""


class GraderFailed(Exception):
    """A grading process died (the server's fault); the check is not counted."""


def _start(settings_json: str) -> None:
    global _BANK
    _BANK = grader.load_course_for(ServerSettings.from_json(settings_json))


def _run(function_name: str, keywords: dict[str, Any]) -> Any:
    assert _BANK is not None, "the grading process was not started with its bank"
    return getattr(grader, function_name)(_BANK, **keywords)


# What a job may ask a grading process to do: the functions of cvgrader.server.grader, by name.
JOBS = frozenset({"view_exercise", "check_item", "preview_part", "grade_file"})


class GradingPool:
    """`size` grading processes; `run` awaits one job's result without holding the event loop."""

    def __init__(self, settings: ServerSettings, *, size: int, pending: int):
        # Forking a process that runs an event loop and threads is unsafe: each grader starts afresh.
        context = multiprocessing.get_context("spawn")
        self._executor = ProcessPoolExecutor(max_workers=size, mp_context=context, initializer=_start,
                                             initargs=(settings.to_json(),))
        self._settings = settings
        self._size = size
        self._limit = size * pending
        self._waiting = 0

    async def run(self, job: str, **keywords: Any) -> Any:
        """The result of grader.<job>(bank, **keywords). Raises Busy when the queue is full,
        GraderFailed when a grading process died, and what the job itself raises."""
        if job not in JOBS:
            raise ValueError(f"unknown grading job {job!r}")
        if self._waiting >= self._limit:
            raise Busy()
        self._waiting += 1
        try:
            future = self._executor.submit(_run, job, keywords)
            return await asyncio.wrap_future(future)
        except BrokenProcessPool:
            self._restart()
            raise GraderFailed() from None
        finally:
            self._waiting -= 1

    def warm(self) -> None:
        """Start every grading process and load its bank now, not on the first student's check."""
        for future in [self._executor.submit(_run_nothing) for _ in range(self._size)]:
            future.result()

    def _restart(self) -> None:
        old = self._executor
        context = multiprocessing.get_context("spawn")
        self._executor = ProcessPoolExecutor(max_workers=self._size, mp_context=context, initializer=_start,
                                             initargs=(self._settings.to_json(),))
        old.shutdown(wait=False, cancel_futures=True)

    def close(self) -> None:
        self._executor.shutdown(wait=True, cancel_futures=True)


def _run_nothing() -> None:
    assert _BANK is not None


class InlinePool:
    """The same interface, grading in this process: for tests and tools that need no isolation."""

    def __init__(self, bank: grader.ServedCourse):
        self._bank = bank

    async def run(self, job: str, **keywords: Any) -> Any:
        if job not in JOBS:
            raise ValueError(f"unknown grading job {job!r}")
        function: Callable[..., Any] = getattr(grader, job)
        return function(self._bank, **keywords)

    def warm(self) -> None:
        pass

    def close(self) -> None:
        pass
