"""Every JSON output is strict JSON: a value that is not a finite number is refused, never written as NaN or Infinity."""

from __future__ import annotations

import base64
import dataclasses
import io
import json
import math

import pytest

from cvgrader import api
from cvgrader.outputs.writers import WRITERS, OutputOptions

from hostile import FIXTURES, small_bank

JSON_WRITERS = ("json", "gradescope", "classroom")


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory):
    bank = small_bank(tmp_path_factory.mktemp("strict-json"))
    return api.submit(answers=FIXTURES / "wrong-answers.yaml", exercises=bank)


@pytest.mark.parametrize("name", JSON_WRITERS)
def test_a_finite_submission_is_written_as_strict_json(graded, name):
    out = io.StringIO()
    WRITERS[name].write(graded, out, OutputOptions())
    text = out.getvalue()
    if name == "classroom":  # result=<base64 of the JSON>
        text = base64.b64decode(text.strip().split("=", 1)[1]).decode("utf-8")
    json.loads(text, parse_constant=lambda constant: pytest.fail(f"{constant} in the {name} output"))


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("name", JSON_WRITERS)
def test_a_non_finite_score_is_refused_not_written(graded, name, value):
    first = dataclasses.replace(graded.items[0], score=value)
    broken = dataclasses.replace(graded, items=(first, *graded.items[1:]))
    out = io.StringIO()
    with pytest.raises(ValueError, match="JSON compliant"):
        WRITERS[name].write(broken, out, OutputOptions())
    assert "NaN" not in out.getvalue() and "Infinity" not in out.getvalue()
