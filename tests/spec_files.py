"""What loading a broken spec file reports; the `write_spec` fixture (tests/conftest.py) writes the files."""

from __future__ import annotations

from pathlib import Path

import pytest

from cvgrader.spec import SpecError, load_exercise


def problems_of(path: Path) -> list[str]:
    """Every problem loading the spec at `path` reports, as printed; fails the test if it loads."""
    with pytest.raises(SpecError) as caught:
        load_exercise(path)
    return [str(problem) for problem in caught.value.problems]
