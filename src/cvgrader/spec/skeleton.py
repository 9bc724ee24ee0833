"""`cvgrade new`: the skeleton of a new spec, every field its kind needs, commented, valid as written."""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from cvgrader.core.errors import CvgraderError
from cvgrader.io import paths
from cvgrader.answers import ANSWER_TYPES, AnswerType
from cvgrader.engine.kinds import KINDS
from cvgrader.engine.kinds.formula import FORMULA
from cvgrader.core.model import Kind, Param, ParamType
from cvgrader.core.registry import Registry
from cvgrader.spec.messages import did_you_mean
from cvgrader.io.yamlio import YamlError, load_file

ID_PATTERN = re.compile(r"^[0-9]+[a-z]+$|^[A-Za-z0-9_-]+$")  # as the schema's id

# The formula kind's skeleton, as (line, comment) pairs: a small exercise that validates as it stands.
_FORMULA_SKELETON: tuple[tuple[str, str], ...] = (
    ("# A new exercise. `cvgrade preview {id}.yaml` shows it as a student sees it, with its key and", ""),
    ("# mistakes; `cvgrade validate FOLDER` checks it. Replace every TODO.", ""),
    ("id: {id}", "as students see it; the file is named {id}.yaml"),
    ("title: TODO a short title", ""),
    ("topic: TODO the topic, e.g. projective geometry", ""),
    ("points: 2", ""),
    ("kind: formula", "the answer is computed by the formulas below"),
    ("prompt: |", "Markdown with $LaTeX$; {{{{name}}}} shows a parameter's value"),
    ("  TODO: the question. Find the line through $p = {{{{p}}}}$ and $q = {{{{q}}}}$, in homogeneous", ""),
    ("  coordinates `[a, b, c]`.", ""),
    ("declare:", "each parameter's type: number, angle (degrees), vector N, matrix MxN"),
    ("  p: {{type: vector 2, doc: the first image point}}", ""),
    ("  q: {{type: vector 2, doc: the second image point}}", ""),
    ("params:", "the printed numbers, as every student gets them without variants"),
    ("  p: [1, 2]", ""),
    ("  q: [4, 3]", ""),
    ("where:", "named steps, each over the parameters and the steps above it (optional)"),
    ("  l: cross(hom(p), hom(q))", ""),
    ("answer:", ""),
    ("  type: homogeneous", "how answers are read: number, vector, matrix, homogeneous, direction, expression"),
    ("  formula: l", "what computes the right answer (with parts: one formula in each part)"),
    ("# tolerance: {{relative: 0.005}}", "how close a decimal must be; or {{sigfigs: 3}}, {{decimals: 2}}"),
    ("mistakes:", "typical wrong answers, each computed like the answer"),
    ("  - name: points_with_w_zero", ""),
    ("    formula: cross(vcat(p, 0), vcat(q, 0))", "or params: {{p: \"q\"}}: the answer for other numbers"),
    ("    credit: 0", "the fraction of the points it still earns"),
    ("    feedback: >-", "what went wrong and what to do, said to the student"),
    ("      TODO: You crossed p and q with a last coordinate of 0, which makes them directions; append a", ""),
    ("      1 to each point first.", ""),
    ("variants:", "how each student's own numbers are drawn, when the course turns them on"),
    ("  draw:", ""),
    ("    p: {{each: {{range: [-5, 5]}}, length: 2}}", ""),
    ("    q: {{each: {{range: [-5, 5]}}, length: 2}}", ""),
    ("  constraints:", "conditions a draw must meet, as formulas: nonzero, positive, distinct"),
    ("    - distinct: [p, q]", ""),
    ("# or, where the printed numbers are the point of the question:  variants: {{fixed: true}}", ""),
)


class SkeletonError(CvgraderError):
    """A skeleton that cannot be made: an id no spec may have, a kind that does not exist, a file already there."""


def skeleton(exercise_id: str, kind_name: str = FORMULA, *, kinds: Registry[Kind] = KINDS,
             answer_types: Registry[AnswerType] = ANSWER_TYPES) -> str:
    """The text of a new spec of kind `kind_name`, every field commented; it validates as written.

    Raises SkeletonError for an id the schema refuses or an unknown kind.
    """
    if not ID_PATTERN.match(exercise_id):
        raise SkeletonError(f"{exercise_id!r} cannot be an exercise id: use letters, digits, - and _, e.g. vp-01")
    if kind_name not in kinds:
        raise SkeletonError(f"unknown exercise kind {kind_name!r}{did_you_mean(kind_name, list(kinds))}; "
                            f"known kinds: {', '.join(kinds)}")
    if kind_name == FORMULA:
        filled = [(line.format(id=exercise_id), comment.format(id=exercise_id)) for line, comment in _FORMULA_SKELETON]
        return "\n".join(_commented(line, comment) if comment else line for line, comment in filled) + "\n"
    kind = kinds[kind_name]
    example = _bundled_example(kind_name)
    params = example.get("params") if example is not None else None
    answer = example.get("answer") if example is not None else None
    lines = [
        f"# A new {kind_name} exercise. `cvgrade preview {exercise_id}.yaml` shows it as a student sees it, with",
        "# its key and mistakes; `cvgrade validate FOLDER` checks it. Replace every TODO.",
        _commented(f"id: {exercise_id}", f"as students see it; the file is named {exercise_id}.yaml"),
        "title: TODO a short title",
        "topic: TODO the topic",
        "points: 2",
        _commented(f"kind: {kind_name}", kind.summary),
        _commented("prompt: |", "Markdown with $LaTeX$; {{name}} shows a parameter's value"),
        "  TODO: the question." + "".join(f" ${name} = {{{{{name}}}}}$" for name in _shown(kind)),
    ]
    if kind.params:
        lines.append(_commented("params:", "the printed numbers, as every student gets them"))
        for param in kind.params:
            value = params[param.name] if params and param.name in params else _placeholder(param)
            required = "" if param.required else " (optional)"
            lines.append(_commented(f"  {param.name}: {json.dumps(value, ensure_ascii=False)}", f"{param.doc}{required}"))
    symbols = example.get("symbols") if example is not None else None
    if symbols:
        lines.append(_commented(f"symbols: {json.dumps(symbols, ensure_ascii=False)}",
                                "free symbols, with the other spellings a student may use"))
    lines.append(_commented("answer:", "how answers are read and compared"))
    lines += ["  " + line for line in _yaml(answer if answer is not None else _answer(kind, answer_types))]
    lines += [
        _commented("# tolerance: {relative: 0.005}", "how close a decimal must be; or {sigfigs: 3}, {decimals: 2}"),
        _commented("# mistakes:", "typical wrong answers, computed like the right one"),
        "#   - name: TODO_a_name",
        _commented("#     params: {...}", "the same kind with some parameters replaced, or formula: / answer:"),
        _commented("#     credit: 0", "the fraction of the points it still earns"),
        "#     feedback: TODO what went wrong and what to do, said to the student",
        _commented("variants: {fixed: true}", "or draw: each student's own numbers (see docs/variants.md)"),
    ]
    return "\n".join(lines) + "\n"


_COMMENT_COLUMN = 36


def _commented(line: str, comment: str) -> str:
    return f"{line.ljust(_COMMENT_COLUMN - 1)} # {comment}"


def _shown(kind: Kind) -> list[str]:
    return [param.name for param in kind.params if param.type is not ParamType.WORD and param.required]


def _bundled_example(kind_name: str) -> Mapping[str, Any] | None:
    """A bundled spec of this kind, whose parameters and answer are known to validate."""
    for path in sorted(paths.bundled("exercises").glob("*/*.yaml")):
        try:
            data = load_file(path).data
        except YamlError:
            continue
        if isinstance(data, dict) and data.get("kind") == kind_name:
            return data
    return None


def _placeholder(param: Param) -> Any:
    """A value of a parameter's type, for a kind no bundled spec shows."""
    if param.default is not None and not param.required:
        return param.default if not isinstance(param.default, tuple) else list(param.default)
    if param.type is ParamType.VECTOR:
        return list(range(1, (param.length or 2) + 1))
    if param.type is ParamType.MATRIX:
        rows, cols = param.shape or (2, 2)
        return [[int(row == col) for col in range(cols)] for row in range(rows)]
    if param.type is ParamType.WORD:
        return param.choices[0] if param.choices else "TODO"
    if param.type is ParamType.WORDS:
        return list(param.choices[:1]) or ["TODO"]
    if param.type is ParamType.PRODUCT:
        return "R(45) T(1, 2)"
    return 1


def _answer(kind: Kind, answer_types: Registry[AnswerType]) -> dict[str, Any]:
    """An answer section for a kind no bundled spec shows: each part of the type the kind computes."""
    def settings(shape: str, part: str | None) -> dict[str, Any]:
        if shape == "choice":
            ids = kind.choice_ids.get(part or "", ("a", "b"))
            return {"type": "choice", "options": [{"id": option, "text": f"TODO {option}"} for option in ids]}
        names = [name for name, answer_type in answer_types.items() if answer_type.can_grade(shape)]
        return {"type": shape if shape in names else names[0]}

    if isinstance(kind.answer, str):
        return settings(kind.answer, None)
    if not kind.answer:  # nothing computed: a choice keyed in the spec
        return {"type": "choice", "options": [{"id": "a", "text": "TODO the right option", "correct": True},
                                              {"id": "b", "text": "TODO a wrong option"}]}
    return {"parts": {part: {**settings(shape, part), "label": f"TODO what {part} is"}
                      for part, shape in kind.answer.items()}}


def _yaml(value: Mapping[str, Any]) -> list[str]:
    return yaml.safe_dump(dict(value), sort_keys=False, allow_unicode=True, width=100).splitlines()


def write_skeleton(exercise_id: str, kind_name: str, folder: Path, *, force: bool = False) -> Path:
    """Write the skeleton as FOLDER/ID.yaml (making FOLDER); returns its path.

    Raises SkeletonError for a bad id or kind, or an existing file without `force`.
    """
    text = skeleton(exercise_id, kind_name)
    path = folder / f"{exercise_id}.yaml"
    if path.exists() and not force:
        raise SkeletonError(f"{path} exists; pass --force to overwrite it", path=str(path))
    folder.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path
