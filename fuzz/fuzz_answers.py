"""Coverage-guided fuzzing of answer grading (atheris): bytes in, a verdict out, never an exception.

    pip install atheris    # a fuzzing tool, not a dependency of the project or its tests
    python fuzz/fuzz_answers.py -max_total_time=300 -timeout=10 -rss_limit_mb=2048 fuzz/corpus

The first byte of an input picks an exercise of the bundled sets (Assignment 1, lecture-12 and the
free-text fixture), the second the shape of the answer (text, list, matrix, parts, a number);
the rest is UTF-8 text (undecodable bytes replaced), split into entries at \\x1f and rows at \\x1e.
The answer is graded with grade_exercise, so reading, comparing and every detector run, and the
report's forms of it are printed. An exception escaping is a crash; libFuzzer's -timeout makes an
input slower than that a hang, -rss_limit_mb one that takes too much memory. An empty corpus
folder is first seeded with the answer key and the hostile-answer table; a file given instead of
a folder is replayed (python fuzz/fuzz_answers.py crash-...).
"""

from __future__ import annotations

import sys
from pathlib import Path

import atheris

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))
sys.setrecursionlimit(2000)

with atheris.instrument_imports(include=["cvgrader"]):
    from cvgrader.api import load_assignment
    from cvgrader.engine.solve import solve
    from cvgrader.grading.submission import grade_exercise
    from cvgrader.spec import load_exercise

EXERCISES = [*load_assignment(), *load_assignment(exercises=ROOT / "exercises" / "lecture-12"),
             load_exercise(ROOT / "tests" / "fixtures" / "free-text" / "1b.yaml")]
SOLUTIONS = [solve(exercise) for exercise in EXERCISES]
ENTRY, ROW = "\x1f", "\x1e"
SHAPES = ("text", "list", "matrix", "parts", "parts-lists", "integer", "float")


def answer_from(shape: str, text: str, exercise) -> object:
    """The YAML-like value an input stands for."""
    if shape == "text":
        return text
    if shape == "list":
        return text.split(ENTRY)
    if shape == "matrix":
        return [row.split(ENTRY) for row in text.split(ROW)]
    if shape in ("parts", "parts-lists"):
        pieces = text.split(ROW)
        names = list(exercise.answer_settings())
        make = (lambda piece: piece.split(ENTRY)) if shape == "parts-lists" else (lambda piece: piece)
        return {str(name): make(piece) for name, piece in zip(names, pieces)}
    digits = "".join(ch for ch in text if ch in "0123456789abcdef")[:4000] or "0"
    if shape == "integer":
        # Hexadecimal as YAML reads 0x...: beyond the 4,300 digits Python allows for decimal text.
        return int(digits, 16) if text.startswith("0x") else int("".join(ch for ch in digits if ch.isdigit()) or "0")
    try:
        return float(text)
    except ValueError:
        return float(len(text))


def test_one_input(data: bytes) -> None:
    if len(data) < 2:
        return
    index = data[0] % len(EXERCISES)
    exercise, solution = EXERCISES[index], SOLUTIONS[index]
    shape = SHAPES[data[1] % len(SHAPES)]
    raw = answer_from(shape, data[2:].decode("utf-8", errors="replace"), exercise)
    result = grade_exercise(exercise, raw, solution)
    for part in result.parts:
        if part.answer is not None:
            part.answer.text, part.answer.latex  # noqa: B018 - what the report prints must not fail
        if part.verdict.failure is not None:
            part.verdict.failure.caret()


def seed(corpus: Path) -> None:
    """Write the answer key and the hostile table into an empty corpus folder."""
    import importlib.util

    import yaml

    corpus.mkdir(parents=True, exist_ok=True)
    if any(corpus.iterdir()):
        return
    spec = importlib.util.spec_from_file_location("hostile", ROOT / "tests" / "parsing" / "test_hostile_answers.py")
    table = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(table)
    answers = yaml.safe_load((ROOT / "solutions" / "assignment-1.yaml").read_text(encoding="utf-8"))["answers"]
    rows = [(exercise_id, raw) for exercise_id, raw in answers.items()]
    rows += [(row[1], row[2]) for row in table.HOSTILE]
    ids = [exercise.id for exercise in EXERCISES]
    for number, (exercise_id, raw) in enumerate(rows):
        if str(exercise_id) not in ids:
            continue
        index = ids.index(str(exercise_id))
        if isinstance(raw, dict):
            shape = "parts-lists" if any(isinstance(v, list) for v in raw.values()) else "parts"
            names = [str(name) for name in EXERCISES[index].answer_settings()]
            text = ROW.join(ENTRY.join(map(str, raw[n])) if isinstance(raw.get(n), list) else str(raw.get(n, ""))
                            for n in names)
        elif isinstance(raw, list) and raw and isinstance(raw[0], list):
            shape, text = "matrix", ROW.join(ENTRY.join(map(str, row)) for row in raw)
        elif isinstance(raw, list):
            shape, text = "list", ENTRY.join(map(str, raw))
        else:
            shape, text = "text", str(raw)
        payload = bytes([index, SHAPES.index(shape)]) + text.encode("utf-8")
        (corpus / f"seed-{number:03d}").write_bytes(payload)


if __name__ == "__main__":
    # A folder is a corpus (seeded when empty); a file is one input to replay, e.g. a crash found.
    folders = [arg for arg in sys.argv[1:] if not arg.startswith("-") and not Path(arg).is_file()]
    if folders:
        seed(Path(folders[0]))
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
