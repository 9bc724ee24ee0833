"""Exercise spec files: loading and validation (`load`), their JSON Schema (`schema`), the problems found.

Loading sits above the answer types because validating a spec means checking that every value
an answer will be compared with is of that answer type's shape.
"""

from cvgrader.spec.load import check_values, load_exercise, load_exercises
from cvgrader.spec.problems import Problem, SpecError
from cvgrader.spec.schema import exercise_schema, schema_json

__all__ = ["Problem", "SpecError", "check_values", "exercise_schema", "load_exercise", "load_exercises", "schema_json"]
