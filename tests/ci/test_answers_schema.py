"""`cvgrade schema --answers`: a JSON Schema of an assignment's answers file that the key and a fresh
template meet, and that refuses ids, parts and option ids the assignment does not have."""

from __future__ import annotations

import json

import jsonschema
import pytest
import yaml

from cvgrader import api
from cvgrader.answers import ANSWER_TYPES
from cvgrader.outputs.sheets import answers_template

from ci_helpers import EXAMPLES, FIXTURES, cvgrade


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    schema = json.loads(api.answers_schema())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_the_key_and_an_empty_template_meet_the_schema(validator):
    key = yaml.safe_load((api.paths.bundled("solutions") / "assignment-1.yaml").read_text(encoding="utf-8"))
    assert list(validator.iter_errors(key)) == []
    template = yaml.safe_load(answers_template(api.load_assignment(), student="jdoe"))
    assert list(validator.iter_errors(template)) == []


@pytest.mark.parametrize("answers, where", [
    ({"9z": 1}, ["answers"]),  # no such exercise
    ({"1b": {"difference": "inverted", "extra": "x"}}, ["answers", "1b"]),  # no such part
    ({"1c": {"focal_length": "huge"}}, ["answers", "1c", "focal_length"]),  # no such option
    ({"1a": {"x": 1}}, ["answers", "1a"]),  # a mapping where a vector goes
])
def test_what_grading_would_ignore_or_refuse_is_refused(validator, answers, where):
    errors = list(validator.iter_errors({"answers": answers}))
    assert errors and list(errors[0].absolute_path)[: len(where)] == where


def test_every_answer_type_describes_its_raw_answers():
    # A type added without answer_schema would let an editor accept anything for it.
    from cvgrader.core.model import AnswerSettings, ChoiceOption

    settings = AnswerSettings("choice", options=(ChoiceOption("a", "A"), ChoiceOption("b", "B")))
    assert all(ANSWER_TYPES[name].answer_schema(settings) for name in ANSWER_TYPES)


@pytest.mark.slow
def test_the_command_prints_the_schema_of_another_set(tmp_path):
    result = cvgrade(["schema", "--answers", "--exercises", str(EXAMPLES / "course-repo" / "exercises" / "week-1")],
                     cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    schema = json.loads(result.stdout)
    assert set(schema["properties"]["answers"]["properties"]) == {"w1a", "w1b", "w1c", "w1d", "w1e"}
    assert cvgrade(["schema"], cwd=tmp_path).stdout != result.stdout  # plain `schema` is still the spec schema
    assert not list(jsonschema.Draft202012Validator(schema).iter_errors(
        yaml.safe_load((FIXTURES.parent.parent / "examples" / "course-repo" / "solutions" / "week-1.yaml")
                       .read_text(encoding="utf-8"))))
