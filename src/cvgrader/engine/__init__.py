"""The reference engine: exercise kinds, exact solving, per-student variants and prompts."""
