"""Allow-list parsing of student answers into exact SymPy values, without ever evaluating code."""

from . import evaluate
from .angles import RADIANS_READING, AngleReading, AngleUnit
from .expression import Value, describe_raw, parse_expression, parse_value, parse_with_angles
from .factors import parse_product
from .failure import FormatFailure
from .limits import DEFAULT_LIMITS, Limits
from .parser import Expecting
from .products import degrees_argument, parse_matrix_expression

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
