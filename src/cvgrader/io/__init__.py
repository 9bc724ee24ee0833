"""Files in and out: YAML read safely, answers files, the course config, the roster, paths, the cache."""
