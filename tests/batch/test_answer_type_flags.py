"""What a batch run assumes of an answer type comes from the type's own flags, not from lists of names."""

from __future__ import annotations

import sympy

from cvgrader.answers import ANSWER_TYPES
from cvgrader.answers.base import is_memoisable
from cvgrader.answers.number import NumberAnswer
from cvgrader.batch import copyindex
from cvgrader.batch.memo import remembering_reads
from cvgrader.core.model import AnswerSettings


def test_the_memoised_types_are_those_whose_class_declares_it() -> None:
    made = remembering_reads(ANSWER_TYPES)
    wrapped = {name for name, answer_type in made.items() if type(answer_type) is not type(ANSWER_TYPES[name])}
    assert wrapped == {name for name, answer_type in ANSWER_TYPES.items() if is_memoisable(answer_type)}
    assert wrapped == {"number", "vector", "matrix", "homogeneous", "direction", "expression", "dimensions", "choice"}


def test_a_subclass_that_may_read_its_own_way_is_memoised_only_once_it_says_so() -> None:
    class Inherited(NumberAnswer):
        name = "inherited"

    class Declared(NumberAnswer):
        name = "declared"
        memoisable = True

    assert not is_memoisable(Inherited()) and is_memoisable(Declared())


def test_copy_checks_fingerprint_the_types_that_read_numbers() -> None:
    value = (sympy.Integer(3), sympy.Integer(4))
    numeric = {name for name, answer_type in ANSWER_TYPES.items() if answer_type.numeric}
    assert numeric == {"number", "vector", "matrix", "homogeneous", "direction"}
    assert copyindex.points(value, AnswerSettings(type="vector"))
    assert copyindex.points(sympy.Integer(3), AnswerSettings(type="expression")) == []
    # A scale-free type fingerprints the direction: both signs of it.
    assert len(copyindex.points(value, AnswerSettings(type="direction"))) == 2
    assert len(copyindex.points(value, AnswerSettings(type="vector"))) == 1
