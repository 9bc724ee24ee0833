"""The grading the server does, as pure functions of a loaded ServedCourse: an exercise page's parts, a check,
a live preview, a whole answers file. They run in the grading processes (see pool)."""

from __future__ import annotations

import dataclasses
import io
import json
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import datetime
from html import escape
from pathlib import Path
from typing import Any

from cvgrader.api.assignment import Assignment
from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES
from cvgrader.answers.base import Context, Noted
from cvgrader.io.answers_file import AnswersFileError, read_answers
from cvgrader.io.course import Course, load_course
from cvgrader.grading.submission import grade_isolated, grade_submission
from cvgrader.core.model import Exercise
from cvgrader.parsing import FormatFailure
from cvgrader.engine.prompts import render_label, render_prompt
from cvgrader.outputs.report.mathml import latex_to_mathml, markdown_to_html, text_with_math
from cvgrader.core.results import ItemResult, PartResult
from cvgrader.io.roster import RosterError, read_roster
from cvgrader.server.render import feedback
from cvgrader.server.settings import ServerSettings
from cvgrader.server.typed import SINGLE, raw_answer, raw_item
from cvgrader.grading.reveal import apply_reveal
from cvgrader.server.visibility import Attempts, reveals_expected, visible_result
from cvgrader.engine.variants import Variant
from cvgrader.outputs.writers import WRITERS, OutputOptions

MAX_VARIANTS = 20_000  # remembered (student, exercise) variants per process: 300 students x 37 items, twice over


@dataclass(frozen=True, slots=True)
class ServedCourse:
    """The course as the server serves it: config, assignments and roster, loaded once per process."""

    course: Course
    assignments: dict[str, Assignment]
    students: frozenset[str] | None  # the roster's ids; None: no roster, anyone holding a token
    templates: Path | None = None
    _variants: dict[tuple[str, str, str | None], Variant] = field(default_factory=dict, compare=False, repr=False)
    _prompts: dict[tuple[str, str, str | None], str] = field(default_factory=dict, compare=False, repr=False)

    def variant(self, assignment: str, exercise_id: str, student: str | None) -> Variant:
        """The exercise with `student`'s own numbers (drawn once per process, then remembered)."""
        key = (assignment, exercise_id, student)
        found = self._variants.get(key)
        if found is None:
            exercise = self.assignments[assignment].exercise(exercise_id)
            if exercise is None:
                raise KeyError(exercise_id)
            found = self.assignments[assignment].variant(exercise, student)
            if len(self._variants) >= MAX_VARIANTS:
                self._variants.pop(next(iter(self._variants)))
            self._variants[key] = found
        return found

    def prompt(self, assignment: str, exercise_id: str, student: str | None) -> str:
        """The exercise's prompt with `student`'s numbers, as HTML (made once per process, then remembered)."""
        key = (assignment, exercise_id, student)
        found = self._prompts.get(key)
        if found is None:
            found = markdown_to_html(render_prompt(self.variant(assignment, exercise_id, student).exercise))
            if len(self._prompts) >= MAX_VARIANTS:
                self._prompts.pop(next(iter(self._prompts)))
            self._prompts[key] = found
        return found


def load_course_for(settings: ServerSettings) -> ServedCourse:
    """Load the course config, every assignment and the roster. Raises CourseConfigError, ExtensionError,
    SpecError or RosterError, each saying what to fix."""
    course = load_course(settings.config)
    folders = settings.exercises or (paths.assignment_dir(),)
    assignments = {}
    for folder in folders:
        assignments[folder.name] = Assignment.load(exercises=folder, course=course, templates=settings.templates)
    return ServedCourse(course, assignments, roster_ids(settings.roster, course), settings.templates)


def roster_ids(roster: Path | None, course: Course) -> frozenset[str] | None:
    """The students of a roster CSV (or a file of ids, one a line), else of the course config; None without one."""
    if roster is not None:
        if roster.suffix.casefold() == ".csv":
            return frozenset(entry.student for entry in read_roster(roster))
        try:
            lines = roster.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise RosterError(f"{roster}: cannot read the roster: {error}") from None
        return frozenset(line.strip() for line in lines if line.strip() and not line.startswith("#"))
    return frozenset(course.roster) if course.roster else None


# --- an exercise page ------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class Preview:
    """How a typed answer is read: its MathML (or the options, or the text), or why it cannot be read."""

    html: str  # safe HTML: the answer as read, or the format advice (caret, message, example)
    readable: bool
    message: str = ""  # the format advice as text ("" when readable)
    notes: tuple[str, ...] = ()  # how it was read (a bare angle taken in degrees, say)

    def as_dict(self) -> dict[str, Any]:
        return {"html": self.html, "readable": self.readable, "message": self.message, "notes": list(self.notes)}


@dataclass(frozen=True, slots=True)
class PartView:
    name: str | None  # None for a single answer
    key: str  # the form field's part name ('' for a single answer)
    label: str  # safe HTML
    hint: str  # what to write, as the answers template says
    options: tuple[tuple[str, str], ...]  # (option id, safe HTML of its text) for a choice
    multiline: bool  # free text: a text area
    text: str  # the answer as last typed
    preview: Preview | None


@dataclass(frozen=True, slots=True)
class ExerciseView:
    id: str
    title: str
    points: float
    prompt: str  # safe HTML, with the student's own numbers
    parts: tuple[PartView, ...]
    feedback: str | None  # safe HTML of the last check's feedback, when there is one


@dataclass(frozen=True, slots=True)
class LastCheck:
    """The answers last checked, with what the check showed (its feedback, its previews) and whether that
    feedback held the expected answers."""

    answers: Mapping[str, str]
    feedback: str | None = None
    revealed: bool = False
    previews: Mapping[str, str] = field(default_factory=dict)  # part -> preview HTML of the checked answer


def view_exercise(bank: ServedCourse, *, assignment: str, exercise: str, student: str, texts: Mapping[str, str],
                  checked: LastCheck | None, attempts: Attempts, now: datetime) -> ExerciseView:
    """The exercise page's content: `student`'s prompt, an input per part with its saved text and
    preview, and the feedback on the answers last checked. That feedback is the check's own while
    what may be revealed is unchanged; otherwise the answers are graded again (a verdict does not
    change, what is shown of it may)."""
    mine = bank.variant(assignment, exercise, student)
    spec = mine.exercise
    shown = item = None
    if checked is not None:
        revealed = reveals_expected(bank.course, student=student, attempts=attempts, now=now)
        if checked.feedback is not None and checked.revealed == revealed:
            shown = checked.feedback
        else:
            item = _graded(mine, checked.answers)
            shown = feedback(visible_result(item, course=bank.course, student=student, attempts=attempts, now=now),
                             student=student, templates=bank.templates)
    parts = []
    for name, settings in spec.answer_settings().items():
        key = SINGLE if name is None else name
        text = texts.get(key, "")
        answer_type = ANSWER_TYPES[settings.type]
        preview = None
        if text.strip():
            # The answers last checked were read by their grading: their preview is that reading.
            same = checked is not None and checked.answers.get(key, "") == text
            graded = next((part for part in item.parts if part.name == name), None) if same and item else None
            if same and checked is not None and checked.previews.get(key):
                preview = Preview(checked.previews[key], True)
            elif graded is not None:
                preview = _preview_of(graded, answer_type.display)
            if preview is None:
                preview = preview_part(bank, assignment=assignment, exercise=exercise, student=student, part=key,
                                       text=text)
        parts.append(PartView(
            name, key, escape(render_label(settings.label or name, spec)) if name is not None else "Your answer",
            answer_type.template_hint(settings),
            tuple((option.id, text_with_math(option.text)) for option in settings.options),
            answer_type.graded_by_person, text, preview))
    return ExerciseView(spec.id, spec.title, spec.points, bank.prompt(assignment, exercise, student), tuple(parts),
                        shown)


def _preview_of(part: PartResult, display: str) -> Preview | None:
    """The preview of a part the grader read (None where it read nothing: the preview reads it itself)."""
    if part.answer is None or part.verdict.failure is not None or display != "math":
        return None
    return Preview(latex_to_mathml(part.answer.latex, display=True), True)


def _graded(mine: Variant, texts: Mapping[str, str]) -> ItemResult:
    raw = raw_item(texts, list(mine.exercise.answer_settings()))
    return grade_isolated(mine.exercise, raw, mine.solution)


@dataclass(frozen=True, slots=True)
class CheckOutcome:
    """A check's result, in plain values for the store (the page grades the same answers again to show them)."""

    status: str
    score: float
    max_score: float
    parts: list[dict[str, Any]]
    feedback: str | None = None  # safe HTML, as the student is shown it right after the check
    revealed: bool = False  # whether that feedback holds the expected answers


def check_item(bank: ServedCourse, *, assignment: str, exercise: str, student: str, texts: Mapping[str, str],
               attempts: Attempts | None = None, now: datetime | None = None) -> CheckOutcome:
    """Grade one item's typed answers against `student`'s numbers; with `attempts` (this check
    included) and `now`, also the feedback the student is shown, as visible_result allows."""
    item = _graded(bank.variant(assignment, exercise, student), texts)
    shown = revealed = None
    if attempts is not None and now is not None:
        revealed = reveals_expected(bank.course, student=student, attempts=attempts, now=now)
        shown = feedback(visible_result(item, course=bank.course, student=student, attempts=attempts, now=now),
                         student=student, templates=bank.templates)
    return CheckOutcome(item.status.value, item.score, item.max_score, part_rows(item), shown, bool(revealed))


def part_rows(item: ItemResult) -> list[dict[str, Any]]:
    """What the store keeps of each part of a check: its verdict, the answer as read (for answer groups)
    and its preview."""
    rows = []
    for part in item.parts:
        answer_type = ANSWER_TYPES.get(part.settings.type)
        preview = _preview_of(part, answer_type.display if answer_type is not None else "math")
        rows.append({"name": part.name, "status": part.verdict.status.value, "score": part.score,
                     "max_score": part.max_score, "answer": part.answer.text if part.answer is not None else None,
                     "preview": preview.html if preview is not None else None})
    return rows


def preview_part(bank: ServedCourse, *, assignment: str, exercise: str, student: str, part: str, text: str) -> Preview:
    """How `text` typed for one part is read, with the same advice as `submit` gives an unreadable answer."""
    mine = bank.variant(assignment, exercise, student)
    settings_by_part = mine.exercise.answer_settings()
    name = None if part == SINGLE and None in settings_by_part else part
    if name not in settings_by_part:
        raise KeyError(part)
    settings = settings_by_part[name]
    answer_type = ANSWER_TYPES[settings.type]
    raw = raw_answer(text)
    if raw is None:
        return Preview('<p class="missing">No answer yet.</p>', False, "You have not answered yet.")
    context = Context.for_part(mine.exercise, name, mine.solution.part(name))
    read = answer_type.read(raw, context)
    notes: tuple[str, ...] = ()
    if isinstance(read, Noted):
        read, notes = read.value, read.notes
    if isinstance(read, FormatFailure):
        example = f'<p class="example">An answer in the expected form: <code>{escape(read.example)}</code></p>' \
            if read.example else ""
        return Preview(f'<div class="unreadable"><pre class="caret">{escape(read.caret())}</pre>'
                       f'<p class="message">{escape(read.message)}</p>{example}</div>', False,
                       read.message + (f" {read.example}" if read.example else ""))
    shown = answer_type.show(read, context)
    if answer_type.display == "choices":
        items = "".join(f"<li><code>{escape(option_id)}</code> "
                        f"{text_with_math(option.text) if (option := settings.option(option_id)) else '(not one of the options)'}</li>"
                        for option_id in shown.choices)
        html = f'<ul class="choices">{items}</ul>'
    elif answer_type.display == "text":
        html = f'<blockquote class="free-text">{escape(shown.text)}</blockquote>'
    else:
        html = latex_to_mathml(shown.latex, display=True)
    html += "".join(f'<p class="note">{escape(note)}</p>' for note in notes)
    return Preview(html, True, notes=notes)


# --- a whole answers file (cvgrade submit --server) -------------------------------------------

@dataclass(frozen=True, slots=True)
class FileOutcome:
    """A remote submission graded: what each output of a local run would hold, and the scores to store."""

    outputs: dict[str, str]  # writer name -> text (table, json, html, junit)
    items: list[dict[str, Any]]  # exercise, status, score, max_score, answers (the parts' texts)
    faulted: bool  # some item has status error
    score: float
    max_score: float


REMOTE_OUTPUTS = ("table", "json", "html", "junit")


class UnusableFile(ValueError):
    """An answers file the server cannot grade; str() says what to fix, as a local run would."""


def grade_file(bank: ServedCourse, *, assignment: str, student: str, text: str, attempts: Mapping[str, Attempts],
               now: datetime) -> FileOutcome:
    """Grade a whole answers file for `student` (whatever its student: line says it must agree) and
    write each remote output, every item as visible_result lets the student see it."""
    # The file is read exactly as a local run reads it, so its problems get the same messages.
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "answers.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            answers_file = read_answers(path)
        except AnswersFileError as error:
            raise UnusableFile(f"answers.yaml:{error.line}: {error.message}" if error.line
                               else f"answers.yaml: {error.message}") from None
    if answers_file.student is not None and answers_file.student != student:
        raise UnusableFile(f"this answers file says student: {answers_file.student}, but your token is "
                           f"{student}'s. Write student: {student}, or delete the student: line.")
    answers = answers_file.answers
    chosen = bank.assignments[assignment]
    mine = [bank.variant(assignment, exercise.id, student) for exercise in chosen.exercises]
    graded = grade_submission([v.exercise for v in mine], answers, student=student, assignment=chosen.id,
                              solutions={v.exercise.id: v.solution for v in mine}, bank=chosen.bank)
    # Shown as a local run of submit shows it, so the two print the same table, report and JSON.
    graded = apply_reveal(dataclasses.replace(graded, title=chosen.title), bank.course.reveal, now=now)
    outputs = {}
    for name in REMOTE_OUTPUTS:
        stream = io.StringIO()
        WRITERS[name].write(graded, stream, OutputOptions(templates=bank.templates))
        outputs[name] = stream.getvalue()
    items = [{"exercise": item.exercise.id, "status": item.status.value, "score": item.score,
              "max_score": item.max_score, "answers": _texts(answers.get(item.exercise.id), item.exercise),
              "parts": part_rows(item)}
             for item in graded.items]
    return FileOutcome(outputs, items, any(item.status.value == "error" for item in graded.items),
                       graded.score, graded.max_score)


def _texts(raw: Any, exercise: Exercise) -> dict[str, str]:
    """An answer from a file as the texts the browser's inputs would hold (YAML flow style)."""
    def text(value: Any) -> str:
        return value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)

    if raw is None:
        return {}
    if exercise.has_parts and isinstance(raw, Mapping):
        return {str(name): text(value) for name, value in raw.items() if value is not None}
    return {SINGLE: text(raw)}


__all__ = ["ServedCourse", "CheckOutcome", "ExerciseView", "FileOutcome", "Preview",
           "UnusableFile", "check_item", "grade_file", "load_course_for", "preview_part", "view_exercise"]
