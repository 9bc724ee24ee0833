"""`cvgrade preview`: a spec as its author needs to see it, one self-contained page: the prompt a student
sees, the key, every mistake's value and feedback, the generic detectors that apply, sample variants."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from jinja2 import ChoiceLoader, Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from cvgrader.core import formatting
from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.answers.base import GENERIC
from cvgrader.engine.solve import Solution
from cvgrader.core.model import AnswerSettings, Exercise, LiteralAnswer
from cvgrader.io.paths import display_path
from cvgrader.engine.prompts import param_text, render_label, render_prompt
from cvgrader.core.registry import Registry
from cvgrader.outputs.report.mathml import latex_to_mathml, markdown_to_html
from cvgrader.spec import Problem, SpecError, load_exercise
from cvgrader.engine.variants import Variant, VariantError, for_student, template_for

TEMPLATE = "preview.html.j2"
SAMPLES = 3
# Sample variants are drawn with a secret of the preview's own: they show what drawing gives, never a
# real student's numbers.
SAMPLE_SECRET = "cvgrade-preview-samples"


@dataclass(frozen=True, slots=True)
class Value:
    """An exact value as the page shows it: its text, its LaTeX (empty for text) and its decimals."""

    text: str
    latex: str = ""
    decimal: str | None = None


@dataclass(frozen=True, slots=True)
class KeyEntry:
    part: str | None
    label: str  # the part's label with the student's numbers, or the answer type for a single answer
    type: str
    value: Value
    hint: str  # what the answers template tells a student to write


@dataclass(frozen=True, slots=True)
class MistakeEntry:
    name: str
    part: str | None
    credit: float
    value: Value
    feedback: str
    source: str  # params, formula or answer: how the spec computes it


@dataclass(frozen=True, slots=True)
class DetectorEntry:
    name: str
    credit: float
    feedback: str
    own: bool  # the spec sets its own credit or feedback


@dataclass(frozen=True, slots=True)
class Sample:
    student: str
    drawn: tuple[tuple[str, str], ...]  # parameter -> value, as a student's sheet shows it
    key: tuple[KeyEntry, ...]
    mistakes: tuple[tuple[str, Value], ...]


@dataclass(frozen=True, slots=True)
class SpecPreview:
    """One spec as the preview shows it; `problems` are what keep it from loading (then little else is set)."""

    file: str
    problems: tuple[Problem, ...] = ()
    exercise: Exercise | None = None  # as the student named (or every student, without variants) sees it
    student: str | None = None
    student_note: str = ""
    drawn: tuple[tuple[str, str], ...] = ()
    key: tuple[KeyEntry, ...] = ()
    mistakes: tuple[MistakeEntry, ...] = ()
    detectors: tuple[tuple[str, str, tuple[DetectorEntry, ...]], ...] = ()  # (part label, type, detectors)
    samples: tuple[Sample, ...] = ()
    sample_note: str = ""

    @property
    def ok(self) -> bool:
        return not self.problems


def preview_spec(path: Path, *, student: str | None = None, secret: str | None = None,
                 answer_types: Registry[AnswerType] = ANSWER_TYPES) -> SpecPreview:
    """What the preview page shows of one spec file. `secret` is the course's, when it turns variants on:
    then the prompt and key are `student`'s own. Never raises for a broken spec: its problems are shown."""
    try:
        exercise = load_exercise(path, answer_types=answer_types)
    except SpecError as error:
        return SpecPreview(display_path(path), tuple(error.problems))
    varies = exercise.variants is not None and exercise.variants.varies
    mine = for_student(exercise, student, secret)
    if student is None:
        note = "The printed numbers: what every student sees unless the course turns variants on."
    elif mine.drawn:
        note = f"What {student} sees: the course gives each student their own numbers."
    elif varies:
        note = (f"What {student} sees: the printed numbers, because the course does not turn variants on "
                "(give --config with a course that does to see their own).")
    else:
        note = f"What {student} sees: this exercise gives every student the printed numbers."
    samples, sample_note = _samples(exercise, answer_types) if varies else ((), _fixed_note(exercise))
    return SpecPreview(
        file=display_path(path), exercise=mine.exercise, student=student, student_note=note,
        drawn=_drawn(mine), key=_key(mine.exercise, mine.solution, answer_types),
        mistakes=_mistakes(mine.exercise, mine.solution), detectors=_detectors(mine.exercise, mine.solution, answer_types),
        samples=samples, sample_note=sample_note,
    )


def _fixed_note(exercise: Exercise) -> str:
    if exercise.variants is not None and exercise.variants.fixed:
        return "No samples: this exercise is fixed (variants: {fixed: true}); every student gets the printed numbers."
    return "No samples: this exercise draws nothing (no variants: draw), so every student gets the printed numbers."


def _samples(exercise: Exercise, answer_types: Registry[AnswerType]) -> tuple[tuple[Sample, ...], str]:
    samples = []
    template = template_for(exercise)  # solved once with symbols, then substituted for each sample
    for index in range(1, SAMPLES + 1):
        student = f"sample-{index}"
        try:
            mine = for_student(exercise, student, SAMPLE_SECRET, template=template)
        except (VariantError, ValueError, ArithmeticError, TypeError) as error:
            return tuple(samples), f"Drawing {student} failed: {error}"
        samples.append(Sample(student, _drawn(mine), _key(mine.exercise, mine.solution, answer_types),
                              tuple((entry.name, entry.value) for entry in _mistakes(mine.exercise, mine.solution))))
    return tuple(samples), ("Drawn with a secret of the preview's own, as the course's secret would draw them for "
                            "three students; cvgrade check-variants checks many more.")


def _drawn(mine: Variant) -> tuple[tuple[str, str], ...]:
    return tuple((name, param_text(mine.exercise.params[name])) for name in mine.drawn)


def _value(value: Any, settings: AnswerSettings | None = None) -> Value:
    if isinstance(value, LiteralAnswer):
        return Value(str(value.raw), "", None)
    forms = formatting.describe(value, settings)
    if forms.get("options"):
        return Value("; ".join(f"{option}: {text}" for option, text in forms["options"].items()), "", None)
    decimal = forms["decimal"] if forms["decimal"] != forms["text"] else None
    return Value(forms["text"], forms["latex"], decimal)


def _key(exercise: Exercise, solution: Solution, answer_types: Registry[AnswerType]) -> tuple[KeyEntry, ...]:
    entries = []
    for part, settings in exercise.answer_settings().items():
        answer_type = answer_types[settings.type]
        label = render_label(settings.label or part, exercise) if part is not None else "the answer"
        entries.append(KeyEntry(part, label, settings.type, _value(solution.part(part), settings),
                                answer_type.template_hint(settings)))
    return tuple(entries)


def _mistakes(exercise: Exercise, solution: Solution) -> tuple[MistakeEntry, ...]:
    settings = exercise.answer_settings()
    return tuple(MistakeEntry(mistake.name, mistake.part, mistake.credit,
                              _value(solution.mistakes[mistake.name], settings.get(mistake.part)), mistake.feedback,
                              "params" if mistake.params is not None else
                              "formula" if mistake.formula is not None else "answer")
                 for mistake in exercise.mistakes)


def _detectors(exercise: Exercise, solution: Solution,
               answer_types: Registry[AnswerType]) -> tuple[tuple[str, str, tuple[DetectorEntry, ...]], ...]:
    found = []
    for part, settings in exercise.answer_settings().items():
        entries = []
        for name in answer_types[settings.type].generic:
            if not _can_fire(name, exercise, solution.part(part)):
                continue
            detector = GENERIC[name]
            credit, feedback = exercise.detectors.get(name, (None, None))
            entries.append(DetectorEntry(name, detector.credit if credit is None else credit,
                                         feedback or detector.feedback, name in exercise.detectors))
        label = render_label(settings.label or part, exercise) if part is not None else "the answer"
        found.append((label, settings.type, tuple(entries)))
    return tuple(found)


def _can_fire(name: str, exercise: Exercise, expected: Any) -> bool:
    """Whether a detector the answer type offers can fire for this exercise at all."""
    if name == "degrees_as_radians":
        return any(param.unit == "degrees" for param in exercise.kind.params)
    if name == "swapped_coordinates":
        return isinstance(expected, tuple) and len(expected) == 2
    return True


def render_preview(previews: Sequence[SpecPreview], *, templates: Path | None = None, title: str = "") -> str:
    """The page: every spec of `previews` in turn, standing alone (no script, no request, MathML for math)."""
    folders = ([templates] if templates is not None else []) + [paths.bundled("templates")]
    env = Environment(loader=ChoiceLoader([FileSystemLoader(folder) for folder in folders]), autoescape=True,
                      undefined=StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.filters.update(markdown=lambda text: Markup(markdown_to_html(text)),
                       tex=lambda latex: Markup(latex_to_mathml(latex)) if latex else "",
                       prompt=render_prompt, points=formatting.points)
    names = [preview.exercise.id if preview.exercise else preview.file for preview in previews]
    heading = title or (f"Preview: {', '.join(names)}" if len(names) <= 3 else f"Preview of {len(names)} specs")
    return env.get_template(TEMPLATE).render(previews=previews, title=heading)
