"""Grading: one submission, copy checks, who is graded, a class's records."""
