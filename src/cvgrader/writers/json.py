"""The results as JSON: what a script, a gradebook or an instructor's tool reads."""

from __future__ import annotations

import json
from typing import TextIO

from ..results import GradedSubmission
from .base import OutputOptions, writer


@writer("json")
def write_json(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The graded submission as JSON (strict: no NaN or Infinity, which JSON does not have).

    Students read this file, so the classmates a wrong answer is right for (copy checks) are in it
    only when options.extra["instructor"] is true: an instructor's own run.
    """
    data = graded.as_dict(instructor=bool(options.extra.get("instructor")))
    out.write(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n")
