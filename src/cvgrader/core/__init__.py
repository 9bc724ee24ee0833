"""Core values and the exercise model: registries, errors, exact values, the model and results."""
