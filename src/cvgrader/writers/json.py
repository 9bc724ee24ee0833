"""The results as JSON: what a script, a gradebook or an instructor's tool reads."""

from __future__ import annotations

import json
import re
from typing import TextIO

from ..results import GradedSubmission
from .base import OutputOptions, writer


_STRING = r'"(?:[^"\\\n]|\\.)*"'
# How this writer's JSON starts, keys in GradedSubmission.as_dict's order and its indent: a file
# that starts otherwise is not results JSON this writer wrote.
_RESULTS = re.compile(rf'\{{\n  "student": (?:null|{_STRING}),\n  "assignment": {_STRING},\n  "title": ')


@writer("json", recognises=lambda head: _RESULTS.match(head) is not None, noun="results file")
def write_json(graded: GradedSubmission, out: TextIO, options: OutputOptions) -> None:
    """The graded submission as JSON (strict: no NaN or Infinity, which JSON does not have).

    Students read this file, so the classmates a wrong answer is right for (copy checks) are in it
    only when options.extra["instructor"] is true: an instructor's own run.
    """
    data = graded.as_dict(instructor=bool(options.extra.get("instructor")))
    out.write(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n")
