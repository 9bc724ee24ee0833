"""The registry of exercise kinds; importing this package registers every built-in kind."""

from . import camera, colour, conceptual, homogeneous, photometry, projection, transform2d, vectors  # noqa: F401
from .base import KINDS, Kind, Param, ParamType

__all__ = ["KINDS", "Kind", "Param", "ParamType"]
