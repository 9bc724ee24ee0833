"""Allow-list parsing of student answers into exact SymPy values, without ever evaluating code."""

from cvgrader.parsing import evaluate
from cvgrader.core.angles import RADIANS_READING, AngleReading, AngleUnit
from cvgrader.parsing.expression import Value, describe_raw, parse_expression, parse_value, parse_with_angles
from cvgrader.parsing.factors import parse_product
from cvgrader.core.failure import FormatFailure
from cvgrader.parsing.limits import DEFAULT_LIMITS, Limits
from cvgrader.parsing.parser import Expecting
from cvgrader.parsing.products import degrees_argument, parse_matrix_expression

__all__ = [
    "AngleReading",
    "AngleUnit",
    "DEFAULT_LIMITS",
    "Expecting",
    "FormatFailure",
    "Limits",
    "RADIANS_READING",
    "Value",
    "degrees_argument",
    "describe_raw",
    "evaluate",
    "parse_expression",
    "parse_matrix_expression",
    "parse_product",
    "parse_value",
    "parse_with_angles",
]
