"""The registry of exercise kinds; importing this package registers every built-in kind."""

from cvgrader.engine.kinds import (calibration, camera, colour, conceptual, decomposition, formula, homogeneous, perspective,  # noqa: F401
               photometry, projection, transform2d, transform3d, vectors)  # noqa: F401
from cvgrader.engine.kinds.base import KINDS, Kind, Param, ParamType

__all__ = ["KINDS", "Kind", "Param", "ParamType"]
