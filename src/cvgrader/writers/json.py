"""The results as JSON: what a script, a gradebook or an instructor's tool reads."""

from __future__ import annotations

import json
from typing import TextIO

from ..results import GradedSubmission
from .base import OutputOptions, writer


@writer("json")
def write_json(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The graded submission as JSON (strict: no NaN or Infinity, which JSON does not have)."""
    out.write(json.dumps(graded.as_dict(), indent=2, ensure_ascii=False, allow_nan=False) + "\n")
