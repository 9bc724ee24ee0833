"""Whether a spec's variants are sound: every sampled draw solves, meets its constraints, and keeps
each mistake distinguishable from the right answer."""

from __future__ import annotations

from dataclasses import dataclass

from cvgrader.answers import ANSWER_TYPES, AnswerType, Context
from cvgrader.answers.base import read_and_match
from cvgrader.core.model import Exercise, VariantRules
from cvgrader.core.registry import Registry
from cvgrader.engine.variants import Stream, Variant, VariantError, draw_value, for_student, satisfies, template_for, variant

MAX_PROBLEMS = 10  # a broken spec fails every draw the same way: ten say enough


@dataclass(frozen=True, slots=True)
class VariantCheck:
    """What checking one spec's variants found."""

    exercise_id: str
    samples: int  # variants drawn (1 for a spec that does not vary)
    problems: tuple[str, ...]


def check_spec(exercise: Exercise, *, samples: int, secret: str,
               answer_types: Registry[AnswerType] = ANSWER_TYPES) -> VariantCheck:
    """Draw `samples` variants (one for a spec that does not vary) and return every way one fails:
    unsolvable, a constraint broken, a mistake that cannot be told from the right answer."""
    rules = exercise.variants
    count = samples if rules is not None and rules.varies else 1
    problems: list[str] = []
    template = template_for(exercise) if count > 1 else None  # solved once with symbols, then substituted
    for index in range(count):
        student = f"sample-{index:05d}"
        try:
            mine = for_student(exercise, student, secret, template=template)
            problems += [f"{student}: {problem}" for problem in _problems_of(mine, rules, answer_types)]
        except (VariantError, ArithmeticError, ValueError, TypeError) as error:
            problems.append(f"{student}: cannot draw or solve a variant: {error}")
        if len(problems) >= MAX_PROBLEMS:
            problems.append(f"… (stopped after {MAX_PROBLEMS} problems)")
            break
    return VariantCheck(exercise.id, count, tuple(problems))


def _problems_of(mine: Variant, rules: VariantRules | None, answer_types: Registry[AnswerType]) -> list[str]:
    problems = []
    if rules is not None and not satisfies(mine.exercise, rules):
        problems.append(f"the drawn parameters break a constraint: {dict(mine.drawn)}")
    broken = mine.exercise.kind.check(mine.exercise.params)
    if broken:
        problems.append(f"{broken[0][0]}: {broken[0][1]} ({dict(mine.drawn)})")
    return problems + _indistinguishable(mine, answer_types)


def _indistinguishable(mine: Variant, answer_types: Registry[AnswerType]) -> list[str]:
    exercise, solution = mine.exercise, mine.solution
    found = []
    for mistake in exercise.mistakes:
        settings = exercise.answer_settings()[mistake.part]
        expected = solution.part(mistake.part)
        context = Context.for_part(exercise, mistake.part, expected)
        reading = read_and_match(answer_types[settings.type], solution.mistakes[mistake.name], expected, context)
        if reading.failure is not None:
            found.append(f"mistake {mistake.name}: its answer cannot be read: {reading.failure.message}")
        elif reading.equal:
            shown = dict(mine.drawn) or "the printed parameters"
            found.append(f"mistake {mistake.name} gives the right answer for {shown}")
    return found


DRAWS = 10_000  # students a check draws per spec: 4 bad draws in 2,000 is a class's worth of students


@dataclass(frozen=True, slots=True)
class DrawProof:
    """What drawing many students' variants of one spec found."""

    exercise_id: str
    draws: int  # students drawn (0 for a spec that does not vary)
    distinct: int  # distinct accepted draws among them
    redrawn: int  # students whose first draw was refused (a constraint, a check, or a mistake at the key)
    problems: tuple[str, ...]  # students for whom no draw was accepted


def prove_draws(exercise: Exercise, *, draws: int = DRAWS, secret: str) -> DrawProof:
    """Draw `draws` students' variants: each must be accepted within MAX_ATTEMPTS, and every accepted
    draw keeps every declared mistake outside the key's tolerance (variant() redraws until it does)."""
    rules = exercise.variants
    if rules is None or not rules.varies:
        return DrawProof(exercise.id, 0, 0, 0, ())
    template = template_for(exercise)  # solved once with symbols for all the draws below
    memo: dict[str, Variant | str] = {}
    accepted: set[str] = set()  # the distinct draws accepted, by their drawn values
    redrawn = 0
    problems: list[str] = []
    for index in range(draws):
        student = f"draw-{index:05d}"
        try:
            mine = variant(exercise, student=student, secret=secret, template=template, memo=memo)
        except (VariantError, ArithmeticError, ValueError, TypeError) as error:
            problems.append(f"{student}: {error}")
            if len(problems) >= MAX_PROBLEMS:
                break
            continue
        accepted.add(repr(sorted(mine.drawn.items())))
        redrawn += mine is not memo.get(repr(sorted(_first_draw(exercise, student, secret).items())))
    return DrawProof(exercise.id, draws, len(accepted), redrawn, tuple(problems))


def _first_draw(exercise: Exercise, student: str, secret: str) -> dict:
    rules = exercise.variants
    assert rules is not None
    stream = Stream(secret, student, exercise.id, 0)
    return {name: draw_value(distribution, stream) for name, distribution in rules.draw.items()}
