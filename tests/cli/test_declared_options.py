"""Shared options are declared once, and each LMS export's settings make its options, its [lms] keys and the docs' table."""

from __future__ import annotations

from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from cvgrader.cli import main
from cvgrader.io.course import CourseConfigError, load_course
from cvgrader.io.lms import LMS_SETTINGS, LmsSettings, Setting, Settings, parse_section, settings_table
from cvgrader.outputs.classwriters import CLASS_WRITERS

ROOT = Path(__file__).resolve().parents[2]
EXPORT_COMMANDS = (("grade",), ("regrade",), ("merge",), ("review", "import"))


def _command(path: tuple[str, ...]) -> click.Command:
    command: click.Command = main
    for name in path:
        assert isinstance(command, click.Group)
        command = command.commands[name]
    return command


def test_every_lms_export_declares_what_it_reads_and_each_setting_is_an_option_of_every_export_command() -> None:
    exports = {setting.export for setting in LMS_SETTINGS}
    assert exports == {"all", "canvas", "moodle", "blackboard"} and exports - {"all"} <= set(CLASS_WRITERS)
    for path in EXPORT_COMMANDS:
        options = {option for param in _command(path).params for option in param.opts}
        assert {setting.option for setting in LMS_SETTINGS} <= options, path


def test_the_docs_table_is_the_one_the_declarations_make() -> None:
    page = (ROOT / "docs" / "config.md").read_text(encoding="utf-8")
    assert settings_table() in page


def test_a_new_setting_is_parsed_from_the_config_and_refused_with_what_it_expects() -> None:
    mine = Settings()
    mine.declare(Setting("sakai_site", "The Sakai site id.", "site-1", "sakai"))
    mine.declare(Setting("format", "The file's format.", "csv", "sakai", choices=("csv", "xlsx")))
    assert parse_section({"sakai_site": 17, "format": "csv"}, settings=mine) == LmsSettings(sakai_site="17",
                                                                                          format="csv")
    with pytest.raises(ValueError, match=r"lms.format: expected one of csv, xlsx"):
        parse_section({"format": "pdf"}, settings=mine)
    with pytest.raises(ValueError, match=r"lms.title: unknown key; expected one of: format, sakai_site"):
        parse_section({"title": "x"}, settings=mine)
    with pytest.raises(Exception, match="already registered"):
        mine.declare(Setting("format", "again", "csv", "sakai"))
    assert "| `--sakai-site` | `lms.sakai_site` | sakai | text | The Sakai site id. |" in settings_table(settings=mine)


def test_a_setting_given_on_the_command_line_reaches_the_exports_as_the_config_would(tmp_path: Path) -> None:
    config = tmp_path / "cvgrade.toml"
    config.write_text('[lms]\nmoodle_identifier = "idnumber"\nexcused = ["ben"]\n', encoding="utf-8")
    assert load_course(config).lms == LmsSettings(moodle_identifier="idnumber", excused=("ben",))
    config.write_text('[lms]\nmoodle_identifier = "login"\n', encoding="utf-8")
    with pytest.raises(CourseConfigError, match="lms.moodle_identifier: expected one of username, idnumber, email"):
        load_course(config)
    refused = CliRunner().invoke(main, ["merge", str(tmp_path), "--out", str(tmp_path / "o"),
                                        "--moodle-identifier", "login"])
    assert refused.exit_code == 2 and "'login' is not one of 'username', 'idnumber', 'email'" in refused.output


@pytest.mark.parametrize("option, commands", [
    ("--exercises", ["key", "submit", "sheet", "schema", "grade", "regrade", "merge"]),
    ("--config", ["validate", "key", "submit", "sheet", "check", "grade", "regrade", "merge", "new", "preview"]),
    ("--force", ["submit", "sheet", "check", "new", "preview"]),
])
def test_a_shared_option_means_the_same_in_every_command(option: str, commands: list[str]) -> None:
    found = [next(param for param in _command((name,)).params if option in param.opts) for name in commands]
    assert len({(param.name, type(param.type), param.is_flag) for param in found}) == 1, option
