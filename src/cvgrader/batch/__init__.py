"""Grading a whole class: discovery, the gradebook, parallel and distributed runs, regrading, review and merging shards."""

from .discovery import DiscoveryError, Submission, discover, safe_id
from .gradebook import POLICIES, Gradebook, GradebookBusy, GradebookError
from .runner import BatchSummary, grade_class

__all__ = ["POLICIES", "BatchSummary", "DiscoveryError", "Gradebook", "GradebookBusy", "GradebookError", "Submission",
           "discover", "grade_class", "safe_id"]
