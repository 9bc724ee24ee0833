"""Where cvgrader keeps its per-user caches (the solved bank, compiled templates)."""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir() -> Path | None:
    """$CVGRADER_CACHE_DIR, else $XDG_CACHE_HOME/cvgrader, else ~/.cache/cvgrader; None when disabled."""
    if os.environ.get("CVGRADER_NO_CACHE"):
        return None
    if os.environ.get("CVGRADER_CACHE_DIR"):
        return Path(os.environ["CVGRADER_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cvgrader"
