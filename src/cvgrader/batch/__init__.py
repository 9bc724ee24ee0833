"""Grading a whole class: discovery, the gradebook, parallel and distributed runs, regrading, review and merging shards."""

from cvgrader.batch.discovery import DiscoveryError, Submission, discover, safe_id
from cvgrader.batch.gradebook import POLICIES, Gradebook, GradebookBusy, GradebookError
from cvgrader.batch.runner import BatchSummary, grade_class

__all__ = ["POLICIES", "BatchSummary", "DiscoveryError", "Gradebook", "GradebookBusy", "GradebookError", "Submission",
           "discover", "grade_class", "safe_id"]
