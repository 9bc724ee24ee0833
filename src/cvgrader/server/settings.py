"""What one course server runs with: its assignments, course config, roster, gradebook and limits."""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

ENVIRONMENT_VARIABLE = "CVGRADER_SERVE_SETTINGS"  # how `--workers N` hands the settings to each process


@dataclass(frozen=True, slots=True)
class ServerSettings:
    """Paths and limits; nothing loaded. Plain values, so each uvicorn worker can rebuild the same app."""

    exercises: tuple[Path, ...] = ()  # one assignment folder each; none: the bundled Assignment 1
    config: Path | None = None
    roster: Path | None = None  # who may sign in and be issued a token (default: the course config's roster)
    db: str = "cvgrade-server.sqlite"  # a SQLite path, or a postgresql:// address
    graders: int = 1  # grading processes of this server process
    pending_per_grader: int = 16  # checks waiting per grading process before "busy, try again"
    checks_per_minute: int = 60  # per student: checks and remote submissions
    previews_per_minute: int = 600  # per student: live previews (one per pause in typing)
    max_body_bytes: int = 1_100_000  # an answers file may hold 1 MB (answers_file's bound)
    templates: Path | None = None  # a course's own templates, over the bundled ones
    # Whether the session cookie is Secure whatever the scheme (behind a TLS proxy that does not say so).
    secure_cookies: bool = False
    extra: dict[str, Any] = field(default_factory=dict)  # room for what later layers add (LTI)

    def to_json(self) -> str:
        data = asdict(self)
        data["exercises"] = [str(path) for path in self.exercises]
        for name in ("config", "roster", "templates"):
            data[name] = str(data[name]) if data[name] is not None else None
        return json.dumps(data)

    @classmethod
    def from_json(cls, text: str) -> ServerSettings:
        data = json.loads(text)
        data["exercises"] = tuple(Path(path) for path in data["exercises"])
        for name in ("config", "roster", "templates"):
            data[name] = Path(data[name]) if data[name] is not None else None
        return cls(**data)

    @classmethod
    def from_environment(cls, environ: dict[str, str] | None = None) -> ServerSettings:
        text = (environ if environ is not None else os.environ).get(ENVIRONMENT_VARIABLE)
        if text is None:
            raise RuntimeError(f"{ENVIRONMENT_VARIABLE} is not set: start the server with `cvgrade serve`")
        return cls.from_json(text)
