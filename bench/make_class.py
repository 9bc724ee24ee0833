"""Makes a class of answers files that looks like a real one, for benchmarks and tests of batch grading.

    python bench/make_class.py OUT --students N [--seed S] [--layout files|folders] [--secret SECRET]

Per item: most students right, in the several notations students use (exact, decimals, tuples,
√); many make one of the spec's own mistakes or a generic one (a flipped sign, swapped
coordinates); some write a wrong number of their own; a few write something unreadable or
nothing. A few files are broken YAML, and a few name another student than their file. With a
secret, each student answers for their own numbers (variants on).
"""

from __future__ import annotations

import argparse
import random
import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import sympy
import yaml

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT / "src") not in sys.path:
    sys.path.insert(0, str(ROOT / "src"))

from cvgrader.core import formatting
from cvgrader.io import paths  # noqa: E402
from cvgrader.api import load_assignment  # noqa: E402
from cvgrader.grading.submission import grade_isolated  # noqa: E402
from cvgrader.core.model import Exercise, LiteralAnswer  # noqa: E402
from cvgrader.core.results import Status  # noqa: E402
from cvgrader.engine.variants import Variant, for_student  # noqa: E402

RIGHT, MISTAKE, UNIQUE, UNREADABLE = 0.62, 0.20, 0.10, 0.04  # the rest: no answer
BROKEN_FILES, OTHER_NAME = 0.005, 0.005
GARBAGE = ("[1, 2", "3,,4", "see my notes", "x = ?", "((1))2)", "1/0/2", "idk", "[[1, 2], [3]]x")
ANGLES = (30, 45, 60, 90, -30, -45, -60, -90)
Form = Callable[[Any], Any]


def _yaml_value(text: str) -> Any:
    return yaml.safe_load(text) if text.startswith("[") else text


def _fewer_digits(text: str) -> str:
    return re.sub(r"-?\d+\.\d+", lambda match: f"{float(match.group()):.4g}", text)


# Notations of a right answer, from its text and decimal forms; each is kept only where it grades right.
NOTATIONS: dict[str, Callable[[dict[str, Any]], Any]] = {
    "exact": lambda forms: _yaml_value(forms["text"]),
    "tuple": lambda forms: "(" + forms["text"][1:-1] + ")" if forms["text"].startswith("[") and
    not forms["text"].startswith("[[") else None,
    "decimal": lambda forms: _yaml_value(_fewer_digits(forms["decimal"])) if forms.get("decimal") and
    forms["decimal"] != forms["text"] else None,
    "unicode": lambda forms: _yaml_value(forms["text"].replace("sqrt(", "√(")) if "sqrt(" in forms["text"] else None,
}


def _described(exercise: Exercise, expected: Any) -> dict[str | None, dict[str, Any]]:
    return formatting.describe_solution(exercise, expected)


class ClassMaker:
    """Answers for each student of a class, from the bank's keys and mistakes."""

    def __init__(self, exercises: Path | None = None, secret: str | None = None, seed: int = 0):
        self.bank = load_assignment(exercises=exercises)
        self.secret = secret
        self.random = random.Random(seed)
        key_file = paths.bundled("solutions") / "assignment-1.yaml"
        self.key = yaml.safe_load(key_file.read_text(encoding="utf-8"))["answers"] if exercises is None else {}
        # Which notations grade right, per exercise and part, found on the printed numbers.
        self.notations: dict[str, dict[str | None, list[str]]] = {}
        for exercise in self.bank:
            self.notations[exercise.id] = self._working_notations(exercise)

    def _working_notations(self, exercise: Exercise) -> dict[str | None, list[str]]:
        variant = for_student(exercise, None, None)
        working: dict[str | None, list[str]] = {}
        described = _described(exercise, variant.solution.expected)
        self.notations[exercise.id] = working
        for part, forms in described.items():
            working[part] = []
            for name, notation in NOTATIONS.items():
                value = notation(forms)
                if value is None:
                    continue
                answer = self._whole(exercise, variant, part, value)
                if grade_isolated(exercise, answer, variant.solution).parts[self._index(exercise, part)].verdict.status \
                        is Status.CORRECT:
                    working[part].append(name)
        return working

    @staticmethod
    def _index(exercise: Exercise, part: str | None) -> int:
        return list(exercise.answer_settings()).index(part)

    def _right_part(self, exercise: Exercise, variant: Variant, part: str | None, notation: str | None = None) -> Any:
        key = self.key.get(exercise.id)
        names = self.notations[exercise.id].get(part) or ["exact"]
        if key is not None and not variant.drawn:
            notation = notation or self.random.choice(["key", *names])
            if notation == "key":
                return key if part is None else key[part]
        forms = _described(variant.exercise, variant.solution.expected)[part]
        return NOTATIONS[notation or self.random.choice(names)](forms)

    def _whole(self, exercise: Exercise, variant: Variant, part: str | None, value: Any) -> Any:
        if part is None:
            return value
        return {name: value if name == part else self._right_part(exercise, variant, name, "exact")
                for name in exercise.answer_settings()}

    def answer(self, exercise: Exercise, variant: Variant) -> tuple[bool, Any]:
        """(whether to answer at all, the answer) for one exercise."""
        roll = self.random.random()
        parts = list(exercise.answer_settings())
        part = self.random.choice(parts)
        if roll < RIGHT:
            if parts == [None]:
                return True, self._right_part(exercise, variant, None)
            return True, {name: self._right_part(exercise, variant, name) for name in parts}
        if roll < RIGHT + MISTAKE:
            return True, self._mistaken(exercise, variant)
        if roll < RIGHT + MISTAKE + UNIQUE:
            return True, self._whole(exercise, variant, part, self._unique(exercise, variant, part))
        if roll < RIGHT + MISTAKE + UNIQUE + UNREADABLE:
            return True, self._whole(exercise, variant, part, self.random.choice(GARBAGE))
        return False, None

    def _mistaken(self, exercise: Exercise, variant: Variant) -> Any:
        mistakes = list(exercise.mistakes)
        generic = [(part, fn) for part in exercise.answer_settings() for fn in (_negated, _swapped)
                   if fn(variant.solution.part(part)) is not None]
        choices = len(mistakes) + len(generic)
        if choices == 0:
            part = self.random.choice(list(exercise.answer_settings()))
            return self._whole(exercise, variant, part, self._unique(exercise, variant, part))
        pick = self.random.randrange(choices)
        if pick < len(mistakes):
            mistake = mistakes[pick]
            value = variant.solution.mistakes[mistake.name]
            part = mistake.part
        else:
            part, fn = generic[pick - len(mistakes)]
            value = fn(variant.solution.part(part))
        if isinstance(value, LiteralAnswer):
            return self._whole(exercise, variant, part, value.raw)
        expected = variant.solution.expected
        replaced = value if part is None else {**expected, part: value}
        return self._whole(exercise, variant, part, _yaml_value(_described(variant.exercise, replaced)[part]["text"]))

    def _unique(self, exercise: Exercise, variant: Variant, part: str | None) -> Any:
        settings = exercise.answer_settings()[part]
        expected = variant.solution.part(part)
        rnd = self.random
        if settings.type == "choice" and settings.options:
            return rnd.choice(settings.options).id
        if settings.type == "transform_product":
            return f"T({rnd.randint(-9, 9)}, {rnd.randint(-9, 9)}) R({rnd.choice(ANGLES)})"
        if settings.type == "expression":
            return f"{rnd.randint(2, 9)}*L*(d/f)^2*cos(alpha)^4"
        if settings.type == "dimensions":
            return f"{rnd.randint(1, 4)}x{rnd.randint(1, 4)}"
        if settings.type == "text":
            return rnd.choice(["because the image flips", "it is the same", "no idea, sorry"])
        if isinstance(expected, sympy.MatrixBase):
            return [[round(rnd.uniform(-20, 20), 2) for _ in range(expected.cols)] for _ in range(expected.rows)]
        if isinstance(expected, tuple):
            return [round(rnd.uniform(-50, 50), 2) for _ in expected]
        return round(rnd.uniform(-50, 50), 3)

    def answers_file(self, student: str) -> str:
        """The text of one student's answers file."""
        roll = self.random.random()
        if roll < BROKEN_FILES:
            return f"student: {student}\nanswers:\n  1a: [30, 20\n"
        named = f"{student}-x" if roll < BROKEN_FILES + OTHER_NAME else student
        answers = {}
        for exercise in self.bank:
            variant = for_student(exercise, student, self.secret)
            given, value = self.answer(exercise, variant)
            if given:
                answers[exercise.id] = value
        return yaml.safe_dump({"student": named, "answers": answers}, sort_keys=False, allow_unicode=True,
                              default_flow_style=None, width=200)


def make_class(folder: Path, students: int, *, seed: int = 0, layout: str = "files", secret: str | None = None,
               exercises: Path | None = None) -> list[Path]:
    """Write `students` answers files under `folder` (files: s00001.yaml; folders: s00001/answers.yaml).
    Returns their paths."""
    maker = ClassMaker(exercises, secret, seed)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for number in range(1, students + 1):
        student = f"s{number:05d}"
        path = folder / f"{student}.yaml" if layout == "files" else folder / student / "answers.yaml"
        path.parent.mkdir(exist_ok=True)
        path.write_text(maker.answers_file(student), encoding="utf-8")
        written.append(path)
    return written


def _negated(value: Any) -> Any:
    if isinstance(value, tuple) and value and all(isinstance(v, sympy.Expr) for v in value):
        return tuple(-v for v in value) if any(v != 0 for v in value) else None
    return None


def _swapped(value: Any) -> Any:
    if isinstance(value, tuple) and len(value) == 2 and value[0] != value[1]:
        return (value[1], value[0])
    return None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--students", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--layout", choices=["files", "folders"], default="files")
    parser.add_argument("--secret", help="turn variants on: each student answers for their own numbers")
    args = parser.parse_args()
    made = make_class(args.out, args.students, seed=args.seed, layout=args.layout, secret=args.secret)
    print(f"{len(made)} answers files in {args.out}")


if __name__ == "__main__":
    main()

