"""Class-level outputs: grades.csv, the Canvas, Moodle and Blackboard imports, the class report; importing registers them.

A batch run calls each with the class's ClassResults: `CLASS_WRITERS[name].write_to(results, out_folder)`.
"""

from cvgrader.outputs.classwriters import blackboard, canvas, class_report, grades_csv, moodle  # noqa: F401
from cvgrader.outputs.classwriters.base import CLASS_WRITERS, ClassOutputError, ClassOutputOptions, ClassWriter, Notes, class_writer

__all__ = ["CLASS_WRITERS", "ClassOutputError", "ClassOutputOptions", "ClassWriter", "Notes", "class_writer"]
