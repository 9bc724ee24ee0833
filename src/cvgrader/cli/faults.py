"""The one place `cvgrade` turns an exception into a message and an exit status (docs/exit-codes.md).

A CvgraderError is the user's to fix: its lines are printed and the command exits with its code.
An OSError is the machine's (a file that cannot be read or written): exit 2, with its message. Any
other exception is cvgrader's own fault: exit 3, one line saying where its traceback was saved,
never reported as bad input.
"""

from __future__ import annotations

import errno
import os
import platform
import sys
import traceback
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

import click
import platformdirs

from cvgrader.core.errors import CvgraderError, ExitCode

FAULT_FOLDER = "cvgrader.fault_folder"  # ctx.meta key: where a batch command keeps its files, for the traceback
MAX_SHOWN = 200  # characters of the exception's own message in the one-line report


def traceback_beside(folder: Path | None) -> None:
    """Say that a traceback of this command belongs in `folder` (a batch run's OUT, or its gradebook's
    folder), where the instructor reads the run's other files."""
    if folder is not None:
        click.get_current_context().meta[FAULT_FOLDER] = Path(folder)


def log_folder() -> Path:
    """The user's own log folder for cvgrader (platformdirs: ~/.local/state/cvgrader/log on Linux)."""
    return platformdirs.user_log_path("cvgrader", appauthor=False)


def save_traceback(error: BaseException, command: str, folder: Path | None) -> Path | None:
    """Write the traceback of `error` to a new file in `folder` (else, or when that fails, the user's
    log folder); returns its path, or None when neither can be written."""
    stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    name = f"cvgrade-traceback-{stamp}-{os.getpid()}.txt"
    try:
        version = metadata.version("cvgrader")
    except metadata.PackageNotFoundError:
        version = "unknown"
    text = (f"cvgrade {command} failed through a fault of cvgrader's own; please report it with this file.\n"
            f"cvgrader {version}, Python {platform.python_version()} on {platform.platform()}\n\n"
            + "".join(traceback.format_exception(error)))
    for place in ([folder] if folder is not None else []) + [log_folder()]:
        try:
            place.mkdir(parents=True, exist_ok=True)
            path = place / name
            with path.open("x", encoding="utf-8") as stream:
                stream.write(text)
            return path
        except OSError:
            continue
    return None


def _one_line(error: BaseException) -> str:
    said = " ".join(str(error).split())
    said = said if len(said) <= MAX_SHOWN else said[:MAX_SHOWN] + "…"
    return f"{type(error).__name__}: {said}" if said else type(error).__name__


class CvgradeGroup(click.Group):
    """A click group whose commands (and subgroups') errors are all mapped here, the same way for each."""

    def invoke(self, ctx: click.Context):  # noqa: ANN201 - click's signature
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.exceptions.Abort, click.ClickException):
            raise  # click's own: usage errors (exit 2), --help, Ctrl-C
        except CvgraderError as error:
            for line in error.lines():
                click.echo(line, err=True)
            ctx.exit(int(error.exit_code))
        except OSError as error:
            if error.errno == errno.EPIPE:
                raise  # a closed pipe (cvgrade key | head): click leaves quietly
            click.echo(f"error: {error}", err=True)
            ctx.exit(int(ExitCode.UNUSABLE))
        except Exception as error:  # noqa: BLE001 - the one place a bug of cvgrader's own is reported
            command = ctx.invoked_subcommand or ctx.info_name or "cvgrade"
            saved = save_traceback(error, command, ctx.meta.get(FAULT_FOLDER))
            where = f"its traceback is saved in {saved}" if saved is not None else "its traceback could not be saved"
            click.echo(f"error: cvgrader failed through a fault of its own, not of your input ({_one_line(error)}); "
                       f"{where}: please report it with that file", err=True)
            if saved is None:
                traceback.print_exception(error, file=sys.stderr)
            ctx.exit(int(ExitCode.FAULT))
