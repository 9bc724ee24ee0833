"""Exercise spec files: loading and validation (`load`), their JSON Schema (`schema`), the problems found.

Loading sits above the answer types because validating a spec means checking that every value
an answer will be compared with is of that answer type's shape.
"""

from .load import check_values, load_exercise, load_exercises
from .problems import Problem, SpecError
from .schema import exercise_schema, schema_json

__all__ = ["Problem", "SpecError", "check_values", "exercise_schema", "load_exercise", "load_exercises", "schema_json"]
