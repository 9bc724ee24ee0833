"""The results as JSON: what a script, a gradebook or an instructor's tool reads."""

from __future__ import annotations

import json
import re
from typing import Any, TextIO

from cvgrader.core.results import GradedSubmission
from cvgrader.outputs.writers.base import OutputOptions, writer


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
    out.write(readable_json(graded.as_dict(instructor=bool(options.extra.get("instructor")))))


def _compact(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, allow_nan=False)


def readable_json(data: dict[str, Any]) -> str:
    """`data` as JSON with a line per top-level key and per entry of a top-level list of objects
    (a submission's items). json's indent= would say the same, but it falls back to json's
    pure-Python encoder, which cost a class's batch as much as writing every report page."""
    lines = []
    for key, value in data.items():
        if isinstance(value, list) and value and all(isinstance(entry, dict) for entry in value):
            entries = ",\n".join("    " + _compact(entry) for entry in value)
            lines.append(f"  {_compact(key)}: [\n{entries}\n  ]")
        else:
            lines.append(f"  {_compact(key)}: {_compact(value)}")
    return "{\n" + ",\n".join(lines) + "\n}\n" if lines else "{}\n"
