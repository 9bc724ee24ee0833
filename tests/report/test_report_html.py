"""The report page: what it shows for each kind of result, that it stands alone, and that students cannot inject markup."""

from __future__ import annotations

from pathlib import Path

import pytest
from jinja2 import UndefinedError

from cvgrader.outputs.report.html import Cell, entry_grid, points, render_html
from cvgrader.core.results import GradedSubmission, Status


def section(page: str, exercise_id: str) -> str:
    """The markup of one exercise's <section>."""
    start = page.index(f'id="exercise-{exercise_id}"')
    return page[page.rindex("<section", 0, start): page.index("</section>", start)]


def text(parse, markup: str) -> str:
    return " ".join(" ".join(parse(markup).text).split())


def test_page_is_self_contained_html(rendered: str, parse) -> None:
    page = parse(rendered)
    assert rendered.startswith("<!DOCTYPE html>")
    assert ("html", {"lang": "en"}) in page.elements and ("meta", {"charset": "utf-8"}) in page.elements
    assert not page.names() & {"link", "script", "img", "iframe", "object", "embed"}
    assert "src" not in page.attributes()
    links = [attrs["href"] for _, attrs in page.elements if "href" in attrs]
    assert links and all(link.startswith("#exercise-") for link in links)  # only within the page
    assert "url(" not in rendered and "@import" not in rendered
    assert page.names() >= {"h1", "h2", "h3", "main", "header", "table", "math"}


def test_header_sums_up(rendered: str, parse) -> None:
    header = text(parse, rendered[: rendered.index("</header>")])
    assert "Assignment 1: feedback" in header
    # 4 points wait for a person (free text 1, undecided 2, a grader fault 1): not counted as lost.
    assert "Total so far: 4.67 / 12 points auto-graded (39%); 4 more to be graded by a person" in header
    for count in ("Correct: 2", "Partly correct: 2", "Incorrect: 1", "Missing: 1", "Unreadable: 1",
                  "To be graded by hand: 1", "To be checked by a person: 1", "Not graded (grader fault): 1"):
        assert count in header
    assert "does not have: 9z" in header


def test_hostile_student_text_is_escaped(submission: GradedSubmission, rendered: str, parse) -> None:
    page = parse(rendered)
    assert not page.names() & {"script", "img"}
    assert not [name for name in page.attributes() if name.startswith("on")]
    data = "".join(page.text)
    assert "Student: <script>alert(1)</script>" in " ".join(data.split())
    assert "<img src=x onerror=alert(1)>" in data
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in rendered
    assert "<title>Assignment 1 feedback for &lt;script&gt;" in rendered


def test_every_exercise_has_a_section_with_badge_and_score(submission: GradedSubmission, rendered: str, parse) -> None:
    for item in submission.items:
        shown = text(parse, section(rendered, item.exercise.id))
        assert shown.startswith(f"{item.exercise.id} {item.exercise.title}")
        assert f"{points(item.score)} / {points(item.max_score)} points" in shown
    assert "✗ Incorrect" in text(parse, section(rendered, "2h"))
    assert 'class="exercise status-incorrect"' in section(rendered, "2h")


def test_prompt_math_is_mathml(rendered: str, parse) -> None:
    prompt = parse(section(rendered, "2h"))
    assert "mtable" in prompt.names()
    assert "$" not in "".join(prompt.text)


def test_correct_vector_marks_each_entry(rendered: str, parse) -> None:
    shown = section(rendered, "1a")
    assert text(parse, shown).count("✓ (right)") == 2 and "Expected" not in shown  # the same as the answer


def test_matrix_marks_wrong_entries_with_colour_and_cross(rendered: str, parse) -> None:
    shown = section(rendered, "2h")
    cells = [attrs.get("class") for name, attrs in parse(shown).elements if name == "td"]
    assert cells.count("entry-wrong") == 2 and cells.count("entry-right") == 7
    assert text(parse, shown).count("✗ (wrong)") == 2
    assert "Expected:" in text(parse, shown) and "mfrac" in parse(shown).names()
    assert "negated_scale" not in shown  # the mistake's internal name is for the instructor, not the student


def test_multi_part_rows(rendered: str, parse) -> None:
    shown = text(parse, section(rendered, "1b"))
    assert "The difference between the two models" in shown
    assert "front The model with the image plane in front of the COP." in shown
    assert "Expected: behind The model with the image plane behind the COP." in shown
    assert "No answer given." in shown and "– Missing" in shown
    assert "0.67 / 0.67" in shown and "image_plane_in_front" not in shown


def test_hidden_expected_answers_stay_hidden(rendered: str, parse) -> None:
    assert "Expected" not in text(parse, section(rendered, "4g"))
    assert "0.17697: round it as 0.177" in text(parse, section(rendered, "4g"))


def test_missing_answer(rendered: str, parse) -> None:
    shown = text(parse, section(rendered, "1e"))
    assert "No answer given." in shown and "You gave no answer." in shown


def test_unreadable_answer_shows_caret_message_and_example(submission: GradedSubmission, rendered: str, parse) -> None:
    failure = next(item for item in submission.items if item.exercise.id == "4b").parts[0].verdict.failure
    shown = parse(section(rendered, "4b"))
    assert failure.caret() in shown.text  # the <pre>'s text, columns intact
    assert ("pre", {"class": "caret"}) in shown.elements
    assert failure.message in "".join(shown.text) and "pi*L*d^2*cos(alpha)^4/(4*f^2)" in "".join(shown.text)


def test_choice_shows_option_text(rendered: str, parse) -> None:
    assert "up_to_scale Points are equal up to scale" in text(parse, section(rendered, "1g"))


def test_free_text_keeps_its_lines(rendered: str, parse) -> None:
    shown = parse(section(rendered, "4d"))
    assert "cone,\nso three" in "".join(shown.text) and "To be graded by hand" in "".join(shown.text)


def test_a_course_template_comes_first(tmp_path: Path, submission: GradedSubmission) -> None:
    (tmp_path / "report.html.j2").write_text("<p>{{ submission.student }} {{ items|length }}</p>")
    assert render_html(submission, templates=tmp_path) == "<p>&lt;script&gt;alert(1)&lt;/script&gt; 10</p>"
    assert render_html(submission, templates=tmp_path / "absent").startswith("<!DOCTYPE html>")


def test_undefined_variables_fail_loudly(tmp_path: Path, submission: GradedSubmission) -> None:
    (tmp_path / "report.html.j2").write_text("{{ no_such_thing }}")
    with pytest.raises(UndefinedError):
        render_html(submission, templates=tmp_path)


def test_entry_grid_without_values_keeps_marks(submission: GradedSubmission) -> None:
    import dataclasses

    part = next(item for item in submission.items if item.exercise.id == "2h").parts[0]
    assert entry_grid(part)[0][:2] == [Cell("-3", False), Cell("0", True)]
    unshaped = dataclasses.replace(part, answer=dataclasses.replace(part.answer, value="not a list"))
    assert [cell.text for row in entry_grid(unshaped) for cell in row] == [""] * 9
    assert entry_grid(dataclasses.replace(part, verdict=dataclasses.replace(part.verdict, entries=()))) == []


@pytest.mark.parametrize(("value", "shown"), [(2.0, "2"), (0.6667, "0.67"), (1.5, "1.5"), (0.0, "0")])
def test_points(value: float, shown: str) -> None:
    assert points(value) == shown


def test_status_labels_cover_every_status(rendered: str) -> None:
    from cvgrader.outputs.report.html import STATUS_LABELS

    assert set(STATUS_LABELS) == set(Status)
