"""What `cvgrade serve` needs beyond the app: settings from its options, a check before listening, uvicorn."""

from __future__ import annotations

import os
from pathlib import Path

from cvgrader.server.grader import load_course_for
from cvgrader.server.settings import ENVIRONMENT_VARIABLE, ServerSettings
from cvgrader.server.store import Store


def settings(*, exercises: tuple[Path, ...], config: Path | None, roster: Path | None, db: str, graders: int,
             templates: Path | None, secure_cookies: bool) -> ServerSettings:
    # Absolute paths: every worker process reads the same files whatever its working folder.
    return ServerSettings(exercises=tuple(path.resolve() for path in exercises),
                          config=config.resolve() if config else None, roster=roster.resolve() if roster else None,
                          db=db if "://" in db else str(Path(db).resolve()), graders=graders,
                          templates=templates.resolve() if templates else None, secure_cookies=secure_cookies)


def check(settings: ServerSettings) -> None:
    """Load the bank and open the database once, so a broken course fails here with its message,
    not in every worker. Raises what they raise."""
    served = load_course_for(settings)
    if served.course.lti.enabled:  # the tool's key, read and parsed once here, not in every worker's traceback
        from cvgrader.server.lti.config import tool_conf  # lazy for start-up time: the LTI libraries

        tool_conf(served.course.lti)
    Store.open(settings.db).close()


def run(settings: ServerSettings, *, host: str, port: int, workers: int, proxy_headers: bool) -> None:
    import uvicorn  # lazy for start-up time: only serving needs it

    os.environ[ENVIRONMENT_VARIABLE] = settings.to_json()
    uvicorn.run("cvgrader.server.app:app_from_environment", factory=True, host=host, port=port, workers=workers,
                proxy_headers=proxy_headers, forwarded_allow_ips="*" if proxy_headers else None,
                log_level="info", timeout_graceful_shutdown=10,
                # A student pauses between checks: a connection kept as long as a proxy keeps its own (nginx: 75 s)
                # is not closed under a request the browser is sending on it.
                timeout_keep_alive=75)
