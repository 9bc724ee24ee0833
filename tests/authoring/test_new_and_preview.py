"""`cvgrade new` writes a skeleton that validates as written, for every kind; `cvgrade preview` shows a spec
as its author needs to see it, in a page that stands alone and that Chromium lays out without errors."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml
from browser import look_at
from click.testing import CliRunner

from cvgrader import api
from cvgrader.cli import main
from cvgrader.engine.kinds import KINDS
from cvgrader.outputs.preview import SAMPLES, preview_spec
from cvgrader.spec.skeleton import SkeletonError, skeleton
from cvgrader.spec import load_exercise

ROOT = Path(__file__).resolve().parents[2]
EXTRAS = ROOT / "exercises" / "projective-extras"
PLANTED = Path(__file__).resolve().parent / "fixtures" / "ten-planted" / "2d.yaml"


@pytest.mark.parametrize("kind", list(KINDS))
def test_every_kind_gets_a_skeleton_that_validates_as_written(tmp_path, kind):
    made = api.new_spec(exercise_id="new-1", kind=kind, folder=tmp_path / "my-set")
    assert made.path == tmp_path / "my-set" / "new-1.yaml" and made.problems == []
    exercise = load_exercise(made.path)
    text = made.path.read_text(encoding="utf-8")
    assert exercise.kind.name == kind and "TODO" in text
    data = yaml.safe_load(text)
    for param in KINDS[kind].params if kind != "formula" else exercise.kind.params:
        assert param.name in data["params"], param.name  # every parameter the kind reads, optional ones too
        if kind != "formula":
            assert f"# {param.doc}" in text  # each explained beside its value


def test_the_formula_skeleton_declares_steps_mistakes_and_variants(tmp_path):
    data = yaml.safe_load(skeleton("vp-01"))
    assert set(data) >= {"declare", "params", "where", "answer", "mistakes", "variants"}
    assert data["answer"]["formula"] and data["mistakes"][0]["formula"] and data["variants"]["draw"]


def test_new_refuses_a_bad_id_an_unknown_kind_and_an_existing_file(tmp_path):
    with pytest.raises(SkeletonError, match="cannot be an exercise id"):
        skeleton("no spaces")
    with pytest.raises(SkeletonError, match=r"did you mean 'pinhole_projection'\?"):
        skeleton("1z", "pinhole_projektion")
    runner = CliRunner()
    first = runner.invoke(main, ["new", "vp-01", "--set", str(tmp_path)])
    assert first.exit_code == 0 and f"cvgrade preview {tmp_path / 'vp-01.yaml'}" in first.output
    (tmp_path / "vp-01.yaml").write_text("my own work\n", encoding="utf-8")
    again = runner.invoke(main, ["new", "vp-01", "--set", str(tmp_path)])
    assert again.exit_code == 2 and "exists; pass --force" in again.output
    assert (tmp_path / "vp-01.yaml").read_text(encoding="utf-8") == "my own work\n"
    assert runner.invoke(main, ["new", "vp-01", "--set", str(tmp_path), "--force"]).exit_code == 0


def test_a_preview_holds_the_prompt_key_mistakes_detectors_and_samples():
    shown = preview_spec(EXTRAS / "pe-03.yaml")
    assert shown.ok and shown.exercise.id == "pe-03"
    assert [(entry.part, entry.value.text) for entry in shown.key] == [("homogeneous", "[7, 10, 3]"),
                                                                      ("point", "[7/3, 10/3]")]
    mistakes = {entry.name: (entry.part, entry.value.text, entry.credit) for entry in shown.mistakes}
    assert mistakes["divided_by_the_first"] == ("point", "[10/7, 3/7]", 0)
    assert mistakes["moved_c_without_its_sign"] == ("point", "[-7/3, -10/3]", 0.25)
    detectors = {label: [d.name for d in found] for label, _, found in shown.detectors}
    assert "swapped_coordinates" in detectors["the intersection as a cartesian point"]
    assert "swapped_coordinates" not in detectors["the intersection in homogeneous coordinates"]  # a 3-vector
    assert all("degrees_as_radians" not in names for names in detectors.values())  # no angle to misread
    assert len(shown.samples) == SAMPLES and len({sample.drawn for sample in shown.samples}) == SAMPLES


def test_a_preview_shows_a_spec_s_own_detector_settings_and_a_fixed_spec_s_lack_of_samples():
    shown = preview_spec(EXTRAS / "pe-08.yaml")
    [(_, _, detectors)] = shown.detectors
    [sign] = [detector for detector in detectors if detector.name == "sign_flip"]
    assert sign.own and sign.feedback.startswith("A distance is never negative")
    fixed = preview_spec(ROOT / "exercises" / "assignment-1" / "1b.yaml")
    assert fixed.samples == () and "No samples" in fixed.sample_note


def test_a_preview_for_a_student_shows_their_own_numbers(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no course config here: variants are off unless --config turns them on
    config = tmp_path / "course" / "cvgrade.toml"
    config.parent.mkdir()
    config.write_text('[variants]\nenabled = true\nsecret = "a-course-secret-for-tests"\n', encoding="utf-8")
    [printed] = api.preview(specs=[EXTRAS / "pe-01.yaml"])
    [theirs] = api.preview(specs=[EXTRAS / "pe-01.yaml"], student="ada", config=config)
    assert printed.drawn == () and theirs.drawn and "What ada sees" in theirs.student_note
    assert theirs.key[0].value != printed.key[0].value
    [unvaried] = api.preview(specs=[EXTRAS / "pe-01.yaml"], student="ada")
    assert unvaried.drawn == () and "does not turn variants on" in unvaried.student_note


def test_a_broken_spec_is_previewed_with_its_problems_and_the_command_exits_1(tmp_path):
    shutil.copyfile(PLANTED, tmp_path / "2d.yaml")
    output = tmp_path / "pages"
    output.mkdir()
    result = CliRunner().invoke(main, ["preview", str(tmp_path / "2d.yaml"), str(EXTRAS / "pe-05.yaml"),
                                       "--output", str(output)])
    assert result.exit_code == 1
    assert sorted(path.name for path in output.iterdir()) == ["2d.html", "pe-05.html"]  # a folder: a page each
    broken = (output / "2d.html").read_text(encoding="utf-8")
    assert "This spec does not load." in broken and "did you mean &#39;tolerance&#39;?" in broken
    assert "mistakes.0.credit: expected a number &lt;= 1" in broken
    assert "2d.yaml:20: mistakes.0.credit: expected a number <= 1, got 1.5" in result.output


@pytest.mark.slow
def test_the_preview_page_renders_in_chromium(tmp_path, chromium):
    page = tmp_path / "preview.html"
    shutil.copyfile(PLANTED, tmp_path / "2d.yaml")
    result = CliRunner().invoke(main, ["preview", str(EXTRAS), str(tmp_path / "2d.yaml"), "--output", str(page)])
    assert result.exit_code == 1  # the planted spec
    seen = look_at(chromium, page, tmp_path / "preview.png")
    assert seen["errors"] == []
    assert seen["requests"] == [seen["url"]], "the page must load nothing but itself"
    assert seen["title"] == f"Preview of {len(list(EXTRAS.glob('*.yaml'))) + 1} specs"
    assert seen["text"].count("As a student sees it") == len(list(EXTRAS.glob("*.yaml")))
    assert len(seen["boxes"]) > 100 and all(width > 0 and height > 0 for width, height in seen["boxes"])
    text = seen["text"]
    for expected in ("pe-06 A homography from four correspondences", "As a student sees it", "Sample variants",
                     "sample-3", "mapped_the_other_way", "Your matrix maps the b's to the a's",
                     "Generic detectors that apply", "transposed", "You filled H column by column",
                     "This spec does not load.", "(did you mean 'angle'?)"):
        assert expected in text, expected
