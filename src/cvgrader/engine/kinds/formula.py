"""The `formula` kind: answers computed from a spec's own formulas over the parameters it declares."""

from __future__ import annotations

import re
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import sympy

from cvgrader.engine import exact
from cvgrader.parsing import FormatFailure
from cvgrader.parsing.formulas import RESERVED_NAMES, FormulaValue, evaluate, is_matrix
from cvgrader.engine.kinds.base import Kind, Param, Params, ParamType, kind

FORMULA = "formula"
DECLARATION = re.compile(r"^\s*(number|angle|vector\s*(\d+)|matrix\s*(\d+)\s*[x×]\s*(\d+))\s*$")
DECLARATION_EXAMPLES = "number, angle, vector 3 or matrix 3x4"
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_CACHE_SIZE = 64
_COMPILED_SIZE = 512

Where = tuple[str | int, ...]


class FormulaProblem(exact.ValueProblem):
    """A formula that cannot be evaluated, with the spec path of the formula that failed."""

    def __init__(self, message: str, where: Where, names: frozenset[str] = frozenset()):
        super().__init__(message)
        self.where = where
        self.names = names  # what the failing formula read, to point at a parameter


def declared_param(name: str, raw: Any) -> Param | str:
    """The parameter a `declare:` entry describes (`vector 3`, or {type: vector 3, doc: ...}), or what is wrong."""
    text, doc = (raw.get("type"), raw.get("doc")) if isinstance(raw, Mapping) else (raw, None)
    found = DECLARATION.match(text) if isinstance(text, str) else None
    if found is None:
        return f"expected a type such as {DECLARATION_EXAMPLES}, got {exact.describe(text)}"
    # By the groups the pattern matched, so that "matrix3x3" (no blank) is a matrix, not a number.
    word = "vector" if found.group(2) else "matrix" if found.group(3) else found.group(1)
    if word == "vector":
        length = int(found.group(2))
        if not 1 <= length <= 64:
            return "a vector has 1 to 64 entries"
        return Param(name, ParamType.VECTOR, doc or f"a vector of {length} entries", length=length)
    if word == "matrix":
        shape = (int(found.group(3)), int(found.group(4)))
        if not (1 <= shape[0] and 1 <= shape[1] and shape[0] * shape[1] <= 64):
            return "a matrix has 1 to 64 entries"
        return Param(name, ParamType.MATRIX, doc or f"a {shape[0]}×{shape[1]} matrix", shape=shape)
    if word == "angle":
        return Param(name, ParamType.NUMBER, doc or "an angle in degrees", unit="degrees")
    return Param(name, ParamType.NUMBER, doc or "a number")


def reserved(name: str) -> bool:
    """Whether a name belongs to the formula language itself (a function or constant), so no parameter may take it."""
    return name in RESERVED_NAMES


@dataclass(frozen=True, slots=True)
class Program:
    """What a formula spec writes: its parameters, its `where:` steps and its answers' formulas, in order."""

    params: tuple[Param, ...]
    steps: tuple[tuple[str, str], ...]  # (name, formula)
    answers: tuple[tuple[str | None, str], ...]  # (part, formula); part None for a single answer
    symbols: tuple[tuple[str, sympy.Symbol], ...] = ()  # every spelling of the spec's free symbols


def answer_path(part: str | None) -> Where:
    """The spec path of an answer's formula: answer.formula, or answer.parts.PART.formula."""
    return ("answer", "formula") if part is None else ("answer", "parts", part, "formula")


class FormulaSolver:
    """Runs a Program for given parameters: the Kind's solve, check and evaluate. Two solvers of one
    Program are equal; what each remembers of recent parameters is its own."""

    def __init__(self, program: Program):
        self.program = program
        self._recent: OrderedDict[tuple, dict[str, FormulaValue] | FormulaProblem] = OrderedDict()
        self._compiled: dict[tuple, tuple[FormulaValue, dict[str, Any]] | None] = {}
        self._first: dict[str, FormulaValue] = {}  # each name's first value: what never changes is built in
        self._varying: set[str] = set()  # the names seen with another value than their first

    def __eq__(self, other: object) -> bool:
        return isinstance(other, FormulaSolver) and other.program == self.program

    def __hash__(self) -> int:
        return hash(tuple(param.name for param in self.program.params))

    # -- the Kind's three entry points -----------------------------------------------------
    def solve(self, params: Params) -> Any:
        """The answer (or part name -> answer) for these parameters. Raises FormulaProblem."""
        names = self.run(params)
        if len(self.program.answers) == 1 and self.program.answers[0][0] is None:
            return answer_shaped(names[_answer_key(None)])
        return {part: answer_shaped(names[_answer_key(part)]) for part, _ in self.program.answers}

    def check(self, params: Params) -> list[tuple[str, str]]:
        """Problems these parameters give the formulas (a shape other than declared, a division by zero,
        a singular matrix), each pinned to a parameter the failing formula reads."""
        for param in self.program.params:
            problem = shape_problem(param, params.get(param.name))
            if problem is not None:
                return [(param.name, problem)]
        try:
            self.run(params)
        except FormulaProblem as problem:
            declared = [param.name for param in self.program.params]
            blamed = next((name for name in declared if name in problem.names), declared[0] if declared else "")
            return [(blamed, f"{'.'.join(map(str, problem.where))}: {problem}")]
        return []

    def evaluate(self, params: Params, raw: Any) -> Any:
        """A mistake's formula or a constraint, over the parameters, the steps and nothing else: a formula
        (text), a number, or a list (of lists) of them. Raises exact.ValueProblem."""
        # Compared, never shown: no tidying owed.
        return answer_shaped(self.formula(raw, self.run(params), ()), tidy=False)

    # -- evaluation ------------------------------------------------------------------------
    def run(self, params: Params) -> dict[str, FormulaValue]:
        """Every parameter, step and answer, by name (answers under names no formula can spell).
        Raises FormulaProblem."""
        key = tuple((param.name, params.get(param.name)) for param in self.program.params)
        found = self._recent.get(key)
        if found is None:
            try:
                found = self._run(params)
            except FormulaProblem as problem:
                found = problem
            self._recent[key] = found
            if len(self._recent) > _CACHE_SIZE:
                self._recent.popitem(last=False)
        if isinstance(found, FormulaProblem):
            raise found
        return found

    def _run(self, params: Params) -> dict[str, FormulaValue]:
        names: dict[str, FormulaValue] = {param.name: formula_value(params[param.name]) for param in self.program.params}
        for name, text in self.program.steps:
            names[name] = self.formula(text, names, ("where", name))
        for part, text in self.program.answers:
            names[_answer_key(part)] = self.formula(text, names, answer_path(part))
        return names

    def formula(self, raw: Any, names: Mapping[str, FormulaValue], where: Where) -> FormulaValue:
        if isinstance(raw, bool) or raw is None:
            raise FormulaProblem(f"expected a formula, got {exact.describe(raw)}", where)
        if isinstance(raw, (int, float)):
            return exact.scalar(raw, {})
        if isinstance(raw, list):
            return self._listed(raw, names, where)
        if not isinstance(raw, str):
            raise FormulaProblem(f"expected a formula, got {exact.describe(raw)}", where)
        visible = {name: value for name, value in names.items() if not name.startswith("\0")}
        substituted = self._substituted(raw, visible)
        if substituted is not None:
            return substituted
        result = evaluate(raw, visible, symbols=dict(self.program.symbols))
        if isinstance(result, FormatFailure):
            column = f" (at character {result.offset + 1})" if result.offset is not None else ""
            raise FormulaProblem(f"cannot evaluate {raw!r}{column}: {result.message}", where,
                                 frozenset(_NAME.findall(raw)) & set(visible))
        return result.value

    # Variants evaluate the same formulas (steps, constraints) for every draw of every student: each is
    # read once, with symbols for the values seen to change (the drawn ones, and the steps made from
    # them) and the rest built in, then evaluated by substitution. What
    # substitution cannot do exactly as a fresh reading would is read afresh: heavy solves, formulas
    # that fail with symbols, numbers with pi in them (an angle written pi/4 is read as radians), a
    # result undefined for these numbers (whose message the fresh reading gives).
    def _substituted(self, text: str, visible: Mapping[str, FormulaValue]) -> FormulaValue | None:
        for name, value in visible.items():
            if name not in self._varying and self._first.setdefault(name, value) != value:
                self._varying.add(name)  # once it has changed it stays a symbol: one reading serves all draws
        changed = frozenset(self._varying.intersection(visible))
        shapes = tuple((name, value.shape if is_matrix(value) else None) for name, value in visible.items())
        key = (text, shapes, changed)
        if key not in self._compiled:
            if len(self._compiled) >= _COMPILED_SIZE:
                self._compiled.pop(next(iter(self._compiled)))
            self._compiled[key] = self._compile(text, visible, changed)
        compiled = self._compiled[key]
        if compiled is None:
            return None
        template, stand_ins = compiled
        substitution: dict[sympy.Symbol, sympy.Expr] = {}
        for name, stand_in in stand_ins.items():
            value = visible[name]
            entries = list(value) if is_matrix(value) else [value]
            if not all(entry.is_number and not entry.has(sympy.pi) for entry in entries):
                return None
            substitution.update(zip(list(stand_in) if is_matrix(stand_in) else [stand_in], entries))
        result = template.xreplace(substitution) if substitution else template
        entries = list(result) if is_matrix(result) else [result]
        if any(entry.has(*_UNDEFINED) for entry in entries):
            return None
        return result

    def _compile(self, text: str, visible: Mapping[str, FormulaValue],
                 changed: frozenset[str]) -> tuple[FormulaValue, dict[str, Any]] | None:
        stand_ins = {name: _stand_in(name, value) for name, value in visible.items() if name in changed}
        result = evaluate(text, {**visible, **stand_ins}, symbols=dict(self.program.symbols))
        if isinstance(result, FormatFailure) or result.heavy:
            return None
        return result.value, {name: stand_ins[name] for name in result.names if name in stand_ins}

    def _listed(self, raw: list, names: Mapping[str, FormulaValue], where: Where) -> FormulaValue:
        if not raw:
            raise FormulaProblem("expected a formula, got an empty list", where)
        if all(isinstance(row, list) for row in raw):
            rows = [[self._entry(entry, names, where) for entry in row] for row in raw]
            if len({len(row) for row in rows}) != 1:
                raise FormulaProblem("the rows of this matrix have different lengths", where)
            return sympy.ImmutableMatrix(rows)
        return sympy.ImmutableMatrix([[self._entry(entry, names, where)] for entry in raw])

    def _entry(self, raw: Any, names: Mapping[str, FormulaValue], where: Where) -> sympy.Expr:
        value = self.formula(raw, names, where)
        if is_matrix(value):
            raise FormulaProblem(f"each entry of a list must be a number, but {raw!r} is a "
                                 f"{value.rows}×{value.cols} matrix", where)
        return value

    def probe(self, params: Params, others: tuple[Any, ...] = ()) -> tuple[dict[str | None, Any], bool]:
        """Each answer (by part; None for a single answer) for the printed parameters, and whether the
        formulas (and `others`, the mistakes' formulas) solve or invert large systems, which only
        concrete numbers make cheap. Raises FormulaProblem for a step or answer that fails."""
        names = {param.name: formula_value(params[param.name]) for param in self.program.params}
        symbols = dict(self.program.symbols)
        heavy = False
        for key, text, where in [*((name, text, ("where", name)) for name, text in self.program.steps),
                                 *((_answer_key(part), text, answer_path(part)) for part, text in self.program.answers)]:
            visible = {name: value for name, value in names.items() if not name.startswith("\0")}
            result = evaluate(text, visible, symbols=symbols) if isinstance(text, str) else None
            if not isinstance(result, FormatFailure) and result is not None:
                names[key], heavy = result.value, heavy or result.heavy
            else:
                names[key] = self.formula(text, names, where)  # raises, saying where and why
        visible = {name: value for name, value in names.items() if not name.startswith("\0")}
        for text in others:
            result = evaluate(text, visible, symbols=symbols) if isinstance(text, str) else None
            heavy = heavy or (result is not None and not isinstance(result, FormatFailure) and result.heavy)
        return {part: answer_shaped(names[_answer_key(part)]) for part, _ in self.program.answers}, heavy


_UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def _stand_in(name: str, value: FormulaValue) -> FormulaValue:
    """Symbols in the shape of a value, so a formula can be read once for all numbers of that shape."""
    if is_matrix(value):
        return sympy.ImmutableMatrix(value.rows, value.cols,
                                     [sympy.Symbol(f"formula_{name}_{i}") for i in range(value.rows * value.cols)])
    return sympy.Symbol(f"formula_{name}")


def shape_problem(param: Param, value: Any) -> str | None:
    """What is wrong with a converted parameter's shape for its declaration, or None."""
    if param.type is ParamType.VECTOR and param.length is not None and len(value) != param.length:
        return f"declared a vector of {param.length} entries, got {len(value)}"
    if param.type is ParamType.MATRIX and param.shape is not None and tuple(value.shape) != param.shape:
        return f"declared a {param.shape[0]}×{param.shape[1]} matrix, got {value.rows}×{value.cols}"
    if param.type is ParamType.NUMBER and (isinstance(value, (tuple, sympy.MatrixBase))):
        return "declared a number, got a list"
    return None


def _answer_key(part: str | None) -> str:
    # Steps are instructors' names; the answers live beside them under names no formula can spell.
    return f"\0answer:{part}"


def formula_value(value: Any) -> FormulaValue:
    """A parameter as the formula language holds it: a vector (tuple) becomes one column."""
    if isinstance(value, tuple):
        return sympy.ImmutableMatrix([[entry] for entry in value])
    if isinstance(value, sympy.MatrixBase):
        return sympy.ImmutableMatrix(value)
    return exact.scalar(value, {}) if isinstance(value, (int, float)) else value


def answer_shaped(value: FormulaValue, *, tidy: bool = True) -> Any:
    """A formula's value as an answer: a column becomes a vector (tuple), a number stays, a matrix stays;
    with `tidy`, in the form a key shows."""
    keep: Any = _tidy if tidy else (lambda entry: entry)
    if is_matrix(value):
        if value.cols == 1:
            return tuple(keep(entry) for entry in value)
        return sympy.ImmutableMatrix(value.applyfunc(keep))
    return keep(value)


def _tidy(entry: sympy.Expr) -> sympy.Expr:
    # The form a key shows (sqrt(2)/2, not 1/sqrt(2)); drawn symbols are left alone, as they are
    # substituted before anyone sees them.
    return sympy.radsimp(entry) if not entry.free_symbols else entry


def shape_of(value: Any) -> str:
    """What an answer-shaped value is, in the words of Kind.answer: number, vector or matrix."""
    if isinstance(value, tuple):
        return "vector"
    return "matrix" if is_matrix(value) else "number"


def describe_shape(value: Any) -> str:
    """An answer-shaped value's shape in words, for messages: a vector of 3 entries, a 3×3 matrix."""
    if isinstance(value, tuple):
        return f"a vector of {len(value)} entries"
    if is_matrix(value):
        return f"a {value.rows}×{value.cols} matrix"
    return "a single number"


@dataclass(frozen=True, slots=True)
class _Entry:
    """One of a FormulaSolver's entry points as a Kind's field: compared by solver and method, so two
    Kinds of one Program are equal (the bank cache checks that what it reads back equals what it wrote)."""

    solver: FormulaSolver
    method: str

    def __call__(self, *args: Any) -> Any:
        return getattr(self.solver, self.method)(*args)


def program_kind(program: Program, answer: str | Mapping[str, str], symbolic: bool = True) -> Kind:
    """The Kind of one formula spec: its declared parameters, its answer's shape, its solver."""
    solver = FormulaSolver(program)
    return Kind(name=FORMULA, summary=FORMULA_KIND.summary, params=program.params, answer=answer,
                solve=_Entry(solver, "solve"), check=_Entry(solver, "check"), evaluate=_Entry(solver, "evaluate"),
                symbolic=symbolic)


def solver_of(formula_kind: Kind) -> FormulaSolver | None:
    """The FormulaSolver behind a formula spec's Kind, or None for any other kind."""
    return formula_kind.solve.solver if isinstance(formula_kind.solve, _Entry) else None


def recipe(formula_kind: Kind) -> tuple | None:
    """A formula spec's Kind as plain data (text, numbers, tuples), which the bank cache keeps in place of
    code; None for any other kind. kind_from_recipe makes the Kind again."""
    solver = solver_of(formula_kind)
    if solver is None:
        return None
    program = solver.program
    params = tuple((param.name, param.type.value, param.doc, param.length, param.shape, param.unit)
                   for param in program.params)
    answer = formula_kind.answer if isinstance(formula_kind.answer, str) else tuple(formula_kind.answer.items())
    return (params, program.steps, program.answers, tuple((spelling, symbol.name) for spelling, symbol in program.symbols),
            answer, formula_kind.symbolic)


def kind_from_recipe(data: Any) -> Kind:
    """The Kind `recipe` describes. Raises ValueError for anything not of a recipe's shape, so a damaged or
    foreign cache entry cannot make one."""
    def texts(value: Any, size: int) -> bool:
        return isinstance(value, tuple) and len(value) == size

    if not (texts(data, 6) and all(isinstance(part, tuple) for part in data[:4]) and isinstance(data[5], bool)):
        raise ValueError("not a formula kind's recipe")
    raw_params, steps, answers, symbols, answer, symbolic = data
    params = []
    for entry in raw_params:
        if not (texts(entry, 6) and isinstance(entry[0], str) and entry[1] in ("number", "vector", "matrix")
                and isinstance(entry[2], str) and (entry[3] is None or isinstance(entry[3], int))
                and (entry[4] is None or texts(entry[4], 2) and all(isinstance(n, int) for n in entry[4]))
                and entry[5] in (None, "degrees")):
            raise ValueError("not a formula kind's parameter")
        name, type_name, doc, length, shape, unit = entry
        params.append(Param(name, ParamType(type_name), doc, length=length, shape=shape, unit=unit))
    if not all(texts(step, 2) and all(isinstance(text, str) for text in step) for step in steps):
        raise ValueError("not a formula kind's steps")
    if not all(texts(entry, 2) and (entry[0] is None or isinstance(entry[0], str)) for entry in answers):
        raise ValueError("not a formula kind's answers")
    if not all(texts(entry, 2) and all(isinstance(text, str) for text in entry) for entry in symbols):
        raise ValueError("not a formula kind's symbols")
    if not (isinstance(answer, str) or isinstance(answer, tuple) and all(
            texts(entry, 2) and all(isinstance(text, str) for text in entry) for entry in answer)):
        raise ValueError("not a formula kind's answer")
    program = Program(tuple(params), steps, answers, tuple((spelling, sympy.Symbol(name)) for spelling, name in symbols))
    return program_kind(program, answer if isinstance(answer, str) else dict(answer), symbolic)


@kind(params=(), answer={})
def formula(params: Params) -> Any:
    """The answer, computed from the spec's own formulas over the parameters it declares (declare:, where:)."""
    # The registered kind only names the family; each spec is solved by its own Kind (program_kind).
    raise ValueError("a formula exercise is solved by the Kind its spec declares")


FORMULA_KIND: Kind = formula
