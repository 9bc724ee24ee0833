"""cvgrader: an auto-grading exercise checker for a computer-vision course."""

__version__ = "0.1.0"
