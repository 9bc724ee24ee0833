"""The YAML reader under answers files, specs and configs: only standard types, bounded work, a line for every refusal."""

from __future__ import annotations

import codecs
import math

import pytest
import yaml

from cvgrader.io import paths
from cvgrader.io import yamlio
from cvgrader.io.yamlio import MAX_DEPTH, MAX_NUMBER_DIGITS, YamlError, load_file, load_text

PARSERS = [pytest.param(yaml.SafeLoader, id="python")]
if hasattr(yaml, "CSafeLoader"):
    PARSERS.append(pytest.param(yaml.CSafeLoader, id="libyaml"))


@pytest.fixture(params=PARSERS, autouse=True)
def parser(request, monkeypatch):
    """Every test runs with PyYAML's Python parser and, where libyaml is installed, the C one."""
    monkeypatch.setattr(yamlio, "_Loader", request.param)
    return request.param


def refusal(text: str, **options) -> tuple[int | None, str]:
    with pytest.raises(YamlError) as caught:
        load_text(text, **options)
    return caught.value.line, caught.value.message


def test_standard_tags_read_as_their_types():
    text = ("a: !!str 30\nb: !!int 30\nc: !!float 1\nd: !!bool yes\ne: !!null ~\n"
            "f: !!seq [1]\ng: !!map {x: 1}\nh: ! 30\n")
    assert load_text(text).data == {"a": "30", "b": 30, "c": 1.0, "d": True, "e": None, "f": [1],
                                    "g": {"x": 1}, "h": "30"}


@pytest.mark.parametrize(("text", "line", "tag"), [
    ("a: 1\nb: !foo 30\n", 2, "!foo"),
    ("a:\n  - !!python/tuple [1, 2]\n", 2, "!!python/tuple"),
    ("a: !!python/object/apply:os.system [echo hi]\n", 1, "!!python/object/apply:os.system"),
    ("a: !!python/name:builtins.eval {}\n", 1, "!!python/name:builtins.eval"),
    ("a: !!set {x, y}\n", 1, "!!set"),
    ("a: !!omap [{x: 1}]\n", 1, "!!omap"),
    ("a: !!binary aGVsbG8=\n", 1, "!!binary"),
    ("a: !!timestamp 2001-12-14\n", 1, "!!timestamp"),
    ("\n!foo k: 1\n", 2, "!foo"),
    ("%TAG !! tag:evil.example,2000:\n---\na: !!str x\n", 3, "tag:evil.example,2000:str"),
])
def test_any_other_tag_is_refused_with_its_line(text, line, tag):
    assert refusal(text) == (line, f"the tag {tag} is not allowed here; remove it (only text, numbers, "
                                   "true/false, null, lists and mappings are read)")


@pytest.mark.parametrize(("text", "message"), [
    ("a: !!str [1]\n", "the tag !!str is not allowed here"),
    ("a: !!seq x\n", "the tag !!seq is not allowed here"),
    ("a: !!int abc\n", "'abc' is not a plain int value, but is tagged !!int; remove the tag"),
    ("a: !!int 0x1f\n", "'0x1f' is not a plain int value"),
    ("a: !!bool maybe\n", "'maybe' is not a plain bool value"),
])
def test_a_standard_tag_must_fit_its_value(text, message):
    line, found = refusal(text)
    assert line == 1 and message in found


@pytest.mark.parametrize(("text", "line", "message"), [
    ("a: 1\n? [1, 2]\n: 3\n", 2, "a mapping key must be a name, not a list or a mapping"),
    ("? {x: 1}\n: 3\n", 1, "a mapping key must be a name, not a list or a mapping"),
    ("? !!python/tuple [1]\n: 1\n", 1, "a mapping key must be a name, not a list or a mapping"),
    ("a: &k x\n*k : 1\n", 2, "an alias (*k) cannot be a key"),
    ("a: 1\n~: 2\n", 2, "this key is empty (YAML reads it as null); write a name"),
    ("? \n: 2\n", 1, "this key is empty"),
    ("yes: 1\n", 1, "the key 'yes' is read as true or false by YAML; put it in quotes ('yes':)"),
    ("2.5: 1\n", 1, "the key '2.5' is read as a number by YAML; put it in quotes ('2.5':)"),
    ("!!int 1: x\n", 1, "the tag !!int is not allowed on a key; remove it"),
    ("a: 1\n<<: {b: 2}\n", 2, "merge keys (<<) are not supported"),
    ("1: a\n'1': b\n", 2, "duplicate key '1' (YAML would silently keep only the last)"),
])
def test_keys_must_be_names(text, line, message):
    found_line, found = refusal(text)
    assert found_line == line and message in found


def test_keys_keep_their_spelling():
    assert load_text("1: a\n010: b\n2001-12-14: c\n'yes': d\n!!str 3: e\n").data == {
        "1": "a", "010": "b", "2001-12-14": "c", "yes": "d", "3": "e"}


@pytest.mark.parametrize("text", [
    "a: &a [*a]\n",
    "a: &m {k: *m}\n",
    "a: &a\n  x:\n    - 1\n    - {y: *a}\n",
])
def test_an_alias_inside_its_own_anchor_is_refused(text):
    line, message = refusal(text)
    assert line in (1, 4) and "refers to the value that contains it" in message


def test_an_alias_to_no_anchor_is_refused():
    assert refusal("a: 1\nb: *nope\n") == (2, "*nope refers to no anchor &nope above it")


def test_an_alias_is_a_copy_of_its_anchor():
    located = load_text("a: &x [1, {b: 2}]\nc: *x\nd: &s text\ne: *s\n")
    assert located.data == {"a": [1, {"b": 2}], "c": [1, {"b": 2}], "d": "text", "e": "text"}
    assert located.data["c"] is not located.data["a"] and located.data["c"][1] is not located.data["a"][1]
    assert located.line_of(("c", 1, "b")) == 2  # inside a copy: the alias's line
    assert load_text("&k 010: 1\nother: *k\n").data == {"010": 1, "other": "010"}  # a key as spelled


def test_aliases_count_as_copies_against_the_budget():
    laughs = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
        f"{name}: &{name} [{', '.join([f'*{previous}'] * 10)}]\n"
        for previous, name in zip("abcdefgh", "bcdefghi"))
    line, message = refusal(laughs)
    assert line is not None and 1 < line <= 9
    assert message.startswith(f"the document holds more than {yamlio.MAX_NODES:,} values")
    # Just inside and just outside a small budget: the mapping, its keys a and b, the lists [1, 2]
    # (three values) and [*a, *a] (one, and three for each alias) are 13 values.
    assert load_text("a: &a [1, 2]\nb: [*a, *a]\n", max_nodes=13).data["b"] == [[1, 2], [1, 2]]
    assert refusal("a: &a [1, 2]\nb: [*a, *a]\n", max_nodes=12)[0] == 2


def test_nesting_is_bounded_also_through_aliases():
    # The top-level value is level 0, so MAX_DEPTH + 1 lists nest as deep as allowed.
    deepest = "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1)
    assert load_text(deepest).line_of(()) == 1
    assert refusal("[" * (MAX_DEPTH + 2) + "]" * (MAX_DEPTH + 2)) == (1, f"the document is nested more than {MAX_DEPTH} levels deep")
    half = MAX_DEPTH // 2 + 1
    assert "nested more than" in refusal(f"a: &a {'[' * half}{']' * half}\nb: {'[' * half}*a{']' * half}\n")[1]


def test_a_hugely_nested_file_is_refused_quickly():
    # 200,000 levels: PyYAML's scanner does work proportional to the depth per token, so reading
    # on after the refusal (to find a later syntax error) must stop at the depth bound too.
    line, message = refusal("a: " + "[" * 200_000 + "]" * 200_000 + "\nb: 1\nb: 2\n")
    assert (line, message) == (1, f"the document is nested more than {MAX_DEPTH} levels deep")


@pytest.mark.parametrize("digits", [MAX_NUMBER_DIGITS + 1, 4301, 5000, 100_000])
def test_numbers_with_too_many_digits_are_refused_not_raised(digits):
    assert refusal(f"a: 1\nb: {'9' * digits}\n") == (2, f"this number has {digits:,} digits; at most "
                                                       f"{MAX_NUMBER_DIGITS:,} are read (write it in "
                                                       "scientific notation, e.g. 1.5e+12)")
    assert refusal(f"b: -0.{'0' * digits}1\n")[0] == 1
    assert refusal(f"b: !!int {'9' * digits}\n")[0] == 1


def test_numbers_up_to_the_bound_are_read():
    assert load_text(f"a: -{'9' * MAX_NUMBER_DIGITS}\n").data == {"a": -int("9" * MAX_NUMBER_DIGITS)}


def test_plain_scalars_read_as_yaml_1_1_reads_them_except_where_that_hides_what_was_typed():
    text = ("a: 10\nb: -3\nc: 0\nd: 1.5\ne: .inf\nf: -.inf\ng: yes\nh: ~\ni:\nj: 1e3\n"
            "k: 0123\nl: 0x1f\nm: 0b101\nn: 1_000\no: 1:30\np: 2001-12-14\nq: 2001-12-14T21:59:43Z\n"
            "r: =\ns: <<\nt: 1_0.5\nu: 1:30.5\n")
    data = load_text(text).data
    assert data == {"a": 10, "b": -3, "c": 0, "d": 1.5, "e": math.inf, "f": -math.inf, "g": True, "h": None,
                    "i": None, "j": "1e3", "k": "0123", "l": "0x1f", "m": "0b101", "n": "1_000", "o": "1:30",
                    "p": "2001-12-14", "q": "2001-12-14T21:59:43Z", "r": "=", "s": "<<", "t": "1_0.5",
                    "u": "1:30.5"}
    assert math.isnan(load_text("a: .nan\n").data["a"])


def test_as_text_keeps_the_spelling_of_plain_scalars():
    text = "id: 0123\nb: yes\nc: 1e3\nd: 1.50\ne: ~\nf:\ng: [0123]\nh: '007'\n"
    located = load_text(text, as_text=[("id",), ("b",), ("c",), ("d",), ("e",), ("f",), ("g",), ("h",)])
    assert located.data == {"id": "0123", "b": "yes", "c": "1e3", "d": "1.50", "e": None, "f": None,
                            "g": ["0123"], "h": "007"}
    assert load_text("id: [0123]\n", as_text=[("id", 0)]).data == {"id": ["0123"]}
    assert load_text("id: 0123\nn: 12\n", as_text=[("id",)]).data == {"id": "0123", "n": 12}


@pytest.mark.parametrize(("text", "line", "message"), [
    ("a: 1\nb: x\x00y\n", 2, "this is not a text file (it holds a NUL byte); save it as UTF-8 text"),
    ("a: \x07\n", 1, "the character U+0007 is not allowed in YAML; remove it"),
    ("a:\n  b:\n\x1b[31m\n", 3, "the character U+001B is not allowed in YAML; remove it"),
])
def test_characters_yaml_does_not_allow_are_refused_by_both_parsers_alike(text, line, message):
    assert refusal(text) == (line, message)


def test_escaped_control_characters_in_double_quotes_are_text():
    # YAML allows them as escapes; whoever reads the text (the answer parser) decides.
    assert load_text('a: "x\\0y\\a"\n').data == {"a": "x\x00y\x07"}


def test_tab_indentation_gets_a_message_that_says_what_to_do():
    assert refusal("answers:\n\t1a: 1\n") == (2, "a tab cannot indent YAML; indent with spaces")


def test_a_second_document_is_refused():
    assert refusal("a: 1\n---\na: 2\n") == (2, "the file holds a second YAML document (after ---); keep only one")


def test_a_syntax_error_after_another_problem_is_what_is_reported():
    line, message = refusal("a: 1\na: 2\nb: [unclosed\n")
    assert line == 3 and message.startswith("not valid YAML")  # where the bracket was left open


def test_reading_on_for_a_later_syntax_error_is_bounded_by_the_budgets():
    items = "".join("  - 1\n" for _ in range(50))
    assert refusal(f"a: !foo 1\nb:\n{items}c: [unclosed\n", max_nodes=100)[1].startswith("not valid YAML")
    assert refusal(f"a: !foo 1\nb:\n{items}c: [unclosed\n", max_nodes=40)[1].startswith("the tag !foo")
    # Nor past MAX_DEPTH (200,000 levels would take PyYAML's scanner minutes): the unclosed
    # brackets are never reached. (libyaml refuses more than 1,000 levels itself.)
    assert refusal("a: !foo 1\nb: " + "[" * 900 + "\n")[1].startswith("the tag !foo")


def test_an_empty_document_is_none_at_line_1():
    for text in ("", "# only a comment\n", "\n\n"):
        located = load_text(text)
        assert located.data is None and located.line_of(()) == 1
    assert load_text("---\n").data is None


@pytest.mark.parametrize(("encoding", "bom"), [
    ("utf-8", codecs.BOM_UTF8), ("utf-16-le", codecs.BOM_UTF16_LE), ("utf-16-be", codecs.BOM_UTF16_BE),
    ("utf-32-le", codecs.BOM_UTF32_LE), ("utf-32-be", codecs.BOM_UTF32_BE), ("utf-8", b""),
])
def test_utf8_and_files_with_a_byte_order_mark_are_read(tmp_path, encoding, bom):
    path = tmp_path / "a.yaml"
    path.write_bytes(bom + "student: 'Zoë'\nanswers:\n  1a: [30, 20]\n".encode(encoding))
    located = load_file(path)
    assert located.data == {"student": "Zoë", "answers": {"1a": [30, 20]}}
    assert located.line_of(("answers", "1a")) == 3


@pytest.mark.parametrize(("content", "line", "message"), [
    ("a: 1\nb: 2\n".encode("utf-16-le"), 1, "this is not a text file (it holds NUL bytes, or it is UTF-16 "
                                           "without a byte-order mark); save it as UTF-8 text"),
    (b"a: 1\nb: \xff\n", 2, "not UTF-8: byte 0xff cannot be decoded; save the file as UTF-8 text"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 3, "this is not a text file"),
    (codecs.BOM_UTF16_LE + "a: 1\n".encode("utf-16-le") + b"\x00\xd8b\x00", 2, "not UTF-16: it cannot be decoded"),
    (codecs.BOM_UTF16_LE + "a: 1\n".encode("utf-16-le") + b"x", 2, "not UTF-16"),
])
def test_files_that_are_not_text_are_refused_with_a_message(tmp_path, content, line, message):
    path = tmp_path / "a.yaml"
    path.write_bytes(content)
    with pytest.raises(YamlError) as caught:
        load_file(path)
    assert caught.value.line == line and caught.value.message.startswith(message)


def test_every_file_is_capped_and_read_only_up_to_the_cap(tmp_path, monkeypatch):
    path = tmp_path / "big.yaml"
    path.write_bytes(b"a: 1\n" + b"#" * yamlio.MAX_FILE_BYTES)
    with pytest.raises(YamlError) as caught:
        load_file(path)
    assert caught.value.line == 1 and f"at most {yamlio.MAX_FILE_BYTES:,} are accepted" in caught.value.message
    assert load_file(path, max_bytes=None).data == {"a": 1}
    with pytest.raises(YamlError, match="cannot read the file"):
        load_file(tmp_path)


def test_both_parsers_read_every_bundled_file_alike(parser):
    if parser is yaml.SafeLoader and not hasattr(yaml, "CSafeLoader"):
        pytest.skip("libyaml is not installed: there is only one parser to compare")
    files = sorted(paths.bundled("exercises").rglob("*.yaml")) + sorted(paths.bundled("solutions").glob("*.yaml"))
    assert len(files) > 40
    for path in files:
        ours = load_file(path)
        yamlio._Loader = yaml.SafeLoader if parser is not yaml.SafeLoader else yaml.CSafeLoader
        theirs = load_file(path)
        yamlio._Loader = parser
        assert ours.data == theirs.data and ours.lines == theirs.lines, path.name
        # Without tags or YAML 1.1 oddities in them, the data is exactly what PyYAML reads.
        assert ours.data == _stringify_keys(yaml.safe_load(path.read_text(encoding="utf-8"))), path.name


def _stringify_keys(value):
    if isinstance(value, dict):
        return {str(key): _stringify_keys(item) for key, item in value.items()}
    if isinstance(value, list):
        return [_stringify_keys(item) for item in value]
    return value
