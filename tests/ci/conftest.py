"""Fixtures of the CI-output tests."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ci_helpers import HOSTILE


@pytest.fixture
def hostile_answers(tmp_path: Path) -> Path:
    """An answers file whose answers carry HOSTILE text: an unreadable number, and a wrong option id."""
    path = tmp_path / "answers.yaml"
    path.write_text("student: mallory\nanswers:\n"
                    f"  1a: {json.dumps(HOSTILE)}\n"
                    f"  1g: {json.dumps('up|to<b>' + HOSTILE[:20])}\n"
                    "  2a: [3, 4]\n", encoding="utf-8")
    return path
