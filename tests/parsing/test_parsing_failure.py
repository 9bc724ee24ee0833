"""FormatFailure.caret points at the fault, clipped to 80 characters."""

import dataclasses

import pytest

from cvgrader.parsing import FormatFailure, parse_expression


def test_caret_under_offset():
    failure = parse_expression("2 + * 3")
    assert failure.caret() == "2 + * 3\n    ^"


def test_caret_at_end_of_text():
    failure = parse_expression("2 +")
    assert failure.caret().splitlines() == ["2 +", "   ^"]


def test_caret_without_offset_shows_only_text():
    assert FormatFailure("You left this answer empty.", "abc", None).caret() == "abc"


@pytest.mark.parametrize("offset", [0, 10, 79, 80, 150, 299, 300])
def test_caret_clips_long_text_around_offset(offset):
    text = "".join(chr(ord("a") + i % 26) for i in range(300))
    line, marker = FormatFailure("m", text, offset).caret().split("\n")
    assert len(line) <= 80
    column = marker.index("^")
    assert set(marker[:column]) <= {" "}
    if offset < len(text):
        assert line[column] == text[offset]


def test_caret_keeps_alignment_with_tabs_and_newlines():
    line, marker = FormatFailure("m", "1\t+\n*", 4).caret().split("\n")
    assert line == "1 + *" and marker == "    ^"


def test_failure_is_frozen():
    failure = FormatFailure("m", "t", 0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        failure.message = "other"
