"""The Gradescope autograder package: its zip (setup.sh, run_autograder, a cvgrader wheel, the set, the
course config) and what run_autograder needs to find in the /autograder tree."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
import tempfile
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from cvgrader.core.errors import CvgraderError
from cvgrader.io import paths
from cvgrader.io.course import Course

PACKAGE_DIR = "cvgrader"  # inside the zip, so /autograder/source/cvgrader
ROOT_VARIABLE = "CVGRADER_AUTOGRADER_ROOT"  # where the /autograder tree is (a test points it at a folder)
ANSWERS_NAME = "answers.yaml"
MAX_SEARCH_DEPTH = 3  # a GitHub or zip submission may nest answers.yaml a folder or two down
ZIP_TIME = (2024, 1, 1, 0, 0, 0)  # fixed, so two builds of the same inputs make the same zip

SETUP_SH = r"""#!/usr/bin/env bash
# Gradescope runs this once, when it builds the autograder image: install a Python of at least
# 3.11 (cvgrader's requires-python; the Ubuntu 22.04 base image has 3.10) and cvgrader from the
# wheel carried in this zip.
set -euo pipefail
ROOT="${CVGRADER_AUTOGRADER_ROOT:-/autograder}"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
WHEELS="$HERE/cvgrader/wheels"

good_python() { "$1" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)' >/dev/null 2>&1; }

PYTHON=""
for candidate in python3.13 python3.12 python3.11 python3; do
  if command -v "$candidate" >/dev/null 2>&1 && good_python "$candidate"; then
    PYTHON="$(command -v "$candidate")"
    break
  fi
done
if [ -z "$PYTHON" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # Ubuntu 22.04's universe archive has 3.11; older images need the deadsnakes archive.
  if ! apt-get install -y -qq python3.11 python3.11-venv; then
    apt-get install -y -qq software-properties-common
    add-apt-repository -y ppa:deadsnakes/ppa
    apt-get update -qq
    apt-get install -y -qq python3.11 python3.11-venv
  fi
  PYTHON="$(command -v python3.11)"
fi

"$PYTHON" -m venv "$ROOT/cvgrader-venv"
if [ -f "$WHEELS/OFFLINE" ]; then
  # Every dependency's wheel is in the zip: no package index is needed.
  "$ROOT/cvgrader-venv/bin/pip" install --no-index --find-links "$WHEELS" cvgrader
else
  "$ROOT/cvgrader-venv/bin/pip" install "$WHEELS"/cvgrader-*.whl
fi
"$ROOT/cvgrader-venv/bin/python" -m cvgrader --version
"""

RUN_AUTOGRADER = r"""#!/usr/bin/env bash
# Gradescope runs this for every submission: grade submission/answers.yaml into
# results/results.json. A results file is always left, with a message when grading could not run.
set -u
ROOT="${CVGRADER_AUTOGRADER_ROOT:-/autograder}"
PYTHON="${CVGRADER_PYTHON:-$ROOT/cvgrader-venv/bin/python}"
mkdir -p "$ROOT/results"
"$PYTHON" -m cvgrader gradescope run --root "$ROOT"
if [ ! -s "$ROOT/results/results.json" ]; then
  # cvgrader itself could not start (setup failed?): the student still gets a true sentence.
  printf '%s\n' '{"score": 0, "output": "The autograder could not run: this is a fault of the autograder, not of your submission. Please tell your teacher: they can see what went wrong in the autograder output of this submission. Your submission is kept; you do not need to submit again.", "output_format": "text", "tests": []}' > "$ROOT/results/results.json"
fi
exit 0
"""


class GradescopeError(CvgraderError):
    """An autograder package that cannot be built (no checkout to build cvgrader from, an unusable wheel)."""


@dataclass(frozen=True, slots=True)
class Package:
    """What run_autograder finds in /autograder/source/cvgrader."""

    exercises: Path
    config: Path | None


def checkout() -> Path | None:
    """The source checkout cvgrader runs from, or None for an installed cvgrader."""
    top = Path(paths.__file__).resolve().parents[3]
    return top if (top / "pyproject.toml").is_file() and (top / "src" / "cvgrader").is_dir() else None


def build_wheel(folder: Path) -> Path:
    """Build cvgrader's wheel from this checkout into `folder` (pip, without dependencies).

    Returns the wheel's path. Raises GradescopeError when there is no checkout or the build fails.
    """
    source = checkout()
    if source is None:
        raise GradescopeError("cvgrader is installed, not run from a checkout: pass --wheel PATH with a cvgrader "
                              "wheel (pip wheel --no-deps ., in a checkout)")
    command = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--wheel-dir", str(folder), str(source)]
    try:
        import hatchling  # noqa: F401 - lazy for start-up time; only tells whether the build needs the index
        command.insert(5, "--no-build-isolation")
    except ImportError:
        pass  # pip fetches hatchling into an isolated build environment
    process = subprocess.run(command, capture_output=True, text=True, check=False)
    wheels = sorted(folder.glob("cvgrader-*.whl"))
    if process.returncode != 0 or not wheels:
        raise GradescopeError(f"building the cvgrader wheel failed: {(process.stderr or process.stdout).strip()[-2000:]}")
    return wheels[-1]


def course_document(course: Course) -> dict[str, Any]:
    """The course config as the autograder reads it: the secret and roster written out, so that
    the container needs neither the instructor's environment nor their files."""
    document: dict[str, Any] = {"gradescope": {"visibility": course.gradescope.visibility,
                                               "student": course.gradescope.student}}
    if course.variants:
        document["variants"] = {"enabled": True, "secret": course.secret}
    if course.roster:
        document["class"] = {"roster": list(course.roster)}
    if course.extensions:
        document["extensions"] = list(course.extensions)
    return document


def is_autograder_zip(path: Path) -> bool:
    """Whether `path` is a zip with setup.sh and run_autograder at its root, as build_zip writes. Raises nothing."""
    try:
        with zipfile.ZipFile(path) as archive:
            return {"setup.sh", "run_autograder"} <= set(archive.namelist())
    except (OSError, ValueError, zipfile.BadZipFile):
        return False


def build_zip(output: Path, *, exercises: Path, course: Course, wheels: Sequence[Path], offline: bool) -> None:
    """Write the autograder zip: setup.sh and run_autograder at its root, the rest under cvgrader/.

    Raises GradescopeError for an extension module that is not in the course folder, OSError when
    a file cannot be read or written.
    """
    output.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=output.parent, prefix=f".{output.name}.", suffix=".tmp",
                                     delete=False) as handle:
        temporary = Path(handle.name)
    try:
        with zipfile.ZipFile(temporary, "w", zipfile.ZIP_DEFLATED) as archive:
            _add(archive, "setup.sh", SETUP_SH.encode(), executable=True)
            _add(archive, "run_autograder", RUN_AUTOGRADER.encode(), executable=True)
            for spec in sorted(exercises.glob("*.yaml")):
                _add(archive, f"{PACKAGE_DIR}/exercises/{exercises.name}/{spec.name}", spec.read_bytes())
            for wheel in wheels:
                _add(archive, f"{PACKAGE_DIR}/wheels/{wheel.name}", wheel.read_bytes())
            if offline:
                _add(archive, f"{PACKAGE_DIR}/wheels/OFFLINE", b"every dependency's wheel is here\n")
            _add(archive, f"{PACKAGE_DIR}/cvgrade.yaml",
                 yaml.safe_dump(course_document(course), sort_keys=True, allow_unicode=True).encode())
            for name, data in _extension_files(course):
                _add(archive, f"{PACKAGE_DIR}/{name}", data)
        temporary.replace(output)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


def _add(archive: zipfile.ZipFile, name: str, data: bytes, *, executable: bool = False) -> None:
    info = zipfile.ZipInfo(name, ZIP_TIME)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = ((0o755 if executable else 0o644) | 0o100000) << 16  # a regular file, with its mode
    archive.writestr(info, data)


def _extension_files(course: Course) -> list[tuple[str, bytes]]:
    files = []
    folder = course.folder or Path.cwd()
    for name in course.extensions:
        top = name.split(".")[0]
        if (folder / f"{top}.py").is_file():
            files.append((f"{top}.py", (folder / f"{top}.py").read_bytes()))
        elif (folder / top).is_dir():
            files += [(path.relative_to(folder).as_posix(), path.read_bytes())
                      for path in sorted((folder / top).rglob("*.py"))]
        else:
            raise GradescopeError(f"extension {name!r}: no {top}.py or {top}/ beside the course config in {folder}")
    return files


def load_package(root: Path) -> Package:
    """The exercise set and course config that run_autograder grades with, from root/source/cvgrader.

    Raises GradescopeError when the package holds no exercise set.
    """
    base = root / "source" / PACKAGE_DIR
    sets = sorted(folder for folder in (base / "exercises").glob("*") if folder.is_dir())
    if len(sets) != 1:
        raise GradescopeError(f"the autograder package should hold one exercise set in {base / 'exercises'}, "
                              f"found {len(sets)}")
    config = base / "cvgrade.yaml"
    return Package(sets[0], config if config.is_file() else None)


class UnsafeSubmission(Exception):
    """A submission whose answers file is a link leading out of submission/, or not a regular file: str() is
    what the student is told. Its target is never read, so no file of the machine can be probed through it."""


def find_answers(submission: Path) -> Path | None:
    """The submitted answers.yaml: at the top of the submission, else the one file of that name a few folders
    down; None when there is none, or several. Raises UnsafeSubmission for one that is a link leading out of
    the submission (or that loops), or is not a regular file: it is refused, not followed."""
    top = submission / ANSWERS_NAME
    if os.path.lexists(top):
        return _inside(top, submission)
    found = sorted(path for path in submission.rglob(ANSWERS_NAME)
                   if len(path.relative_to(submission).parts) <= MAX_SEARCH_DEPTH + 1)
    return _inside(found[0], submission) if len(found) == 1 else None


def _inside(path: Path, submission: Path) -> Path:
    shown = path.relative_to(submission).as_posix()
    try:
        target = path.resolve(strict=True)
        root = submission.resolve(strict=True)
    except (OSError, RuntimeError):
        raise UnsafeSubmission(f"Your {shown} is a link that leads nowhere; upload the answers file itself, not a "
                               "link to it, and submit again.") from None
    if root not in target.parents:
        raise UnsafeSubmission(f"Your {shown} is a link to a file outside your submission, which is not read; "
                               "upload the answers file itself, not a link to it, and submit again.")
    if not stat.S_ISREG(target.stat().st_mode):
        raise UnsafeSubmission(f"Your {shown} is not a regular file; upload the answers file itself and submit again.")
    return path


def failure_results(message: str, *, visibility: str = "visible") -> dict[str, Any]:
    """A results.json that gives no points and says, in plain text, why nothing was graded."""
    return {"score": 0, "output": message, "output_format": "text", "visibility": visibility, "tests": []}


def write_results(path: Path, results: dict[str, Any]) -> None:
    """Write results.json (replacing any earlier one). Raises OSError when it cannot be written."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results, indent=2, ensure_ascii=False, allow_nan=False) + "\n", encoding="utf-8")
