"""What a batch command grades with and exports to: its own options, else what the gradebook remembers of earlier runs."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from cvgrader.grading.class_results import ClassResults, SubmissionRecord
from cvgrader.io.course import LmsSettings, find_config
from cvgrader.io.lms import LMS_SETTINGS
from cvgrader.io.paths import display_path
from cvgrader.io.roster import Roster, read_roster, roster_of_ids
from cvgrader.batch.classexport import default_title
from cvgrader.batch.discovery import safe_id
from cvgrader.batch.gradebook import Gradebook, GradebookError
from cvgrader.batch.grader import Grader, Setup, spec_hash

# The gradebook's meta keys a run leaves for the next: what graded it, the exports' settings given on
# a command line (those of the course config are read from it afresh each time), and a hash of all
# the exports were last written with.
REMEMBERED = ("exercises", "config", "spec_hash", "roster", "lms", "exports", "times", "assignment")
NAMES_SHOWN = 20


@dataclass(frozen=True, slots=True)
class Options:
    """What a command line gave; None is an option not given."""

    exercises: Path | None = None
    config: Path | None = None
    templates: Path | None = None
    roster: Path | None = None  # a roster CSV
    lms: LmsSettings = LmsSettings()
    times: Path | None = None  # a times file (student,submitted)
    times_from: str | None = None  # or one of times.FROM


@dataclass(frozen=True, slots=True)
class RunSettings:
    """What a run uses, and what it says about where that came from."""

    setup: Setup
    lms: LmsSettings  # given on command lines: this one's over those the gradebook remembers
    notes: tuple[str, ...]
    moved: bool = False  # the exercises are another folder than the one remembered

    def to_remember(self) -> dict[str, str]:
        """The gradebook meta that lets the next run on this gradebook do the same."""
        kept = {"exercises": str(self.setup.exercises), "config": str(self.setup.config or ""),
                "lms": json.dumps(self.lms.given(), sort_keys=True, ensure_ascii=False)}
        if self.setup.roster is not None:
            kept["roster"] = str(self.setup.roster)
        if self.setup.times is not None:
            kept["times"] = json.dumps({"file": str(self.setup.times)})
        elif self.setup.times_from is not None:
            kept["times"] = json.dumps({"from": self.setup.times_from})
        return kept


def memory(book: Gradebook) -> dict[str, str]:
    """What an open gradebook remembers of earlier runs."""
    return {key: value for key in REMEMBERED if (value := book.meta(key)) is not None}


def memory_at(db: Path) -> dict[str, str]:
    """What the gradebook at `db` remembers; nothing when there is none yet. Raises GradebookError for a
    file that is not a gradebook."""
    if not db.exists():
        return {}
    with Gradebook.open(db, write=False, create=False) as book:
        return memory(book)


def remembered_lms(remembered: Mapping[str, str]) -> LmsSettings:
    """The LMS settings earlier command lines gave, as the gradebook keeps them."""
    try:
        given = json.loads(remembered.get("lms") or "{}")
    except json.JSONDecodeError:
        return LmsSettings()
    values = {name: value for name, value in given.items() if name in LMS_SETTINGS} if isinstance(given, dict) else {}
    for name, value in values.items():
        if isinstance(value, list):  # a setting of many ids, kept in JSON as a list
            values[name] = tuple(value)
    return LmsSettings(**values)


def settings_for(remembered: Mapping[str, str], options: Options, *, default_exercises: Path | None = None,
           regrade_hint: bool = True) -> RunSettings:
    """The exercises, course config, roster and LMS settings of a run: each given option, else the one the
    gradebook remembers, else `default_exercises` and the working directory's course config.

    The notes say what was taken from the gradebook, and when the exercises are another folder than
    the one remembered, whether their specs differ (with `regrade_hint`, that cvgrade regrade grades
    earlier attempts again). Raises GradebookError when the gradebook names a folder or file that is
    gone, or when there are no exercises to grade with.
    """
    used: list[str] = []  # what was taken from the gradebook, for the note that says so
    notes: list[str] = []
    old_folder = remembered.get("exercises")
    moved = False
    if options.exercises is not None:
        folder = options.exercises.resolve()
        if old_folder and Path(old_folder) != folder:
            moved = True
            notes.append(_moved(folder, Path(old_folder), remembered.get("spec_hash"), regrade_hint))
    elif old_folder:
        folder = _still_there(Path(old_folder), "exercises folder", "--exercises DIR", is_dir=True)
        used.append(f"the exercises {display_path(folder)}")
    elif default_exercises is not None:
        folder = default_exercises.resolve()
    else:
        raise GradebookError("this gradebook does not say which exercises graded it; give --exercises DIR")

    old_config = remembered.get("config")
    if options.config is not None:
        config: Path | None = options.config.resolve()
        if old_config and Path(old_config) != config:
            notes.append(f"the course config is now {display_path(config)}, not {display_path(Path(old_config))} "
                         "as this gradebook remembers")
    elif old_config:
        config = _still_there(Path(old_config), "course config", "--config FILE", is_dir=False)
        used.append(f"the course config {display_path(config)}")
    else:
        config = find_config()

    roster = options.roster.resolve() if options.roster is not None else None
    if roster is None and remembered.get("roster"):
        roster = _still_there(Path(remembered["roster"]), "roster", "--roster FILE", is_dir=False)
        used.append(f"the roster {display_path(roster)}")

    times, times_from = options.times, options.times_from
    if times is None and times_from is None:
        try:
            kept_times = json.loads(remembered.get("times") or "{}")
        except json.JSONDecodeError:
            kept_times = {}
        if isinstance(kept_times, dict) and isinstance(kept_times.get("file"), str):
            times = _still_there(Path(kept_times["file"]), "times file", "--times FILE", is_dir=False)
            used.append(f"the submission times in {display_path(times)}")
        elif isinstance(kept_times, dict) and isinstance(kept_times.get("from"), str):
            times_from = kept_times["from"]
            if times_from != "none":
                used.append(f"--times-from {times_from}")
    elif times is not None:
        times = times.resolve()

    earlier = remembered_lms(remembered)
    lms = options.lms.over(earlier)
    kept = {name: value for name, value in earlier.given().items() if options.lms.get(name) is None}
    used += [f"--{name.replace('_', '-')} {_shown(value)}" for name, value in kept.items()]
    if used:
        notes.insert(0, "using what this gradebook remembers of earlier runs: " + ", ".join(used)
                     + "; give the options again to change them")
    # One instant for the whole run, in every process: what its reports show of the key (the reveal
    # policy) must not differ between two students graded a second apart.
    return RunSettings(Setup(folder, config, options.templates.resolve() if options.templates is not None else None,
                        roster=roster, shown_at=datetime.now(timezone.utc), times=times, times_from=times_from,
                        assignment=remembered.get("assignment")), lms, tuple(notes), moved)


def _shown(value: str | list[str]) -> str:
    return " ".join(value) if isinstance(value, list) else value


def _still_there(path: Path, what: str, option: str, *, is_dir: bool) -> Path:
    if path.is_dir() if is_dir else path.is_file():
        return path
    raise GradebookError(f"this gradebook remembers the {what} {display_path(path)}, which is not there any more; "
                         f"give {option}")


def _moved(folder: Path, old: Path, old_hash: str | None, regrade_hint: bool) -> str:
    new_hash = spec_hash(folder)
    start = f"the exercises are now {display_path(folder)}, not {display_path(old)} as this gradebook remembers"
    if old_hash == new_hash:
        return f"{start}; their specs are the same (spec hash {new_hash})"
    hint = "; run cvgrade regrade to grade them again" if regrade_hint else ""
    return (f"{start}, and their specs differ (spec hash {old_hash or 'unknown'} → {new_hash}): attempts graded "
            f"before were graded with the old ones{hint}")


# --- what the class's exports are told ---------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class ClassExport:
    """The roster and settings a class's results go to their exports with (ClassResults.roster and .settings)."""

    roster: Roster | None
    title: str | None  # the assignment's name in the exports; None: from its folder's name
    settings: dict[str, object]

    @property
    def key(self) -> str:
        """A hash of everything here: when it is the one the class files were last written with, they stand."""
        entries = [dataclasses.astuple(entry) for entry in self.roster] if self.roster is not None else None
        text = json.dumps([entries, self.title, sorted(self.settings.items())], ensure_ascii=False, default=list)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]

    def results(self, grader: Grader, records: tuple[SubmissionRecord, ...]) -> ClassResults:
        """A class's results (of these records) as they go to the exports."""
        return ClassResults(grader.assignment, self.title or default_title(grader.assignment), tuple(grader.bank),
                            records, dict(self.settings), self.roster)


def class_export(grader: Grader, lms: LmsSettings) -> ClassExport:
    """The exports' roster and settings: `lms` (the command lines') over the course config's [lms], and the
    roster CSV given on a command line, else the course config's roster. Raises RosterError."""
    chosen = lms.over(grader.course.lms)
    if grader.setup.roster is not None:
        roster: Roster | None = read_roster(grader.setup.roster)
    elif grader.course.roster_csv is not None:
        roster = read_roster(grader.course.roster_csv)
    elif grader.course.roster:
        roster = roster_of_ids(grader.course.roster)
    else:
        roster = None
    settings: dict[str, object] = {name: value for name, value in chosen.given().items() if name != "title"}
    excused = chosen.get("excused")
    if excused is not None:
        settings["excused"] = tuple(safe_id(student) for student in excused)
    return ClassExport(_by_safe_id(roster) if roster is not None else None, chosen.title, settings)


def _by_safe_id(roster: Roster) -> Roster:
    """The roster keyed as the gradebook keys students: by their ids made safe as file names."""
    entries = {}
    for entry in roster:
        safe = safe_id(entry.student)
        entries[safe] = entry if safe == entry.student else dataclasses.replace(entry, student=safe)
    return dataclasses.replace(roster, entries=entries)


def named(students: list[str] | tuple[str, ...]) -> str:
    """Students named in a note, the first few of many."""
    more = f" and {len(students) - NAMES_SHOWN} more" if len(students) > NAMES_SHOWN else ""
    return ", ".join(students[:NAMES_SHOWN]) + more
